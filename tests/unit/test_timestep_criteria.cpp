// The timestep a particle asks for (timestep/timestep_criteria.hpp): the smaller of the Courant
// step 2 C h / v_sig and the acceleration criterion sqrt(2 eta L / |a|) of Springel (2005,
// eq. 34), L the softening with self-gravity and the kernel support h without it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "psph/core/error.hpp"

#include "psph/timestep/timestep_criteria.hpp"

namespace psph {
namespace {

Particles one_particle(double h, double vsig, double acc) {
  Particles p;
  p.resize(1);
  p.id[0] = 1;
  p.h[0] = h;
  p.vsig_max[0] = vsig;
  p.acc[0][0] = 0.6 * acc;  // |a| = acc
  p.acc[1][0] = -0.8 * acc;
  return p;
}

TimestepConfig config(double softening) {
  TimestepConfig c;
  c.courant_fac = 0.1;
  c.accuracy = 0.025;
  c.softening = softening;
  c.max_dt = 1.0;
  return c;
}

TEST(TimestepCriteria, AccelerationCriterionUsesTheSofteningWithSelfGravity) {
  const Particles p = one_particle(0.04, 1e-3, 100.0);  // Courant step 8: the acceleration rules
  EXPECT_NEAR(particle_timestep(p, 0, config(0.0)), std::sqrt(2.0 * 0.025 * 0.04 / 100.0), 1e-15);
  EXPECT_NEAR(particle_timestep(p, 0, config(0.01)), std::sqrt(2.0 * 0.025 * 0.01 / 100.0),
              1e-15);
}

TEST(TimestepCriteria, CourantStepWhenSmaller) {
  const Particles p = one_particle(0.04, 100.0, 1.0);  // Courant 8e-5, acceleration ~ 0.02
  EXPECT_NEAR(particle_timestep(p, 0, config(0.01)), 2.0 * 0.1 * 0.04 / 100.0, 1e-18);
}

// A step below MinSizeTimestep names the particle and the criterion that set it.
std::string min_step_error(const Particles& p) {
  TimestepConfig c = config(0.0);
  c.min_dt = 1.0;  // above both steps of the particles below
  try {
    particle_timestep(p, 0, c);
  } catch (const RunError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TimestepCriteria, StepBelowMinimumNamesItsCriterion) {
  const std::string acceleration = min_step_error(one_particle(0.04, 1e-3, 100.0));
  EXPECT_NE(acceleration.find("particle ID 1 "), std::string::npos) << acceleration;
  EXPECT_NE(acceleration.find("acceleration step"), std::string::npos) << acceleration;
  const std::string courant = min_step_error(one_particle(0.04, 100.0, 1.0));
  EXPECT_NE(courant.find("Courant step"), std::string::npos) << courant;
}

}  // namespace
}  // namespace psph
