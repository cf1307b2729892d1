#pragma once
#include <array>

#include "psph/core/constants.hpp"

namespace psph {

// Wendland (1995) C4 kernel in 3D: w = norm (1-q)^6 (1 + 6q + 35/3 q^2). Default 200 neighbours.
struct WendlandC4 {
  static constexpr const char* name = "wendland-c4";
  static constexpr double default_num_ngb = 200.0;
  static constexpr double norm = 495.0 / (32.0 * constants::pi);  // Dehnen & Aly 2012, Table 1 (3D)
  static constexpr std::array<double, 0> knots{};

  static double w(double q) {
    if (q >= 1.0) return 0.0;
    const double t2 = (1.0 - q) * (1.0 - q);
    return norm * t2 * t2 * t2 * (1.0 + q * (6.0 + q * (35.0 / 3.0)));  // D&A 2012, Table 1
  }
  static double dw_dq(double q) {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    const double t2 = t * t;
    // Derivative of Dehnen & Aly 2012, Table 1: -(56/3) q (1-q)^5 (1+5q).
    return -(56.0 / 3.0) * norm * q * t2 * t2 * t * (1.0 + 5.0 * q);
  }
};

}  // namespace psph
