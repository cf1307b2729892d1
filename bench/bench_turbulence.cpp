// Cost of the turbulence tools, one core (OMP_NUM_THREADS=1, one MPI rank): one power spectrum
// (deposition, slab FFTs, shell sums) of n^3 lattice particles with 32 neighbours on an N^3
// grid for (n, N) = (64, 64), (128, 128); the driving field at 10^5 particles (61 modes).
// The driving's share of a step is measured in runs by psph's phase timer "driving".
#include <benchmark/benchmark.h>
#include <mpi.h>

#include <cmath>
#include <numbers>
#include <random>

#include "psph/analysis/power_spectra.hpp"
#include "psph/core/particles.hpp"
#include "psph/turbulence/turbulence_driving.hpp"

namespace psph {
namespace {

const Box unit_box{{1.0, 1.0, 1.0}, true};

// n^3 particles on a cell-centred lattice of the unit box, random velocities, h for 32
// neighbours ((4 pi / 3) h^3 n^3 = 32, Hopkins 2012 eq. 3).
Particles lattice(int n) {
  Particles p;
  p.resize(static_cast<std::size_t>(n) * n * n);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.3);
  const double h = std::cbrt(3.0 * 32.0 / (4.0 * std::numbers::pi)) / n;
  std::size_t j = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c, ++j) {
        p.id[j] = j + 1;
        p.pos[0][j] = (a + 0.5) / n, p.pos[1][j] = (b + 0.5) / n, p.pos[2][j] = (c + 0.5) / n;
        for (int k = 0; k < 3; ++k) p.vel[k][j] = g(rng);
        p.mass[j] = 1.0 / p.size();
        p.density[j] = 1.0;
        p.h[j] = h;
      }
  return p;
}

void BM_PowerSpectrum(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Particles p = lattice(n);
  for (auto _ : state)
    benchmark::DoNotOptimize(power_spectra(p, p.size(), unit_box, KernelType::cubic_spline, n,
                                           MPI_COMM_SELF, serial_reductions()));
  state.counters["particles"] = static_cast<double>(p.size());
}
BENCHMARK(BM_PowerSpectrum)->Arg(64)->Arg(128)->Unit(benchmark::kSecond)->Iterations(1);

void BM_DrivingField(benchmark::State& state) {
  DrivingConfig cfg;
  cfg.acceleration = 0.25;
  TurbulenceDriving drive(cfg, unit_box, 0.0);
  Particles p = lattice(46);  // 97336 particles
  std::vector<std::uint32_t> all(p.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<std::uint32_t>(i);
  for (auto _ : state) drive.add_accelerations(p, all);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(p.size()));
}
BENCHMARK(BM_DrivingField)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace psph

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
