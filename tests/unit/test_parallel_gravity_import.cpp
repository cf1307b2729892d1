// The gravity tree walk across ranks (gravity/tree_import.hpp), run by ctest under mpirun on 1-4
// ranks. Every rank generates the same particle set and owns a part of it (slabs, slabs across the
// periodic boundary, or every R-th particle: each rank's particles spread over the whole volume,
// so that every rank needs nearly all of the others' trees); SelfGravity on the world's ranks
// gives the owned particles' forces, which are compared with direct summation (open box) or
// Ewald summation (periodic TreePM) and with SelfGravity on one rank holding every particle.
//
// The bound: a target's walk on R ranks makes, at every node of every rank's tree, the decision
// its walk of that tree alone would make (a sent node is tested by the target itself, a pruned
// one passed the sender's test for every point of the target's box: essential_tree.hpp), so its
// force is the sum of R tree walks, one over each rank's tree, each of whose accepted nodes obeys
// the opening criterion with the target's own threshold: each walk's error is of the kind of the
// one-rank tree's, bounded by the one-rank tests (test_gravity_tree.cpp,
// test_gravity_self_gravity.cpp: p99 < 1e-2 for the first, geometric theta = 0.5 force, p99 <
// alpha for the relative criterion, potentials within 1e-3; TreePM: rms relative error <= 2e-3,
// test_parallel_tree_pm.cpp). R walks accept up to R times the nodes of one; their errors, of
// trees over different particles, have independent signs and add in quadrature: the bounds grow
// by sqrt(R) in the open box, where a node's error is a fixed fraction alpha of |a| (measured on
// the interleaved owners, where each rank's tree spans the whole sphere and the walks accept
// nearly R times the nodes: relative p99 2.4e-3, 3.2e-3, 3.8e-3, 4.3e-3 on 1-4 ranks, against
// 2.4e-3 sqrt(R) = 3.4e-3, 4.2e-3, 4.8e-3; slabs 2.4e-3 to 2.7e-3). In TreePM the short-range
// walk reaches only r_cut, its error is below the cut-off's (2e-3), and the bound is kept. The
// R-rank and the one-rank forces differ by at most the sum of two errors: per particle
// e_R + e_1, where at most 1% of the particles exceed the p99 bound in either, so at most 2%
// exceed the sum of the bounds (the 98th percentile of the difference is below it); for the rms,
// Minkowski's inequality gives rms(a_R - a_1) <= 2 x 2e-3.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <random>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/constants.hpp"
#include "psph/core/particles.hpp"
#include "psph/gravity/direct_gravity.hpp"
#include "psph/gravity/ewald.hpp"
#include "psph/gravity/force_split.hpp"
#include "psph/gravity/self_gravity.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "psph/ranks/ranks.hpp"
#include "test_periodic_gravity_fixtures.hpp"
#include "test_world_ranks.hpp"

namespace psph::gravity {
namespace {

using psph::test::world_rank;
using psph::test::world_size;

constexpr double eps = 0.01;
// The fields of a gravity run in either box (acc_pm only used, and nonzero, in a periodic one).
constexpr OptionalFields both_boxes{.gravity = true, .long_range = true};

// A Plummer sphere (scale 1, mass 1) of n equal masses, cut at 10 scale radii: radii by the
// inverse of M(<r) = r^3 / (1 + r^2)^(3/2), isotropic directions.
Particles plummer(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  hold_optional_fields(p, both_boxes);
  p.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double r = 0.0;
    do r = 1.0 / std::sqrt(std::pow(u(rng), -2.0 / 3.0) - 1.0);
    while (r > 10.0);
    const double z = 2.0 * u(rng) - 1.0, phi = 2.0 * constants::pi * u(rng);
    const double s = std::sqrt(1.0 - z * z);
    p.pos[0][i] = r * s * std::cos(phi);
    p.pos[1][i] = r * s * std::sin(phi);
    p.pos[2][i] = r * z;
    p.id[i] = i + 1;
    p.mass[i] = 1.0 / static_cast<double>(n);
  }
  return p;
}

Particles from_sources(const test::Sources& s) {
  Particles p;
  hold_optional_fields(p, both_boxes);
  p.resize(s.mass.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) p.pos[a][i] = s.pos[a][i];
    p.id[i] = i + 1;
    p.mass[i] = s.mass[i];
  }
  return p;
}

// Rank of each particle: R slabs of equal count along x (x shifted by `shift`, periodically in
// [0, 1), so that a slab may wrap round the box), or every R-th particle (interleaved).
std::vector<int> slab_owners(const Particles& p, double shift, bool periodic) {
  const auto key = [&](std::size_t i) {
    const double x = p.pos[0][i] + shift;
    return periodic ? x - std::floor(x) : x;
  };
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return key(i) < key(j); });
  std::vector<int> owner(p.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    owner[order[k]] = static_cast<int>(k * world_size() / order.size());
  return owner;
}
std::vector<int> interleaved_owners(std::size_t n) {
  std::vector<int> owner(n);
  for (std::size_t i = 0; i < n; ++i) owner[i] = static_cast<int>(i % world_size());
  return owner;
}

