// Tree gravity against direct summation: two bodies, a uniform sphere and a centrally
// concentrated random set; error percentiles as ErrTolForceAcc varies, quadrupole against
// monopole, and momentum conservation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/gravity/direct_gravity.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/momentum_error.hpp"
#include "psph/gravity/tree_gravity.hpp"
#include "psph/tree/octree.hpp"

namespace psph::gravity {
namespace {

struct Sources {
  Vec3Field pos;
  std::vector<double> mass, h;
};

// n points of equal mass 1/n: uniform in the unit sphere (concentration 0) or the Hernquist (1990)
// profile of scale length 1/concentration cut at radius 1 (M(r) ~ r^2 / (r + a)^2, eq. 3).
Sources sphere(std::size_t n, double concentration, double eps, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss;
  Sources s;
  for (std::size_t i = 0; i < n; ++i) {
    double r = std::cbrt(u(rng));
    if (concentration > 0.0) {
      const double a = 1.0 / concentration, xmax = 1.0 / ((1.0 + a) * (1.0 + a));
      const double q = std::sqrt(u(rng) * xmax);  // q = r / (r + a)
      r = a * q / (1.0 - q);
    }
    std::array<double, 3> d{gauss(rng), gauss(rng), gauss(rng)};
    const double norm = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int a = 0; a < 3; ++a) s.pos[a].push_back(r * d[a] / norm);
  }
  s.mass.assign(n, 1.0 / n);
  s.h.assign(n, 2.8 * eps);
  return s;
}

struct Evaluation {
  GravityResult result;
  std::vector<double> magnitude;
};

Evaluation tree_forces(const Sources& s, const GravityOptions& o,
                       std::span<const double> old = {}) {
  Octree octree(gravity_leaf_size);
  octree.build(s.pos, s.h, s.mass, Box{{0.0, 0.0, 0.0}, false});
  const GravityTree tree(octree, s.pos, s.mass, s.h);
  Evaluation e{tree_gravity(tree, o, old), {}};
  for (std::size_t i = 0; i < s.mass.size(); ++i)
    e.magnitude.push_back(std::hypot(e.result.acc[0][i], e.result.acc[1][i], e.result.acc[2][i]));
  return e;
}

GravityResult direct_forces(const Sources& s) {
  std::vector<std::uint32_t> all(s.mass.size());
  std::iota(all.begin(), all.end(), 0u);
  return direct_gravity(s.pos, s.mass, s.h, 1.0, all);
}

// Sorted relative errors |a - a_exact| / |a_exact|.
std::vector<double> relative_errors(const GravityResult& a, const GravityResult& exact) {
  std::vector<double> err;
  for (std::size_t i = 0; i < exact.potential.size(); ++i) {
    const double d = std::hypot(a.acc[0][i] - exact.acc[0][i], a.acc[1][i] - exact.acc[1][i],
                                a.acc[2][i] - exact.acc[2][i]);
    err.push_back(d / std::hypot(exact.acc[0][i], exact.acc[1][i], exact.acc[2][i]));
  }
  std::sort(err.begin(), err.end());
  return err;
}

double percentile(const std::vector<double>& sorted, double p) {
  return sorted[static_cast<std::size_t>(p / 100.0 * (sorted.size() - 1))];
}

GravityOptions geometric(double theta, bool quadrupole) {
  GravityOptions o;
  o.criterion = OpeningCriterion::geometric;
  o.opening_angle = theta;
  o.quadrupole = quadrupole;
  return o;
}

TEST(GravityTree, TwoBodiesAreSummedExactly) {
  Sources s;
  s.pos = {std::vector<double>{0.0, 3.0}, {0.0, 0.0}, {0.0, 4.0}};
  s.mass = {2.0, 0.5};
  s.h = {0.1, 0.1};
  const GravityResult t = tree_forces(s, geometric(0.7, true)).result;
  // Separation 5: |a_0| = G m_1 / 25 along +(3, 0, 4) / 5, to roundoff.
  EXPECT_NEAR(t.acc[0][0], 0.5 / 25.0 * 0.6, 1e-15);
  EXPECT_NEAR(t.acc[2][0], 0.5 / 25.0 * 0.8, 1e-15);
  EXPECT_NEAR(t.acc[0][1], -2.0 / 25.0 * 0.6, 1e-15);
  EXPECT_NEAR(t.potential[1], -2.0 / 5.0, 1e-15);
}

TEST(GravityTree, DirectSummationConservesMomentumToRoundoff) {
  const Sources s = sphere(3000, 10.0, 1e-3, 1);
  // Each pair's two terms cancel exactly in exact arithmetic; the sums of N ~ 3e3 terms of
  // either sign carry relative roundoff ~ sqrt(N) 1e-16 of sum m|a|: 1e-13 is a safe bound.
  EXPECT_LT(momentum_error(direct_forces(s), s.mass), 1e-13);
}

TEST(GravityTree, QuadrupoleBeatsMonopoleAtFixedOpeningAngle) {
  const Sources s = sphere(4000, 0.0, 1e-3, 2);
  const GravityResult exact = direct_forces(s);
  for (double theta : {0.5, 0.8}) {
    const auto mono = relative_errors(tree_forces(s, geometric(theta, false)).result, exact);
    const auto quad = relative_errors(tree_forces(s, geometric(theta, true)).result, exact);
    // The quadrupole removes the leading truncated term (order theta^2 relative); the octupole
    // remainder is smaller by another factor ~theta, so at least a factor 2 at theta <= 0.8.
    EXPECT_LT(percentile(quad, 50), 0.5 * percentile(mono, 50)) << "theta " << theta;
    EXPECT_LT(percentile(quad, 90), 0.5 * percentile(mono, 90)) << "theta " << theta;
  }
}

// GADGET-2's sequence: geometric first (no old accelerations), then the relative criterion with
// those accelerations. The criterion bounds each accepted node's monopole-truncation estimate
// G M l^2 / r^4 by alpha |a|; with quadrupoles the actual per-node error is a higher order,
// smaller still, and the errors of the accepted nodes add with mixed signs. So the relative force
// error is below alpha at the percentiles checked, and shrinks with alpha.
void check_relative_criterion(const Sources& s) {
  const GravityResult exact = direct_forces(s);
  const Evaluation first = tree_forces(s, GravityOptions{});
  double previous_p90 = 1.0;
  for (double alpha : {0.02, 0.005, 0.001}) {
    GravityOptions o;
    o.err_tol_force_acc = alpha;
    const GravityResult r = tree_forces(s, o, first.magnitude).result;
    const auto err = relative_errors(r, exact);
    EXPECT_LT(percentile(err, 50), 0.2 * alpha) << "alpha " << alpha;
    EXPECT_LT(percentile(err, 99), alpha) << "alpha " << alpha;
    EXPECT_LT(percentile(err, 90), previous_p90) << "alpha " << alpha;
    previous_p90 = percentile(err, 90);
    // A tree force is not pairwise symmetric: the momentum error is of the order of the force
    // error (it is a mass-weighted sum of per-particle errors), bounded by the 90th percentile.
    EXPECT_LT(momentum_error(r, s.mass), percentile(err, 90)) << "alpha " << alpha;
  }
}

TEST(GravityTree, RelativeCriterionOnAUniformSphere) { check_relative_criterion(sphere(4000, 0.0, 1e-3, 3)); }

TEST(GravityTree, RelativeCriterionOnAConcentratedSphere) {
  check_relative_criterion(sphere(4000, 10.0, 1e-3, 4));
}

TEST(GravityTree, PotentialAgreesWithDirectSummation) {
  const Sources s = sphere(3000, 10.0, 1e-3, 5);
  const GravityResult exact = direct_forces(s);
  const GravityResult r = tree_forces(s, geometric(0.5, true)).result;
  double worst = 0.0;
  for (std::size_t i = 0; i < s.mass.size(); ++i)
    worst = std::max(worst, std::abs(r.potential[i] / exact.potential[i] - 1.0));
  // The potential's truncation error is a factor ~theta smaller than the force's (one power of
  // l/r less per order) and all terms have one sign: far below the force errors.
  EXPECT_LT(worst, 1e-3);
}

TEST(GravityTree, RejectsOldAccelerationsOfTheWrongLength) {
  const Sources s = sphere(100, 0.0, 1e-3, 6);
  const std::vector<double> old(99, 1.0);
  EXPECT_THROW(tree_forces(s, GravityOptions{}, old), std::invalid_argument);
}

}  // namespace
}  // namespace psph::gravity
