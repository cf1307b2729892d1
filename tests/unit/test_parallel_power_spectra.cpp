// Power spectra (analysis/power_spectra.hpp) against exact answers, run by ctest under mpirun on
// 1, 2, 3 and 4 ranks; each rank holds a slice of the particles and the FFT's slabs.
//  - A lattice whose particles sit on the grid nodes, with a sine velocity: the SPH interpolant
//    at a node is A S(k) sin(k.x), S(k) = sum_r W(r) cos(k.r) / sum_r W(r) over the lattice
//    offsets r (the sine part cancels by symmetry), so all the power is in the shell of |k|, with
//    E_V = A^2 S^2 / 4 exactly: checked to roundoff.
//  - The same for a field of ~500 modes with a k^(-5/3) spectrum and random phases.
//  - Parseval on a disordered set (random positions, masses, h, velocities): the shell sums equal
//    the node means of v^2 / 2, rho v^2 / 2 and rho^2 of a brute-force deposition (every node
//    against every particle by minimum image), to roundoff.
//  - The same spectra on this rank count and on one rank (MPI_COMM_SELF, every particle).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <numeric>
#include <random>

#include "psph/analysis/power_spectra.hpp"
#include "psph/core/constants.hpp"
#include "psph/domain/domain.hpp"
#include "psph/kernels/kernel.hpp"
#include "test_world_ranks.hpp"

using namespace psph;
using psph::test::world_rank;
using psph::test::world_size;

namespace {

constexpr double pi = constants::pi;

Box unit_box() { return Box{{1.0, 1.0, 1.0}, true}; }

// The slice [r N / R, (r + 1) N / R) of the particles for this rank.
Particles my_slice(Particles all) {
  const std::size_t n = all.size(), r = world_rank(), R = world_size();
  std::vector<std::uint32_t> slice((r + 1) * n / R - r * n / R);
  std::iota(slice.begin(), slice.end(), static_cast<std::uint32_t>(r * n / R));
  all.permute(slice);
  return all;
}

// Lattice kernel sums over the offsets r = (a, b, c) d with |r| < h: sum W and sum W cos(k.r).
struct LatticeSums {
  double w = 0.0, w_cos = 0.0;
};
LatticeSums lattice_sums(double d, double h, const std::array<int, 3>& mode) {
  LatticeSums s;
  const int reach = static_cast<int>(std::ceil(h / d));
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double r = d * std::sqrt(double(a * a + b * b + c * c));
        const double w = kernel_w<CubicSpline>(r, 1.0 / h);
        s.w += w;
        s.w_cos += w * std::cos(2.0 * pi * (mode[0] * a + mode[1] * b + mode[2] * c) * d);
      }
  return s;
}

// n^3 particles on the grid nodes of the unit box, v_x = A sin(2 pi m.x), v_y = B cos(2 pi m'.x),
// density the lattice's kernel sum.
Particles sine_lattice(int n, double h, double A, std::array<int, 3> m, double B,
                       std::array<int, 3> m2) {
  Particles p;
  p.resize(static_cast<std::size_t>(n) * n * n);
  const double d = 1.0 / n, mass = d * d * d;
  const double rho = mass * lattice_sums(d, h, m).w;
  std::size_t j = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c, ++j) {
        const double x[3] = {a * d, b * d, c * d};
        p.id[j] = j + 1;
        for (int k = 0; k < 3; ++k) p.pos[k][j] = x[k];
        const double phase = 2.0 * pi * (m[0] * x[0] + m[1] * x[1] + m[2] * x[2]);
        const double phase2 = 2.0 * pi * (m2[0] * x[0] + m2[1] * x[1] + m2[2] * x[2]);
        p.vel[0][j] = A * std::sin(phase);
        p.vel[1][j] = B * std::cos(phase2);
        p.vel[2][j] = 0.0;
        p.mass[j] = mass;
        p.h[j] = h;
        p.density[j] = rho;
      }
  return p;
}

double norm3(const std::array<int, 3>& m) { return std::sqrt(double(m[0] * m[0] + m[1] * m[1] + m[2] * m[2])); }

