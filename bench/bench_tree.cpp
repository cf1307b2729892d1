// Octree build and neighbour search for 10^6 uniform random particles in a periodic unit box,
// with h such that (4 pi / 3) h^3 n = 64. Run single-threaded with OMP_NUM_THREADS=1.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/tree/octree.hpp"

namespace psph {
namespace {

constexpr std::size_t kNumParticles = 1'000'000;
constexpr double kNumNgb = 64.0;

struct UniformSet {
  Vec3Field pos;
  std::vector<double> h, mass;
  Box box{{1.0, 1.0, 1.0}, true};

  UniformSet() {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (auto& p : pos) {
      p.resize(kNumParticles);
      for (double& x : p) x = u(rng);
    }
    // (4 pi / 3) h^3 n = N_ngb, Hopkins 2012 eq. 3, with n = N in a unit volume.
    const double h0 = std::cbrt(3.0 * kNumNgb / (4.0 * std::numbers::pi * kNumParticles));
    h.assign(kNumParticles, h0);
    mass.assign(kNumParticles, 1.0 / kNumParticles);
  }

  // The driver's state after a build: particle arrays permuted into tree order.
  void permute_into(const Octree& tree, UniformSet& out) const {
    const auto order = tree.order();
    for (int a = 0; a < 3; ++a)
      for (std::size_t k = 0; k < order.size(); ++k) out.pos[a][k] = pos[a][order[k]];
  }
};

const UniformSet& random_set() {
  static const UniformSet set;
  return set;
}

void BM_TreeBuild(benchmark::State& state) {
  const UniformSet& s = random_set();
  Octree tree;
  for (auto _ : state) {
    tree.build(s.pos, s.h, s.mass, s.box);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
  state.counters["nodes"] = static_cast<double>(tree.nodes().size());
}

// All neighbours of all particles, queried in tree order as the driver does after permuting.
template <bool Symmetric>
void BM_AllNeighbours(benchmark::State& state) {
  static UniformSet sorted;
  static Octree tree;
  if (tree.size() == 0) {
    tree.build(random_set().pos, random_set().h, random_set().mass, random_set().box);
    random_set().permute_into(tree, sorted);
    tree.relabel_in_tree_order();
  }
  const auto n = static_cast<std::int64_t>(kNumParticles);
  const double h0 = sorted.h[0];
  std::int64_t pairs = 0;
  for (auto _ : state) {
    pairs = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : pairs)
    for (std::int64_t i = 0; i < n; ++i) {
      const std::array<double, 3> x{sorted.pos[0][i], sorted.pos[1][i], sorted.pos[2][i]};
      auto count = [&pairs](std::uint32_t, const Vec3&, double) { ++pairs; };
      if constexpr (Symmetric) {
        tree.for_each_symmetric(x, h0, count);
      } else {
        tree.for_each_within(x, h0, count);
      }
    }
  }
  state.counters["ngb_per_particle"] = static_cast<double>(pairs) / kNumParticles;
}

BENCHMARK(BM_TreeBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllNeighbours<false>)->Name("BM_AllNeighboursWithin")
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllNeighbours<true>)->Name("BM_AllNeighboursSymmetric")
    ->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace psph

BENCHMARK_MAIN();
