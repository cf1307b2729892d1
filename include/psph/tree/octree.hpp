#pragma once
// Octree over particle positions for neighbour search (and, through its node moments, gravity).
// Particles are sorted by Morton key; every node covers a contiguous range of that order.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/vec3.hpp"
#include "psph/tree/neighbour_block.hpp"
#include "psph/tree/octree_node.hpp"

namespace psph {

class Octree {
 public:
  // A node with at most max_leaf_size particles is not split further. 64 is the fastest choice
  // for DesNumNgb = 64 neighbour searches (bench_tree); smaller leaves give deeper trees.
  static constexpr std::uint32_t default_max_leaf_size = 64;
  explicit Octree(std::uint32_t max_leaf_size = default_max_leaf_size)
      : max_leaf_size_(std::max(max_leaf_size, 1u)) {}

  // Build over positions (SoA), with per-particle support radius h and mass (node moments).
  // Periodic boxes: positions lie in [0, L); queries use the minimum image per axis
  // (box.size may differ per axis). Open boxes: the tree covers the particles' bounding box.
  // Throws std::invalid_argument if the array lengths differ.
  void build(const Vec3Field& pos, std::span<const double> h, std::span<const double> mass,
             const Box& box);
  // Tree (space-filling-curve) order of the particle indices; Particles::permute(order())
  // makes the particle arrays contiguous per node (the driver does this after each build).
  std::span<const std::uint32_t> order() const { return order_; }
  // After the caller applied Particles::permute(order()), make the indices of order(), refresh_h()
  // and the query callbacks refer to the permuted arrays (order() becomes the identity).
  void relabel_in_tree_order();
  // Recompute the per-node maximum h after h changed (positions unchanged).
  void refresh_h(std::span<const double> h);
  // The same after only the h of the particles `changed` changed: their leaves and those leaves'
  // ancestors, with the same result as refresh_h(h).
  void refresh_h(std::span<const double> h, std::span<const std::uint32_t> changed);
  // Moves the tree to new positions, h and masses of the particles it was built over (the same
  // arrays in the same order, e.g. after a drift): every node's bounding box, largest h and mass
  // moments are recomputed bottom-up from its particles (octree_refit.cpp), while which
  // particles a node holds, and the cubes of cells(), stay as built. Queries stay exact; they
  // slow down as the boxes of the nodes grow and overlap (leaf_spread). Throws std::invalid_argument if the lengths
  // differ from the build's.
  void refit(const Vec3Field& pos, std::span<const double> h, std::span<const double> mass);
  // Sum over the leaves of their bounding boxes' half extents (all three axes): what refits let
  // grow as particles of different leaves mix; a build makes it as small as the tree allows.
  double leaf_spread() const;

  // Calls f(j, d, r2) for every particle j with r2 = |d|^2 < radius^2, d (a Vec3) = x - x_j
  // under the minimum image; includes j itself when x is its position.
  template <class F>
  void for_each_within(const std::array<double, 3>& x, double radius, F&& f) const;
  // Same callback for every j with |x - x_j| < max(h_i, h_j) (the symmetric/force search).
  template <class F>
  void for_each_symmetric(const std::array<double, 3>& x, double h_i, F&& f) const;

  // The leaf (node index) holding particle i (an index of the build() arrays; after
  // relabel_in_tree_order() of the permuted ones).
  std::uint32_t leaf_of(std::uint32_t i) const { return leaf_of_[i]; }
  // Fills `out`, in tree order, with every particle j within `reach` of some point of node's box
  // (Symmetric: within max(reach, h_j)). It holds the for_each_within(x, r) (for_each_symmetric(x,
  // h_i)) neighbours of every point x of the box with r <= reach (h_i <= reach).
  template <bool Symmetric>
  void gather_near(std::uint32_t node, double reach, NeighbourBlock& out) const;

  std::size_t size() const { return order_.size(); }
  std::uint32_t max_leaf_size() const { return max_leaf_size_; }
  const Box& box() const { return box_; }
  // Depth-first node order, root at 0 (empty for an empty tree); cells()[i] belongs to nodes()[i].
  std::span<const OctreeNode> nodes() const { return nodes_; }
  std::span<const OctreeCell> cells() const { return cells_; }
  std::span<const NodeSpheres> spheres() const { return spheres_; }

