#pragma once
#include "psph/core/units.hpp"
#include "psph/gravity/gravity_config.hpp"
#include "psph/params/param_set.hpp"

namespace psph {

// Throws InputError (naming the key) for SelfGravity 1 in a periodic box (TreePM does not exist
// yet), without SofteningGas, or on more than one MPI rank (the tree walk does not yet import
// other ranks' particles). Run before the ICs are read.
void check_gravity_params(const params::ParamSet& params, int num_ranks);

// Self-gravity settings from SelfGravity, GravityConstantInternal (0: G from the units),
// TypeOfOpeningCriterion, ErrTolTheta, ErrTolForceAcc and SofteningGas (the checks above but
// the rank count applied).
gravity::GravityConfig gravity_config_from_params(const params::ParamSet& params,
                                                  const Units& units);

}  // namespace psph
