// The integrator pieces on their own: Morris & Monaghan (1997) alpha evolution against a
// fine-step Runge-Kutta solution of its ODE, periodic wrapping in drift, and the RunErrors of
// the Courant limiter and of a kick that would make the thermal variable non-positive.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "psph/core/error.hpp"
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

TEST(HydroLeapfrog, AlphaEvolutionSolvesTheMorrisMonaghanEquation) {
  ViscosityConfig v;  // alpha_max 1, alpha_min 0.05, tau = 5 h / c
  Particles p = make_gas(3);
  const double div[3] = {0.0, -3.0, 40.0};  // decay only; growth; expansion (decay only)
  for (int i = 0; i < 3; ++i) {
    p.alpha[i] = 0.5, p.div_v[i] = div[i], p.h[i] = 0.1, p.sound_speed[i] = 2.0;
  }
  const double dt = 0.3;  // > tau = 0.25: the update must be stable for any dt
  evolve_alpha(p, all_indices(p), dt, v);
  for (int i = 0; i < 3; ++i) {
    // RK4 with 1e4 steps has error ~(dt/1e4 / tau)^4 ~ 1e-17: a reference to roundoff.
    const double reference = rk4_alpha(0.5, div[i], 0.1, 2.0, v, dt, 10000);
    EXPECT_NEAR(p.alpha[i], reference, 1e-12) << "particle " << i;
    EXPECT_GE(p.alpha[i], v.alpha_min);
    EXPECT_LE(p.alpha[i], v.alpha);
  }
}

TEST(HydroLeapfrog, DriftWrapsIntoThePeriodicBox) {
  Particles p = make_gas(2);
  const Box box{{1.0, 2.0, 3.0}, true};
  p.pos[0] = {0.95, 0.05}, p.pos[1] = {1.9, 0.1}, p.pos[2] = {2.9, 0.1};
  p.vel[0] = {1.0, -1.0}, p.vel[1] = {1.0, -1.0}, p.vel[2] = {1.0, -1.0};
  p.thermal_pred = {1.0, 1.0};
  drift(p, 0.2, box, ThermalVariable::entropy);
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(p.pos[a][i], 0.0);
      EXPECT_LT(p.pos[a][i], box.size[a]);
    }
  EXPECT_NEAR(p.pos[0][0], 0.15, 1e-15);
  EXPECT_NEAR(p.pos[2][1], 2.9, 1e-15);
}

TEST(HydroLeapfrog, TimestepBelowMinimumNamesTheParticle) {
  Particles p = make_gas(4);
  for (int i = 0; i < 4; ++i) p.h[i] = 0.1, p.vsig_max[i] = 1.0;
  p.vsig_max[2] = 1e6;  // ID 3
  const CourantStep step = courant_timestep(p, all_indices(p), 0.15);
  EXPECT_EQ(step.particle, 2u);
  EXPECT_DOUBLE_EQ(step.dt, 2.0 * 0.15 * 0.1 / 1e6);  // 2 C h / v_sig
  EXPECT_DOUBLE_EQ(limit_timestep(step, 1e-9, 0.0, p), 1e-9);
  try {
    limit_timestep(step, 1.0, 1e-6, p);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle ID 3 "), std::string::npos) << e.what();
  }
}

TEST(HydroLeapfrog, KickNeverMakesTheThermalVariableNonPositive) {
  Particles p = make_gas(3);
  p.internal_energy = {1.0, 1.0, 1.0};
  p.dthermal_dt = {-1.0, -30.0, 5.0};  // ID 2 would reach -2 over dt = 0.1
  try {
    kick(p, all_indices(p), 0.1, ThermalVariable::energy);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle ID 2 "), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace psph::test
