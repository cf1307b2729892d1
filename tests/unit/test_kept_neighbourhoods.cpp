// The force loop's neighbourhoods kept for the timestep limiter (tree/kept_neighbourhoods.hpp):
// a kept list is the symmetric neighbourhood a brute-force search finds, and the limiter reading
// kept lists gives exactly the bins and wake-ups of the limiter searching its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "psph/timestep/timestep_limiter.hpp"
#include "psph/tree/kept_neighbourhoods.hpp"
#include "test_hydro_fixtures.hpp"

namespace psph::test {
namespace {

struct Lattice {
  Particles p;
  Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
};

// 8^3 jittered lattice with h varying by a factor 2 (20-90 neighbours).
Lattice lattice() {
  std::mt19937_64 rng(11);
  Lattice l;
  l.p = stretched_lattice(8, 0.0, 0.1, rng);
  std::uniform_real_distribution<double> u(0.17, 0.34);
  for (double& h : l.p.h) h = u(rng);
  l.tree.build(l.p.pos, l.p.h, l.p.mass, l.box);
  return l;
}

std::vector<std::uint32_t> every_third(std::size_t n) {
  std::vector<std::uint32_t> which;
  for (std::uint32_t i = 0; i < n; i += 3) which.push_back(i);
  return which;
}

KeptNeighbourhoods kept_for(const Lattice& l, const std::vector<std::uint32_t>& which) {
  KeptNeighbourhoods kept;
  kept.keep_for(which, l.p.size());
  for_each_symmetric_neighbourhood(l.tree, l.p, which,
                                   [&](std::uint32_t i, const NeighbourList& n) {
                                     kept.record(i, n);
                                   });
  return kept;
}

TEST(KeptNeighbourhoods, HoldTheSymmetricNeighbourhoodOfEachKeptParticle) {
  const Lattice l = lattice();
  const std::vector<std::uint32_t> which = every_third(l.p.size());
  KeptNeighbourhoods kept = kept_for(l, which);
  for (const std::uint32_t i : which) {
    ASSERT_TRUE(kept.holds(i));
    std::vector<std::uint32_t> got(kept.of(i).begin(), kept.of(i).end()), want;
    std::sort(got.begin(), got.end());
    for (std::uint32_t j = 0; j < l.p.size(); ++j) {
      double r2 = 0.0;
      for (int a = 0; a < 3; ++a) r2 += std::pow(l.box.wrap(l.p.pos[a][j] - l.p.pos[a][i], a), 2);
      if (r2 < std::pow(std::max(l.p.h[i], l.p.h[j]), 2)) want.push_back(j);
    }
    EXPECT_EQ(got, want) << "particle " << i;
  }
  EXPECT_FALSE(kept.holds(1));
  kept.clear();
  EXPECT_FALSE(kept.holds(which[0]));
}

// Random current bins (44-50) and own steps, a third of the particles active with requested bins
// 40-50: bins lowered and wake-ups the same with and without the kept lists.
TEST(KeptNeighbourhoods, LimiterReadingThemMatchesTheLimiterSearching) {
  const Lattice l = lattice();
  const std::size_t n = l.p.size();
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> current(44, 50), requested(40, 50);
  ParticleSteps steps;
  steps.resize(n);
  const Timeline timeline{0.0, 1.0};
  const Tick now = Timeline::ticks / 2;
  for (std::size_t j = 0; j < n; ++j) {
    steps.bin[j] = current(rng);
    steps.begin[j] = 0;
    steps.end[j] = Timeline::ticks;
  }
  const std::vector<std::uint32_t> active = every_third(n);
  std::vector<double> own_dt(n);
  for (std::size_t j = 0; j < n; ++j) own_dt[j] = std::ldexp(1.5, steps.bin[j] - 50);
  std::vector<int> requested_bins(active.size());
  for (std::size_t k = 0; k < active.size(); ++k) {
    requested_bins[k] = requested(rng);
    steps.end[active[k]] = now;
    own_dt[active[k]] = std::ldexp(1.5, requested_bins[k] - 50);
  }
  const OwnSteps own{own_dt, timeline};
  const KeptNeighbourhoods kept = kept_for(l, active);
  std::vector<int> searched_bins = requested_bins, kept_bins = requested_bins;
  TimestepLimiter searching, reading;
  const std::vector<WakeUp> w1 =
      searching.apply(l.tree, l.p, steps, active, now, 2, searched_bins, own);
  const std::vector<WakeUp> w2 =
      reading.apply(l.tree, l.p, steps, active, now, 2, kept_bins, own, {}, &kept);
  EXPECT_EQ(kept_bins, searched_bins);
  EXPECT_NE(searched_bins, requested_bins);  // the limiter acted
  ASSERT_EQ(w1.size(), w2.size());
  ASSERT_FALSE(w1.empty());
  for (std::size_t k = 0; k < w1.size(); ++k) {
    EXPECT_EQ(w1[k].particle, w2[k].particle);
    EXPECT_EQ(w1[k].end, w2[k].end);
  }
}

}  // namespace
}  // namespace psph::test
