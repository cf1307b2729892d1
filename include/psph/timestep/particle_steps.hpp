#pragma once
// Where each particle is on the integer timeline: its time bin and its current step
// [begin, end). Normally end = begin + 2^bin; the timestep limiter may move end earlier (a
// wake-up), which makes the step shorter than its bin. A particle is active at tick ti when its
// step ends there: it then gets density, forces, its closing and opening half kicks and a new bin.
// Indexed like Particles, and permuted with them (permute).
#include <cstdint>
#include <span>
#include <vector>

#include "psph/timestep/timeline.hpp"

namespace psph {

struct ParticleSteps {
  std::vector<int> bin;
  std::vector<Tick> begin, end;

  std::size_t size() const { return bin.size(); }
  void resize(std::size_t n) {
    bin.resize(n), begin.resize(n), end.resize(n);
  }
  // Reorder like Particles::permute: new index k holds old index order[k].
  void permute(std::span<const std::uint32_t> order);

  // The first tick at which some step ends.
  Tick next_end() const;
  // The particles whose step ends at ti, in increasing index order.
  std::vector<std::uint32_t> active_at(Tick ti) const;
};

}  // namespace psph
