#pragma once
// The gravity sources of a step: the gas, then the collisionless particles, in one set of arrays
// (positions, masses, spline supports from each particle's type, the relative criterion's old
// |a|), so that one tree holds them all.
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/gravity/softening.hpp"

namespace psph::gravity {

struct GravitySources {
  Vec3Field pos;
  std::vector<double> mass, support, old_acc;
  std::size_t num_gas = 0;  // rows [0, num_gas): the gas; collisionless k at row num_gas + k

  // The rows of the active gas particles, then of the active collisionless ones.
  std::vector<std::uint32_t> rows_of(std::span<const std::uint32_t> gas,
                                     std::span<const std::uint32_t> collisionless) const;
};

// The gas particles [0, owned) (softening eps[0]; the ghosts behind them are other ranks') and
// every collisionless one (eps of its type). Throws std::invalid_argument naming the particle if
// its type has no positive softening.
GravitySources gravity_sources(const Particles& gas, std::size_t owned,
                               const Collisionless& collisionless, const SofteningTable& eps);

}  // namespace psph::gravity
