// Energy conservation of the integrated scheme (KDK leapfrog + density + force loops): on a smooth
// adiabatic flow the total-energy error over a fixed time is the O(dt^2) truncation error of the
// second-order integrator, so it falls ~4x per halving of dt; the EOM itself conserves energy
// exactly. With viscosity on, viscous heating must balance the kinetic-energy loss equally well.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "psph/hydro/conserved_totals.hpp"
#include "global_kdk_step.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

constexpr double end_time = 0.25;  // a quarter of the sound-crossing time of the box

// A standing sound wave v_x = 0.1 c sin(2 pi x) on a jittered 8^3 lattice (periodic unit box),
// masses +-10%, u (or the A of rho = 1) varying smoothly by +-20%: smooth, with particle noise.
Particles sound_wave(const HydroConfig& cfg) {
  std::mt19937_64 rng(1989);
  Particles p = stretched_lattice(8, 0.0, 0.08, rng);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double c = std::sqrt(cfg.gamma * (cfg.gamma - 1.0));  // u = 1
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.mass[i] = (1.0 + 0.1 * u(rng)) / p.size();
    // +-20% smooth thermal variation across y (not in pressure balance: it drives flow too)
    const double theta = 1.0 + 0.2 * std::sin(2.0 * constants::pi * p.pos[1][i]);
    p.internal_energy[i] = theta;
    p.entropy[i] = (cfg.gamma - 1.0) * theta;  // A = (gamma-1) u / rho^(gamma-1) at rho = 1
    p.vel[0][i] = 0.1 * c * std::sin(2.0 * constants::pi * p.pos[0][i]);
  }
  guess_h(p, 1.0, cfg.num_ngb);
  start_state(p, cfg);
  return p;
}

class Run {
 public:
  explicit Run(const HydroConfig& cfg)
      : cfg_(cfg), p_(sound_wave(cfg)), solver_(make_hydro_solver(cfg)), all_(all_indices(p_)) {
    evaluate(*solver_, p_, tree_, box_);
  }

  // Largest |E(t_n) - E(0)| / E(0) over `steps` equal steps to end_time.
  double relative_energy_error(int steps) {
    const double e0 = total_energy();
    const double dt = end_time / steps;
    double worst = 0.0;
    for (int n = 0; n < steps; ++n) {
      kdk_step(p_, box_, cfg_, all_, dt, [this] { evaluate(*solver_, p_, tree_, box_); });
      const double e = total_energy();
      if (std::abs(e - e0) > std::abs(worst)) worst = e - e0;
    }
    return worst / e0;
  }
  // The density fields must describe the synchronised state (u_{n+1}, A_{n+1}): recompute them.
  double total_energy() {
    tree_.build(p_.pos, p_.h, p_.mass, box_);
    solver_->density(p_, tree_, box_, all_);
    return conserved_totals(p_, cfg_).total;
  }
  double max_courant_step() const {
    return courant_timestep(p_, all_, TimestepConfig{}.courant_fac).dt;
  }

 private:
  HydroConfig cfg_;
  Particles p_;
  std::unique_ptr<HydroSolver> solver_;
  std::vector<std::uint32_t> all_;
  Box box_{{1.0, 1.0, 1.0}, true};
  Octree tree_;
};

// Errors for 48, 96, 192 steps (dt = T/48 is below the Courant step; checked).
std::vector<double> energy_errors(const HydroConfig& cfg, const std::string& name) {
  std::vector<double> errors;
  for (const int steps : {48, 96, 192}) {
    Run run(cfg);
    if (steps == 48) {
      EXPECT_LT(end_time / steps, run.max_courant_step());
    }
    errors.push_back(run.relative_energy_error(steps));
  }
  std::printf("[ energy   ] %-34s max|dE|/E = %.2e %.2e %.2e  ratios %.2f %.2f\n", name.c_str(),
              errors[0], errors[1], errors[2], errors[0] / errors[1], errors[1] / errors[2]);
  return errors;
}

// Second order: the ratio tends to 4; [3, 5.5] allows the O(dt^4) remainder at the largest dt.
void expect_second_order(const std::vector<double>& e) {
  EXPECT_GE(e[0] / e[1], 3.0);
  EXPECT_LE(e[0] / e[1], 5.5);
  EXPECT_GE(e[1] / e[2], 3.0);
  EXPECT_LE(e[1] / e[2], 5.5);
  EXPECT_LE(std::abs(e[2]), 1e-6);
}

class HydroEnergy : public testing::TestWithParam<Scheme> {};

TEST_P(HydroEnergy, InviscidErrorIsSecondOrderInDt) {
  expect_second_order(energy_errors(inviscid(config_for(GetParam())), GetParam().name));
}

INSTANTIATE_TEST_SUITE_P(SixSchemes, HydroEnergy, testing::ValuesIn(exact_schemes()), scheme_name);

HydroConfig strongly_viscous(const Scheme& s) {
  HydroConfig cfg = config_for(s);
  cfg.viscosity.scheme = ViscosityScheme::constant;
  cfg.viscosity.alpha = 1.0;
  cfg.viscosity.balsara = false;
  return cfg;
}

HydroConfig viscous_and_conducting(const Scheme& s) {
  HydroConfig cfg = strongly_viscous(s);
  cfg.conduction = {.scheme = ConductionScheme::price08, .alpha = 1.0};
  return cfg;
}

// Viscous heating converted into dA/dt with the formulation's own rho_bar must balance the
// kinetic loss: the same second-order behaviour as without viscosity.
class HydroEnergyViscous : public testing::TestWithParam<Scheme> {};

TEST_P(HydroEnergyViscous, HeatingBalancesKineticLoss) {
  expect_second_order(energy_errors(strongly_viscous(GetParam()), GetParam().name));
}

INSTANTIATE_TEST_SUITE_P(
    EntropySchemes, HydroEnergyViscous,
    testing::Values(Scheme{SphFormulation::density_entropy, SmoothingLengthWeight::same,
                           "viscous_density_entropy_same"},
                    Scheme{SphFormulation::pressure_entropy, SmoothingLengthWeight::number,
                           "viscous_pressure_entropy_number"}),
    scheme_name);

// Conduction (ArtCondScheme price08) on top: its heat, converted into dA/dt like the viscous
// heating, must leave the same second-order energy error (the pair exchange itself is exact:
// test_hydro_conduction.cpp). The sound wave's +-20% thermal variation is not in pressure
// balance, so the signal velocity sqrt(|P_i - P_j| / rho_ij) is non-zero and conduction acts.
class HydroEnergyConductive : public testing::TestWithParam<Scheme> {};

TEST_P(HydroEnergyConductive, HeatingBalancesKineticLoss) {
  expect_second_order(energy_errors(viscous_and_conducting(GetParam()), GetParam().name));
}

INSTANTIATE_TEST_SUITE_P(
    EntropySchemes, HydroEnergyConductive,
    testing::Values(Scheme{SphFormulation::density_entropy, SmoothingLengthWeight::number,
                           "conductive_density_entropy_number"},
                    Scheme{SphFormulation::pressure_entropy, SmoothingLengthWeight::number,
                           "conductive_pressure_entropy_number"}),
    scheme_name);

}  // namespace
}  // namespace psph::test
