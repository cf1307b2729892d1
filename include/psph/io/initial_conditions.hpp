#pragma once
#include <mpi.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/thermal_variable.hpp"

namespace psph {

// Gas and collisionless particles read from a GADGET- or SWIFT-style HDF5 IC file or a GADGET
// binary IC file, with what the header says.
struct InitialConditions {
  std::string file;      // the file actually read (path, or path + ".hdf5")
  Particles particles;   // gas: id, pos, vel, mass, h and the thermal variable; other fields 0
  Collisionless collisionless;  // types 1-5, this rank's share: id, type, pos, vel, mass
  ThermalVariable thermal = ThermalVariable::energy;  // u in .internal_energy, A in .entropy
  bool has_smoothing_length = false;      // false: h = 0, to be found by the density loop
  std::optional<std::array<double, 3>> box_size;  // Header BoxSize (a scalar is a cube)
  std::optional<double> time;                     // Header Time
  std::uint64_t total_count = 0;  // gas particles in the file (all ranks together)
  std::uint64_t first_row = 0;    // the file row of particles[0] (0 for a serial read)
};

// Reads path, or path + ".hdf5" when path itself does not exist. A file without the HDF5
// signature whose first record marker is that of a GADGET binary file (format 1 or 2) is read
// by read_gadget_binary (gadget_binary.hpp). For HDF5, the thermal variable is u for
// an InternalEnergy(ies) dataset, A for Entropy(ies), and A for InternalEnergy when Header
// Flag_Entropy_ICs (scalar or per type) is non-zero, as in GADGET; InternalEnergy wins when
// both are present. Masses come from Masses, else from Header MassTable[k] when non-zero.
// PartType1..5 are the collisionless particles (ic_collisionless.hpp); a file holding some of
// them needs no PartType0.
// A BoxSize of 0 (GADGET's value for open boundaries) counts as absent.
// Throws psph::InputError("<file>: <object>: <problem>") for a missing or non-HDF5 file, a
// missing Header, PartType0 or required dataset, mismatched lengths, NaN/Inf, non-positive
// masses, negative u/A/h, duplicate IDs (over all types), particles of a type beyond 5, or
// multi-file ICs.
InitialConditions read_initial_conditions(const std::string& path);

// The same, collective over comm: each rank reads only its slice, the rows [N r / size,
// N (r + 1) / size) of the file (r its rank, N the particle count), by independent hyperslab
// reads, and returns them as .particles in file order (.first_row and .total_count say where they
// lie); likewise the slice of each collisionless type's rows as .collisionless. Every check of
// the serial read is made, duplicate IDs across slices included (an MPI sample sort of the IDs),
// and an error found on any rank is thrown on every rank: the InputError of the first bad
// dataset and, in it, of the lowest rank, i.e. the message a serial read gives.
// GADGET binary ICs are read whole by every rank, which then keeps its slice of the gas and of
// the collisionless particles.
InitialConditions read_initial_conditions(const std::string& path, MPI_Comm comm);

// For a periodic box, throws psph::InputError naming the first particle ID outside [0, L) and
// its position; does nothing for an open box.
void check_inside_box(const Particles& p, const Box& box, const std::string& file);
// The same for the collisionless particles (the dataset of each one's type).
void check_inside_box(const Collisionless& c, const Box& box, const std::string& file);

}  // namespace psph
