#include "psph/gravity/direct_gravity.hpp"

#include <algorithm>
#include <cstdint>

#include "psph/core/vec3.hpp"
#include "psph/gravity/softened_pair.hpp"

namespace psph::gravity {

GravityResult direct_gravity(const Vec3Field& pos, std::span<const double> mass,
                             std::span<const double> h, double g,
                             std::span<const std::uint32_t> targets) {
  const auto n = static_cast<std::uint32_t>(mass.size());
  const auto num_targets = static_cast<std::int64_t>(targets.size());
  GravityResult out;
  for (auto& a : out.acc) a.assign(targets.size(), 0.0);
  out.potential.assign(targets.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 16)
  for (std::int64_t t = 0; t < num_targets; ++t) {
    const std::uint32_t i = targets[t];
    double ax = 0.0, ay = 0.0, az = 0.0, phi = 0.0;
    for (std::uint32_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Vec3 d{pos[0][i] - pos[0][j], pos[1][i] - pos[1][j], pos[2][i] - pos[2][j]};
      const PairTerm p = softened_pair(g * mass[j], dot(d, d), std::max(h[i], h[j]));
      ax -= p.factor * d.x;
      ay -= p.factor * d.y;
      az -= p.factor * d.z;
      phi += p.potential;
    }
    out.acc[0][t] = ax;
    out.acc[1][t] = ay;
    out.acc[2][t] = az;
    out.potential[t] = phi;
  }
  out.particle_interactions = static_cast<std::uint64_t>(num_targets) * (n > 0 ? n - 1 : 0);
  return out;
}

}  // namespace psph::gravity
