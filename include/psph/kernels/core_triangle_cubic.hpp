#pragma once
#include <array>

#include "psph/core/constants.hpp"
#include "psph/kernels/cubic_spline.hpp"

namespace psph {

// Cubic core-triangle kernel (Read, Hayfield & Agertz 2010): the cubic spline with its
// centre replaced by a linear core, so that |dw/dq| stays finite as q -> 0 and close pairs repel
// (no pairing instability).
//
// Built from the derivative, so that w and dw/dq are an exact pair (psph's EOM is Lagrangian):
// the spline shape s(q) = 1 - 6q^2 + 6q^3 (q < 1/2), 2(1-q)^3 (q < 1) has s'(q) = -12q + 18q^2,
// whose extremum (s'' = 0) is at q_c = 1/3 with s'(q_c) = -2. The kernel keeps s' for q >= q_c and
// s' = -2 inside; integrating inwards from w(1) = 0 gives s(q) outside and 11/9 - 2q inside.
// The core radius at the extremum makes dw/dq continuous and, as s''(q_c) = 0, also d2w/dq2.
// Normalising 4 pi norm int_0^1 q^2 s dq = 1 gives norm = 29160 / (3661 pi).
// Default 32 neighbours, as for the cubic spline: outside the core the two shapes coincide and
// their standard deviations differ by 0.2% (0.4734 h against 0.4743 h).
struct CoreTriangleCubic {
  static constexpr const char* name = "core-triangle-cubic";
  static constexpr double default_num_ngb = 32.0;
  static constexpr double core_radius = 1.0 / 3.0;
  static constexpr double norm = 29160.0 / (3661.0 * constants::pi);  // 4 pi int q^2 w dq = 1
  static constexpr std::array<double, 2> knots{core_radius, 0.5};

  static double w(double q) {
    if (q < core_radius) return norm * (11.0 / 9.0 - 2.0 * q);  // RHA10 core: linear inside q_c
    return outer_scale * CubicSpline::w(q);
  }
  static double dw_dq(double q) {
    if (q < core_radius) return -2.0 * norm;  // RHA10 core: s'(q_c) held constant
    return outer_scale * CubicSpline::dw_dq(q);
  }

 private:
  static constexpr double outer_scale = norm / CubicSpline::norm;  // = 3645/3661
};

}  // namespace psph
