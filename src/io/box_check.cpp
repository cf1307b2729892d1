#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/io/initial_conditions.hpp"

namespace psph {

void check_inside_box(const Particles& p, const Box& box, const std::string& file) {
  if (!box.periodic) return;
  const auto& L = box.size;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.pos[0][i], y = p.pos[1][i], z = p.pos[2][i];
    if (x >= 0.0 && x < L[0] && y >= 0.0 && y < L[1] && z >= 0.0 && z < L[2]) continue;
    throw InputError(fmt::format(
        "{}: /PartType0/Coordinates: particle ID {} at ({}, {}, {}) lies outside the periodic box "
        "[0, {}) x [0, {}) x [0, {})",
        file, p.id[i], x, y, z, L[0], L[1], L[2]));
  }
}

}  // namespace psph