// The particles this rank owns (their indices in `mine`).
Particles owned_part(const Particles& all, const std::vector<int>& owner,
                     std::vector<std::uint32_t>& mine) {
  mine.clear();
  for (std::uint32_t i = 0; i < all.size(); ++i)
    if (owner[i] == world_rank()) mine.push_back(i);
  Particles p;
  hold_optional_fields(p, both_boxes);
  p.resize(mine.size());
  for (std::size_t k = 0; k < mine.size(); ++k) {
    for (int a = 0; a < 3; ++a) p.pos[a][k] = all.pos[a][mine[k]];
    p.id[k] = all.id[mine[k]];
    p.mass[k] = all.mass[mine[k]];
  }
  return p;
}

// Two force computations of every particle of p, as a run's first two: the geometric criterion
// (no old |a|), then the relative one. Returns both fields (acc and potential per particle).
std::array<GravityResult, 2> two_forces(Particles& p, SelfGravity& gravity) {
  std::array<GravityResult, 2> out;
  Collisionless none;  // gas only
  const std::vector<std::uint32_t> all = [&] {
    std::vector<std::uint32_t> v(p.size());
    std::iota(v.begin(), v.end(), 0u);
    return v;
  }();
  for (GravityResult& r : out) {
    for (auto& a : p.acc) std::fill(a.begin(), a.end(), 0.0);
    gravity.add_accelerations(p, p.size(), all, none, {});
    r.acc = p.acc;  // the walk's, plus in a periodic box the mesh's (zero in an open one)
    for (int a = 0; a < 3; ++a)
      for (std::size_t i = 0; i < p.size(); ++i) r.acc[a][i] += p.acc_pm[a][i];
    r.potential = p.potential;
  }
  return out;
}

std::vector<double> gathered(const std::vector<double>& mine) {
  return Ranks(MPI_COMM_WORLD).all_gather(std::span<const double>(mine));
}

// The q-quantile of every rank's values.
double world_percentile(const std::vector<double>& mine, double q) {
  std::vector<double> all = gathered(mine);
  std::sort(all.begin(), all.end());
  return all[static_cast<std::size_t>(q * static_cast<double>(all.size() - 1))];
}

// |a_k - b_j| / |ref_j| for this rank's rows k and rows j = index[k] of b and ref.
std::vector<double> relative_errors(const GravityResult& a, const GravityResult& b,
                                    const GravityResult& ref,
                                    const std::vector<std::uint32_t>& index) {
  std::vector<double> e;
  for (std::size_t k = 0; k < index.size(); ++k)
    e.push_back(test::difference(a, k, b, index[k]) / test::magnitude(ref, index[k]));
  return e;
}

GravityResult rows(const GravityResult& r, std::span<const std::uint32_t> which) {
  GravityResult out;
  for (const std::uint32_t i : which) {
    for (int a = 0; a < 3; ++a) out.acc[a].push_back(r.acc[a][i]);
    out.potential.push_back(r.potential[i]);
  }
  return out;
}

GravityConfig open_config() {
  GravityConfig c;
  c.on = true;
  c.softening[0] = eps;
  c.options.g = 1.0;
  c.options.opening_angle = 0.5;
  c.options.err_tol_force_acc = 0.005;
  return c;
}

void check_plummer_split(const char* name, const std::vector<int>& owner, const Particles& all,
                         const std::array<GravityResult, 2>& one, const GravityResult& exact,
                         bool pruning_expected) {
  const Box open_box{{0.0, 0.0, 0.0}, false};
  std::vector<std::uint32_t> mine;
  Particles p = owned_part(all, owner, mine);
  SelfGravity gravity(open_config(), open_box, Ranks(MPI_COMM_WORLD));
  const std::array<GravityResult, 2> many = two_forces(p, gravity);
  const double bounds[2] = {1e-2, open_config().options.err_tol_force_acc};
  const double growth = std::sqrt(static_cast<double>(world_size()));  // R walks' errors (above)
  for (int pass = 0; pass < 2; ++pass) {
    const std::vector<double> vs_exact = relative_errors(many[pass], exact, exact, mine);
    const std::vector<double> vs_one = relative_errors(many[pass], one[pass], exact, mine);
    const double p99 = world_percentile(vs_exact, 0.99), p98 = world_percentile(vs_one, 0.98);
    if (world_rank() == 0)
      std::printf("%s, %d ranks, %s force: p99 vs direct %.3e, p98 vs one rank %.3e\n", name,
                  world_size(), pass == 0 ? "geometric" : "relative", p99, p98);
    EXPECT_LT(p99, growth * bounds[pass]) << name << " pass " << pass;
    EXPECT_LT(p98, (1.0 + growth) * bounds[pass]) << name << " pass " << pass;
    for (std::size_t k = 0; k < mine.size(); ++k)
      ASSERT_NEAR(many[pass].potential[k], exact.potential[mine[k]],
                  growth * 1e-3 * std::abs(exact.potential[mine[k]]))
          << name << " pass " << pass << " particle " << mine[k];
  }
  const ImportCounters& in = gravity.imports();
  const std::uint64_t remote = all.size() - p.size();
  if (world_size() == 1) {
    EXPECT_EQ(in.force_computations, 0u);
    return;
  }
  std::printf("%s, rank %d of %d: per force imported %.0f nodes (%.0f pruned), %.0f of the %llu "
              "remote particles\n",
              name, world_rank(), world_size(), in.nodes / 2.0, in.pruned / 2.0,
              in.particles / 2.0, static_cast<unsigned long long>(remote));
  EXPECT_EQ(in.force_computations, 2u);
  EXPECT_GT(in.nodes, 0u);
  // Slabs: the far parts of the other slabs are accepted as nodes, so not every particle is sent.
  if (pruning_expected) {
    EXPECT_LT(in.particles, 2 * remote);
  }
}

