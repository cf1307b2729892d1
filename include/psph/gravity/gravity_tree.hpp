#pragma once
// Multipole moments of psph's octree for gravity: per node the mass and centre of mass (taken from
// the octree's build), the traceless quadrupole about that centre and the largest spline support,
// plus copies of the sources in tree order for cache-friendly leaf sums. Computed in one pass
// after Octree::build, so the octree and its neighbour queries are unchanged.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/gravity/multipole.hpp"
#include "psph/tree/octree.hpp"

namespace psph::gravity {

struct GravityNode {
  std::array<double, 3> centre_of_mass;
  double mass;
  Quadrupole quadrupole;
  std::array<double, 3> cell_centre;  // geometric cube of the octree cell ...
  double cell_side;                   // ... and its side length l
  double h_max;                       // largest spline support among the node's particles
  std::uint32_t begin, end, next;     // tree positions and the index after the subtree
  bool leaf;
  double second_moment;  // sum m |d|^2 about the centre of mass (short_range_terms.hpp)
  // An imported node whose subtree another rank did not send (tree_import.hpp): accepted whole,
  // as that rank's test found it acceptable from every point of this rank's target boxes.
  bool pruned;
};

// Leaf size of the octree gravity is built on: leaves are summed particle by particle unless
// accepted whole, so small leaves let the criterion accept more of the tree (bench_gravity).
inline constexpr std::uint32_t gravity_leaf_size = 8;

class GravityTree {
 public:
  // tree must have been built over pos and mass (in this order); h is the spline support of each
  // particle (spline_supports). Throws std::invalid_argument if the lengths differ.
  GravityTree(const Octree& tree, const Vec3Field& pos, std::span<const double> mass,
              std::span<const double> h);
  // A tree given as its nodes (depth-first, begin/end/next as built; a forest of several roots
  // is walked as one tree) and its particles in tree order: the imports of tree_import.hpp.
  // Throws std::invalid_argument if the particle arrays differ in length or a node's range
  // lies beyond them.
  GravityTree(std::vector<GravityNode> nodes, Vec3Field pos, std::vector<double> mass,
              std::vector<double> h);

  std::span<const GravityNode> nodes() const { return nodes_; }
  std::size_t size() const { return order_.size(); }
  // Tree position -> index in the arrays given to the constructor.
  std::span<const std::uint32_t> order() const { return order_; }
  const Vec3Field& positions() const { return pos_; }  // in tree order
  std::span<const double> masses() const { return mass_; }
  std::span<const double> supports() const { return h_; }

 private:
  void leaf_moments(GravityNode& node) const;
  void combine_children(std::uint32_t index);

  std::vector<GravityNode> nodes_;
  std::vector<std::uint32_t> order_;
  Vec3Field pos_;
  std::vector<double> mass_, h_;
};

}  // namespace psph::gravity
