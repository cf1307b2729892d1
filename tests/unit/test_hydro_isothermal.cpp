// Isothermal gas (hydro/gas_law.hpp, docs/equations.md "Isothermal gas"): the gamma = 1, A = c_s^2
// limit of the entropy formulations. P = c_s^2 rho_bar and c = c_s; A never changes; the viscous
// heating goes to heat_removed instead of A; the thermal energy the EOM conserves is
// E_th = sum m c_s^2 ln(rho_bar), so that E_kin + E_th + (heat removed) is conserved to the
// integrator's O(dt^2); pressure-entropy is density-entropy there; pressure-energy and the
// other settings without an isothermal meaning are refused, in parameter files with file:line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "psph/app/hydro_config_from_params.hpp"
#include "psph/core/error.hpp"
#include "psph/hydro/conserved_totals.hpp"
#include "psph/hydro/thermal_state.hpp"
#include "psph/params/reader.hpp"
#include "global_kdk_step.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

constexpr double c_s = isothermal_test_sound_speed;

// A disordered set with masses over a factor 4 and random velocities of rms ~0.3 c_s,
// evaluated once (density and forces) with the given viscosity alpha (constant scheme).
Particles evaluated(const HydroConfig& cfg, double alpha) {
  std::mt19937_64 rng(15);
  Particles p = stretched_lattice(8, 0.5, 0.3, rng);
  vary_masses_and_thermal(p, rng);
  std::normal_distribution<double> n(0.0, 0.3 * c_s / std::sqrt(3.0));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a) p.vel[a][i] = n(rng);
  HydroConfig c = cfg;
  c.viscosity = {.scheme = ViscosityScheme::constant, .alpha = alpha, .balsara = false};
  guess_h(p, 1.0, c.num_ngb);
  start_state(p, c);
  Octree tree;
  evaluate(*make_hydro_solver(c), p, tree, Box{{1.0, 1.0, 1.0}, true});
  return p;
}

class Isothermal : public testing::TestWithParam<Scheme> {};

// rho_bar = m y / x; for pressure-entropy x = c_s^2 m, y = c_s^2 rho, so rho_bar is the kernel
// density too. Both are products and quotients of a few roundings: 1e-14.
TEST_P(Isothermal, PressureIsCs2RhoBarAndSoundSpeedIsCs) {
  const HydroConfig cfg = config_for(GetParam());
  const Particles p = evaluated(cfg, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double rho_bar = p.mass[i] * p.y[i] / p.weight[i];
    EXPECT_NEAR(p.pressure[i], c_s * c_s * rho_bar, 1e-14 * p.pressure[i]);
    EXPECT_NEAR(p.sound_speed[i], c_s, 1e-15 * c_s);
    EXPECT_EQ(p.entropy[i], c_s * c_s);
    if (cfg.formulation == SphFormulation::pressure_entropy) {
      EXPECT_NEAR(p.weight[i], c_s * c_s * p.mass[i], 1e-15 * p.weight[i]);
      EXPECT_NEAR(rho_bar, p.density[i], 1e-13 * rho_bar);
    }
  }
}

// The force loop leaves A alone (dA/dt = 0 exactly) and puts the viscous heating into
// heat_removed; its mass-weighted sum is the viscous power -sum m v . a_visc (pairwise
// antisymmetric forces, symmetric heating: docs/equations.md), to the roundoff of the sums.
TEST_P(Isothermal, ViscousHeatingIsRemovedNotAddedToA) {
  const HydroConfig cfg = config_for(GetParam());
  const Particles viscous = evaluated(cfg, 1.0), inviscid = evaluated(cfg, 0.0);
  double heat = 0.0, power = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < viscous.size(); ++i) {
    EXPECT_EQ(viscous.dthermal_dt[i], 0.0);
    EXPECT_EQ(inviscid.heat_removed[i], 0.0);
    heat += viscous.mass[i] * viscous.heat_removed[i];
    for (int a = 0; a < 3; ++a) {
      const double term =
          viscous.mass[i] * viscous.vel[a][i] * (viscous.acc[a][i] - inviscid.acc[a][i]);
      power += term;
      scale += std::abs(term);
    }
  }
  std::printf("[ isotherm ] %-36s heat removed %.6e, viscous power %.6e\n",
              GetParam().name.c_str(), heat, power);
  EXPECT_GT(heat, 0.0);
  EXPECT_NEAR(heat, -power, 1e-12 * scale);
}