 private:
  struct Summary;  // bounding box and moments of a subtree, returned while building
  struct BuildInput;  // sorted keys and the masses, needed only while building
  Summary build_subtree(const BuildInput& in, std::uint32_t begin, std::uint32_t end, int level,
                        const OctreeCell& cell);
  Summary summarise_children(const BuildInput& in, std::uint32_t begin, std::uint32_t end,
                             int level, const OctreeCell& cell);
  Summary summarise_leaf(const BuildInput& in, std::uint32_t begin, std::uint32_t end) const;
  void store_node(std::uint32_t index, const Summary& s, std::uint32_t begin, std::uint32_t end,
                  bool leaf);
  void store_summary(std::uint32_t index, const Summary& s);
  void refresh_node_h(std::uint32_t index);
  template <bool Wrap>
  bool spheres_miss(std::uint32_t index, const std::array<double, 3>& centre,
                    const std::array<double, 3>& half, double margin) const;

  template <bool Wrap>
  double separation(double d, int axis) const;
  template <bool Wrap>
  double box_distance2(const OctreeNode& node, const std::array<double, 3>& x,
                       double margin) const;
  template <bool Wrap>
  double box_distance2(const OctreeNode& node, const std::array<double, 3>& centre,
                       const std::array<double, 3>& half, double margin) const;
  template <bool Wrap, bool Symmetric>
  void gather_walk(const OctreeNode& target, double reach, double margin, bool images,
                   NeighbourBlock& out) const;
  template <class Prune, class Leaf>
  void traverse(Prune prune, Leaf leaf) const;
  template <bool Wrap, class NodeLimit2, class ParticleLimit2, class F>
  void walk(const std::array<double, 3>& x, double margin, NodeLimit2 node_limit2,
            ParticleLimit2 particle_limit2, F& f) const;
  template <class NodeLimit2, class ParticleLimit2, class F>
  void search(const std::array<double, 3>& x, double reach, NodeLimit2 node_limit2,
              ParticleLimit2 particle_limit2, F& f) const;

  std::uint32_t max_leaf_size_;
  Box box_;
  std::vector<std::uint32_t> order_;  // tree position -> index in the build() arrays
  Vec3Field pos_;                     // positions in tree order (for cache-friendly leaf scans)
  std::vector<double> h_;             // h in tree order
  std::vector<std::uint32_t> leaf_of_;  // particle index -> its leaf node
  std::vector<OctreeNode> nodes_;
  std::vector<NodeSpheres> spheres_;  // same index as nodes_, read only by symmetric gathers
  std::vector<OctreeCell> cells_;
  double coordinate_scale_ = 0.0;  // largest |coordinate| or box side, sets the roundoff margin
};

// Minimum-image separation along one axis, or the plain difference when the walk is known not to
// need images.
template <bool Wrap>
inline double Octree::separation(double d, int axis) const {
  return Wrap ? box_.wrap(d, axis) : d;
}

// Lower bound on the squared separation from x to any particle of node. The margin absorbs the
// roundoff of the box centre/half extent, so pruning never drops a particle that the exact
// per-particle test would accept.
template <bool Wrap>
inline double Octree::box_distance2(const OctreeNode& node, const std::array<double, 3>& x,
                                    double margin) const {
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d =
        std::abs(separation<Wrap>(x[a] - node.box_centre[a], a)) - node.box_half[a] - margin;
    const double e = std::max(d, 0.0);  // (no branch: the leaf loops vectorise)
    d2 += e * e;
  }
  return d2;
}

// The same bound from node to any point of the box centre +- half.
template <bool Wrap>
inline double Octree::box_distance2(const OctreeNode& node, const std::array<double, 3>& centre,
                                    const std::array<double, 3>& half, double margin) const {
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::abs(separation<Wrap>(centre[a] - node.box_centre[a], a)) -
                     node.box_half[a] - half[a] - margin;
    const double e = std::max(d, 0.0);  // (no branch: the leaf loops vectorise)
    d2 += e * e;
  }
  return d2;
}

