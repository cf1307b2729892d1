#pragma once
#include <array>
#include <cstdint>

#include "psph/core/box.hpp"
#include "psph/core/units.hpp"
#include "psph/gravity/gravity_config.hpp"
#include "psph/params/param_set.hpp"

namespace psph {

// Throws InputError (naming the key) for SelfGravity 1 in a periodic box without PMGridSize or
// without any Softening<Type> key. Run before the ICs are read.
void check_gravity_params(const params::ParamSet& params);

// Particles of each GADGET type in the ICs (or a restart set).
using TypeCounts = std::array<std::uint64_t, gravity::num_particle_types>;

// Throws InputError (naming the key) if the ICs hold collisionless particles without
// SelfGravity 1, or with SelfGravity 1 a type whose Softening<Type> is not given. counts: the
// particles of each type on all ranks together. Run after the ICs are read, before any output.
void check_particle_types(const params::ParamSet& params, const TypeCounts& counts);

// Self-gravity settings from SelfGravity, GravityConstantInternal (0: G from the units),
// TypeOfOpeningCriterion, ErrTolTheta, ErrTolForceAcc and the Softening<Type> keys given, and in
// a periodic box PMGridSize, TreePMSplitScale and TreePMCutoff (check_gravity_params applied;
// InputError for a periodic box that is not a cube or a cut-off beyond half the mesh).
gravity::GravityConfig gravity_config_from_params(const params::ParamSet& params,
                                                  const Units& units, const Box& box);

}  // namespace psph
