#include "psph/gravity/gravity_sources.hpp"

namespace psph::gravity {

namespace {

// The first n of from, then all of more.
std::vector<double> joined(const std::vector<double>& from, std::size_t n,
                           const std::vector<double>& more) {
  std::vector<double> to(from.begin(), from.begin() + static_cast<std::ptrdiff_t>(n));
  to.insert(to.end(), more.begin(), more.end());
  return to;
}

}  // namespace

std::vector<std::uint32_t> GravitySources::rows_of(
    std::span<const std::uint32_t> gas, std::span<const std::uint32_t> collisionless) const {
  std::vector<std::uint32_t> rows(gas.begin(), gas.end());
  for (const std::uint32_t k : collisionless)
    rows.push_back(static_cast<std::uint32_t>(num_gas + k));
  return rows;
}

GravitySources gravity_sources(const Particles& gas, std::size_t owned,
                               const Collisionless& collisionless, const SofteningTable& eps) {
  GravitySources s;
  s.num_gas = owned;
  for (int a = 0; a < 3; ++a) s.pos[a] = joined(gas.pos[a], owned, collisionless.pos[a]);
  s.mass = joined(gas.mass, owned, collisionless.mass);
  s.old_acc = joined(gas.grav_acc_old, owned, collisionless.grav_acc_old);
  std::vector<std::uint8_t> types(owned, 0);
  types.insert(types.end(), collisionless.type.begin(), collisionless.type.end());
  s.support = spline_supports(types, eps);
  return s;
}

}  // namespace psph::gravity