// A disordered set: random positions, masses within a factor 2, h in [1.5, 3] grid spacings,
// densities and velocities random (the deposition takes them as given).
Particles random_set(std::size_t count, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Particles p;
  p.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    p.id[j] = j + 1;
    for (int k = 0; k < 3; ++k) p.pos[k][j] = u(rng);
    for (int k = 0; k < 3; ++k) p.vel[k][j] = u(rng) - 0.5;
    p.mass[j] = (1.0 + u(rng)) / count;
    p.h[j] = (1.5 + 1.5 * u(rng)) / n;
    p.density[j] = 0.5 + u(rng);
  }
  return p;
}

}  // namespace

TEST(PowerSpectra, SineModesOnALatticeLandInTheirShellsWithTheInterpolantsAmplitude) {
  const int n = 16;
  const double h = 2.5 / n, A = 0.3, B = 0.2;
  const std::array<int, 3> m{2, 1, 0}, m2{0, 3, 3};  // |m| = 2.24 (shell 2), |m2| = 4.24 (shell 4)
  const Particles all = sine_lattice(n, h, A, m, B, m2);
  const Particles p = my_slice(all);
  const Domain domain(MPI_COMM_WORLD);
  const PowerSpectra s =
      power_spectra(p, p.size(), unit_box(), KernelType::cubic_spline, n, MPI_COMM_WORLD, domain);
  const LatticeSums s1 = lattice_sums(1.0 / n, h, m), s2 = lattice_sums(1.0 / n, h, m2);
  const double S1 = s1.w_cos / s1.w, S2 = s2.w_cos / s2.w;
  const double rho = all.density[0];
  std::vector<double> expect_v(s.k.size(), 0.0), expect_m(s.k.size(), 0.0);
  expect_v[2] = A * A * S1 * S1 / 4;
  expect_v[4] = B * B * S2 * S2 / 4;
  for (std::size_t b = 0; b < s.k.size(); ++b) expect_m[b] = rho * expect_v[b];
  // Roundoff: ~1e-16 per term of sums over ~N^3 nodes and ~100 kernel neighbours.
  const double total = expect_v[2] + expect_v[4];
  for (std::size_t b = 0; b < s.k.size(); ++b) {
    EXPECT_NEAR(s.velocity_volume[b], expect_v[b], 1e-13 * total) << "shell " << b;
    EXPECT_NEAR(s.velocity_mass[b], expect_m[b], 1e-13 * rho * total) << "shell " << b;
    EXPECT_NEAR(s.density[b], b == 0 ? rho * rho : 0.0, 1e-13 * rho * rho) << "shell " << b;
  }
  // Shell geometry: the modes of shell 2 are those with round(|k|) = 2, mean |k| in between.
  EXPECT_NEAR(std::accumulate(s.modes.begin(), s.modes.end(), 0.0), double(n) * n * n, 0.0);
  EXPECT_GT(s.k[2], 1.5 * 2 * pi);
  EXPECT_LT(s.k[2], 2.5 * 2 * pi);
  EXPECT_NEAR(s.mean_h, h, 1e-15);
  EXPECT_NEAR(norm3(m), 2.236, 1e-3);
}

// A Kolmogorov-like random field on the lattice of sine_lattice: every wavevector n of the half
// space with 1 <= |n| <= 6 (all components below the Nyquist 8 of n = 16) carries
// A_n sin(2 pi n.x + phi_n), A_n = |n|^(-11/6) (so E ~ k^2 A^2 ~ k^(-5/3)), random phases. The
// modes are orthogonal on the grid, so each shell holds exactly sum A_n^2 S(n)^2 / 4 over its
// modes, S the lattice kernel transform: the interpolation error of kernel and grid is S^2.
TEST(PowerSpectra, PowerLawFieldOnALatticeHasThePredictedSpectrumInEveryShell) {
  const int n = 16;
  const double h = 2.5 / n, d = 1.0 / n;
  Particles all = sine_lattice(n, h, 0.0, {1, 0, 0}, 0.0, {1, 0, 0});
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 2.0 * pi);
  std::vector<double> expect(static_cast<std::size_t>(std::lround(std::sqrt(3.0) * n / 2)) + 1, 0.0);
  for (int a = 0; a <= 6; ++a)
    for (int b = -6; b <= 6; ++b)
      for (int c = -6; c <= 6; ++c) {
        const std::array<int, 3> m{a, b, c};
        const double k = norm3(m);
        const bool half = a > 0 || (a == 0 && (b > 0 || (b == 0 && c > 0)));
        if (!half || k > 6.0) continue;
        const double amp = std::pow(k, -11.0 / 6.0), phi = u(rng);
        for (std::size_t j = 0; j < all.size(); ++j)
          all.vel[0][j] += amp * std::sin(2 * pi * (a * all.pos[0][j] + b * all.pos[1][j] +
                                                    c * all.pos[2][j]) + phi);
        const LatticeSums ls = lattice_sums(d, h, m);
        expect[static_cast<std::size_t>(std::lround(k))] += amp * amp * std::pow(ls.w_cos / ls.w, 2) / 4;
      }
  const Particles p = my_slice(all);
  const Domain domain(MPI_COMM_WORLD);
  const PowerSpectra s =
      power_spectra(p, p.size(), unit_box(), KernelType::cubic_spline, n, MPI_COMM_WORLD, domain);
  const double total = std::accumulate(expect.begin(), expect.end(), 0.0);
  // Roundoff of sums over ~500 modes, 4096 nodes and ~100 neighbours: 1e-13 of the total.
  for (std::size_t b = 0; b < expect.size(); ++b)
    EXPECT_NEAR(s.velocity_volume[b], expect[b], 1e-13 * total) << "shell " << b;
}

