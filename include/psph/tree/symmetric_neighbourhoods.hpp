#pragma once
// The symmetric neighbourhoods (r_ij < max(h_i, h_j), the force loop's relation) of many
// particles at once, found through leaf blocks (leaf_groups.hpp): one gather per leaf, narrowed per
// chunk, one branch-free selection per particle, instead of a tree walk per particle. The same
// particles as Octree::for_each_symmetric from each of them, in block order.
#include <cstdint>
#include <iterator>
#include <span>

#include "psph/core/particles.hpp"
#include "psph/hydro/parallel_threshold.hpp"
#include "psph/tree/leaf_groups.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

// Calls body(i, list) for every i of `which` (each once, any order, from several OpenMP threads
// when `which` is large: body must be safe for that), list holding every j of the tree with
// |x_i - x_j| < max(h_i, h_j), i itself included (r2 = 0), and the separations x_i - x_j.
template <class Body>
void for_each_symmetric_neighbourhood(const Octree& tree, const Particles& p,
                                      std::span<const std::uint32_t> which, Body&& body) {
  const LeafGroups groups = group_by_leaf(tree, which);
  const auto n = static_cast<std::int64_t>(groups.size());
#pragma omp parallel if (std::ssize(which) >= min_parallel_neighbour_loop)
  {
    LeafScratch scratch;
    NeighbourList list;
    const auto reach_of = [&p](std::uint32_t i) { return p.h[i]; };
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t g = 0; g < n; ++g)
      for_each_leaf_chunk<true>(
          tree, p.pos, groups.leaf[g], groups.of(g), reach_of, scratch,
          [&](std::span<const std::uint32_t> chunk, const NeighbourBlock& block) {
            for (const std::uint32_t i : chunk) {
              select_symmetric(tree.box(), block, {p.pos[0][i], p.pos[1][i], p.pos[2][i]}, p.h[i],
                               list);
              body(i, std::as_const(list));
            }
          });
  }
}

}  // namespace psph
