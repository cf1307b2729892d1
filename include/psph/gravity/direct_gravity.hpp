#pragma once
// Direct summation of the softened pair force (softened_pair.hpp) over all sources, for chosen
// target particles: the reference the tree is tested and benchmarked against.
#include <cstdint>
#include <span>

#include "psph/core/particles.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

// Acceleration and potential of each target (indices into pos/mass/h) from every other particle,
// spline support max(h_i, h_j) per pair; result rows follow targets.
GravityResult direct_gravity(const Vec3Field& pos, std::span<const double> mass,
                             std::span<const double> h, double g,
                             std::span<const std::uint32_t> targets);

}  // namespace psph::gravity
