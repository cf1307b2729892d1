// Self-gravity in the step loop (gravity/self_gravity.hpp): forces of a subset of targets equal
// those of the all-particle walk, only the active particles' acceleration, potential and old
// |a| change, the added field matches direct summation to the tree's accuracy in both the first
// (geometric) and later (relative) evaluations, and the potential energy of a pair is exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/gravity/direct_gravity.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/self_gravity.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {
namespace {

constexpr double eps = 0.01;
const Box open_box{{0.0, 0.0, 0.0}, false};

// n particles of mass 1/n uniform in the unit ball, with some hydro acceleration already set.
Particles ball(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Particles p;
  hold_optional_fields(p, {.gravity = true});
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> x{};
    do {
      for (double& c : x) c = u(rng);
    } while (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] >= 1.0);
    for (int a = 0; a < 3; ++a) {
      p.pos[a][i] = x[a];
      p.acc[a][i] = 0.1 * u(rng);
    }
    p.id[i] = i + 1;
    p.mass[i] = 1.0 / static_cast<double>(n);
  }
  return p;
}

GravityConfig config(OpeningCriterion criterion) {
  GravityConfig c;
  c.on = true;
  c.softening[0] = eps;
  c.options.g = 1.0;
  c.options.criterion = criterion;
  c.options.opening_angle = 0.5;
  c.options.err_tol_force_acc = 0.005;
  return c;
}

// Every third particle.
std::vector<std::uint32_t> some(std::size_t n) {
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = 0; i < n; i += 3) v.push_back(i);
  return v;
}

// The 99th percentile of |a_added - a_direct| / |a_direct| over targets.
double p99_error(const Particles& before, const Particles& after,
                 const std::vector<std::uint32_t>& targets) {
  const std::vector<double> h(before.size(), spline_support_per_plummer_eps * eps);
  const GravityResult exact = direct_gravity(before.pos, before.mass, h, 1.0, targets);
  std::vector<double> err;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::uint32_t i = targets[k];
    double d2 = 0.0, a2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double added = after.acc[a][i] - before.acc[a][i];
      d2 += (added - exact.acc[a][k]) * (added - exact.acc[a][k]);
      a2 += exact.acc[a][k] * exact.acc[a][k];
    }
    err.push_back(std::sqrt(d2 / a2));
    EXPECT_NEAR(after.potential[i], exact.potential[k], 1e-3 * std::abs(exact.potential[k]));
  }
  std::sort(err.begin(), err.end());
  return err[err.size() * 99 / 100];
}

TEST(SelfGravity, TargetSubsetEqualsTheWalkOfEveryParticle) {
  const Particles p = ball(3000, 1);
  const std::vector<double> h(p.size(), spline_support_per_plummer_eps * eps);
  Octree octree(gravity_leaf_size);
  octree.build(p.pos, h, p.mass, open_box);
  const GravityTree tree(octree, p.pos, p.mass, h);
  const GravityOptions o = config(OpeningCriterion::geometric).options;
  const GravityResult all = tree_gravity(tree, o, {});
  const std::vector<std::uint32_t> targets = some(p.size());
  const GravityResult part = tree_gravity(tree, o, {}, targets);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(part.acc[a][k], all.acc[a][targets[k]]);
    EXPECT_EQ(part.potential[k], all.potential[targets[k]]);
  }
  const std::vector<std::uint32_t> beyond{static_cast<std::uint32_t>(p.size())};
  EXPECT_THROW(tree_gravity(tree, o, {}, beyond), std::invalid_argument);
}

// The first force (no old |a|: geometric, theta 0.5) and the next (relative, alpha 0.005) of the
// active particles: test_gravity_tree bounds these criteria by p99 < 1e-2 (theta 0.5 with the
// quadrupole: docs/gravity.md measures 1e-3) and p99 < alpha; inactive particles are untouched.
TEST(SelfGravity, AddsTheFieldOfTheActiveParticlesOnly) {
  Particles p = ball(4000, 2);
  SelfGravity gravity(config(OpeningCriterion::relative), open_box);
  const std::vector<std::uint32_t> active = some(p.size());
  for (const double bound : {1e-2, 0.005}) {
    const Particles before = p;
    Collisionless none;  // gas only
    gravity.add_accelerations(p, p.size(), active, none, {});
    EXPECT_LT(p99_error(before, p, active), bound);
    std::vector<std::uint8_t> is_active(p.size(), 0);
    for (const std::uint32_t i : active) is_active[i] = 1;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double added = std::hypot(p.acc[0][i] - before.acc[0][i],
                                      p.acc[1][i] - before.acc[1][i],
                                      p.acc[2][i] - before.acc[2][i]);
      if (is_active[i]) {
        EXPECT_NEAR(p.grav_acc_old[i], added, 1e-12 * added);
      } else {
        EXPECT_EQ(added, 0.0);
        EXPECT_EQ(p.potential[i], before.potential[i]);
        EXPECT_EQ(p.grav_acc_old[i], before.grav_acc_old[i]);
      }
    }
    for (auto& a : p.acc) std::fill(a.begin(), a.end(), 0.0);  // the next step's hydro
  }
  EXPECT_EQ(gravity.walks(), 2 * active.size());
  EXPECT_GT(gravity.interactions(), gravity.walks());  // at least one term per walk
}

// Two bodies farther apart than the spline support: E_pot = -G m1 m2 / d exactly (each pair
// once: sum m phi / 2).
TEST(SelfGravity, PotentialEnergyOfAPair) {
  Particles p;
  hold_optional_fields(p, {.gravity = true});
  p.resize(2);
  p.pos[0] = {0.25, 1.25};
  p.pos[1] = {0.5, 0.5};
  p.pos[2] = {0.5, 0.5};
  p.mass = {2.0, 3.0};
  GravityConfig c = config(OpeningCriterion::geometric);
  c.options.g = 0.7;
  SelfGravity gravity(c, open_box);
  const std::vector<std::uint32_t> both{0, 1};
  Collisionless none;
  gravity.add_accelerations(p, p.size(), both, none, {});
  EXPECT_NEAR(SelfGravity::potential_energy(p, 2, none), -0.7 * 2.0 * 3.0 / 1.0, 1e-15);
  EXPECT_NEAR(p.acc[0][0], 0.7 * 3.0, 1e-15);   // towards the other body, G m2 / d^2
  EXPECT_NEAR(p.acc[0][1], -0.7 * 2.0, 1e-15);
}

}  // namespace
}  // namespace psph::gravity
