// TreePM gravity in a periodic cube against Ewald summation, run by ctest under mpirun on 1, 2, 3
// and 4 ranks; every rank holds a slice of a random set for the mesh (the mesh's slabs are
// spread over the ranks) and the whole set for the short-range tree and the Ewald reference,
// which each rank evaluates for its slice's targets.
//  - The mesh's field on this rank count equals that on one rank (MPI_COMM_SELF, every particle).
//  - The mesh's field against Ewald's reciprocal part at alpha = 1 / (2 r_s), CIC and TSC.
//  - TreePM (mesh + short-range tree, relative opening criterion) against the whole Ewald sum at
//    GADGET-2's defaults: rms relative error <= 2e-3 (issue 16).
//  - The run loop's SelfGravity in a periodic box gives TreePM's field (one rank, MPI_COMM_SELF,
//    on every rank).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/constants.hpp"
#include "psph/gravity/ewald.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/pm_mesh.hpp"
#include "psph/gravity/self_gravity.hpp"
#include "psph/gravity/tree_pm.hpp"
#include "psph/tree/octree.hpp"
#include "test_periodic_gravity_fixtures.hpp"
#include "test_world_ranks.hpp"

namespace psph::gravity {
namespace {

using psph::test::world_rank;
using psph::test::world_size;

constexpr double pi = constants::pi;

using test::difference;
using test::magnitude;
using test::random_cube;
using test::Sources;

// This rank's slice [r N / R, (r + 1) N / R) of the particles.
std::uint32_t slice_begin(std::size_t n) {
  return static_cast<std::uint32_t>(world_rank() * n / world_size());
}
Sources my_slice(const Sources& all) {
  const std::size_t n = all.mass.size();
  const std::size_t b = slice_begin(n), e = (world_rank() + 1) * n / world_size();
  Sources s;
  for (int a = 0; a < 3; ++a) s.pos[a].assign(all.pos[a].begin() + b, all.pos[a].begin() + e);
  s.mass.assign(all.mass.begin() + b, all.mass.begin() + e);
  s.h.assign(all.h.begin() + b, all.h.begin() + e);
  return s;
}

double world_sum(double x) {
  MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return x;
}

PmSettings mesh_settings(int grid, MassAssignment a, bool interlace = true) {
  return pm_settings(TreePmSettings{grid, 1.25, 4.5, a, interlace}, 1.0);
}

TEST(PmMesh, SameOnThisRankCountAsOnOneRank) {
  // The same arithmetic but for the order of the ranks' plane sums, FFTW's distributed against
  // its serial transform and the total mass's sum: roundoff of ~1e-16 relative per operation,
  // grown by sqrt of the number of terms (~1e2): 1e-12 of the rms field is a 10^2 margin.
  const Sources all = random_cube(3000, 0.002, 11);
  const Sources mine = my_slice(all);
  for (MassAssignment a : {MassAssignment::cic, MassAssignment::tsc}) {
    PmMesh spread(mesh_settings(16, a), MPI_COMM_WORLD);
    PmMesh one(mesh_settings(16, a), MPI_COMM_SELF);
    const GravityResult r = spread.field(mine.pos, mine.mass, 1.0);
    const GravityResult s = one.field(all.pos, all.mass, 1.0);
    double rms_acc = 0.0, rms_phi = 0.0;
    for (std::size_t i = 0; i < all.mass.size(); ++i) {
      rms_acc += magnitude(s, i) * magnitude(s, i) / all.mass.size();
      rms_phi += s.potential[i] * s.potential[i] / all.mass.size();
    }
    const std::size_t b = slice_begin(all.mass.size());
    for (std::size_t i = 0; i < mine.mass.size(); ++i) {
      EXPECT_LT(difference(r, i, s, b + i), 1e-12 * std::sqrt(rms_acc)) << i;
      EXPECT_NEAR(r.potential[i], s.potential[b + i], 1e-12 * std::sqrt(rms_phi)) << i;
    }
  }
}


// Every stride-th particle of this rank's slice, as indices into the whole set.
std::vector<std::uint32_t> my_targets(std::size_t n, std::size_t stride) {
  std::vector<std::uint32_t> t;
  const std::size_t e = (world_rank() + 1) * n / world_size();
  for (std::size_t i = slice_begin(n); i < e; ++i)
    if (i % stride == 0) t.push_back(static_cast<std::uint32_t>(i));
  return t;
}

// The mesh's field of every particle of the slice, at the targets (indices of the whole set).
GravityResult at_targets(const GravityResult& slice_field, std::span<const std::uint32_t> targets,
                         std::uint32_t begin) {
  GravityResult r;
  for (const std::uint32_t t : targets) {
    for (int a = 0; a < 3; ++a) r.acc[a].push_back(slice_field.acc[a][t - begin]);
    r.potential.push_back(slice_field.potential[t - begin]);
  }
  return r;
}

// Over every rank's targets: sqrt(mean |a - b|^2 / mean |b|^2) and the rms of |a - b| / |b|.
struct Errors {
  double rms_of_field, rms_relative;
};
Errors world_errors(const GravityResult& a, const GravityResult& b) {
  double d2 = 0.0, b2 = 0.0, rel2 = 0.0;
  for (std::size_t i = 0; i < b.potential.size(); ++i) {
    const double d = difference(a, i, b, i), m = magnitude(b, i);
    d2 += d * d;
    b2 += m * m;
    rel2 += d * d / (m * m);
  }
  const double count = world_sum(static_cast<double>(b.potential.size()));
  return {std::sqrt(world_sum(d2) / world_sum(b2)), std::sqrt(world_sum(rel2) / count)};
}

// rms over every rank's targets of phi - phi_exact - offset.
double world_potential_error(const GravityResult& a, const GravityResult& b, double offset) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < b.potential.size(); ++i) {
    const double d = a.potential[i] - b.potential[i] - offset;
    d2 += d * d;
  }
  return std::sqrt(world_sum(d2) / world_sum(static_cast<double>(b.potential.size())));
}