TEST(GravityImport, PlummerSphereOnRanksMatchesDirectSummationAndOneRank) {
  const Particles all = plummer(3000, 5);
  const std::vector<double> h(all.size(), spline_support_per_plummer_eps * eps);
  std::vector<std::uint32_t> every(all.size());
  std::iota(every.begin(), every.end(), 0u);
  const GravityResult exact = direct_gravity(all.pos, all.mass, h, 1.0, every);
  Particles whole = all;
  SelfGravity serial(open_config(), Box{{0.0, 0.0, 0.0}, false});
  const std::array<GravityResult, 2> one = two_forces(whole, serial);
  check_plummer_split("slabs", slab_owners(all, 0.0, false), all, one, exact, true);
  check_plummer_split("interleaved", interleaved_owners(all.size()), all, one, exact, false);
}

// TreePM in the unit cube (4096 random particles, N = 16, the defaults; test_parallel_tree_pm's
// set): slabs that wrap round the periodic boundary, and interleaved owners.
TEST(GravityImport, PeriodicTreePmOnRanksMatchesEwaldAndOneRank) {
  const test::Sources s = test::random_cube(4096, 0.002, 13);
  const Particles all = from_sources(s);
  GravityConfig c;
  c.on = true;
  c.softening[0] = 0.002;
  c.tree_pm = TreePmSettings{16};
  const Box cube{{1.0, 1.0, 1.0}, true};
  Particles whole = all;
  SelfGravity serial(c, cube);
  const GravityResult one = two_forces(whole, serial)[1];
  const double alpha = 0.5 / force_split(c.tree_pm, 1.0).split_scale;
  const double scale = constants::pi / (alpha * alpha);  // the short-range potential's, G = rho = 1
  for (const bool slabs : {true, false}) {
    std::vector<std::uint32_t> mine;
    Particles p = owned_part(all, slabs ? slab_owners(all, 0.3, true) : interleaved_owners(all.size()),
                             mine);
    SelfGravity gravity(c, cube, Ranks(MPI_COMM_WORLD));
    const GravityResult many = two_forces(p, gravity)[1];
    std::vector<std::uint32_t> rows_checked, targets;  // every 8th owned particle
    for (std::uint32_t k = 0; k < mine.size(); k += 8) rows_checked.push_back(k), targets.push_back(mine[k]);
    const GravityResult exact = ewald_gravity(s.pos, s.mass, s.h, 1.0, 1.0, targets, 4.5);
    const GravityResult r = rows(many, rows_checked);
    std::vector<double> e_exact, e_one, dphi2;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const double m = test::magnitude(exact, k);
      e_exact.push_back(std::pow(test::difference(r, k, exact, k) / m, 2));
      e_one.push_back(std::pow(test::difference(r, k, one, targets[k]) / m, 2));
      dphi2.push_back(std::pow(r.potential[k] - one.potential[targets[k]], 2));
    }
    const auto rms = [](const std::vector<double>& squares) {
      const std::vector<double> all_squares = gathered(squares);
      return std::sqrt(std::accumulate(all_squares.begin(), all_squares.end(), 0.0) /
                       static_cast<double>(all_squares.size()));
    };
    const double rms_exact = rms(e_exact), rms_one = rms(e_one), rms_dphi = rms(dphi2);
    if (world_rank() == 0)
      std::printf("TreePM %s, %d ranks: rms relative error vs Ewald %.3e, vs one rank %.3e; rms "
                  "dphi vs one rank %.3e of the short-range scale\n",
                  slabs ? "wrapped slabs" : "interleaved", world_size(), rms_exact, rms_one,
                  rms_dphi / scale);
    EXPECT_LT(rms_exact, 2e-3);
    EXPECT_LT(rms_one, 2.0 * 2e-3);
    EXPECT_LT(rms_dphi, 2.0 * 2e-3 * scale);
  }
}

}  // namespace
}  // namespace psph::gravity
