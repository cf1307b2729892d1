#include "psph/gravity/gravity_tree.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace psph::gravity {
namespace {

// Adds m (3 d d^T - |d|^2 I) to q: a point mass m at offset d (the parallel-axis shift of a
// traceless quadrupole).
void add_point_quadrupole(Quadrupole& q, double m, const std::array<double, 3>& d) {
  const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  q[0] += m * (3.0 * d[0] * d[0] - d2);
  q[1] += m * (3.0 * d[1] * d[1] - d2);
  q[2] += m * (3.0 * d[2] * d[2] - d2);
  q[3] += m * 3.0 * d[0] * d[1];
  q[4] += m * 3.0 * d[0] * d[2];
  q[5] += m * 3.0 * d[1] * d[2];
}

}  // namespace

GravityTree::GravityTree(const Octree& tree, const Vec3Field& pos, std::span<const double> mass,
                         std::span<const double> h) {
  const std::size_t n = tree.size();
  if (pos[0].size() != n || pos[1].size() != n || pos[2].size() != n || mass.size() != n ||
      h.size() != n)
    throw std::invalid_argument("GravityTree: position, mass and h arrays differ from the tree");
  order_.assign(tree.order().begin(), tree.order().end());
  for (auto& p : pos_) p.resize(n);
  mass_.resize(n);
  h_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) pos_[a][k] = pos[a][order_[k]];
    mass_[k] = mass[order_[k]];
    h_[k] = h[order_[k]];
  }
  const auto src = tree.nodes();
  const auto cells = tree.cells();
  nodes_.resize(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) {
    const OctreeCell& c = cells[i];
    nodes_[i] = {c.centre_of_mass, c.mass, {},  c.centre, 2.0 * c.half_width, 0.0,
                 src[i].begin,     src[i].end, src[i].next, src[i].leaf, 0.0, false};
  }
  // Children follow their parent in depth-first order: a reverse sweep finishes them first.
  for (auto i = static_cast<std::uint32_t>(nodes_.size()); i-- > 0;) {
    if (nodes_[i].leaf)
      leaf_moments(nodes_[i]);
    else
      combine_children(i);
  }
}

GravityTree::GravityTree(std::vector<GravityNode> nodes, Vec3Field pos, std::vector<double> mass,
                         std::vector<double> h)
    : nodes_(std::move(nodes)), pos_(std::move(pos)), mass_(std::move(mass)), h_(std::move(h)) {
  const std::size_t n = mass_.size();
  if (pos_[0].size() != n || pos_[1].size() != n || pos_[2].size() != n || h_.size() != n)
    throw std::invalid_argument("GravityTree: position, mass and h arrays differ in length");
  for (const GravityNode& node : nodes_)
    if (node.begin > node.end || node.end > n || node.next > nodes_.size())
      throw std::invalid_argument("GravityTree: a node's particles lie beyond the arrays");
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
}

void GravityTree::leaf_moments(GravityNode& node) const {
  for (std::uint32_t k = node.begin; k < node.end; ++k) {
    const std::array<double, 3> d{pos_[0][k] - node.centre_of_mass[0],
                                  pos_[1][k] - node.centre_of_mass[1],
                                  pos_[2][k] - node.centre_of_mass[2]};
    add_point_quadrupole(node.quadrupole, mass_[k], d);
    node.second_moment += mass_[k] * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    node.h_max = std::max(node.h_max, h_[k]);
  }
}

void GravityTree::combine_children(std::uint32_t index) {
  GravityNode& node = nodes_[index];
  for (std::uint32_t c = index + 1; c < node.next; c = nodes_[c].next) {
    const GravityNode& child = nodes_[c];
    for (int j = 0; j < 6; ++j) node.quadrupole[j] += child.quadrupole[j];
    const std::array<double, 3> d{child.centre_of_mass[0] - node.centre_of_mass[0],
                                  child.centre_of_mass[1] - node.centre_of_mass[1],
                                  child.centre_of_mass[2] - node.centre_of_mass[2]};
    add_point_quadrupole(node.quadrupole, child.mass, d);
    node.second_moment +=
        child.second_moment + child.mass * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    node.h_max = std::max(node.h_max, child.h_max);
  }
}

}  // namespace psph::gravity