double world_rms_potential(const GravityResult& b) {
  GravityResult zero;
  zero.potential.assign(b.potential.size(), 0.0);
  return world_potential_error(b, zero, 0.0);
}

// The mesh's error is mostly aliasing: a mode k of the particles' field reaches the mesh also at
// k - 2 pi n / d, weakened relative to its own by prod_a (sinc(pi n_a - x_a) / sinc(x_a))^p,
// x = k d / 2, for an assignment of order p (mass_assignment.hpp); dividing the window out does
// not undo it. The long-range field peaks near k = 1 / r_s, x = d / (2 r_s) = 0.4 at ASMTH 1.25.
// The largest alias there is n = e_a, (sinc(pi - x) / sinc(x))^p: 2.2e-2 for CIC, 3.2e-3 for TSC;
// interlacing cancels it (pm_mesh.hpp), leaving n = 2 e_a, (sinc(2 pi - x) / sinc(x))^p:
// 4.6e-3 and 3.1e-4. The rms error is bounded by 1.5 times the largest alias left.
double alias_estimate(const PmSettings& s) {
  const double x = s.box_side / (s.grid * 2 * s.split_scale), n = s.interlace ? 2.0 : 1.0;
  const double ratio = std::abs(std::sin(n * pi - x) / (n * pi - x)) / (std::sin(x) / x);
  return std::pow(ratio, stencil_nodes(s.assignment));
}

TEST(PmMesh, MatchesTheReciprocalPartOfEwaldsSum) {
  const Sources all = random_cube(4096, 0.002, 12);
  const Sources mine = my_slice(all);
  const auto targets = my_targets(all.mass.size(), 8);
  const double split_scale = mesh_settings(16, MassAssignment::tsc).split_scale;
  const GravityResult exact = ewald_gravity(all.pos, all.mass, all.h, 1.0, 1.0, targets,
                                            0.5 / split_scale, {false, true});
  for (bool interlace : {false, true})
    for (MassAssignment a : {MassAssignment::cic, MassAssignment::tsc}) {
      const PmSettings settings = mesh_settings(16, a, interlace);
      PmMesh mesh(settings, MPI_COMM_WORLD);
      const GravityResult pm = at_targets(mesh.field(mine.pos, mine.mass, 1.0), targets,
                                          slice_begin(all.mass.size()));
      const Errors e = world_errors(pm, exact);
      const double alias = alias_estimate(settings);
      if (world_rank() == 0)
        std::printf("PM %s%s: rms |da| / rms |a_long| = %.3e (alias estimate %.3e)\n",
                    a == MassAssignment::cic ? "CIC" : "TSC", interlace ? " interlaced" : "",
                    e.rms_of_field, alias);
      EXPECT_LT(e.rms_of_field, 1.5 * alias);
      EXPECT_LT(world_potential_error(pm, exact, 0.0), 1.5 * alias * world_rms_potential(exact));
    }
}

