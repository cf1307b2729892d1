// IC conversion u -> A and the reverse bookkeeping: the thermal energy that the EOM conserves,
// sum m P dV / ((gamma-1) m) from the formulation's own volume, must reproduce the IC's sum m u.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "psph/hydro/conserved_totals.hpp"
#include "psph/kernels/kernel.hpp"
#include "psph/hydro/thermal_state.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

struct Gas {
  Particles p;
  Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  std::unique_ptr<HydroSolver> solver;
  HydroConfig cfg;

  explicit Gas(const Scheme& s) : cfg(config_for(s)) {
    std::mt19937_64 rng(2012);
    p = stretched_lattice(8, 0.8, 0.3, rng);
    vary_masses_and_thermal(p, rng);  // u varies by 2x particle to particle: strong disorder
    for (double& a : p.entropy) a = 0.0;  // the IC has no entropy
    guess_h(p, 1.0, cfg.num_ngb);
    start_state(p, cfg);
    solver = make_hydro_solver(cfg);
    tree.build(p.pos, p.h, p.mass, box);
  }
  void update_density() { solver->density(p, tree, box, all_indices(p)); }
};

// u_i = P_i dV_i / ((gamma-1) m_i) recomputed by brute force from the A the code set and the
// code's h (checked in test_hydro_smoothing_length): y_i = sum_j x_j W(r_ij, h_i) over all
// particles, x = m or m A^(1/gamma), P = A (m y / x)^gamma (Hopkins 2012 eq. 8, 19; §2.1).
double brute_force_u(const Gas& g, std::size_t i) {
  const Particles& p = g.p;
  const double gamma = g.cfg.gamma;
  const bool pressure_entropy = g.cfg.formulation == SphFormulation::pressure_entropy;
  const auto x = [&](std::size_t j) {
    return pressure_entropy ? p.mass[j] * std::pow(p.entropy[j], 1.0 / gamma) : p.mass[j];
  };
  double y = 0.0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    double r2 = 0.0;
    for (int a = 0; a < 3; ++a) r2 += std::pow(g.box.wrap(p.pos[a][i] - p.pos[a][j], a), 2);
    y += x(j) * kernel_w<CubicSpline>(std::sqrt(r2), 1.0 / p.h[i]);
  }
  const double rho_bar = p.mass[i] * y / x(i);
  return p.entropy[i] * std::pow(rho_bar, gamma - 1.0) / (gamma - 1.0);
}

double total_ic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) e += p.mass[i] * p.internal_energy[i];
  return e;
}

class HydroThermalState : public testing::TestWithParam<Scheme> {};

TEST_P(HydroThermalState, EntropyFromEnergyReproducesTheIcEnergy) {
  Gas g(GetParam());
  const std::vector<double> u_ic = g.p.internal_energy;
  const double e_ic = total_ic_energy(g.p);
  const int updates = initialize_thermal_state(g.p, g.cfg, [&] { g.update_density(); });
  const double e = conserved_totals(g.p, g.cfg).thermal;
  double worst = 0.0;
  const bool entropy = evolved_field(g.cfg).variable == ThermalVariable::entropy;
  for (std::size_t i = 0; i < g.p.size(); ++i) {
    const double u = entropy ? brute_force_u(g, i) : g.p.thermal_pred[i];
    worst = std::max(worst, std::abs(u / u_ic[i] - 1.0));
  }
  std::printf("[ thermal  ] %-26s %2d density updates: |E/E_ic - 1| = %.2e, "
              "max |u/u_ic - 1| = %.2e\n",
              GetParam().name.c_str(), updates, std::abs(e / e_ic - 1.0), worst);
  // Converged to |ln(u/u_ic)| <= 1e-10 per particle (default tolerance); the brute-force sum
  // differs from the code's by roundoff (~1e-15) and h, solved to 1e-10 on N ~ 32 (~1e-12).
  EXPECT_LE(worst, 1.1e-10);
  EXPECT_LE(std::abs(e / e_ic - 1.0), 1e-6);
  // density-entropy: rho does not depend on A, so one update after the first density is exact.
  if (GetParam().formulation == SphFormulation::density_entropy) {
    EXPECT_EQ(updates, 2);
  }
  // The snapshot's InternalEnergy is the consistent u again.
  update_thermal_bookkeeping(g.p, g.cfg);
  for (std::size_t i = 0; i < g.p.size(); ++i)
    EXPECT_NEAR(g.p.internal_energy[i], u_ic[i], 1.1e-10 * u_ic[i]);
}

// pressure-energy evolves u itself; the bookkeeping entropy A = P (dV/m)^gamma must give back
// P = A (m/dV)^gamma (roundoff of two pow calls).
TEST_P(HydroThermalState, BookkeepingEntropyReproducesThePressure) {
  if (GetParam().formulation != SphFormulation::pressure_energy) GTEST_SKIP();
  Gas g(GetParam());
  initialize_thermal_state(g.p, g.cfg, [&] { g.update_density(); });
  for (std::size_t i = 0; i < g.p.size(); ++i) {
    const double rho_bar = g.p.mass[i] * g.p.y[i] / g.p.weight[i];
    EXPECT_NEAR(g.p.entropy[i] * std::pow(rho_bar, g.cfg.gamma), g.p.pressure[i],
                1e-13 * g.p.pressure[i]);
  }
}

INSTANTIATE_TEST_SUITE_P(SixSchemes, HydroThermalState, testing::ValuesIn(exact_schemes()),
                         scheme_name);

}  // namespace
}  // namespace psph::test
