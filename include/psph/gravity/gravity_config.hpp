#pragma once
// Settings of self-gravity in a run (SelfGravity, GravityConstantInternal, TypeOfOpeningCriterion,
// ErrTolTheta, ErrTolForceAcc, SofteningGas; docs/gravity.md).
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

struct GravityConfig {
  bool on = false;             // SelfGravity
  GravityOptions options;      // G in internal units and the opening criterion
  double softening_gas = 0.0;  // SofteningGas: Plummer-equivalent eps of the gas (PartType0)
};

}  // namespace psph::gravity