// TreePM of the targets: a first geometric walk (ErrTolTheta 0.5) gives |a_old|, then the
// relative criterion at ErrTolForceAcc 0.005, as GADGET-2's first two force computations.
GravityResult tree_pm(const Sources& all, const Sources& mine, const TreePmSettings& settings,
                      std::span<const std::uint32_t> targets) {
  Octree octree(gravity_leaf_size);
  octree.build(all.pos, all.h, all.mass, Box{{1.0, 1.0, 1.0}, true});
  const GravityTree tree(octree, all.pos, all.mass, all.h);
  PmMesh mesh(pm_settings(settings, 1.0), MPI_COMM_WORLD);
  const GravityResult long_range = at_targets(mesh.field(mine.pos, mine.mass, 1.0), targets,
                                              slice_begin(all.mass.size()));
  const ForceSplit split = force_split(settings, 1.0);
  std::vector<double> old(all.mass.size(), 0.0);
  GravityOptions options;
  GravityResult r;
  for (int pass = 0; pass < 2; ++pass) {
    r = short_range_gravity(tree, options, 1.0, split, old, targets);
    for (std::size_t t = 0; t < targets.size(); ++t) {
      for (int a = 0; a < 3; ++a) r.acc[a][t] += long_range.acc[a][t];
      r.potential[t] += long_range.potential[t];
      old[targets[t]] = magnitude(r, t);
    }
  }
  return r;
}

// One particle per mesh cell (4096 on 16^3), Plummer softening 1/30 of the spacing, TSC.
// The bound: rms relative force error <= 2e-3. It is close to the defaults' floor: the
// cut-off leaves out a random force of variance n (G m)^2 4 pi int_{r_cut} s1(r)^2 / r^2 dr,
// 2e-3 of the typical (Holtsmark, 2.6 G m n^(2/3)) force at RCUT 4.5 (s1 = 0.018 at r_cut); the
// interlaced TSC mesh adds 3e-4 of the long-range part, the tree its error. Other random sets
// give 1.5e-3 to 1.8e-3 (docs/gravity.md). The short-range potential has the part beyond r_cut
// at the mean density (short_range_gravity.hpp), the constant 4 pi G rho I(alpha r_cut) / alpha^2
// = 2.1e-4 here; what is left is the tree's error, which the relative criterion keeps to ~1e-3 of
// the short-range potential's scale pi G rho / alpha^2 (as in the open box,
// test_gravity_tree.cpp), and the smaller Poisson noise of the part beyond r_cut: the rms of
// phi - phi_exact is bounded by 2e-3 of that scale.
TEST(TreePm, MatchesEwaldSummationAtTheDefaults) {
  const Sources all = random_cube(4096, 0.002, 13);
  const Sources mine = my_slice(all);
  const auto targets = my_targets(all.mass.size(), 8);
  const GravityResult exact = ewald_gravity(all.pos, all.mass, all.h, 1.0, 1.0, targets, 4.5);
  const GravityResult r = tree_pm(all, mine, TreePmSettings{16}, targets);
  const Errors e = world_errors(r, exact);
  const double alpha = 0.5 / force_split(TreePmSettings{16}, 1.0).split_scale;
  const double scale = pi / (alpha * alpha);  // G = rho = 1
  const double phi = world_potential_error(r, exact, 0.0);
  if (world_rank() == 0)
    std::printf("TreePM: rms relative error %.3e, rms |da| / rms |a| %.3e, rms dphi %.3e "
                "(short-range scale %.3e)\n",
                e.rms_relative, e.rms_of_field, phi, scale);
  EXPECT_LT(e.rms_relative, 2e-3);
  EXPECT_LT(phi, 2e-3 * scale);
}

