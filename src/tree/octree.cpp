#include "psph/tree/octree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "psph/tree/morton_key.hpp"
#include "octree_summary.hpp"

namespace psph {

namespace {

// The cube the tree subdivides, and the largest coordinate magnitude (for roundoff margins).
struct RootCube {
  std::array<double, 3> origin;
  double side;
  double coordinate_scale;
};

RootCube root_cube(const Vec3Field& pos, const Box& box) {
  RootCube cube{{0.0, 0.0, 0.0}, 0.0, 0.0};
  for (int a = 0; a < 3; ++a) {
    const auto [lo, hi] = std::minmax_element(pos[a].begin(), pos[a].end());
    cube.origin[a] = *lo;
    cube.side = std::max(cube.side, *hi - *lo);
    cube.coordinate_scale = std::max({cube.coordinate_scale, std::abs(*lo), std::abs(*hi)});
  }
  if (box.periodic) {
    cube.origin = {0.0, 0.0, 0.0};
    cube.side = std::max({box.size[0], box.size[1], box.size[2]});
  }
  if (!(cube.side > 0.0)) cube.side = 1.0;  // all particles coincide: any cube holds them
  cube.coordinate_scale = std::max(cube.coordinate_scale, cube.side);
  return cube;
}

// (Morton key, particle index) for every particle, sorted by key.
std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted_keys(const Vec3Field& pos,
                                                                 const RootCube& cube) {
  const double inv_width = morton_grid_size / cube.side;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(pos[0].size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    std::array<std::uint32_t, 3> g{};
    for (int a = 0; a < 3; ++a) g[a] = morton_grid_index(pos[a][i], cube.origin[a], inv_width);
    keys[i] = {morton_key(g[0], g[1], g[2]), static_cast<std::uint32_t>(i)};
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

OctreeCell child_cell(const OctreeCell& parent, unsigned octant) {
  const double q = 0.5 * parent.half_width;
  OctreeCell child{parent.centre, q, 0.0, {0.0, 0.0, 0.0}};
  child.centre[0] += (octant & 4u) ? q : -q;
  child.centre[1] += (octant & 2u) ? q : -q;
  child.centre[2] += (octant & 1u) ? q : -q;
  return child;
}

// End of the run of keys in [first, end) whose octant at this level is <= octant.
std::uint32_t octant_end(std::span<const std::uint64_t> keys, std::uint32_t first,
                         std::uint32_t end, int level, unsigned octant) {
  const auto it = std::partition_point(
      keys.begin() + first, keys.begin() + end,
      [level, octant](std::uint64_t key) { return morton_octant(key, level) <= octant; });
  return static_cast<std::uint32_t>(it - keys.begin());
}

}  // namespace

void Octree::build(const Vec3Field& pos, std::span<const double> h, std::span<const double> mass,
                   const Box& box) {
  const std::size_t n = pos[0].size();
  if (pos[1].size() != n || pos[2].size() != n || h.size() != n || mass.size() != n)
    throw std::invalid_argument("Octree::build: position, h and mass arrays differ in length");
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("Octree::build: more than 2^32-1 particles on one rank");
  box_ = box;
  nodes_.clear();
  spheres_.clear();
  cells_.clear();
  if (n == 0) {
    order_.clear();
    h_.clear();
    leaf_of_.clear();
    for (auto& p : pos_) p.clear();
    return;
  }
  const RootCube cube = root_cube(pos, box);
  coordinate_scale_ = cube.coordinate_scale;
  const auto sorted = sorted_keys(pos, cube);
  std::vector<std::uint64_t> keys(n);
  order_.resize(n);
  h_.resize(n);
  leaf_of_.resize(n);
  for (auto& p : pos_) p.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    keys[k] = sorted[k].first;
    order_[k] = sorted[k].second;
    for (int a = 0; a < 3; ++a) pos_[a][k] = pos[a][order_[k]];
    h_[k] = h[order_[k]];
  }
  const double half = 0.5 * cube.side;
  const OctreeCell root{{cube.origin[0] + half, cube.origin[1] + half, cube.origin[2] + half},
                        half, 0.0, {0.0, 0.0, 0.0}};
  build_subtree(BuildInput{keys, mass}, 0, static_cast<std::uint32_t>(n), 0, root);
}

Octree::Summary Octree::build_subtree(const BuildInput& in, std::uint32_t begin,
                                      std::uint32_t end, int level, const OctreeCell& cell) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  spheres_.emplace_back();
  cells_.push_back(cell);
  const bool leaf = end - begin <= max_leaf_size_ || level == morton_bits_per_axis;
  const Summary s =
      leaf ? summarise_leaf(in, begin, end) : summarise_children(in, begin, end, level, cell);
  store_node(index, s, begin, end, leaf);
  return s;
}

Octree::Summary Octree::summarise_children(const BuildInput& in, std::uint32_t begin,
                                           std::uint32_t end, int level,
                                           const OctreeCell& cell) {
  Summary total = Summary::empty();
  std::uint32_t first = begin;
  for (unsigned octant = 0; octant < 8; ++octant) {
    const std::uint32_t stop = octant_end(in.keys, first, end, level, octant);
    if (stop > first)
      total.add(build_subtree(in, first, stop, level + 1, child_cell(cell, octant)));
    first = stop;
  }
  return total;
}

Octree::Summary Octree::summarise_leaf(const BuildInput& in, std::uint32_t begin,
                                       std::uint32_t end) const {
  Summary s = Summary::empty();
  for (std::uint32_t k = begin; k < end; ++k) {
    const double m = in.mass[order_[k]];
    for (int a = 0; a < 3; ++a) {
      s.lo[a] = std::min(s.lo[a], pos_[a][k]);
      s.hi[a] = std::max(s.hi[a], pos_[a][k]);
      s.mass_moment[a] += m * pos_[a][k];
    }
    s.h_max = std::max(s.h_max, h_[k]);
    s.spheres.add_sphere(pos_[0][k], pos_[1][k], pos_[2][k], h_[k]);
    s.mass += m;
  }
  return s;
}

void Octree::store_node(std::uint32_t index, const Summary& s, std::uint32_t begin,
                        std::uint32_t end, bool leaf) {
  OctreeNode& node = nodes_[index];
  node.begin = begin;
  node.end = end;
  node.next = static_cast<std::uint32_t>(nodes_.size());
  node.leaf = leaf;
  store_summary(index, s);
  if (leaf)
    for (std::uint32_t k = begin; k < end; ++k) leaf_of_[order_[k]] = index;
}

void Octree::store_summary(std::uint32_t index, const Summary& s) {
  OctreeNode& node = nodes_[index];
  OctreeCell& cell = cells_[index];
  for (int a = 0; a < 3; ++a) {
    node.box_centre[a] = 0.5 * (s.lo[a] + s.hi[a]);
    node.box_half[a] = 0.5 * (s.hi[a] - s.lo[a]);
    // Massless nodes get the box centre, so the centre of mass always lies inside the node.
    cell.centre_of_mass[a] = s.mass > 0.0 ? s.mass_moment[a] / s.mass : node.box_centre[a];
  }
  node.h_max = s.h_max;
  spheres_[index] = s.spheres;
  cell.mass = s.mass;
}

void Octree::relabel_in_tree_order() {
  std::vector<std::uint32_t> leaf_of(order_.size());
  for (std::size_t k = 0; k < order_.size(); ++k) leaf_of[k] = leaf_of_[order_[k]];
  leaf_of_ = std::move(leaf_of);
  std::iota(order_.begin(), order_.end(), 0u);
}

void Octree::refresh_h(std::span<const double> h) {
  if (h.size() != order_.size())
    throw std::invalid_argument("Octree::refresh_h: h has a different length than the tree");
  for (std::size_t k = 0; k < order_.size(); ++k) h_[k] = h[order_[k]];
  // Children follow their parent, so a reverse sweep updates children first.
  for (auto i = static_cast<std::uint32_t>(nodes_.size()); i-- > 0;) refresh_node_h(i);
}

void Octree::refresh_h(std::span<const double> h, std::span<const std::uint32_t> changed) {
  if (h.size() != order_.size())
    throw std::invalid_argument("Octree::refresh_h: h has a different length than the tree");
  std::vector<std::uint8_t> dirty(nodes_.size(), 0);
  for (const std::uint32_t i : changed) dirty[leaf_of_[i]] = 1;
  // As refresh_h(h): children before their parent; a parent is dirty if one of its children is.
  for (auto i = static_cast<std::uint32_t>(nodes_.size()); i-- > 0;) {
    const OctreeNode& node = nodes_[i];
    if (node.leaf) {
      if (!dirty[i]) continue;
      for (std::uint32_t k = node.begin; k < node.end; ++k) h_[k] = h[order_[k]];
    } else {
      for (std::uint32_t c = i + 1; c < node.next && !dirty[i]; c = nodes_[c].next)
        dirty[i] = dirty[c];
      if (!dirty[i]) continue;
    }
    refresh_node_h(i);
  }
}

// The largest h and the sphere box of node `index`: from its particles if a leaf, else from its
// (already refreshed) children.
void Octree::refresh_node_h(std::uint32_t index) {
  OctreeNode& node = nodes_[index];
  double h_max = -std::numeric_limits<double>::infinity();
  NodeSpheres s = NodeSpheres::empty();
  if (node.leaf) {
    for (std::uint32_t k = node.begin; k < node.end; ++k) {
      h_max = std::max(h_max, h_[k]);
      s.add_sphere(pos_[0][k], pos_[1][k], pos_[2][k], h_[k]);
    }
  } else {
    for (std::uint32_t c = index + 1; c < node.next; c = nodes_[c].next) {
      h_max = std::max(h_max, nodes_[c].h_max);
      s.add(spheres_[c]);
    }
  }
  node.h_max = h_max;
  spheres_[index] = s;
}

// Walks with minimum images only if the target box widened by the largest reach of the search
// crosses a periodic face (as search() does for a ball). Such a block then stores each candidate
// at its image nearest the target box centre c, so that its separations need no minimum image,
// whenever the widened box fits in half a side (half + outer < L/2 per axis): a candidate within
// `outer` of a point x of the box has its minimum image from x within half + outer < L/2 of c,
// and only one image of a particle lies that close to c.
template <bool Symmetric>
void Octree::gather_near(std::uint32_t node, double reach, NeighbourBlock& out) const {
  reach = std::max(reach, 0.0);
  if (nodes_.empty()) return out.clear(reach, false);
  const OctreeNode& target = nodes_[node];
  const double margin = 2e-14 * coordinate_scale_;  // as search(): |x| <= coordinate_scale_
  const double outer = Symmetric ? std::max(reach, nodes_[0].h_max) : reach;
  bool crosses = false, images_fit = true;
  for (int a = 0; a < 3; ++a) {
    const double extent = target.box_half[a] + outer + margin;
    crosses |= target.box_centre[a] - extent < 0.0 || target.box_centre[a] + extent > box_.size[a];
    images_fit &= extent + margin < 0.5 * box_.size[a];
  }
  const bool wrap = box_.periodic && crosses;
  out.clear(reach, wrap && !images_fit);
  if (wrap)
    gather_walk<true, Symmetric>(target, reach, margin, images_fit, out);
  else
    gather_walk<false, Symmetric>(target, reach, margin, false, out);
}

// The stackless walk of walk() with the target box for the query point: a node is opened unless
// its box lies at or beyond the limit from the target box (Symmetric: or, though within h_max
// of it, the bounding box of its support spheres misses it: spheres_miss), a particle kept if it
// lies within its limit; with `images` at its image nearest the target box centre. The spheres
// only skip nodes without a particle to keep, so the block is the same as without them. A leaf's
// distances are one vectorised pass (block_detail::box_distances2, scratch out.r2), its appends a
// branch-free one.
template <bool Wrap, bool Symmetric>
void Octree::gather_walk(const OctreeNode& target, double reach, double margin, bool images,
                         NeighbourBlock& out) const {
  const auto limit = [reach](double h) { return Symmetric ? std::max(reach, h) : reach; };
  std::array<double, 3> wrap_at{HUGE_VAL, HUGE_VAL, HUGE_VAL};  // as box_distance2<Wrap>
  if constexpr (Wrap)
    for (int a = 0; a < 3; ++a) wrap_at[a] = 0.5 * box_.size[a];
  const auto image = [&](double x, int a) {
    const double d = x - target.box_centre[a], L = box_.size[a];
    return !images ? x : (d > 0.5 * L ? x - L : (d < -0.5 * L ? x + L : x));
  };
  traverse(
      [&](const OctreeNode& node) {
        const double d2 = box_distance2<Wrap>(node, target.box_centre, target.box_half, margin);
        if (d2 < reach * reach) return false;
        if (!Symmetric || d2 >= node.h_max * node.h_max) return true;
        const auto index = static_cast<std::uint32_t>(&node - nodes_.data());
        return spheres_miss<Wrap>(index, target.box_centre, target.box_half, margin);
      },
      [&](const OctreeNode& node) {
        const std::uint32_t b = node.begin, n = node.end - node.begin;
        if (out.r2.size() < n) out.r2.resize(n);
        double* const dist2 = out.r2.data();
        block_detail::box_distances2(&pos_[0][b], &pos_[1][b], &pos_[2][b], n, target.box_centre,
                                     target.box_half, margin, box_.size, wrap_at, dist2);
        out.make_room(n);
        for (std::uint32_t k = b; k < node.end; ++k) {
          const double lim = limit(h_[k]);
          out.append_if(dist2[k - b] < lim * lim, order_[k], image(pos_[0][k], 0),
                        image(pos_[1][k], 1), image(pos_[2][k], 2), h_[k]);
        }
      });
}

template void Octree::gather_near<false>(std::uint32_t, double, NeighbourBlock&) const;
template void Octree::gather_near<true>(std::uint32_t, double, NeighbourBlock&) const;

}  // namespace psph
