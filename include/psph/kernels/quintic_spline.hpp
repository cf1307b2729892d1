#pragma once
#include <array>

#include "psph/core/constants.hpp"

namespace psph {

// Quintic B-spline M6 (Schoenberg 1946) rescaled to support radius h: the sum of truncated powers
// (1-q)^5 - 6 (2/3-q)^5 + 15 (1/3-q)^5, each term present while its base is positive.
// Default 128 neighbours as in Hopkins 2012 (sect. 3.3).
struct QuinticSpline {
  static constexpr const char* name = "quintic-spline";
  static constexpr double default_num_ngb = 128.0;
  static constexpr double norm = 2187.0 / (40.0 * constants::pi);  // Dehnen & Aly 2012, Tab. 1
  static constexpr std::array<double, 2> knots{1.0 / 3.0, 2.0 / 3.0};

  static double w(double q) {
    if (q >= 1.0) return 0.0;
    double s = pow5(1.0 - q);
    if (q < knots[1]) s -= 6.0 * pow5(knots[1] - q);
    if (q < knots[0]) s += 15.0 * pow5(knots[0] - q);
    return norm * s;
  }
  static double dw_dq(double q) {
    if (q >= 1.0) return 0.0;
    double s = -5.0 * pow4(1.0 - q);
    if (q < knots[1]) s += 30.0 * pow4(knots[1] - q);
    if (q < knots[0]) s -= 75.0 * pow4(knots[0] - q);
    return norm * s;
  }

 private:
  static double pow4(double x) { return (x * x) * (x * x); }
  static double pow5(double x) { return pow4(x) * x; }
};

}  // namespace psph