// SelfGravity's field is TreePM's (tested against Ewald above), bitwise: the walk's part in acc,
// the mesh's in acc_pm, their sum tree_pm_gravity's; its first force with the geometric
// criterion, the next with the relative one from the first's |a|. A force computation without
// the mesh (inside a PM step, timestep/long_range_stepper.hpp) leaves acc_pm, potential_pm and
// the inactive particles untouched and adds the stored potential_pm to the active ones' phi.
TEST(SelfGravityPeriodic, AddsTheTreePmFieldToTheActiveParticlesOnly) {
  const Sources s = random_cube(2000, 0.002, 14);
  Particles p;
  hold_optional_fields(p, {.gravity = true, .long_range = true});
  p.resize(s.mass.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) p.pos[a][i] = s.pos[a][i];
    p.mass[i] = s.mass[i];
  }
  GravityConfig c;
  c.on = true;
  c.softening[0] = 0.002;
  c.tree_pm = TreePmSettings{12};  // FFTW's mixed radix
  SelfGravity gravity(c, Box{{1.0, 1.0, 1.0}, true});
  std::vector<std::uint32_t> all(p.size());
  std::iota(all.begin(), all.end(), 0u);
  Octree octree(gravity_leaf_size);
  octree.build(s.pos, s.h, s.mass, Box{{1.0, 1.0, 1.0}, true});
  const GravityTree tree(octree, s.pos, s.mass, s.h);
  PmMesh mesh(pm_settings(c.tree_pm, 1.0), MPI_COMM_SELF);
  std::vector<double> old(p.size(), 0.0);
  Collisionless none;  // gas only
  for (int pass = 0; pass < 2; ++pass) {
    for (auto& a : p.acc) std::fill(a.begin(), a.end(), 0.0);
    gravity.add_accelerations(p, p.size(), all, none, {}, true);
    const GravityResult r = tree_pm_gravity(mesh, tree, c.options, 1.0,
                                            force_split(c.tree_pm, 1.0), s.pos, s.mass, old, all);
    for (std::size_t i = 0; i < p.size(); ++i) {
      for (int a = 0; a < 3; ++a)
        ASSERT_EQ(p.acc[a][i] + p.acc_pm[a][i], r.acc[a][i]) << pass << " " << i;
      ASSERT_EQ(p.potential[i], r.potential[i]);
      old[i] = magnitude(r, i);
      ASSERT_EQ(p.grav_acc_old[i], old[i]);
    }
  }
  EXPECT_EQ(gravity.mesh_evaluations(), 2u);
  for (auto& a : p.acc_pm) std::fill(a.begin(), a.end(), 0.25);  // marks: no mesh may write them
  std::fill(p.potential_pm.begin(), p.potential_pm.end(), 0.5);
  const Particles before = p;
  std::vector<std::uint32_t> even;
  for (std::uint32_t i = 0; i < p.size(); i += 2) even.push_back(i);
  gravity.add_accelerations(p, p.size(), even, none, {}, false);
  EXPECT_EQ(gravity.mesh_evaluations(), 2u);
  const GravityResult walk = short_range_gravity(tree, c.options, 1.0,
                                                 force_split(c.tree_pm, 1.0), old, even);
  for (std::size_t k = 0; k < even.size(); ++k) {
    const std::uint32_t i = even[k];
    for (int a = 0; a < 3; ++a) ASSERT_EQ(p.acc[a][i], before.acc[a][i] + walk.acc[a][k]);
    ASSERT_EQ(p.potential[i], walk.potential[k] + 0.5);
  }
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) ASSERT_EQ(p.acc_pm[a][i], 0.25);
    ASSERT_EQ(p.potential_pm[i], 0.5);
    if (i % 2 == 1) {
      for (int a = 0; a < 3; ++a) ASSERT_EQ(p.acc[a][i], before.acc[a][i]);
      ASSERT_EQ(p.potential[i], before.potential[i]);
    }
  }
}

}  // namespace
}  // namespace psph::gravity
