// One full density + force evaluation (Hopkins 2012 pressure-entropy, xtilde = 1, viscosity on)
// on 63^3 = 250047 particles: a lattice jittered by +-0.3 spacings (glass-like), periodic unit
// box, particle arrays in tree order as the driver keeps them. Reported: particle updates per
// CPU-second (all threads), counter "updates_per_cpu_s".
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include "psph/core/constants.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/hydro_solver.hpp"
#include "psph/hydro/viscosity_alpha.hpp"
#include "psph/timestep/kick_drift.hpp"
#include "psph/tree/octree.hpp"

namespace psph {
namespace {

constexpr int kCells = 63;

Particles jittered_lattice() {
  Particles p;
  p.resize(static_cast<std::size_t>(kCells) * kCells * kCells);
  std::iota(p.id.begin(), p.id.end(), std::uint64_t{1});
  std::mt19937_64 rng(63);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::size_t k = 0;
  for (int ix = 0; ix < kCells; ++ix)
    for (int iy = 0; iy < kCells; ++iy)
      for (int iz = 0; iz < kCells; ++iz, ++k) {
        const int cell[3] = {ix, iy, iz};
        for (int a = 0; a < 3; ++a) {
          const double x = (cell[a] + 0.5 + u(rng)) / kCells;
          p.pos[a][k] = x - std::floor(x);
          p.vel[a][k] = 0.01 * u(rng);  // some compression, so that the viscosity does work
        }
        p.mass[k] = 1.0 / p.size();
        p.internal_energy[k] = 1.0;
        p.entropy[k] = 2.0 / 3.0;  // (gamma - 1) u at rho = 1
      }
  return p;
}

struct Workload {
  Particles p;
  Box box{{1.0, 1.0, 1.0}, true};
  Octree tree;
  std::unique_ptr<HydroSolver> solver;
  std::vector<std::uint32_t> all;
  std::vector<double> h_converged;

  Workload(KernelType kernel, double num_ngb) : p(jittered_lattice()), all(p.size()) {
    HydroConfig cfg;
    cfg.kernel = kernel;
    cfg.num_ngb = num_ngb;
    solver = make_hydro_solver(cfg);
    std::iota(all.begin(), all.end(), 0u);
    const double h0 = std::cbrt(3.0 * num_ngb / (4.0 * constants::pi * p.size()));
    p.h.assign(p.size(), h0);
    tree.build(p.pos, p.h, p.mass, box);
    p.permute(tree.order());
    tree.relabel_in_tree_order();
    initialize_alpha(p, cfg.viscosity);
    synchronize_predicted(p, all, evolved_field(cfg));
    solver->density(p, tree, box, all);  // converged h: the state after a previous step
    h_converged = p.h;
  }

  // The first guess of a later step: h off by ~1% (as after a drift), tree h refreshed.
  void perturb_h() {
    for (std::size_t i = 0; i < p.size(); ++i)
      p.h[i] = h_converged[i] * (1.0 + 0.01 * (static_cast<double>(i % 3) - 1.0));
    tree.refresh_h(p.h);
  }
  void evaluate() {
    solver->density(p, tree, box, all);
    tree.refresh_h(p.h);
    solver->forces(p, tree, box, all);
  }
};

void run(benchmark::State& state, KernelType kernel, double num_ngb) {
  Workload w(kernel, num_ngb);
  for (auto _ : state) {
    state.PauseTiming();
    w.perturb_h();
    state.ResumeTiming();
    w.evaluate();
    benchmark::DoNotOptimize(w.p.acc[0].data());
  }
  state.counters["updates_per_cpu_s"] = benchmark::Counter(
      static_cast<double>(w.p.size()), benchmark::Counter::kIsIterationInvariantRate);
  double ngb = 0.0;
  for (const double n : w.p.num_ngb) ngb += n;
  state.counters["mean_num_ngb"] = ngb / w.p.size();
}

void BM_HydroCubic48(benchmark::State& state) { run(state, KernelType::cubic_spline, 48.0); }
void BM_HydroQuintic128(benchmark::State& state) { run(state, KernelType::quintic_spline, 128.0); }

BENCHMARK(BM_HydroCubic48)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(3);
BENCHMARK(BM_HydroQuintic128)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(2);

}  // namespace
}  // namespace psph

BENCHMARK_MAIN();
