// The Morris & Monaghan (1997) alpha evolution (hydro/viscosity_alpha.hpp) against a fine-step
// Runge-Kutta solution of its ODE.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

// d alpha/dt = -(alpha - alpha_min)/tau + S (alpha_max - alpha), S = max(-div v, 0), tau = f h / c.
double rk4_alpha(double alpha, double div_v, double h, double c, const ViscosityConfig& v,
                 double dt, int steps) {
  const double tau = v.decay_factor * h / c, s = std::max(-div_v, 0.0);
  const auto rate = [&](double a) { return -(a - v.alpha_min) / tau + s * (v.alpha - a); };
  const double k = dt / steps;
  for (int n = 0; n < steps; ++n) {
    const double k1 = rate(alpha), k2 = rate(alpha + 0.5 * k * k1), k3 = rate(alpha + 0.5 * k * k2),
                 k4 = rate(alpha + k * k3);
    alpha += k / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return alpha;
}

TEST(HydroViscosityAlpha, AlphaEvolutionSolvesTheMorrisMonaghanEquation) {
  ViscosityConfig v;  // alpha_max 1, alpha_min 0.05, tau = 5 h / c
  Particles p = make_gas(3);
  const double div[3] = {0.0, -3.0, 40.0};  // decay only; growth; expansion (decay only)
  for (int i = 0; i < 3; ++i) {
    p.alpha[i] = 0.5, p.div_v[i] = div[i], p.h[i] = 0.1, p.sound_speed[i] = 2.0;
  }
  const double dt = 0.3;  // > tau = 0.25: the update must be stable for any dt
  evolve_alpha(p, all_indices(p), equal_steps(p.size(), dt), v);
  for (int i = 0; i < 3; ++i) {
    // RK4 with 1e4 steps has error ~(dt/1e4 / tau)^4 ~ 1e-17: a reference to roundoff.
    const double reference = rk4_alpha(0.5, div[i], 0.1, 2.0, v, dt, 10000);
    EXPECT_NEAR(p.alpha[i], reference, 1e-12) << "particle " << i;
    EXPECT_GE(p.alpha[i], v.alpha_min);
    EXPECT_LE(p.alpha[i], v.alpha);
  }
}

}  // namespace
}  // namespace psph::test