TEST(PowerSpectra, ShellSumsEqualTheNodeMeansOfABruteForceDeposition) {
  const int n = 8;
  const Particles all = random_set(300, n, 7);
  const Particles p = my_slice(all);
  const Domain domain(MPI_COMM_WORLD);
  const PowerSpectra s =
      power_spectra(p, p.size(), unit_box(), KernelType::cubic_spline, n, MPI_COMM_WORLD, domain);
  const Box box = unit_box();
  double v2 = 0.0, m2 = 0.0, r2 = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const double g[3] = {double(a) / n, double(b) / n, double(c) / n};
        double rho = 0.0, v[3] = {}, mom[3] = {};
        for (std::size_t j = 0; j < all.size(); ++j) {
          double r = 0.0;
          for (int k = 0; k < 3; ++k) {
            const double dx = box.wrap(g[k] - all.pos[k][j], k);
            r += dx * dx;
          }
          const double w = kernel_w<CubicSpline>(std::sqrt(r), 1.0 / all.h[j]);
          rho += all.mass[j] * w;
          for (int k = 0; k < 3; ++k) {
            v[k] += all.mass[j] / all.density[j] * all.vel[k][j] * w;
            mom[k] += all.mass[j] * all.vel[k][j] * w;
          }
        }
        for (int k = 0; k < 3; ++k) {
          v2 += v[k] * v[k];
          if (rho > 0.0) m2 += mom[k] * mom[k] / rho;
        }
        r2 += rho * rho;
      }
  const double nodes = double(n) * n * n;
  const auto sum = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); };
  // Parseval holds to roundoff of the FFT (~log2(N^3) 1e-16) and of the kernel sums.
  EXPECT_NEAR(sum(s.velocity_volume), 0.5 * v2 / nodes, 1e-13 * v2 / nodes);
  EXPECT_NEAR(sum(s.velocity_mass), 0.5 * m2 / nodes, 1e-13 * m2 / nodes);
  EXPECT_NEAR(sum(s.density), r2 / nodes, 1e-13 * r2 / nodes);
}

TEST(PowerSpectra, SameOnThisRankCountAsOnOneRank) {
  const int n = 16;
  const Particles all = random_set(3000, n, 11);
  const Particles p = my_slice(all);
  const Domain domain(MPI_COMM_WORLD);
  const PowerSpectra here =
      power_spectra(p, p.size(), unit_box(), KernelType::cubic_spline, n, MPI_COMM_WORLD, domain);
  const PowerSpectra one = power_spectra(all, all.size(), unit_box(), KernelType::cubic_spline, n,
                                         MPI_COMM_SELF, serial_reductions());
  // Only the order of the node sums (particles per rank) and the FFT's algorithm differ: roundoff.
  // Every shell of a random field has power, so each is compared relative to itself.
  for (std::size_t b = 0; b < one.k.size(); ++b) {
    EXPECT_NEAR(here.velocity_volume[b], one.velocity_volume[b], 1e-12 * one.velocity_volume[b]);
    EXPECT_NEAR(here.velocity_mass[b], one.velocity_mass[b], 1e-12 * one.velocity_mass[b]);
    EXPECT_NEAR(here.density[b], one.density[b], 1e-12 * one.density[b]);
    EXPECT_EQ(here.modes[b], one.modes[b]);
    EXPECT_NEAR(here.k[b], one.k[b], 1e-14 * one.k[b]);
  }
}
