#include "psph/timestep/particle_steps.hpp"

#include <algorithm>

#include "psph/core/reorder.hpp"

namespace psph {

void ParticleSteps::permute(std::span<const std::uint32_t> order) {
  reorder(bin, order);
  reorder(begin, order);
  reorder(end, order);
}

Tick ParticleSteps::next_end() const {
  return end.empty() ? Timeline::ticks : *std::min_element(end.begin(), end.end());
}

std::vector<std::uint32_t> ParticleSteps::active_at(Tick ti) const {
  std::vector<std::uint32_t> active;
  for (std::size_t i = 0; i < end.size(); ++i)
    if (end[i] == ti) active.push_back(static_cast<std::uint32_t>(i));
  return active;
}

}  // namespace psph
