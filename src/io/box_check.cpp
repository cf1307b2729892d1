#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/io/initial_conditions.hpp"

namespace psph {

namespace {

// The first of ids/pos outside [0, L) of a periodic box, as a one-line InputError naming the
// group's dataset (group(i): "PartType<k>").
template <class Group>
void check_positions(const std::vector<std::uint64_t>& id, const Vec3Field& pos, const Box& box,
                     const std::string& file, Group group) {
  if (!box.periodic) return;
  const auto& L = box.size;
  for (std::size_t i = 0; i < id.size(); ++i) {
    const double x = pos[0][i], y = pos[1][i], z = pos[2][i];
    if (x >= 0.0 && x < L[0] && y >= 0.0 && y < L[1] && z >= 0.0 && z < L[2]) continue;
    throw InputError(fmt::format(
        "{}: /{}/Coordinates: particle ID {} at ({}, {}, {}) lies outside the periodic box "
        "[0, {}) x [0, {}) x [0, {})",
        file, group(i), id[i], x, y, z, L[0], L[1], L[2]));
  }
}

}  // namespace

void check_inside_box(const Particles& p, const Box& box, const std::string& file) {
  check_positions(p.id, p.pos, box, file, [](std::size_t) { return std::string("PartType0"); });
}

void check_inside_box(const Collisionless& c, const Box& box, const std::string& file) {
  check_positions(c.id, c.pos, box, file,
                  [&c](std::size_t i) { return fmt::format("PartType{}", int{c.type[i]}); });
}

}  // namespace psph
