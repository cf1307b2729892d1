// The gravity tree walk across MPI ranks (gravity/tree_import.hpp) on bench_gravity's Hernquist
// sphere (1e5 equal masses, M = a = G = 1, cut at 100 a, eps = 0.01 a), run under mpirun by
// scripts/bench gravity on 1, 2 and 4 ranks. Each rank owns an equal-count segment of the
// Peano-Hilbert key order (as the domain decomposes the gas) and computes, with SelfGravity, the
// forces of its particles twice: the first with the geometric criterion (ErrTolTheta 0.5), the
// next with the relative one (ErrTolForceAcc 0.005), as a run's first two. Printed per force:
// the 50/90/99th percentile relative errors against direct summation on 1000 random targets,
// the interactions per particle, what a rank imported (nodes, pruned nodes, particles, bytes;
// mean and largest over the ranks), and the wall time of the force computation and of its
// import (largest over the ranks; the machine is shared, so these are indicative).
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include "gravity_bench_report.hpp"
#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/domain/peano_hilbert.hpp"
#include "psph/gravity/direct_gravity.hpp"
#include "psph/gravity/self_gravity.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "psph/ranks/mpi_session.hpp"
#include "psph/ranks/ranks.hpp"

namespace psph::gravity {
namespace {

constexpr std::size_t kNumParticles = 100'000;
constexpr std::size_t kNumTargets = 1000;
constexpr double kEps = 0.01;

// This rank's particles: the segment [r N / R, (r + 1) N / R) of the Peano-Hilbert order of all
// (ids: the index in `all` plus one).
Particles owned_segment(const Vec3Field& all, const Ranks& ranks) {
  std::array<double, 3> lo{}, extent{};
  for (int a = 0; a < 3; ++a) {
    const auto [min, max] = std::minmax_element(all[a].begin(), all[a].end());
    lo[a] = *min;
    extent[a] = *max - *min;
  }
  const double side = *std::max_element(extent.begin(), extent.end());  // a cube, as the domain
  const std::vector<PHKey> keys = peano_hilbert_keys(all, all[0].size(), lo, {side, side, side});
  std::vector<std::uint32_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return keys[i] < keys[j]; });
  const std::size_t n = order.size(), r = ranks.rank(), size = ranks.size();
  Particles p;
  p.resize((r + 1) * n / size - r * n / size);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t i = order[r * n / size + k];
    for (int a = 0; a < 3; ++a) p.pos[a][k] = all[a][i];
    p.id[k] = i + 1;
    p.mass[k] = 1.0 / static_cast<double>(n);
  }
  return p;
}

// The relative errors |a - a_direct| / |a_direct| of this rank's particles among the targets.
std::vector<double> target_errors(const Particles& p, const std::vector<std::uint32_t>& targets,
                                  const GravityResult& exact) {
  std::vector<int> row(kNumParticles, -1);
  for (std::size_t t = 0; t < targets.size(); ++t) row[targets[t]] = static_cast<int>(t);
  std::vector<double> err;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const int t = row[p.id[k] - 1];
    if (t < 0) continue;
    const double d = std::hypot(p.acc[0][k] - exact.acc[0][t], p.acc[1][k] - exact.acc[1][t],
                                p.acc[2][k] - exact.acc[2][t]);
    err.push_back(d / std::hypot(exact.acc[0][t], exact.acc[1][t], exact.acc[2][t]));
  }
  return err;
}

// Mean and largest over the ranks.
std::array<double, 2> mean_and_max(const Ranks& ranks, double x) {
  const std::vector<double> all = ranks.all_gather(x);
  return {std::accumulate(all.begin(), all.end(), 0.0) / static_cast<double>(all.size()),
          *std::max_element(all.begin(), all.end())};
}

void print_row(const Ranks& ranks, const char* pass, std::vector<double> err,
               const SelfGravity& gravity, const ImportCounters& before, double wall,
               std::uint64_t interactions_before) {
  err = ranks.all_gather(std::span<const double>(err));
  std::sort(err.begin(), err.end());
  const auto pct = [&](int q) { return err[q * (err.size() - 1) / 100]; };
  const ImportCounters& in = gravity.imports();
  const auto nodes = mean_and_max(ranks, static_cast<double>(in.nodes - before.nodes));
  const auto pruned = mean_and_max(ranks, static_cast<double>(in.pruned - before.pruned));
  const auto parts = mean_and_max(ranks, static_cast<double>(in.particles - before.particles));
  const auto bytes = mean_and_max(ranks, static_cast<double>(in.bytes - before.bytes));
  const double import_time = mean_and_max(ranks, in.seconds - before.seconds)[1];
  const double time = mean_and_max(ranks, wall)[1];
  std::array<double, 1> inter{static_cast<double>(gravity.interactions() - interactions_before)};
  ranks.ordered_sum_each(inter);
  if (!ranks.is_root()) return;
  std::printf("| %d | %s | %.1e | %.1e | %.1e | %.0f | %.0f / %.0f | %.0f / %.0f | %.0f / %.0f "
              "(%.3f) | %.2f / %.2f | %.2f | %.3f |\n",
              ranks.size(), pass, pct(50), pct(90), pct(99), inter[0] / kNumParticles, nodes[0],
              nodes[1], pruned[0], pruned[1], parts[0], parts[1], parts[0] / kNumParticles,
              bytes[0] / 1e6, bytes[1] / 1e6, time, import_time);
}

void run(const Ranks& ranks) {
  std::mt19937_64 rng(1990);  // bench_gravity's sphere and targets
  const Vec3Field all = hernquist_positions(kNumParticles, 100.0, rng);
  const std::vector<std::uint32_t> targets = random_targets(kNumParticles, kNumTargets, rng);
  const std::vector<double> mass(kNumParticles, 1.0 / kNumParticles);
  const std::vector<double> h(kNumParticles, spline_support_per_plummer_eps * kEps);
  const GravityResult exact = direct_gravity(all, mass, h, 1.0, targets);
  Particles p = owned_segment(all, ranks);
  GravityConfig config;
  config.on = true;
  config.softening[0] = kEps;
  SelfGravity gravity(config, Box{{0.0, 0.0, 0.0}, false}, ranks);
  std::vector<std::uint32_t> active(p.size());
  std::iota(active.begin(), active.end(), 0u);
  Collisionless none;
  if (ranks.is_root())
    std::printf("| ranks | force | p50 | p90 | p99 | interactions | nodes mean / max | pruned "
                "mean / max | particles mean / max (fraction) | MB mean / max | wall s | import "
                "s |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* pass : {"geometric", "relative"}) {
    for (auto& a : p.acc) std::fill(a.begin(), a.end(), 0.0);
    const ImportCounters before = gravity.imports();
    const std::uint64_t interactions = gravity.interactions();
    const auto start = std::chrono::steady_clock::now();
    gravity.add_accelerations(p, p.size(), active, none, {});
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    print_row(ranks, pass, target_errors(p, targets, exact), gravity, before, wall.count(),
              interactions);
  }
}

}  // namespace
}  // namespace psph::gravity

int main(int argc, char** argv) {
  const psph::MpiSession mpi(argc, argv);
  psph::gravity::run(psph::Ranks(mpi.world()));
  return 0;
}
