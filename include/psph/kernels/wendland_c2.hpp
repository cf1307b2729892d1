#pragma once
#include <array>

#include "psph/core/constants.hpp"

namespace psph {

// Wendland (1995) C2 kernel in 3D: w = norm (1-q)^4 (1+4q). Stable against pairing at any
// neighbour number (Dehnen & Aly 2012); default 100 neighbours.
struct WendlandC2 {
  static constexpr const char* name = "wendland-c2";
  static constexpr double default_num_ngb = 100.0;
  static constexpr double norm = 21.0 / (2.0 * constants::pi);  // Dehnen & Aly 2012, Table 1 (3D)
  static constexpr std::array<double, 0> knots{};

  static double w(double q) {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    return norm * (t * t) * (t * t) * (1.0 + 4.0 * q);  // Dehnen & Aly 2012, Table 1
  }
  static double dw_dq(double q) {
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    return -20.0 * norm * q * t * t * t;  // derivative of Dehnen & Aly 2012, Table 1
  }
};

}  // namespace psph