// True if on some axis the support spheres of node `index` (NodeSpheres) lie beyond the box
// centre +- half by more than the roundoff of both boxes: then no particle j of the node has
// the box within h_j. The slack covers the margin of box_distance2 and the rounding of x +- h.
template <bool Wrap>
inline bool Octree::spheres_miss(std::uint32_t index, const std::array<double, 3>& centre,
                                 const std::array<double, 3>& half, double margin) const {
  const NodeSpheres& s = spheres_[index];
  bool miss = false;
  for (int a = 0; a < 3; ++a) {
    const double c = 0.5 * (s.lo[a] + s.hi[a]), w = 0.5 * (s.hi[a] - s.lo[a]);
    const double slack = 2.0 * margin + 4e-16 * (std::abs(s.lo[a]) + std::abs(s.hi[a]));
    miss |= std::abs(separation<Wrap>(centre[a] - c, a)) - half[a] - w > slack;
  }
  return miss;
}

// Stackless depth-first traversal: the subtree of a node for which prune(node) holds is skipped,
// leaf(node) is called on every other leaf.
template <class Prune, class Leaf>
void Octree::traverse(Prune prune, Leaf leaf) const {
  const OctreeNode* const nodes = nodes_.data();
  const auto num_nodes = static_cast<std::uint32_t>(nodes_.size());
  for (std::uint32_t i = 0; i < num_nodes;) {
    const OctreeNode& node = nodes[i];
    if (prune(node)) {
      i = node.next;
      continue;
    }
    if (!node.leaf) {
      ++i;
      continue;
    }
    leaf(node);
    i = node.next;
  }
}

// A node is opened unless its box lies at or beyond node_limit2(node) (squared); in leaves,
// particle k (tree position) is reported if r2 < particle_limit2(k).
template <bool Wrap, class NodeLimit2, class ParticleLimit2, class F>
void Octree::walk(const std::array<double, 3>& x, double margin, NodeLimit2 node_limit2,
                  ParticleLimit2 particle_limit2, F& f) const {
  // Raw pointers in locals: callbacks that write memory would otherwise force reloads.
  const double* const px = pos_[0].data();
  const double* const py = pos_[1].data();
  const double* const pz = pos_[2].data();
  const std::uint32_t* const order = order_.data();
  traverse(
      [&](const OctreeNode& node) { return box_distance2<Wrap>(node, x, margin) >= node_limit2(node); },
      [&](const OctreeNode& node) {
        for (std::uint32_t k = node.begin; k < node.end; ++k) {
          const Vec3 d{separation<Wrap>(x[0] - px[k], 0), separation<Wrap>(x[1] - py[k], 1),
                       separation<Wrap>(x[2] - pz[k], 2)};
          const double r2 = dot(d, d);
          if (r2 < particle_limit2(k)) f(order[k], d, r2);
        }
      });
}

// Walks with minimum images only if the ball of radius reach around x crosses a periodic face.
// Otherwise every particle within reach has |dx| < reach <= L / 2 per axis, where the minimum
// image is the plain difference, and every image lies outside [0, L), beyond reach.
template <class NodeLimit2, class ParticleLimit2, class F>
void Octree::search(const std::array<double, 3>& x, double reach, NodeLimit2 node_limit2,
                    ParticleLimit2 particle_limit2, F& f) const {
  // Relative roundoff of the box-distance bound is a few ulp; 1e-14 leaves a wide safety factor.
  const double margin =
      1e-14 * (coordinate_scale_ + std::max({std::abs(x[0]), std::abs(x[1]), std::abs(x[2])}));
  bool crosses = false;
  for (int a = 0; a < 3; ++a)
    crosses |= x[a] - reach - margin < 0.0 || x[a] + reach + margin > box_.size[a];
  if (box_.periodic && crosses)
    walk<true>(x, margin, node_limit2, particle_limit2, f);
  else
    walk<false>(x, margin, node_limit2, particle_limit2, f);
}

template <class F>
void Octree::for_each_within(const std::array<double, 3>& x, double radius, F&& f) const {
  const double reach = std::max(radius, 0.0);
  const double limit2 = reach * reach;
  search(x, reach, [limit2](const OctreeNode&) { return limit2; },
         [limit2](std::uint32_t) { return limit2; }, f);
}

template <class F>
void Octree::for_each_symmetric(const std::array<double, 3>& x, double h_i, F&& f) const {
  const double reach = nodes_.empty() ? 0.0 : std::max(h_i, nodes_[0].h_max);
  search(
      x, reach,
      [h_i](const OctreeNode& node) {
        const double hm = std::max(h_i, node.h_max);
        return hm * hm;
      },
      [this, h_i](std::uint32_t k) {
        const double hm = std::max(h_i, h_[k]);
        return hm * hm;
      },
      f);
}

}  // namespace psph
