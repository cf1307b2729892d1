// Tree gravity on a Hernquist (1990) sphere of 1e5 equal-mass particles (M = a = G = 1, cut at
// r = 100 a, Plummer-equivalent softening 0.01 a): the 50/90/99th percentile relative force
// errors |a_tree - a_direct| / |a_direct| on 1000 random targets against direct summation over all
// particles, the momentum error |sum m a| / sum m |a| and the cost per particle, for several
// ErrTolForceAcc values and octree leaf sizes. GADGET-2's sequence: the old accelerations the
// relative criterion needs come from a first, geometric (theta = 0.5) tree force. Run
// single-threaded with OMP_NUM_THREADS=1.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/gravity/direct_gravity.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/momentum_error.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "psph/gravity/tree_gravity.hpp"
#include "psph/tree/octree.hpp"
#include "gravity_bench_report.hpp"

namespace psph::gravity {
namespace {

constexpr std::size_t kNumParticles = 100'000;
constexpr std::size_t kNumTargets = 1000;
constexpr double kCutRadius = 100.0;
constexpr double kEps = 0.01;

struct Halo {
  Vec3Field pos;
  std::vector<double> mass, h;
  std::vector<std::uint32_t> targets;
  GravityResult exact;           // at targets
  std::vector<double> first_acc; // |a| of the geometric first force, per particle

  Halo() {
    std::mt19937_64 rng(1990);
    pos = hernquist_positions(kNumParticles, kCutRadius, rng);
    mass.assign(kNumParticles, 1.0 / kNumParticles);
    h.assign(kNumParticles, spline_support_per_plummer_eps * kEps);
    targets = random_targets(kNumParticles, kNumTargets, rng);
    exact = direct_gravity(pos, mass, h, 1.0, targets);
    const GravityResult first = forces(GravityOptions{}, {}, gravity_leaf_size);
    for (std::size_t i = 0; i < kNumParticles; ++i)
      first_acc.push_back(std::hypot(first.acc[0][i], first.acc[1][i], first.acc[2][i]));
  }

  GravityResult forces(const GravityOptions& o, std::span<const double> old,
                       std::uint32_t leaf) const {
    Octree octree(leaf);
    octree.build(pos, h, mass, Box{{0.0, 0.0, 0.0}, false});
    const GravityTree tree(octree, pos, mass, h);
    return tree_gravity(tree, o, old);
  }
};

const Halo& halo() {
  static const Halo set;
  return set;
}

void report_errors(benchmark::State& state, const Halo& s, const GravityResult& r) {
  report_force_errors(state, s.targets, s.exact, r, s.mass);
}

// Args: ErrTolForceAcc x 1e4, leaf size. Timed: octree build, moments and the tree walk.
void BM_RelativeCriterion(benchmark::State& state) {
  const Halo& s = halo();
  GravityOptions o;
  o.err_tol_force_acc = static_cast<double>(state.range(0)) * 1e-4;
  GravityResult r;
  for (auto _ : state) r = s.forces(o, s.first_acc, static_cast<std::uint32_t>(state.range(1)));
  report_errors(state, s, r);
}

// Args: opening angle x 100, quadrupole (1) or monopole (0): the first force computation.
void BM_GeometricCriterion(benchmark::State& state) {
  const Halo& s = halo();
  GravityOptions o;
  o.criterion = OpeningCriterion::geometric;
  o.opening_angle = static_cast<double>(state.range(0)) * 1e-2;
  o.quadrupole = state.range(1) != 0;
  GravityResult r;
  for (auto _ : state) r = s.forces(o, {}, gravity_leaf_size);
  report_errors(state, s, r);
}

// The octree build and the quadrupole sweep alone (what a force computation pays before walking).
void BM_BuildAndMoments(benchmark::State& state) {
  const Halo& s = halo();
  for (auto _ : state) {
    Octree octree(gravity_leaf_size);
    octree.build(s.pos, s.h, s.mass, Box{{0.0, 0.0, 0.0}, false});
    const GravityTree tree(octree, s.pos, s.mass, s.h);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  state.counters["s_per_particle"] = benchmark::Counter(
      kNumParticles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_BuildAndMoments)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RelativeCriterion)
    ->ArgNames({"ErrTolForceAcc_e4", "leaf"})
    ->Args({200, 8})->Args({100, 8})->Args({50, 8})->Args({25, 8})->Args({10, 8})
    ->Args({50, 4})->Args({50, 16})->Args({50, 64})
    ->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GeometricCriterion)
    ->ArgNames({"theta_e2", "quadrupole"})
    ->Args({50, 1})->Args({50, 0})->Args({70, 1})->Args({70, 0})
    ->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace psph::gravity

BENCHMARK_MAIN();
