#pragma once
// Octree nodes, stored in depth-first (pre-)order with the root at index 0. A node's children
// follow it directly; `next` skips its whole subtree, which makes walks stackless.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>

namespace psph {

// What a neighbour walk reads: kept small and separate from the moments for cache efficiency.
struct OctreeNode {
  std::array<double, 3> box_centre;  // tight bounding box of the node's particles: centre ...
  std::array<double, 3> box_half;    // ... and half extent per axis
  double h_max;                      // largest support radius h among the node's particles
  std::uint32_t begin, end;          // the node's particles are tree positions [begin, end)
  std::uint32_t next;                // index of the first node after this subtree
  bool leaf;
};

// The bounding box of a node's support spheres, x_k +- h_k per axis over its particles k. A
// symmetric search may skip a node whose h_max reaches the target when this box misses it (in a
// steep density gradient the largest h of a node belongs to its far side).
struct NodeSpheres {
  std::array<double, 3> lo, hi;

  static NodeSpheres empty() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {{inf, inf, inf}, {-inf, -inf, -inf}};
  }
  void add_sphere(double x, double y, double z, double h) {
    const std::array<double, 3> c{x, y, z};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], c[a] - h), hi[a] = std::max(hi[a], c[a] + h);
  }
  void add(const NodeSpheres& o) {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], o.lo[a]), hi[a] = std::max(hi[a], o.hi[a]);
  }
};

// Geometry of the cubic cell and mass moments (for Barnes-Hut gravity), same index as the node.
struct OctreeCell {
  std::array<double, 3> centre;
  double half_width;
  double mass;
  std::array<double, 3> centre_of_mass;
};

}  // namespace psph
