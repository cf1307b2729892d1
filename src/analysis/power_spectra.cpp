#include "psph/analysis/power_spectra.hpp"

#include <cmath>
#include <functional>

#include "psph/analysis/grid_deposition.hpp"
#include "psph/analysis/slab_transform.hpp"
#include "psph/core/constants.hpp"

namespace psph {

namespace {

int signed_frequency(int i, int n) { return i <= n / 2 ? i : i - n; }

int shell_count(int n) { return static_cast<int>(std::lround(std::sqrt(3.0) * n / 2)) + 1; }

// Visits every mode of this rank's slab once with its shell and its multiplicity in the whole
// k space: the r2c output holds kz in [0, N/2]; kz in (0, N/2) stands for +-kz (2 modes).
void for_each_mode(const SlabTransform& fft,
                   const std::function<void(int i, int j, int k, int shell, double weight,
                                            double kmag)>& f) {
  const int n = fft.n();
  for (int i = 0; i < fft.planes(); ++i) {
    const int kx = signed_frequency(fft.first_plane() + i, n);
    for (int j = 0; j < n; ++j) {
      const int ky = signed_frequency(j, n);
      for (int k = 0; k <= n / 2; ++k) {
        const double kmag = std::sqrt(double(kx) * kx + double(ky) * ky + double(k) * k);
        const double weight = (k == 0 || k == n / 2) ? 1.0 : 2.0;
        f(i, j, k, static_cast<int>(std::lround(kmag)), weight, kmag);
      }
    }
  }
}

// Transforms the node values value(node index) and adds factor |f^|^2 of each mode to its shell.
void add_power(SlabTransform& fft, const std::function<double(std::size_t)>& value, double factor,
               std::vector<double>& power) {
  const int n = fft.n();
  for (int i = 0; i < fft.planes(); ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k)
        fft.real(i, j, k) = value((static_cast<std::size_t>(i) * n + j) * n + k);
  fft.forward();
  for_each_mode(fft, [&](int i, int j, int k, int shell, double weight, double) {
    power[shell] += factor * weight * std::norm(fft.mode(i, j, k));
  });
}

void shell_geometry(const SlabTransform& fft, double k0, PowerSpectra& s) {
  for_each_mode(fft, [&](int, int, int, int shell, double weight, double kmag) {
    s.modes[shell] += weight;
    s.k[shell] += weight * kmag * k0;
  });
}

// Every rank's shell sums added in rank order; the mean |k| of each shell.
void reduce_shells(PowerSpectra& s, const Reductions& sums) {
  for (auto* v : {&s.k, &s.modes, &s.velocity_volume, &s.velocity_mass, &s.density})
    sums.sum_each(*v);
  for (std::size_t b = 0; b < s.k.size(); ++b)
    if (s.modes[b] > 0.0) s.k[b] /= s.modes[b];
}

double mean_h(const Particles& p, std::size_t owned, const Reductions& sums) {
  double total = 0.0;
  for (std::size_t j = 0; j < owned; ++j) total += p.h[j];
  return sums.sum(total) / static_cast<double>(sums.sum(static_cast<long long>(owned)));
}

}  // namespace

PowerSpectra power_spectra(const Particles& p, std::size_t owned, const Box& box,
                           KernelType kernel, int n, MPI_Comm comm, const Reductions& sums) {
  PowerSpectra s;
  s.grid = n;
  s.box_size = box.size[0];
  const std::size_t shells = static_cast<std::size_t>(shell_count(n));
  for (auto* v : {&s.k, &s.modes, &s.velocity_volume, &s.velocity_mass, &s.density})
    v->assign(shells, 0.0);
  SlabTransform fft(n, comm);
  const std::vector<double> slab = fft.gather_slab(deposit_on_grid(p, owned, box, kernel, n));
  const auto field = [&](std::size_t node, int f) { return slab[node * grid_fields + f]; };
  const double norm = 1.0 / std::pow(double(n), 6);
  for (int a = 0; a < 3; ++a) {
    add_power(fft, [&](std::size_t g) { return field(g, vel_field + a); }, 0.5 * norm,
              s.velocity_volume);
    add_power(fft, [&](std::size_t g) {  // w = p / sqrt(rho); no particle reaches the node: 0
      const double rho = field(g, rho_field);
      return rho > 0.0 ? field(g, mom_field + a) / std::sqrt(rho) : 0.0;
    }, 0.5 * norm, s.velocity_mass);
  }
  add_power(fft, [&](std::size_t g) { return field(g, rho_field); }, norm, s.density);
  shell_geometry(fft, 2.0 * constants::pi / box.size[0], s);
  reduce_shells(s, sums);
  s.mean_h = mean_h(p, owned, sums);
  return s;
}

}  // namespace psph