INSTANTIATE_TEST_SUITE_P(EntropySchemes, Isothermal, testing::ValuesIn(isothermal_schemes()),
                         scheme_name);

// With every A = c_s^2, pressure-entropy's x = m c_s^2 is density-entropy's x = m times a
// constant, which cancels in the EOM (x_i x_j P_i / y_i^2) and in the constraint (xtilde = x or
// 1): the same forces to roundoff, for either xtilde (docs/turbulence.md).
TEST(IsothermalFormulations, PressureEntropyIsDensityEntropy) {
  const auto schemes = isothermal_schemes();  // de_same, de_number, pe_same, pe_number
  for (int w = 0; w < 2; ++w) {
    const Particles de = evaluated(config_for(schemes[w]), 1.0);
    const Particles pe = evaluated(config_for(schemes[w + 2]), 1.0);
    double worst = 0.0;
    for (std::size_t i = 0; i < de.size(); ++i) {
      const double a = std::hypot(de.acc[0][i], de.acc[1][i], de.acc[2][i]);
      const double d = std::hypot(de.acc[0][i] - pe.acc[0][i], de.acc[1][i] - pe.acc[1][i],
                                  de.acc[2][i] - pe.acc[2][i]);
      worst = std::max(worst, d / a);
      EXPECT_NEAR(de.h[i], pe.h[i], 1e-12 * de.h[i]);
    }
    EXPECT_LT(worst, 1e-11) << schemes[w].name;
  }
}

// Start-up: A = c_s^2 whatever the IC's u (here also 0 and negative: unused, so not an error);
// the bookkeeping's u is c_s^2 (P = u rho_bar) and the conserved E_th is sum m c_s^2 ln(rho_bar).
TEST(IsothermalState, StartsAtCs2AndCountsLnRhoBarAsThermalEnergy) {
  const HydroConfig cfg = config_for(isothermal_schemes()[3]);
  std::mt19937_64 rng(7);
  Particles p = stretched_lattice(8, 0.5, 0.3, rng);
  vary_masses_and_thermal(p, rng);
  p.internal_energy[0] = 0.0, p.internal_energy[1] = -1.0;
  guess_h(p, 1.0, cfg.num_ngb);
  initialize_alpha(p, cfg.viscosity);
  auto solver = make_hydro_solver(cfg);
  Octree tree;
  const Box box{{1.0, 1.0, 1.0}, true};
  const std::vector<std::uint32_t> all = all_indices(p);
  const int updates = initialize_thermal_state(p, cfg, [&] {
    tree.build(p.pos, p.h, p.mass, box);
    solver->density(p, tree, box, all);
  });
  EXPECT_EQ(updates, 1);
  double e_th = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.entropy[i], c_s * c_s);
    EXPECT_EQ(p.thermal_pred[i], c_s * c_s);
    EXPECT_EQ(p.internal_energy[i], c_s * c_s);
    e_th += p.mass[i] * c_s * c_s * std::log(p.mass[i] * p.y[i] / p.weight[i]);
  }
  for (double& v : p.vel_pred[0]) v = 0.0;
  EXPECT_NEAR(conserved_totals(p, cfg).thermal, e_th, 1e-14);
}

