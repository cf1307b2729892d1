#pragma once
#include <array>

#include "psph/core/constants.hpp"

namespace psph {

// Quartic core-triangle kernel: the core-triangle construction of Read, Hayfield & Agertz 2010
// (RHA10) applied to the quartic B-spline M5 (Schoenberg 1946; Dehnen & Aly 2012, Table 1),
// rescaled to support h: s(q) = (1-q)^4 - 5 (3/5-q)^4 + 10 (1/5-q)^4 (truncated powers).
// RHA10's own quartic kernel, HOCT4, is a separately parametrised piecewise quartic with other
// knot positions; it is not reproduced here.
//
// Built from the derivative, so that w and dw/dq are an exact pair (psph's EOM is Lagrangian):
// s'' = 12(1-q)^2 - 60(3/5-q)^2 vanishes on [1/5, 3/5) where (1-q) = sqrt5 (3/5-q), i.e. at
// q_c = (5 - sqrt5)/10 = 0.2764 (on [0, 1/5) s'' = 72q^2 - 24/5 < 0, no extremum there), with
// s'(q_c) = -(12 + 4 sqrt5)/25 and s(q_c) = (14 + 6 sqrt5)/125. The kernel keeps s' for
// q >= q_c and s'(q_c) inside; integrating inwards from w(1) = 0 gives the linear core
// (34 + 10 sqrt5)/125 - (12 + 4 sqrt5)/25 q. The 1/5 knot lies inside the core and drops out.
// dw/dq and d2w/dq2 are continuous at q_c. Normalising 4 pi norm int_0^1 q^2 s dq = 1 gives
// norm = 1640625 / (16 pi (2422 + 425 sqrt5)).
//
// Default 128 neighbours. The triangle core removes the pairing bound on N_ngb, and core-triangle
// kernels need more neighbours than splines for the same gradient error because of their central
// bias (Hopkins 2012, footnote 9), so matching only the resolution of the cubic spline at 32
// (equal standard deviation, N_ngb = 43) is too few. 128 is psph's quintic-spline default and
// Hopkins' choice for the cubic core-triangle kernel (his Fig. 4); its resolution length
// sigma = (int r^2 W d^3r)^(1/2) = 0.428 h then equals that of the cubic spline with 94
// neighbours. Read et al. and Hopkins
// use 442 with HOCT4; set DesNumNgb for that.
struct CoreTriangleQuartic {
  static constexpr const char* name = "core-triangle-quartic";
  static constexpr double default_num_ngb = 128.0;
  static constexpr double sqrt5 = 2.23606797749978969641;
  static constexpr double core_radius = (5.0 - sqrt5) / 10.0;
  static constexpr double norm =  // 4 pi int q^2 w dq = 1
      1640625.0 / (16.0 * constants::pi * (2422.0 + 425.0 * sqrt5));
  static constexpr std::array<double, 2> knots{core_radius, 0.6};

  static double w(double q) {
    if (q < core_radius) return norm * (core_value - core_slope * q);  // RHA10 linear core
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    double s = (t * t) * (t * t);
    if (q < knots[1]) {
      const double u = knots[1] - q;
      s -= 5.0 * (u * u) * (u * u);
    }
    return norm * s;
  }
  static double dw_dq(double q) {
    if (q < core_radius) return -norm * core_slope;  // RHA10 core: s'(q_c) held constant
    if (q >= 1.0) return 0.0;
    const double t = 1.0 - q;
    double s = -4.0 * t * t * t;
    if (q < knots[1]) {
      const double u = knots[1] - q;
      s += 20.0 * u * u * u;
    }
    return norm * s;
  }

 private:
  static constexpr double core_value = (34.0 + 10.0 * sqrt5) / 125.0;
  static constexpr double core_slope = (12.0 + 4.0 * sqrt5) / 25.0;
};

}  // namespace psph
