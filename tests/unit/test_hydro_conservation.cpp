// Momentum and angular momentum of one force evaluation (viscosity on, per-particle alpha):
// every pair force is antisymmetric and central, so sum m a = 0 and sum r x m a = 0 to roundoff.
// For pressure-energy also the instantaneous energy budget sum m v . a + sum m du/dt = 0.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

// A disordered, moving blob in an open box, off the origin so that r x F is not small:
// n^3 jittered lattice points inside a ball, masses and thermal state varying, random
// velocities (compressing and receding pairs) and random alpha in [alpha_min, alpha_max].
Particles moving_blob(const HydroConfig& cfg) {
  std::mt19937_64 rng(1997);
  Particles lattice = stretched_lattice(9, 0.0, 0.4, rng);
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < lattice.size(); ++i) {
    double r2 = 0.0;
    for (int a = 0; a < 3; ++a) r2 += std::pow(lattice.pos[a][i] - 0.5, 2);
    if (r2 < 0.25) keep.push_back(i);
  }
  Particles p = make_gas(keep.size());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::array<double, 3> centre{3.0, -2.0, 1.0};
  for (std::size_t k = 0; k < keep.size(); ++k)
    for (int a = 0; a < 3; ++a) {
      p.pos[a][k] = centre[a] + lattice.pos[a][keep[k]];
      p.vel[a][k] = 0.5 * u(rng);
    }
  vary_masses_and_thermal(p, rng);
  guess_h(p, 4.0 * constants::pi / 3.0 * 0.125, cfg.num_ngb);
  start_state(p, cfg);
  for (double& a : p.alpha)
    a = cfg.viscosity.alpha_min + 0.5 * (1.0 + u(rng)) * cfg.viscosity.alpha;
  return p;
}

struct Budget {
  double momentum, momentum_scale;  // |sum F|, sum |F|
  double angular, angular_scale;    // |sum r x F|, sum |r x F|
  double power, power_scale;        // |sum m (v . a + du/dt)|, sum |m v . a|
};

Budget budget(const Particles& p) {
  Budget b{};
  std::array<double, 3> f_sum{}, l_sum{};
  double power = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double m = p.mass[i];
    const std::array<double, 3> f{m * p.acc[0][i], m * p.acc[1][i], m * p.acc[2][i]};
    const std::array<double, 3> r{p.pos[0][i], p.pos[1][i], p.pos[2][i]};
    const std::array<double, 3> l{r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2],
                                  r[0] * f[1] - r[1] * f[0]};
    for (int a = 0; a < 3; ++a) f_sum[a] += f[a], l_sum[a] += l[a];
    b.momentum_scale += std::hypot(f[0], f[1], f[2]);
    b.angular_scale += std::hypot(l[0], l[1], l[2]);
    const double work = f[0] * p.vel[0][i] + f[1] * p.vel[1][i] + f[2] * p.vel[2][i];
    power += work + m * p.dthermal_dt[i];
    b.power_scale += std::abs(work);
  }
  b.momentum = std::hypot(f_sum[0], f_sum[1], f_sum[2]);
  b.angular = std::hypot(l_sum[0], l_sum[1], l_sum[2]);
  b.power = std::abs(power);
  return b;
}

Budget evaluate_blob(const HydroConfig& cfg) {
  Particles p = moving_blob(cfg);
  const Box box{{1.0, 1.0, 1.0}, false};
  auto solver = make_hydro_solver(cfg);
  Octree tree;
  evaluate(*solver, p, tree, box);
  return budget(p);
}

HydroConfig viscous(const Scheme& s) {
  HydroConfig cfg = config_for(s);
  cfg.max_ngb_deviation = 1e-6;  // conservation does not depend on how well h is solved
  cfg.viscosity.scheme = ViscosityScheme::morris_monaghan;
  cfg.viscosity.balsara = true;
  return cfg;
}

class HydroConservation : public testing::TestWithParam<Scheme> {};

// Each pair term is computed with commutative operations only, so the two sides of a pair are
// bitwise opposite; what remains is the roundoff of summing ~10^2 terms per particle and of
// a = F/m, i.e. ~1e-16 * sqrt(N) relative: 1e-12 is a roundoff-level bound.
TEST_P(HydroConservation, MomentumAndAngularMomentumToRoundoff) {
  const Budget b = evaluate_blob(viscous(GetParam()));
  std::printf("[ conserve ] %-26s |sum F|/sum|F| = %.2e  |sum r x F|/sum|r x F| = %.2e\n",
              GetParam().name.c_str(), b.momentum / b.momentum_scale, b.angular / b.angular_scale);
  EXPECT_LE(b.momentum, 1e-12 * b.momentum_scale);
  EXPECT_LE(b.angular, 1e-12 * b.angular_scale);
}

// For u formulations the energy equation is the pairwise counterpart of the EOM (docs/equations.md)
// and the viscous heating that of the viscous force: the total power vanishes to roundoff.
TEST_P(HydroConservation, EnergyRateBalancesForPressureEnergy) {
  if (GetParam().formulation != SphFormulation::pressure_energy) GTEST_SKIP();
  const Budget b = evaluate_blob(viscous(GetParam()));
  std::printf("[ conserve ] %-26s |dE/dt| / sum|m v.a| = %.2e\n", GetParam().name.c_str(),
              b.power / b.power_scale);
  EXPECT_LE(b.power, 1e-12 * b.power_scale);
}

INSTANTIATE_TEST_SUITE_P(SixSchemes, HydroConservation, testing::ValuesIn(exact_schemes()),
                         scheme_name);

// Power of the test: the Morris (1996) gradient (P_j - P_i) / (rho_i rho_j) is not antisymmetric
// and must show a momentum error far above roundoff on the same particles.
TEST(HydroConservationMorris96, MomentumIsNotConserved) {
  const Budget b = evaluate_blob(
      viscous({SphFormulation::density_entropy, SmoothingLengthWeight::same, "morris96",
               EquationOfState::adiabatic, PressureGradient::morris96}));
  std::printf("[ conserve ] morris96                   |sum F|/sum|F| = %.2e\n",
              b.momentum / b.momentum_scale);
  EXPECT_GT(b.momentum, 1e-6 * b.momentum_scale);
}

}  // namespace
}  // namespace psph::test
