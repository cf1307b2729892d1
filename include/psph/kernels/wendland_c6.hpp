#pragma once
#include <array>

#include "psph/core/constants.hpp"

namespace psph {

// Wendland (1995) C6 kernel in 3D: w = norm (1-q)^8 (1 + 8q + 25q^2 + 32q^3). Default 300
// neighbours.
struct WendlandC6 {
  static constexpr const char* name = "wendland-c6";
  static constexpr double default_num_ngb = 300.0;
  static constexpr double norm = 1365.0 / (64.0 * constants::pi);  // Dehnen & Aly 2012, Tab. 1
  static constexpr std::array<double, 0> knots{};

  static double w(double q) {
    if (q >= 1.0) return 0.0;
    const double t2 = (1.0 - q) * (1.0 - q);
    const double t4 = t2 * t2;
    return norm * t4 * t4 * (1.0 + q * (8.0 + q * (25.0 + 32.0 * q)));  // D&A 2012, Table 1
  }
  static double dw_dq(double q) {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    const double t2 = t * t;
    // Derivative of Dehnen & Aly 2012, Table 1: -22 q (1-q)^7 (1 + 7q + 16q^2).
    return -22.0 * norm * q * t2 * t2 * t2 * t * (1.0 + q * (7.0 + 16.0 * q));
  }
};

}  // namespace psph