// ------------------------------------------------------------------ energy over time
// E_kin + E_th + E_removed over a fixed time on a viscous standing wave: the KDK integrator's
// O(dt^2) truncation error (test_hydro_energy.cpp for the adiabatic schemes). E_removed is summed
// as the kicks apply the rates: dt/2 of the rates before and dt/2 of those after each step.
class IsothermalRun {
 public:
  explicit IsothermalRun(const HydroConfig& cfg)
      : cfg_(cfg), solver_(make_hydro_solver(cfg)) {
    std::mt19937_64 rng(1989);
    p_ = stretched_lattice(8, 0.0, 0.08, rng);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < p_.size(); ++i) {
      p_.mass[i] = (1.0 + 0.1 * u(rng)) / p_.size();
      p_.vel[0][i] = 0.3 * c_s * std::sin(2.0 * constants::pi * p_.pos[0][i]);
      p_.vel[1][i] = 0.2 * c_s * std::sin(2.0 * constants::pi * p_.pos[2][i]);
    }
    guess_h(p_, 1.0, cfg.num_ngb);
    start_state(p_, cfg);
    all_ = all_indices(p_);
    evaluate(*solver_, p_, tree_, box_);
  }

  // (E(t_end) - E(0)) / E_kin(0) after `steps` equal steps; *worst: the largest |E(t_n) - E(0)|
  // / E_kin(0) on the way, *removed: E_removed(t_end) / E_kin(0).
  double relative_error(int steps, double t_end, double* worst, double* removed_fraction) {
    const double e_kin0 = totals().kinetic, e0 = totals().total;
    const double dt = t_end / steps;
    double removed = 0.0, e = e0;
    *worst = 0.0;
    for (int n = 0; n < steps; ++n) {
      removed += 0.5 * dt * heat_rate();
      kdk_step(p_, box_, cfg_, all_, dt, [this] { evaluate(*solver_, p_, tree_, box_); });
      removed += 0.5 * dt * heat_rate();
      e = totals().total + removed;
      *worst = std::max(*worst, std::abs(e - e0) / e_kin0);
    }
    *removed_fraction = removed / e_kin0;
    return (e - e0) / e_kin0;
  }
  double courant_step() const {
    return courant_timestep(p_, all_, TimestepConfig{}.courant_fac).dt;
  }

 private:
  double heat_rate() const {
    double q = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) q += p_.mass[i] * p_.heat_removed[i];
    return q;
  }
  // The density fields of the synchronised state (kdk_step ends with the kick).
  ConservedTotals totals() {
    tree_.build(p_.pos, p_.h, p_.mass, box_);
    solver_->density(p_, tree_, box_, all_);
    return conserved_totals(p_, cfg_);
  }

  HydroConfig cfg_;
  std::unique_ptr<HydroSolver> solver_;
  Particles p_;
  std::vector<std::uint32_t> all_;
  Box box_{{1.0, 1.0, 1.0}, true};
  Octree tree_;
};

class IsothermalEnergy : public testing::TestWithParam<Scheme> {};

// Over half a sound crossing (t = 0.5 / c_s) with alpha = 1 the viscosity removes half of
// E_kin, so E_removed is tested, not only E_kin + E_th. Errors for 48, 96, 192 steps (dt = T/48
// below the Courant step; checked): the ratios of the largest errors tend to 4 (second order;
// [3, 5.5] allows the higher-order remainder). The error cannot be below a fixed tolerance at
// every dt (measured 1.3e-4 of E_kin(0) at 192 steps). Richardson's a = (4 e(dt/2) - e(dt)) / 3
// of the signed errors at t_end removes the dt^2 term; what is left is the higher-order
// remainder (the predictor v_pred = v + a dt of the velocity-dependent viscosity makes it O(dt^3))
// plus any bookkeeping bias that does not shrink with dt (a half kick of heating not counted, a
// wrong factor in E_th). The remainder must fall at least 4x from the coarser to the finer pair,
// which a bias larger than a third of it would prevent, and be < 5% of the finest error.
TEST_P(IsothermalEnergy, KineticPlusThermalPlusRemovedIsConservedToSecondOrder) {
  HydroConfig cfg = config_for(GetParam());
  cfg.viscosity = {.scheme = ViscosityScheme::constant, .alpha = 1.0, .balsara = false};
  const double t_end = 0.5 / c_s;
  std::vector<double> end, worst;
  double removed = 0.0;
  for (const int steps : {48, 96, 192}) {
    IsothermalRun run(cfg);
    if (steps == 48) {
      EXPECT_LT(t_end / steps, run.courant_step());
    }
    double w = 0.0;
    end.push_back(run.relative_error(steps, t_end, &w, &removed));
    worst.push_back(w);
  }
  const double a1 = (4.0 * end[1] - end[0]) / 3.0, a2 = (4.0 * end[2] - end[1]) / 3.0;
  std::printf("[ isotherm ] %-36s removed %.3f E_kin(0); max|dE|/E_kin(0) = %.2e %.2e %.2e  "
              "ratios %.2f %.2f; Richardson remainders %.2e %.2e\n",
              GetParam().name.c_str(), removed, worst[0], worst[1], worst[2],
              worst[0] / worst[1], worst[1] / worst[2], a1, a2);
  EXPECT_GT(removed, 0.2);
  EXPECT_GE(worst[0] / worst[1], 3.0);
  EXPECT_LE(worst[0] / worst[1], 5.5);
  EXPECT_GE(worst[1] / worst[2], 3.0);
  EXPECT_LE(worst[1] / worst[2], 5.5);
  EXPECT_LE(std::abs(a2), 0.25 * std::abs(a1));
  EXPECT_LE(std::abs(a2), 0.05 * std::abs(end[2]));
}

