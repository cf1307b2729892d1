// The integrator pieces on their own: periodic wrapping in drift, the RunErrors of the timestep
// limit and of a kick that would make the thermal variable non-positive, and the kicked power of
// the pressure-entropy A.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "psph/core/error.hpp"
#include "psph/hydro/hydro_solver.hpp"
#include "global_kdk_step.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

TEST(TimestepKickDrift, DriftWrapsIntoThePeriodicBox) {
  Particles p = make_gas(2);
  const Box box{{1.0, 2.0, 3.0}, true};
  p.pos[0] = {0.95, 0.05}, p.pos[1] = {1.9, 0.1}, p.pos[2] = {2.9, 0.1};
  p.vel[0] = {1.0, -1.0}, p.vel[1] = {1.0, -1.0}, p.vel[2] = {1.0, -1.0};
  p.thermal_pred = {1.0, 1.0};
  drift(p, 0.2, box);
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 2; ++i) {
      EXPECT_GE(p.pos[a][i], 0.0);
      EXPECT_LT(p.pos[a][i], box.size[a]);
    }
  EXPECT_NEAR(p.pos[0][0], 0.15, 1e-15);
  EXPECT_NEAR(p.pos[2][1], 2.9, 1e-15);
}

TEST(TimestepKickDrift, TimestepBelowMinimumNamesTheParticle) {
  Particles p = make_gas(4);
  for (int i = 0; i < 4; ++i) p.h[i] = 0.1, p.vsig_max[i] = 1.0;
  p.vsig_max[2] = 1e6;  // ID 3
  const StepRequest step = courant_timestep(p, all_indices(p), 0.15);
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

TEST(TimestepKickDrift, KickNeverMakesTheThermalVariableNonPositive) {
  Particles p = make_gas(3);
  p.internal_energy = {1.0, 1.0, 1.0};
  p.dthermal_dt = {-1.0, -30.0, 5.0};  // ID 2 would reach -2 over dt = 0.1
  try {
    kick(p, all_indices(p), equal_steps(p.size(), 0.1), EnergyVolume::evolved_field);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("particle ID 2 "), std::string::npos) << e.what();
  }
}

// A prediction that would make a thermal variable <= 0 reports the first such particle and
// leaves its state unpredicted (the stepper then stops the run naming it), for a formulation
// that advances u itself and for pressure-entropy, which advances x = m A^(1/gamma).
TEST(TimestepKickDrift, PredictionNeverMakesTheThermalVariableNonPositive) {
  for (const SphFormulation f : {SphFormulation::pressure_energy, SphFormulation::pressure_entropy}) {
    HydroConfig cfg;
    cfg.formulation = f;
    const std::unique_ptr<HydroSolver> hydro = make_hydro_solver(cfg);
    Particles p = make_gas(3);
    p.mass = {1.0, 1.0, 1.0};
    p.thermal_pred = {1.0, 1.0, 1.0};
    p.y = {1.0, 1.0, 1.0};
    hydro->update_weights(p, all_indices(p));
    p.dthermal_dt = {-1.0, -30.0, -40.0};  // IDs 2 and 3 reach s < 0 over dt = 0.1
    const Particles before = p;
    EXPECT_EQ(hydro->predict(p, 0.1), 1u);
    for (const std::size_t i : {1, 2}) {
      EXPECT_EQ(p.thermal_pred[i], before.thermal_pred[i]) << i;
      EXPECT_EQ(p.weight[i], before.weight[i]) << i;
    }
    EXPECT_LT(p.thermal_pred[0], 1.0);
    const std::string message = predicted_thermal_error(p, 1, evolved_field(cfg), 0.1).what();
    EXPECT_NE(message.find("particle ID 2 "), std::string::npos) << message;
  }
}

// Pressure-entropy kicks s = A^(1/gamma), in which its thermal energy x y^(gamma-1) / (gamma-1)
// is linear at fixed y (formulation.hpp): a heating rate deposits rate * tau in s even when s
// grows a hundredfold in one kick, two half kicks make one whole one, and the prediction over
// the same time gives the same value and the weight x = m s. All to roundoff (a few ulps of pow).
TEST(TimestepKickDrift, PressureEntropyKicksTheWeightLinearly) {
  HydroConfig cfg;
  cfg.formulation = SphFormulation::pressure_entropy;
  const EvolvedField evolved = evolved_field(cfg);
  const double e = 1.0 / cfg.gas().gamma;
  ASSERT_DOUBLE_EQ(evolved.kick_exponent, e);
  Particles p = make_gas(2);
  p.entropy = {1e-6, 2.0};
  const double tau = 0.1;
  p.dthermal_dt = {100.0 * std::pow(1e-6, e) / tau, 0.5};  // s of ID 1 grows 101-fold
  p.mass = {1.0, 3.0};
  p.thermal_pred = p.entropy;
  const std::unique_ptr<HydroSolver> hydro = make_hydro_solver(cfg);
  hydro->update_weights(p, all_indices(p));  // x = m s: what the prediction advances
  Particles halves = p;
  kick(p, all_indices(p), equal_steps(2, tau), evolved);
  for (int k = 0; k < 2; ++k)
    kick(halves, all_indices(halves), equal_steps(2, tau / 2), evolved);
  ASSERT_EQ(hydro->predict(halves, tau), 2u);  // from the old values
  const double s0[2] = {std::pow(1e-6, e), std::pow(2.0, e)};
  for (int i = 0; i < 2; ++i) {
    const double s = s0[i] + p.dthermal_dt[i] * tau;
    EXPECT_NEAR(std::pow(p.entropy[i], e), s, 1e-14 * s) << i;
    EXPECT_NEAR(halves.entropy[i], p.entropy[i], 1e-14 * p.entropy[i]) << i;
    EXPECT_NEAR(halves.thermal_pred[i], p.entropy[i], 1e-14 * p.entropy[i]) << i;
    EXPECT_NEAR(halves.weight[i], p.mass[i] * s, 1e-14 * p.mass[i] * s) << i;
  }
}

}  // namespace
}  // namespace psph::test
