#pragma once
#include <array>

#include "psph/core/constants.hpp"

namespace psph {

// Cubic B-spline M4 (Monaghan & Lattanzio 1985) in GADGET-2's normalisation (Springel 2005, eq. 4).
struct CubicSpline {
  static constexpr const char* name = "cubic-spline";
  static constexpr double default_num_ngb = 32.0;
  static constexpr double norm = 8.0 / constants::pi;
  static constexpr std::array<double, 1> knots{0.5};

  static double w(double q) {
    if (q < 0.5) return norm * (1.0 - 6.0 * q * q + 6.0 * q * q * q);
    const double t = 1.0 - q;
    return q < 1.0 ? norm * 2.0 * t * t * t : 0.0;
  }
  static double dw_dq(double q) {
    if (q < 0.5) return norm * q * (-12.0 + 18.0 * q);
    const double t = 1.0 - q;
    return q < 1.0 ? -norm * 6.0 * t * t : 0.0;
  }
};

}  // namespace psph
