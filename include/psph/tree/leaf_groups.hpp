#pragma once
// Particles grouped by the tree leaf that holds them, so that a neighbour loop gathers the
// candidates of a leaf once (Octree::gather_near) for all of its particles in the group.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

struct LeafGroups {
  std::vector<std::uint32_t> leaf;     // node index of group g
  std::vector<std::uint32_t> start;    // members of g: members[start[g], start[g + 1])
  std::vector<std::uint32_t> members;  // the particles, by leaf (in leaf order)

  std::size_t size() const { return leaf.size(); }
  std::span<const std::uint32_t> of(std::size_t g) const {
    return std::span(members).subspan(start[g], start[g + 1] - start[g]);
  }
};

// The particles `which` grouped by leaf; O(|which| log |which|), independent of the tree's size.
LeafGroups group_by_leaf(const Octree& tree, std::span<const std::uint32_t> which);

// What one thread reuses from leaf to leaf: the leaf's candidates and a chunk's.
struct LeafScratch {
  NeighbourBlock leaf, chunk;
};

// A chunk of this many members of a leaf scans candidates narrowed to its own box. Measured (bench_hydro, docs/performance.md):
// 16 as fast as 8 or up to 5% faster, 4 and 32 slower.
inline constexpr std::size_t leaf_chunk_size = 16;

// Gathers the candidates of the leaf of group `members` once (out to the largest reach_of(i),
// Symmetric as in Octree::gather_near), then calls body(chunk, block) for consecutive chunks of
// members with the candidates narrowed to the chunk: complete for the search radius reach_of(i)
// (Symmetric: h_i <= reach_of(i)) of every i of the chunk.
template <bool Symmetric, class Reach, class Body>
void for_each_leaf_chunk(const Octree& tree, const Vec3Field& pos, std::uint32_t leaf,
                         std::span<const std::uint32_t> members, Reach reach_of,
                         LeafScratch& scratch, Body&& body) {
  double leaf_reach = 0.0;
  for (const std::uint32_t i : members) leaf_reach = std::max(leaf_reach, reach_of(i));
  tree.gather_near<Symmetric>(leaf, leaf_reach, scratch.leaf);
  for (std::size_t first = 0; first < members.size(); first += leaf_chunk_size) {
    const auto chunk = members.subspan(first, std::min(leaf_chunk_size, members.size() - first));
    std::array<double, 3> lo{pos[0][chunk[0]], pos[1][chunk[0]], pos[2][chunk[0]]}, hi = lo;
    double reach = 0.0;
    for (const std::uint32_t i : chunk) {
      for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], pos[a][i]), hi[a] = std::max(hi[a], pos[a][i]);
      reach = std::max(reach, reach_of(i));
    }
    narrow_block<Symmetric>(tree.box(), scratch.leaf, lo, hi, reach, scratch.chunk);
    body(chunk, std::as_const(scratch.chunk));
  }
}

}  // namespace psph
