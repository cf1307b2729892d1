#pragma once
// What building and refitting the octree compute per node (octree.cpp, octree_refit.cpp): the
// bounding box, largest h and mass moments of a subtree, and the build's sorted keys and masses.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include "psph/tree/octree.hpp"

namespace psph {

struct Octree::Summary {
  std::array<double, 3> lo{}, hi{};  // bounding box of the particles
  double h_max = 0.0;
  NodeSpheres spheres{};  // bounding box of the particles' support spheres
  double mass = 0.0;
  std::array<double, 3> mass_moment{};  // sum of m x

  static Summary empty() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {{inf, inf, inf}, {-inf, -inf, -inf}, -inf, NodeSpheres::empty(), 0.0, {0.0, 0.0, 0.0}};
  }
  void add(const Summary& o) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], o.lo[a]);
      hi[a] = std::max(hi[a], o.hi[a]);
      mass_moment[a] += o.mass_moment[a];
    }
    h_max = std::max(h_max, o.h_max);
    spheres.add(o.spheres);
    mass += o.mass;
  }
};

struct Octree::BuildInput {
  std::span<const std::uint64_t> keys;  // Morton keys in tree order (empty when refitting)
  std::span<const double> mass;         // masses in build() order
};

}  // namespace psph
