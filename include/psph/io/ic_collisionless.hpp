#pragma once
// The collisionless particles of an HDF5 IC file: GADGET's PartType1..PartType5 groups, each
// with ParticleIDs, Coordinates, Velocities and Masses (or Header MassTable[k] > 0).
#include "psph/core/collisionless.hpp"
#include "psph/io/hdf5_location.hpp"
#include "psph/io/ic_header.hpp"
#include "psph/ranks/ranks.hpp"

namespace psph {

// This rank's share of the particles of types 1-5: of each type's group the rows
// [N r / R, N (r + 1) / R) (r the rank, R the ranks, N the group's rows; on one process every
// row), in type order and file order within a type. Collective over ranks. Throws, on every rank,
// psph::InputError("<file>: <object>: <problem>") for a type the header counts without its group,
// a missing or misshapen dataset, NaN/Inf, a non-positive mass, or a type without Masses whose
// MassTable entry is 0 (the first bad dataset's error, as a serial read reports it). An empty
// group holds no particles.
Collisionless read_collisionless_types(const h5::Location& root, const IcHeader& header,
                                       const Ranks& ranks);

}  // namespace psph