INSTANTIATE_TEST_SUITE_P(EntropySchemes, IsothermalEnergy,
                         testing::ValuesIn(isothermal_schemes()), scheme_name);

// ------------------------------------------------------------------ refusals
TEST(IsothermalConfig, RefusesPressureEnergyConductionAndNoSoundSpeed) {
  HydroConfig cfg = config_for(isothermal_schemes()[0]);
  EXPECT_NO_THROW(check_equation_of_state(cfg));
  cfg.formulation = SphFormulation::pressure_energy;
  EXPECT_THROW(make_hydro_solver(cfg), std::invalid_argument);
  cfg.eos = EquationOfState::adiabatic;  // pressure-energy is fine for adiabatic gas
  EXPECT_NO_THROW(make_hydro_solver(cfg));
  cfg = config_for(isothermal_schemes()[0]);
  cfg.conduction.scheme = ConductionScheme::price08;
  EXPECT_THROW(check_equation_of_state(cfg), std::invalid_argument);
  cfg = config_for(isothermal_schemes()[0]);
  cfg.isothermal_sound_speed = 0.0;
  EXPECT_THROW(check_equation_of_state(cfg), std::invalid_argument);
}

const std::string kRequired = "InitCondFile ic.hdf5\nOutputDir out\nTimeMax 1\n";

// The InputError message of hydro_config_from_params on the file text (parsed as run.param).
std::string config_error(const std::string& text) {
  try {
    hydro_config_from_params(params::parse_params(text, "run.param"));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

void expect_message(const std::string& message, const std::string& start,
                    const std::string& detail) {
  EXPECT_EQ(message.rfind(start, 0), 0u) << message;
  EXPECT_NE(message.find(detail), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(IsothermalParams, ReadsTheSoundSpeedAndGammaOne) {
  const HydroConfig cfg = hydro_config_from_params(params::parse_params(
      kRequired + "EquationOfState isothermal\nIsothermalSoundSpeed 0.5\n", "run.param"));
  EXPECT_EQ(cfg.eos, EquationOfState::isothermal);
  EXPECT_EQ(cfg.gas().gamma, 1.0);
  EXPECT_EQ(cfg.gas().isothermal_c2, 0.25);
  const HydroConfig adiabatic = hydro_config_from_params(params::parse_params(kRequired,
                                                                              "run.param"));
  EXPECT_EQ(adiabatic.eos, EquationOfState::adiabatic);
  EXPECT_FALSE(adiabatic.gas().isothermal());
}

TEST(IsothermalParams, BadCombinationsNameFileLineAndKey) {
  expect_message(config_error(kRequired + "EquationOfState isothermal\n"),
                 "run.param:4: IsothermalSoundSpeed: ", "required with EquationOfState isothermal");
  expect_message(config_error(kRequired + "IsothermalSoundSpeed 1\n"),
                 "run.param:4: IsothermalSoundSpeed: ", "only used with EquationOfState isothermal");
  expect_message(config_error(kRequired + "SphFormulation pressure-energy\n"
                              "EquationOfState isothermal\nIsothermalSoundSpeed 1\n"),
                 "run.param:5: EquationOfState: ", "pressure-energy");
  expect_message(config_error(kRequired + "ArtCondScheme price08\n"
                              "EquationOfState isothermal\nIsothermalSoundSpeed 1\n"),
                 "run.param:5: EquationOfState: ", "ArtCondScheme none");
  expect_message(config_error(kRequired + "EquationOfState isothermal\nIsothermalSoundSpeed 1\n"
                              "InjectionEnergy 2\n"),
                 "run.param:6: InjectionEnergy: ", "cannot be heated");
  expect_message(config_error(kRequired + "GammaAdiabatic 1.4\nEquationOfState isothermal\n"
                              "IsothermalSoundSpeed 1\n"),
                 "run.param:4: GammaAdiabatic: ", "not used by isothermal gas");
  try {
    params::parse_params(kRequired + "EquationOfState isothermal\nIsothermalSoundSpeed 0\n",
                         "run.param");
    ADD_FAILURE() << "IsothermalSoundSpeed 0 accepted";
  } catch (const InputError& e) {
    expect_message(e.what(), "run.param:5: IsothermalSoundSpeed: ", "> 0");
  }
}

}  // namespace
}  // namespace psph::test
