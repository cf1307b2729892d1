// The integrator pieces on their own: periodic wrapping in drift, and the RunErrors of the
// timestep limit and of a kick that would make the thermal variable non-positive.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "psph/core/error.hpp"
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
  drift(p, 0.2, box, DensityVolume::evolved_field);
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

}  // namespace
}  // namespace psph::test
