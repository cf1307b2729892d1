#include "psph/gravity/ewald.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/constants.hpp"
#include "psph/gravity/force_split.hpp"
#include "psph/gravity/short_range_terms.hpp"

namespace psph::gravity {
namespace {

constexpr double pi = constants::pi;

// A wave vector of the half space (k and -k contribute alike) and its weight
// 2 * 4 pi exp(-k^2 / 4 alpha^2) / (V k^2).
struct Wave {
  std::array<double, 3> k;
  double weight;
};

std::vector<Wave> half_space_waves(double side, double alpha) {
  const double k0 = 2.0 * pi / side, k_max = 12.2 * alpha;
  const int h_max = static_cast<int>(std::ceil(k_max / k0));
  std::vector<Wave> waves;
  for (int a = 0; a <= h_max; ++a)
    for (int b = -h_max; b <= h_max; ++b)
      for (int c = -h_max; c <= h_max; ++c) {
        if (a == 0 && (b < 0 || (b == 0 && c <= 0))) continue;  // the other half, and k = 0
        const std::array<double, 3> k{k0 * a, k0 * b, k0 * c};
        const double k2 = k[0] * k[0] + k[1] * k[1] + k[2] * k[2];
        if (k2 > k_max * k_max) continue;
        waves.push_back({k, 8.0 * pi * std::exp(-k2 / (4.0 * alpha * alpha)) /
                                (side * side * side * k2)});
      }
  return waves;
}

// The real-space sum of target i over every particle's 27 nearest images.
void add_real(const Vec3Field& pos, std::span<const double> mass, std::span<const double> h,
              double g, double side, double alpha, std::uint32_t i, std::array<double, 4>& f) {
  const double reach2 = (6.0 / alpha) * (6.0 / alpha);
  for (std::size_t j = 0; j < mass.size(); ++j) {
    const std::array<double, 3> d{minimum_image(pos[0][i] - pos[0][j], side),
                                  minimum_image(pos[1][i] - pos[1][j], side),
                                  minimum_image(pos[2][i] - pos[2][j], side)};
    for (int n = 0; n < 27; ++n) {
      const std::array<double, 3> e{d[0] + (n / 9 - 1) * side, d[1] + (n / 3 % 3 - 1) * side,
                                    d[2] + (n % 3 - 1) * side};
      const double r2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
      const bool nearest = n == 13;
      if (r2 >= reach2 || (nearest && j == i)) continue;
      const PairTerm p = short_range_pair(g * mass[j], r2, nearest ? std::max(h[i], h[j]) : 0.0,
                                          alpha);
      for (int a = 0; a < 3; ++a) f[a] -= p.factor * e[a];
      f[3] += p.potential;
    }
  }
}

// sum_j m_j cos(k.x_j) and sum_j m_j sin(k.x_j) of every wave.
std::vector<std::array<double, 2>> structure_factors(const Vec3Field& pos,
                                                     std::span<const double> mass,
                                                     const std::vector<Wave>& waves) {
  std::vector<std::array<double, 2>> s(waves.size(), {0.0, 0.0});
  const auto count = static_cast<std::int64_t>(waves.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t w = 0; w < count; ++w) {
    const auto& k = waves[w].k;
    for (std::size_t j = 0; j < mass.size(); ++j) {
      const double phase = k[0] * pos[0][j] + k[1] * pos[1][j] + k[2] * pos[2][j];
      s[w][0] += mass[j] * std::cos(phase);
      s[w][1] += mass[j] * std::sin(phase);
    }
  }
  return s;
}

// The reciprocal sum at x: a = -G sum w k [sin(k.x) C - cos(k.x) S],
// phi = -G sum w [cos(k.x) C + sin(k.x) S].
void add_reciprocal(const std::vector<Wave>& waves, const std::vector<std::array<double, 2>>& s,
                    double g, const std::array<double, 3>& x, std::array<double, 4>& f) {
  for (std::size_t w = 0; w < waves.size(); ++w) {
    const auto& k = waves[w].k;
    const double phase = k[0] * x[0] + k[1] * x[1] + k[2] * x[2];
    const double c = std::cos(phase), sn = std::sin(phase);
    const double along = -g * waves[w].weight * (sn * s[w][0] - c * s[w][1]);
    for (int a = 0; a < 3; ++a) f[a] += along * k[a];
    f[3] -= g * waves[w].weight * (c * s[w][0] + sn * s[w][1]);
  }
}

}  // namespace

GravityResult ewald_gravity(const Vec3Field& pos, std::span<const double> mass,
                            std::span<const double> h, double g, double side,
                            std::span<const std::uint32_t> targets, double alpha,
                            EwaldParts parts) {
  if (!(alpha * side >= 4.0))
    throw std::invalid_argument("ewald_gravity: alpha L below 4 needs more than 27 images");
  const std::vector<Wave> waves =
      parts.reciprocal ? half_space_waves(side, alpha) : std::vector<Wave>{};
  const auto s = structure_factors(pos, mass, waves);
  double total_mass = 0.0;
  for (double m : mass) total_mass += m;
  const double zero = g * pi * total_mass / (alpha * alpha * side * side * side);
  GravityResult out;
  for (auto& a : out.acc) a.assign(targets.size(), 0.0);
  out.potential.assign(targets.size(), 0.0);
  const auto count = static_cast<std::int64_t>(targets.size());
#pragma omp parallel for schedule(dynamic, 4)
  for (std::int64_t t = 0; t < count; ++t) {
    const std::uint32_t i = targets[t];
    std::array<double, 4> f{};
    if (parts.real) add_real(pos, mass, h, g, side, alpha, i, f);
    if (parts.reciprocal) {
      add_reciprocal(waves, s, g, {pos[0][i], pos[1][i], pos[2][i]}, f);
      f[3] += zero + 2.0 * g * mass[i] * alpha * inv_sqrt_pi;
    }
    for (int a = 0; a < 3; ++a) out.acc[a][t] = f[a];
    out.potential[t] = f[3];
  }
  return out;
}

}  // namespace psph::gravity
