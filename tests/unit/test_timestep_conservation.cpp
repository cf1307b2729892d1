// Conservation under hierarchical steps, on a small blast (12^3 cold particles, 1e3-fold u in the
// central 8, ~5 bins between hot and cold). With one bin for all particles the stepper is the
// global KDK of global_kdk_step.hpp (bitwise), and momentum is conserved to roundoff; with many
// bins pairs are kicked over different intervals and momentum and energy errors appear: they are
// measured and printed (with and without the limiter).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "global_kdk_step.hpp"
#include "test_timestep_fixtures.hpp"

namespace psph::test {
namespace {

constexpr int n = 12;
constexpr std::size_t hot = 8;
constexpr double segment = 0.02;  // ~ 2 Courant steps of the cold gas, ~50 of the hot spot

HydroConfig blast_config() {
  HydroConfig cfg = config_for({SphFormulation::pressure_entropy, SmoothingLengthWeight::number, ""});
  cfg.max_ngb_deviation = 1e-8;
  return cfg;
}

double blast_energy() { return static_cast<double>(hot) / (n * n * n) * 1e3; }

// Constant alpha: with the Morris-Monaghan scheme the opening alpha update would use the sound
// speed of the kicked state (the stepper re-expresses the density fields of kicked particles),
// kdk_step the predicted one, a legitimate O(dt) difference in alpha.
TEST(TimestepConservation, OneBinIsTheGlobalKdkBitwise) {
  HydroConfig cfg = blast_config();
  cfg.viscosity.scheme = ViscosityScheme::constant;
  BlastRun hierarchical(cfg, blast_steps(false, true, 1.0), n, hot, blast_energy());
  BlastRun global(cfg, blast_steps(false, true, 1.0), n, hot, blast_energy());
  hierarchical.begin_segment(0.0, segment);
  std::vector<double> dts;
  while (!hierarchical.stepper().segment_done()) {
    const double before = hierarchical.stepper().time();
    EXPECT_EQ(hierarchical.step().size(), hierarchical.particles().size());  // all active
    dts.push_back(hierarchical.stepper().time() - before);
  }
  const Box box{{1.0, 1.0, 1.0}, true};
  for (const double dt : dts)
    kdk_step(global.particles(), box, cfg, global.all(), dt, [&] { global.evaluate(global.all()); });
  const Particles& a = hierarchical.particles();
  const Particles& b = global.particles();
  for (int d = 0; d < 3; ++d) {
    EXPECT_EQ(a.pos[d], b.pos[d]);
    EXPECT_EQ(a.vel[d], b.vel[d]);
  }
  EXPECT_EQ(a.entropy, b.entropy);
  EXPECT_GT(dts.size(), 16u);
}

struct Errors {
  double momentum, energy;
  long long updates;
};

Errors blast_errors(bool individual, bool limiter) {
  BlastRun run(blast_config(), blast_steps(individual, limiter, 1.0), n, hot, blast_energy());
  const double e0 = run.synchronised_totals().total;
  const long long updates = run.run_segment(0.0, segment);
  const ConservedTotals t = run.synchronised_totals();
  return {momentum_error(t, run.particles()), (t.total - e0) / e0, updates};
}

TEST(TimestepConservation, MomentumToRoundoffWithOneBinAndMeasuredWithMany) {
  const Errors global = blast_errors(false, true);
  const Errors limited = blast_errors(true, true);
  const Errors unlimited = blast_errors(true, false);
  // One bin: every pair force is bitwise antisymmetric and both partners are kicked with it over
  // the same interval. What remains is the roundoff of summing ~60 pair terms per particle and
  // 1728 momenta, ~1e-16 * sqrt(60 * 1728) per step, over ~50 steps: < 1e-12 of sum m |v|.
  EXPECT_LT(global.momentum, 1e-12);
  // Many bins: the momentum error is that of the time integration, far above roundoff.
  EXPECT_GT(limited.momentum, 1e3 * global.momentum);
  EXPECT_LT(limited.updates, global.updates);
  std::printf("[ conserve ] |sum m v| / sum m|v|: one bin %.2e, many bins %.2e (limiter off %.2e)\n",
              global.momentum, limited.momentum, unlimited.momentum);
  std::printf("[ conserve ] dE/E: one bin %.2e, many bins %.2e (limiter off %.2e); particle "
              "updates %lld, %lld, %lld\n", global.energy, limited.energy, unlimited.energy,
              global.updates, limited.updates, unlimited.updates);
}

}  // namespace
}  // namespace psph::test
