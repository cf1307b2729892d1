// Octree::refit: a tree built at one set of positions and refitted to moved particles answers
// every query exactly as a brute-force loop over the moved particles does; refitted to the
// positions it was built from it is the built tree bit for bit; leaf_spread grows as the
// particles of different leaves mix.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/tree/octree.hpp"

namespace psph {
namespace {

struct Set {
  Vec3Field pos;
  std::vector<double> h, mass;
  Box box;
};

// n particles uniform in the box, h in [h0, 2 h0), masses in [1, 2).
Set random_set(std::size_t n, bool periodic, std::uint64_t seed) {
  Set s;
  s.box = Box{{1.0, 0.5, 2.0}, periodic};
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) s.pos[a].push_back(u(rng) * s.box.size[a]);
    s.h.push_back(0.1 * (1.0 + u(rng)));
    s.mass.push_back(1.0 + u(rng));
  }
  return s;
}

// Every particle displaced by up to `step` per axis (wrapped into a periodic box), h rescaled.
void move(Set& s, double step, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t i = 0; i < s.h.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      const double x = s.pos[a][i] + step * u(rng);
      s.pos[a][i] = s.box.periodic ? s.box.into_box(x, a) : x;
    }
    s.h[i] *= 1.0 + 0.3 * u(rng);
  }
}

double distance2(const Set& s, const std::array<double, 3>& x, std::size_t j) {
  double r2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = s.box.periodic ? s.box.wrap(x[a] - s.pos[a][j], a) : x[a] - s.pos[a][j];
    r2 += d * d;
  }
  return r2;
}

// The symmetric query of every particle against the brute-force r < max(h_i, h_j).
void expect_symmetric_queries_exact(const Octree& tree, const Set& s) {
  for (std::size_t i = 0; i < s.h.size(); ++i) {
    const std::array<double, 3> x{s.pos[0][i], s.pos[1][i], s.pos[2][i]};
    std::vector<std::uint32_t> found, expected;
    tree.for_each_symmetric(x, s.h[i], [&](std::uint32_t j, const Vec3&, double) {
      found.push_back(j);
    });
    for (std::size_t j = 0; j < s.h.size(); ++j) {
      const double hm = std::max(s.h[i], s.h[j]);
      if (distance2(s, x, j) < hm * hm) expected.push_back(static_cast<std::uint32_t>(j));
    }
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "particle " << i;
  }
}

class OctreeRefit : public ::testing::TestWithParam<bool> {};

TEST_P(OctreeRefit, QueriesAfterTheParticlesMovedAreExact) {
  Set s = random_set(2000, GetParam(), 7);
  Octree tree(16);  // small leaves: deep tree, many boxes to refit
  tree.build(s.pos, s.h, s.mass, s.box);
  move(s, 0.15, 8);  // beyond h: particles cross many leaves
  tree.refit(s.pos, s.h, s.mass);
  expect_symmetric_queries_exact(tree, s);
}

TEST_P(OctreeRefit, RefitToTheBuildArraysIsTheBuild) {
  Set s = random_set(1500, GetParam(), 11);
  Octree built(16), refitted(16);
  built.build(s.pos, s.h, s.mass, s.box);
  Set moved = s;
  move(moved, 0.2, 12);
  refitted.build(moved.pos, moved.h, moved.mass, moved.box);
  refitted.build(s.pos, s.h, s.mass, s.box);
  refitted.refit(moved.pos, moved.h, moved.mass);
  refitted.refit(s.pos, s.h, s.mass);
  ASSERT_EQ(built.nodes().size(), refitted.nodes().size());
  for (std::size_t k = 0; k < built.nodes().size(); ++k) {
    const OctreeNode &a = built.nodes()[k], &b = refitted.nodes()[k];
    EXPECT_EQ(a.box_centre, b.box_centre);
    EXPECT_EQ(a.box_half, b.box_half);
    EXPECT_EQ(a.h_max, b.h_max);
    EXPECT_EQ(built.cells()[k].mass, refitted.cells()[k].mass);
    EXPECT_EQ(built.cells()[k].centre_of_mass, refitted.cells()[k].centre_of_mass);
  }
  EXPECT_EQ(built.leaf_spread(), refitted.leaf_spread());
}

TEST_P(OctreeRefit, MixingGrowsTheLeafSpreadAndARebuildShrinksIt) {
  Set s = random_set(4000, GetParam(), 21);
  Octree tree(16);
  tree.build(s.pos, s.h, s.mass, s.box);
  const double at_build = tree.leaf_spread();
  move(s, 0.1, 22);
  tree.refit(s.pos, s.h, s.mass);
  const double refitted = tree.leaf_spread();
  // Leaves hold ~16 particles, cells ~0.1 wide: displacements of 0.1 widen every leaf box.
  EXPECT_GT(refitted, 1.3 * at_build);
  tree.build(s.pos, s.h, s.mass, s.box);
  EXPECT_LT(tree.leaf_spread(), 0.8 * refitted);
}

INSTANTIATE_TEST_SUITE_P(PeriodicAndOpen, OctreeRefit, ::testing::Bool());

TEST(OctreeRefitErrors, ArraysOfAnotherLengthAreRefused) {
  Set s = random_set(100, true, 3);
  Octree tree;
  tree.build(s.pos, s.h, s.mass, s.box);
  Set other = random_set(101, true, 3);
  EXPECT_THROW(tree.refit(other.pos, other.h, other.mass), std::invalid_argument);
}

}  // namespace
}  // namespace psph
