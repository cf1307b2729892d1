#pragma once
// The symmetric neighbourhoods (r_ij < max(h_i, h_j)) of some particles, kept as index lists by
// the force loop for the timestep limiter of the same step. Both loops ask for the same relation
// on the same tree at the same positions and h (the kicks between them move neither), so the
// limiter takes the kept lists instead of searching again: the same particles, and it takes only
// minima over them, so its results are bitwise those of a search. The owner clears the lists
// whenever positions, h or the tree change (a drift, a density loop).
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/hydro/parallel_threshold.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree.hpp"
#include "psph/tree/symmetric_neighbourhoods.hpp"

namespace psph {

class KeptNeighbourhoods {
 public:
  // Makes room for the lists of `which` (local indices below n), dropping what was kept.
  void keep_for(std::span<const std::uint32_t> which, std::size_t n);
  // Keeps nothing.
  void clear();
  // Whether i's list is to be kept (record it) or is held (read it).
  bool wanted(std::uint32_t i) const { return i < slot_.size() && slot_[i] >= 0; }
  bool holds(std::uint32_t i) const { return wanted(i) && recorded_[slot_[i]] != 0; }
  // Keeps `list` (the neighbours of i, i itself included) for a wanted i; safe from several
  // threads for different i.
  void record(std::uint32_t i, const NeighbourList& list);
  std::span<const std::uint32_t> of(std::uint32_t i) const { return lists_[slot_[i]]; }

 private:
  std::vector<std::int32_t> slot_;  // position of each particle's list, -1 if none
  std::vector<std::vector<std::uint32_t>> lists_;
  std::vector<std::uint8_t> recorded_;
  std::vector<std::uint32_t> kept_;  // the particles with a slot
};

inline void KeptNeighbourhoods::keep_for(std::span<const std::uint32_t> which, std::size_t n) {
  clear();
  slot_.resize(n, -1);
  kept_.assign(which.begin(), which.end());
  if (lists_.size() < which.size()) lists_.resize(which.size());
  recorded_.assign(which.size(), 0);
  for (std::size_t k = 0; k < which.size(); ++k) slot_[which[k]] = static_cast<std::int32_t>(k);
}

inline void KeptNeighbourhoods::clear() {
  for (const std::uint32_t i : kept_) slot_[i] = -1;
  kept_.clear();
  recorded_.clear();
}

inline void KeptNeighbourhoods::record(std::uint32_t i, const NeighbourList& list) {
  const auto k = static_cast<std::size_t>(slot_[i]);
  const auto end = list.index.begin() + static_cast<std::ptrdiff_t>(list.size());
  lists_[k].assign(list.index.begin(), end);
  recorded_[k] = 1;
}

// Calls body(i, indices) for every i of `which` (each once, any order, from several OpenMP
// threads when `which` is large), indices holding i's symmetric neighbourhood, i included: the
// list `kept` holds for i if there is one (kept may be null), else one found through the leaf
// blocks.
template <class Body>
void for_each_symmetric_index_list(const Octree& tree, const Particles& p,
                                   std::span<const std::uint32_t> which,
                                   const KeptNeighbourhoods* kept, Body&& body) {
  std::vector<std::uint32_t> held, searched;
  for (const std::uint32_t i : which) (kept && kept->holds(i) ? held : searched).push_back(i);
  const auto n = static_cast<std::int64_t>(held.size());
#pragma omp parallel for schedule(dynamic, 64) if (n >= min_parallel_neighbour_loop)
  for (std::int64_t k = 0; k < n; ++k) body(held[k], kept->of(held[k]));
  for_each_symmetric_neighbourhood(tree, p, searched, [&](std::uint32_t i, const NeighbourList& l) {
    body(i, std::span<const std::uint32_t>(l.index.data(), l.size()));
  });
}

}  // namespace psph
