#include "psph/core/particles.hpp"

#include "psph/core/reorder.hpp"

namespace psph {

void Particles::permute(std::span<const std::uint32_t> order) {
  for_each_field([order](auto& field) { reorder(field, order); });
}

}  // namespace psph
