#pragma once
// G in psph's internal units: G_cgs M_unit T_unit^2 / L_unit^3 = G_cgs M_unit / (L_unit V_unit^2).
#include "psph/core/constants.hpp"
#include "psph/core/units.hpp"

namespace psph::gravity {

inline double gravitational_constant(const Units& units) {
  return constants::gravitational_constant_cgs * units.mass_g /
         (units.length_cm * units.velocity_cm_per_s * units.velocity_cm_per_s);
}

}  // namespace psph::gravity
