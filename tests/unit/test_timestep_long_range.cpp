// TreePM's long-range step (timestep/long_range_stepper.hpp): its three criteria, the bin on the
// timeline, the split KDK kicks (exact for a constant field: the long-range half kicks sum to
// a dt), the predicted velocities inside the step, and MinSizeTimestep.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "psph/core/error.hpp"
#include "psph/timestep/long_range_stepper.hpp"

using namespace psph;

namespace {

LongRangeStepConfig config() {
  LongRangeStepConfig c;
  c.accuracy = 0.025;
  c.split_scale = 0.1;
  c.displacement = 0.2;
  c.g = 2.0;
  c.volume = 8.0;
  c.max_dt = 10.0;
  return c;
}

// One gas particle and two collisionless ones, all of mass 1, with a long-range field.
struct Set {
  Particles p;
  Collisionless c;
};

Set particles(double acc_pm, double v0) {
  Set s;
  hold_optional_fields(s.p, {.gravity = true, .long_range = true});
  hold_optional_fields(s.c, {.gravity = true, .long_range = true});
  s.p.resize(1);
  s.c.resize(2);
  s.p.mass = {1.0};
  s.c.mass = {1.0, 1.0};
  for (int a = 0; a < 3; ++a) {
    s.p.acc_pm[a] = {a == 0 ? acc_pm : 0.0};
    s.p.vel[a] = s.p.vel_pred[a] = {a == 0 ? v0 : 0.0};
    s.c.acc_pm[a] = {a == 0 ? -acc_pm : 0.0, 0.0};
    s.c.vel[a] = {a == 1 ? v0 : 0.0, 0.0};
  }
  return s;
}

}  // namespace

TEST(LongRangeStep, CriteriaAreTheGrowthAccelerationAndDisplacementSteps) {
  const LongRangeStepConfig c = config();
  const double mass = 4.0, rho = mass / c.volume;
  const double p[3] = {4.0, 0.0, 0.0};  // every particle moving at v = 1 along x: no displacement
  const LongRangeStepRequest bulk = long_range_step_request(c, mass, 0.5, p, 4.0);
  EXPECT_DOUBLE_EQ(bulk.growth, std::sqrt(2.0 * 0.025 / (4.0 * std::numbers::pi * c.g * rho)));
  EXPECT_DOUBLE_EQ(bulk.acceleration, std::sqrt(2.0 * 0.025 * 0.1 / 0.5));  // eq. 34 with r_s
  EXPECT_TRUE(std::isinf(bulk.displacement));  // a uniform motion moves no particle relative to
                                               // the others: Galilean invariance
  // Half the mass at +1, half at -1: v_rms = 1 about the mean 0.
  const double none[3] = {0.0, 0.0, 0.0};
  const LongRangeStepRequest hot = long_range_step_request(c, mass, 0.0, none, 4.0);
  EXPECT_DOUBLE_EQ(hot.displacement, 0.2 * 0.1 / 1.0);
  EXPECT_TRUE(std::isinf(hot.acceleration));
  EXPECT_STREQ(hot.criterion(), "displacement");
  EXPECT_EQ(hot.dt(), hot.displacement);
}

TEST(LongRangeStep, SplitKicksAreExactForAConstantField) {
  const Timeline timeline(0.0, 1.0);
  LongRangeStepConfig c = config();
  c.g = 0.0;  // no growth criterion
  LongRangeStepper pm(c, serial_reductions());
  Set s = particles(0.5, 0.0);
  EXPECT_TRUE(pm.due(Timeline::ticks));  // before the first step: the mesh is due at once
  pm.begin_segment();
  const int bin = pm.start(s.p, 1, s.c, timeline, 0);
  const double dt = std::sqrt(2.0 * 0.025 * 0.1 / 0.5);  // the acceleration criterion
  EXPECT_EQ(bin, timeline.bin_for(dt));
  EXPECT_EQ(pm.bin(), bin);
  EXPECT_TRUE(pm.open());
  const Tick end = Timeline::step(bin);
  const double step = timeline.duration(0, end);
  EXPECT_DOUBLE_EQ(s.p.vel[0][0], 0.5 * 0.5 * step);  // the opening half kick
  EXPECT_EQ(s.p.vel_pred[0][0], 0.0);                  // the prediction stays at t = 0
  // A quarter into the step: v(t) = a t, from vel (kicked to the middle) and the prediction.
  const Tick quarter = end / 4;
  const double t = timeline.time(quarter);
  pm.drift(s.p, t);
  EXPECT_DOUBLE_EQ(s.p.vel_pred[0][0], 0.5 * t);
  s.p.vel_pred[0][0] = s.p.vel[0][0];  // the particle is synchronised there (synchronize_predicted)
  pm.predict(s.p, std::vector<std::uint32_t>{0}, timeline, quarter);
  EXPECT_DOUBLE_EQ(s.p.vel_pred[0][0], 0.5 * t);
  Vec3Field v = s.c.vel;
  pm.add_to_velocities(v, s.c, timeline, quarter);
  EXPECT_DOUBLE_EQ(v[0][0], -0.5 * t);
  EXPECT_FALSE(pm.due(quarter));
  EXPECT_TRUE(pm.due(end));
  // The closing half kick with the field of the step's end (constant here): v = a dt.
  s.p.vel_pred[0][0] = s.p.vel[0][0];
  pm.close(s.p, 1, s.c, timeline);
  EXPECT_DOUBLE_EQ(s.p.vel[0][0], 0.5 * step);
  EXPECT_DOUBLE_EQ(s.p.vel_pred[0][0], 0.5 * step);
  EXPECT_DOUBLE_EQ(s.c.vel[0][0], -0.5 * step);
  EXPECT_FALSE(pm.open());
  EXPECT_EQ(pm.bin(), Timeline::max_bin);
  v = s.c.vel;
  pm.add_to_velocities(v, s.c, timeline, end);  // closed: the velocities are of the sync point
  EXPECT_EQ(v[0][0], s.c.vel[0][0]);
}

TEST(LongRangeStep, BinIsCappedBySynchronisationAndMaxSizeTimestep) {
  const Timeline timeline(0.0, 1.0);
  LongRangeStepConfig c = config();
  c.g = 0.0;
  c.max_dt = 1e-3;
  LongRangeStepper pm(c, serial_reductions());
  Set s = particles(0.5, 0.0);
  pm.restore(Timeline::step(2), Timeline::step(2));  // between steps at tick 4
  EXPECT_EQ(pm.start(s.p, 1, s.c, timeline, Timeline::step(2)), 2);
  pm.restore(0, 0);
  EXPECT_EQ(pm.start(s.p, 1, s.c, timeline, 0), timeline.bin_for(1e-3));
}

TEST(LongRangeStep, AStepBelowMinSizeTimestepStopsTheRun) {
  const Timeline timeline(0.0, 1.0);
  LongRangeStepConfig c = config();
  c.min_dt = 0.5;
  LongRangeStepper pm(c, serial_reductions());
  Set s = particles(0.5, 0.0);
  pm.restore(0, 0);
  try {
    pm.start(s.p, 1, s.c, timeline, 0);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("long-range (PM) step"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("MinSizeTimestep"), std::string::npos) << e.what();
  }
}
