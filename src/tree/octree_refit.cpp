// Refitting the octree to moved particles (Octree::refit) and the measure of how far a refitted
// tree has drifted from a fresh build (Octree::leaf_spread).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "octree_summary.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

namespace {
// Below this many particles the gather into tree order runs on one thread.
constexpr std::int64_t min_parallel_gather = 20000;
}  // namespace

void Octree::refit(const Vec3Field& pos, std::span<const double> h, std::span<const double> mass) {
  const std::size_t n = order_.size();
  if (pos[0].size() != n || pos[1].size() != n || pos[2].size() != n || h.size() != n ||
      mass.size() != n)
    throw std::invalid_argument("Octree::refit: arrays differ in length from the tree's build");
  const auto count = static_cast<std::int64_t>(n);
  double scale = coordinate_scale_;
#pragma omp parallel for schedule(static) reduction(max : scale) if (count >= min_parallel_gather)
  for (std::int64_t k = 0; k < count; ++k) {
    const std::uint32_t i = order_[k];
    for (int a = 0; a < 3; ++a) {
      pos_[a][k] = pos[a][i];
      scale = std::max(scale, std::abs(pos[a][i]));
    }
    h_[k] = h[i];
  }
  // Particles of an open box may move beyond the build's extent: the queries' roundoff margin
  // follows. It only decides which nodes are opened, never which particles are reported.
  coordinate_scale_ = scale;
  // The leaves' summaries, each from its own particles, in parallel; then the internal nodes:
  // children follow their parent in depth-first order, so a reverse sweep meets them first. The
  // children are added in the order of the build, so a refit to the build's own arrays gives
  // back the built nodes bit for bit.
  const BuildInput in{{}, mass};
  std::vector<Summary> sums(nodes_.size());
  const auto num_nodes = static_cast<std::int64_t>(nodes_.size());
#pragma omp parallel for schedule(static) if (count >= min_parallel_gather)
  for (std::int64_t i = 0; i < num_nodes; ++i)
    if (nodes_[i].leaf) sums[i] = summarise_leaf(in, nodes_[i].begin, nodes_[i].end);
  for (auto i = static_cast<std::uint32_t>(nodes_.size()); i-- > 0;) {
    const OctreeNode& node = nodes_[i];
    if (!node.leaf) {
      Summary s = Summary::empty();
      for (std::uint32_t c = i + 1; c < node.next; c = nodes_[c].next) s.add(sums[c]);
      sums[i] = s;
    }
    store_summary(i, sums[i]);
  }
}

double Octree::leaf_spread() const {
  double spread = 0.0;
  for (const OctreeNode& node : nodes_)
    if (node.leaf) spread += node.box_half[0] + node.box_half[1] + node.box_half[2];
  return spread;
}

}  // namespace psph
