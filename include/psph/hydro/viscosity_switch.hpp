#pragma once
// The shock indicator of the Cullen & Dehnen (2010, MNRAS 408, 669; CD10) viscosity switch
// (ArtViscScheme cullen-dehnen), as small pure functions. h is read as the kernel support radius
// (W = 0 for r >= h) throughout. How psph applies it:
//  - the density loop estimates d(div v)/dt and raises alpha_i to alpha_loc,i when below it
//    (CD10 eq. 14, 16): alpha is at its shock value the first step the indicator fires;
//  - evolve_alpha() relaxes alpha towards alpha_min on tau = ArtViscDecayTime h / c (CD10 eq. 16
//    with tau = h / (2 l v_sig), l = 1 / (2 ArtViscDecayTime), and v_sig -> c away from shocks,
//    which is where the decay acts). CD10 relax towards alpha_loc instead; since the density loop
//    lifts alpha back to alpha_loc at every evaluation, the two differ only while
//    alpha_min < alpha_loc < alpha, inside a shock front, for a few steps of ~1% of tau;
//  - the pairs carry no second shear limiter (pair_shear_limiter).
#include <algorithm>
#include <array>

#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/pair_terms.hpp"

namespace psph {

// Velocity-gradient tensor V_ab = dv_b / dx_a of one particle, stored row-major (index 3a + b).
using VelocityGradient = std::array<double, 9>;

// The Lagrangian rate of the velocity divergence, d(div v)/dt = div a - tr(V V), the trace of
// dV/dt = grad a - V V (CD10 appendix B): it needs accelerations, not a previous div v.
inline double divergence_rate(double div_a, const VelocityGradient& v) {
  double trace = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) trace += v[3 * a + b] * v[3 * b + a];
  return div_a - trace;
}

// alpha_loc = alpha_max h^2 A / (v_sig^2 + h^2 A) with A = xi max(-d(div v)/dt, 0) (CD10 eq.
// 13-14). xi is the shear limiter: CD10 eq. 18 there, the Balsara (1989) factor here (1 with
// BalsaraSwitch off). v_sig is the particle's signal velocity (CD10 eq. 15).
inline double cullen_dehnen_alpha_loc(double alpha_max, double h, double v_sig, double div_rate,
                                      double xi) {
  const double h2a = h * h * xi * std::max(-div_rate, 0.0);
  return h2a > 0.0 ? alpha_max * h2a / (v_sig * v_sig + h2a) : 0.0;
}

// The shear limiter on each pair's alpha_ij (viscosity_alpha_ij): the Balsara factor for the
// Morris-Monaghan and constant schemes with BalsaraSwitch on; 1 for Cullen & Dehnen, whose alpha
// is already limited through xi in its source (CD10 eq. 13-18), so a second factor on the pair
// would limit it twice.
inline double pair_shear_limiter(const ViscosityConfig& v, double div_v, double curl_v, double c,
                                 double h) {
  if (!v.balsara || v.scheme == ViscosityScheme::cullen_dehnen) return 1.0;
  return balsara_factor(div_v, curl_v, c, h);
}

}  // namespace psph
