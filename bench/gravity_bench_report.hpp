#pragma once
// What the gravity benchmarks (bench_gravity.cpp, bench_tree_pm.cpp, bench_gravity_import.cpp)
// share: the Hernquist sphere, random targets and the counters of a force evaluation against its
// reference.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "psph/gravity/momentum_error.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

// n positions of a Hernquist (1990) sphere (a = 1) by the inverse of M(<r) / M = r^2 / (r + a)^2
// (eq. 3), truncated at r_cut, isotropic directions.
inline Vec3Field hernquist_positions(std::size_t n, double r_cut, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss;
  const double q_max = r_cut / (r_cut + 1.0);
  Vec3Field pos;
  for (std::size_t i = 0; i < n; ++i) {
    const double q = q_max * std::sqrt(u(rng));
    const double r = q / (1.0 - q);
    const std::array<double, 3> d{gauss(rng), gauss(rng), gauss(rng)};
    const double norm = std::hypot(d[0], d[1], d[2]);
    for (int a = 0; a < 3; ++a) pos[a].push_back(r * d[a] / norm);
  }
  return pos;
}

// `count` distinct particle indices out of n, at random.
inline std::vector<std::uint32_t> random_targets(std::size_t n, std::size_t count,
                                                 std::mt19937_64& rng) {
  std::vector<std::uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0u);
  std::shuffle(all.begin(), all.end(), rng);
  return {all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count)};
}

// Counters of r (rows: every particle) against exact (rows: targets): the 50/90/99th percentile
// and the rms of |a - a_exact| / |a_exact|, the momentum error, the interactions and the time
// per particle.
inline void report_force_errors(benchmark::State& state, std::span<const std::uint32_t> targets,
                                const GravityResult& exact, const GravityResult& r,
                                std::span<const double> mass) {
  std::vector<double> err;
  double sum2 = 0.0;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::uint32_t i = targets[t];
    const double d = std::hypot(r.acc[0][i] - exact.acc[0][t], r.acc[1][i] - exact.acc[1][t],
                                r.acc[2][i] - exact.acc[2][t]);
    err.push_back(d / std::hypot(exact.acc[0][t], exact.acc[1][t], exact.acc[2][t]));
    sum2 += err.back() * err.back();
  }
  std::sort(err.begin(), err.end());
  for (int p : {50, 90, 99})
    state.counters["err_p" + std::to_string(p)] = err[p * (err.size() - 1) / 100];
  state.counters["err_rms"] = std::sqrt(sum2 / err.size());
  state.counters["momentum_err"] = momentum_error(r, mass);
  const auto n = static_cast<double>(mass.size());
  state.counters["interactions"] =
      static_cast<double>(r.node_interactions + r.particle_interactions) / n;
  state.counters["s_per_particle"] = benchmark::Counter(
      n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace psph::gravity
