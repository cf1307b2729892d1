// Hierarchical steps with the Durier & Dalla Vecchia (2012) limiter: a hot spot takes many short
// steps while a particle far from it keeps the largest bin; a suddenly heated particle wakes
// every neighbour within one of its new steps; the wake-up correction leaves a particle exactly
// where a KDK step of the shorter length would have put it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "psph/timestep/step_kicks.hpp"
#include "test_timestep_fixtures.hpp"

namespace psph::test {
namespace {

HydroConfig blast_config() {
  HydroConfig cfg = config_for({SphFormulation::density_entropy, SmoothingLengthWeight::number, ""});
  cfg.max_ngb_deviation = 1e-6;
  return cfg;
}

// Distance from the centre of the unit box (minimum image).
double distance_from_centre(const Particles& p, std::uint32_t i) {
  double r2 = 0.0;
  for (int a = 0; a < 3; ++a) r2 += std::pow(p.pos[a][i] - 0.5, 2);
  return std::sqrt(r2);
}

// 16^3 cold particles (c = 1.05, Courant step ~9e-3) with u raised 1e6-fold in the central 8
// (c ~ 1e3): over a segment of 2e-4 the hot spot takes >= 16 steps; the cold gas would take one.
TEST(TimestepLimiter, ParticleFarFromActivityKeepsItsLargeBin) {
  const int n = 16;
  const double energy = 8.0 / (n * n * n) * 1e6;
  BlastRun run(blast_config(), blast_steps(true, true, 1.0), n, 8, energy);
  Particles& p = run.particles();
  std::vector<int> smallest(p.size(), Timeline::max_bin);
  std::vector<int> updates(p.size(), 0);
  run.begin_segment(0.0, 2e-4);
  const auto record = [&] {
    for (std::size_t i = 0; i < p.size(); ++i)
      smallest[i] = std::min(smallest[i], run.stepper().steps().bin[i]);
  };
  record();
  long long total = 0;
  while (!run.stepper().segment_done()) {
    const auto active = run.step();
    for (const auto i : active) ++updates[i];
    total += static_cast<long long>(active.size());
    record();
  }
  int hot_min = Timeline::max_bin, far_count = 0;
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const double r = distance_from_centre(p, i);
    if (r < 0.1) hot_min = std::min(hot_min, smallest[i]);
    // The limiter lets bins grow by 2 per kernel (h = 0.12): 45 -> 47 -> 49 -> 50, three kernels
    // around a hot spot that itself expands by c_hot * 2e-4 = 0.2; measured reach r = 0.50.
    if (r > 0.6) {
      ++far_count;
      EXPECT_EQ(smallest[i], Timeline::max_bin) << "particle " << i << " at r = " << r;
      EXPECT_EQ(updates[i], 1) << "particle " << i << " at r = " << r;
    }
  }
  EXPECT_GT(far_count, 100);
  EXPECT_LE(hot_min, Timeline::max_bin - 4);  // >= 16 steps in the segment
  std::printf("[ limiter  ] hot spot bin %d (max %d); %lld particle updates, %lld with one global "
              "step\n", hot_min, Timeline::max_bin, total,
              static_cast<long long>(p.size()) << (Timeline::max_bin - hot_min));
}

// A cold lattice with one warm particle (u = 16). At its first synchronisation point its u is
// raised 1e4-fold: its new bin is ~6 lower, and every neighbour (r < max(h_i, h_j)) must end its
// step within that new step, and be active (get forces and a new bin) by then.
TEST(TimestepLimiter, SuddenlyHeatedParticleWakesItsNeighboursWithinOneOfItsSteps) {
  const int n = 12;
  BlastRun run(blast_config(), blast_steps(true, true, 1.0), n, 1, 15.0 / (n * n * n));
  Particles& p = run.particles();
  const std::uint32_t hot = run.injection().particles.front();
  HierarchicalStepper& stepper = run.stepper();
  run.begin_segment(0.0, 0.01);  // below the cold Courant step (0.0117): cold gas in bin 50
  while (stepper.steps().end[hot] != stepper.steps().next_end()) run.step();
  stepper.drift_to_next(p, run.solver());
  const std::vector<std::uint32_t> active = stepper.active();
  ASSERT_LT(active.size(), p.size() / 2) << "the heated particle should be active with few others";
  p.entropy[hot] *= 1e4, p.thermal_pred[hot] *= 1e4;  // sudden heating at its sync point
  run.evaluate_step(active);
  stepper.finish_steps(p, run.solver(), active);
  const int old_bin = stepper.steps().bin[hot];
  stepper.start_steps(p, run.tree(), active);
  const Tick deadline = stepper.now() + Timeline::step(stepper.steps().bin[hot]);
  EXPECT_LE(stepper.steps().bin[hot], old_bin - 6);
  std::vector<std::uint32_t> neighbours;
  run.tree().for_each_symmetric({p.pos[0][hot], p.pos[1][hot], p.pos[2][hot]}, p.h[hot],
                                [&](std::uint32_t j, const Vec3&, double) {
                                  if (j != hot) neighbours.push_back(j);
                                });
  ASSERT_GT(neighbours.size(), 20u);
  std::vector<bool> was_active(p.size(), false);
  for (const std::uint32_t j : neighbours) EXPECT_LE(stepper.steps().end[j], deadline) << j;
  while (stepper.now() < deadline)
    for (const std::uint32_t j : run.step()) was_active[j] = true;
  for (const std::uint32_t j : neighbours) EXPECT_TRUE(was_active[j]) << "neighbour " << j;
  std::printf("[ limiter  ] heated particle bin %d -> %d: all %zu neighbours active within its "
              "step\n", old_bin, stepper.steps().bin[hot], neighbours.size());
}

// The limiter alone: every particle of a lattice is mid-way through a step of bin 50 except one,
// which is active at a quarter of it and requests bin 40. Each neighbour must be woken to end
// at now + 2^40 (the end of that step); particles further away are left alone.
TEST(TimestepLimiter, WakesMidStepNeighboursToTheEndOfTheFastStep) {
  std::mt19937_64 rng(5);
  Particles p = stretched_lattice(8, 0.0, 0.1, rng);
  for (double& h : p.h) h = 0.25;  // ~ 2 spacings: ~ 33 neighbours
  const Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  tree.build(p.pos, p.h, p.mass, box);
  ParticleSteps steps;
  steps.resize(p.size());
  std::fill(steps.bin.begin(), steps.bin.end(), Timeline::max_bin);
  std::fill(steps.begin.begin(), steps.begin.end(), Tick{0});
  std::fill(steps.end.begin(), steps.end.end(), Timeline::ticks);
  const std::uint32_t fast = 100;
  const Tick now = Timeline::ticks / 4;
  steps.end[fast] = now;
  std::vector<int> bins{40};
  TimestepLimiter limiter;
  const std::vector<std::uint32_t> active{fast};
  // On the unit timeline one tick is 2^-50: own steps 1 (bin 50) and 2^-10 (bin 40).
  std::vector<double> own_dt(p.size(), 1.0);
  own_dt[fast] = std::ldexp(1.0, -10);
  const OwnSteps own{own_dt, Timeline{0.0, 1.0}};
  const std::vector<WakeUp> wake_ups = limiter.apply(tree, p, steps, active, now, 2, bins, own);
  EXPECT_EQ(bins[0], 40);  // its neighbours' bins (50) do not limit it
  std::vector<Tick> end(p.size(), Timeline::ticks);
  for (const WakeUp& w : wake_ups) end[w.particle] = w.end;
  std::size_t neighbours = 0;
  for (std::uint32_t j = 0; j < p.size(); ++j) {
    if (j == fast) continue;
    double r2 = 0.0;
    for (int a = 0; a < 3; ++a) r2 += std::pow(box.wrap(p.pos[a][j] - p.pos[a][fast], a), 2);
    const bool neighbour = r2 < 0.25 * 0.25;
    neighbours += neighbour;
    EXPECT_EQ(end[j], neighbour ? now + Timeline::step(40) : Timeline::ticks) << "particle " << j;
  }
  EXPECT_EQ(wake_ups.size(), neighbours);
}

// Neighbours within a factor 2 of each other's own step share the lower bin: on a lattice at a
// synchronisation point, particle a (own step 2.4 u, bin 41, u = 2^-10 of the unit timeline's
// 2^50 ticks) next to b (own step 1.5 u, bin 40) takes b's bin 40; c, next to a particle of own
// step 0.7 u (bin 39) but with 2.4 >= 2 x 0.7, keeps its 41; a particle with no faster neighbour
// keeps its own bin.
TEST(TimestepLimiter, NeighboursWithinAFactorTwoOfStepShareTheLowerBin) {
  std::mt19937_64 rng(5);
  Particles p = stretched_lattice(8, 0.0, 0.1, rng);
  for (double& h : p.h) h = 0.25;
  const Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  tree.build(p.pos, p.h, p.mass, box);
  const auto neighbours = [&](std::uint32_t i, std::uint32_t j) {
    double r2 = 0.0;
    for (int a = 0; a < 3; ++a) r2 += std::pow(box.wrap(p.pos[a][j] - p.pos[a][i], a), 2);
    return r2 < 0.25 * 0.25;
  };
  // a and b are neighbours; c is far from both and has the faster neighbour f.
  const std::uint32_t a = 0, b = 1;
  std::uint32_t c = 0, f = 0;
  for (std::uint32_t k = 0; k < p.size() && c == 0; ++k)
    if (!neighbours(a, k) && !neighbours(b, k)) c = k;
  for (std::uint32_t k = 0; k < p.size() && f == 0; ++k)
    if (k != c && neighbours(c, k) && !neighbours(a, k) && !neighbours(b, k)) f = k;
  ASSERT_TRUE(neighbours(a, b));
  ASSERT_GT(c, 0u);
  ASSERT_GT(f, 0u);
  ParticleSteps steps;
  steps.resize(p.size());
  std::fill(steps.bin.begin(), steps.bin.end(), 41);
  std::fill(steps.end.begin(), steps.end.end(), Timeline::step(41));
  const double u = std::ldexp(1.0, -10);
  std::vector<double> own_dt(p.size(), 2.4 * u);
  own_dt[b] = 1.5 * u;
  own_dt[f] = 0.7 * u;
  const OwnSteps own{own_dt, Timeline{0.0, 1.0}};
  ASSERT_EQ(own.bin(a), 41);
  ASSERT_EQ(own.bin(b), 40);
  ASSERT_EQ(own.bin(f), 39);
  std::vector<std::uint32_t> active(p.size());
  std::vector<int> bins(p.size());
  for (std::uint32_t k = 0; k < p.size(); ++k) active[k] = k, bins[k] = own.bin(k);
  TimestepLimiter limiter;
  const std::vector<WakeUp> wake_ups = limiter.apply(tree, p, steps, active, 0, 2, bins, own);
  EXPECT_TRUE(wake_ups.empty());
  EXPECT_EQ(bins[a], 40);
  EXPECT_EQ(bins[b], 40);
  EXPECT_EQ(bins[c], 41);
  EXPECT_EQ(bins[f], 39);
  for (std::uint32_t k = 0; k < p.size(); ++k)
    EXPECT_EQ(bins[k], neighbours(k, b) && k != f ? 40 : own.bin(k)) << "particle " << k;
}

// One particle with constant acceleration and entropy rate: a step [0, 1] cut at t = 1/4 to end
// at 1/2 must leave v = v0 + a/4, A = A0 + r/4 and x = x0 + (v0 + a/4) / 4, the state of a KDK
// step [0, 1/2] at t = 1/4.
TEST(TimestepLimiter, WakeUpGivesTheStateOfTheShorterStep) {
  Particles p = make_gas(1);
  const double x0 = 0.3, v0 = 0.7, a = -1.9, A0 = 2.0, rate = 0.6;
  for (int d = 0; d < 3; ++d) p.pos[d][0] = x0, p.vel[d][0] = v0, p.acc[d][0] = a;
  p.entropy[0] = p.thermal_pred[0] = A0;
  p.dthermal_dt[0] = rate;
  const Timeline t(0.0, 1.0);
  ParticleSteps steps;
  steps.resize(1);
  steps.begin[0] = 0, steps.end[0] = Timeline::ticks, steps.bin[0] = Timeline::max_bin;
  HydroConfig cfg = inviscid(blast_config());
  const std::vector<std::uint32_t> one{0};
  half_kicks(p, one, half_steps(steps, t, one), evolved_field(cfg), cfg.viscosity);
  const Box box{{10.0, 10.0, 10.0}, true};
  drift(p, 0.25, box);
  const WakeUp w{0, Timeline::ticks / 2};
  apply_wake_ups(p, steps, t, Timeline::ticks / 4, std::span(&w, 1), box,
                 DensityVolume::evolved_field);
  EXPECT_EQ(steps.end[0], Timeline::ticks / 2);
  // All quantities are sums of a few terms with powers-of-two factors: exact to a few ulp.
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(p.vel[d][0], v0 + a / 4.0, 1e-15);
    EXPECT_NEAR(p.pos[d][0], x0 + (v0 + a / 4.0) / 4.0, 1e-15);
  }
  EXPECT_NEAR(p.entropy[0], A0 + rate / 4.0, 1e-15);
}

}  // namespace
}  // namespace psph::test
