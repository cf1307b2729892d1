#include "psph/gravity/target_boxes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tree_walk.hpp"

namespace psph::gravity {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TargetBox empty_box() { return {{inf, inf, inf}, {-inf, -inf, -inf}, 0.0, inf, false}; }

bool holds_any(const TargetBox& b) { return b.lo[0] <= b.hi[0]; }

// Widens b by a target at x of support h and opening threshold t (0: geometric).
void add_target(TargetBox& b, const std::array<double, 3>& x, double h, double t) {
  for (int a = 0; a < 3; ++a) b.lo[a] = std::min(b.lo[a], x[a]), b.hi[a] = std::max(b.hi[a], x[a]);
  b.h_max = std::max(b.h_max, h);
  if (t > 0.0)
    b.threshold = std::min(b.threshold, t);
  else
    b.geometric = true;
}

}  // namespace

std::vector<TargetBox> target_boxes(const GravityTree& tree, const GravityOptions& options,
                                    std::span<const double> old_acc_magnitude,
                                    std::span<const std::uint32_t> targets) {
  // The opening threshold of each tree position, NaN where there is no target.
  const auto order = tree.order();
  std::vector<std::uint32_t> position(order.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) position[order[k]] = k;
  std::vector<double> threshold(order.size(), std::numeric_limits<double>::quiet_NaN());
  for (const std::uint32_t i : targets)
    threshold[position[i]] = walk_detail::opening_threshold(options, old_acc_magnitude, i);
  const auto cap = std::max<std::size_t>(gravity_leaf_size, tree.size() / 64);
  const auto nodes = tree.nodes();
  const Vec3Field& pos = tree.positions();
  std::vector<TargetBox> boxes;
  for (std::uint32_t i = 0; i < nodes.size();) {
    const GravityNode& node = nodes[i];
    if (!node.leaf && node.end - node.begin > cap) {
      ++i;
      continue;
    }
    TargetBox b = empty_box();
    for (std::uint32_t k = node.begin; k < node.end; ++k)
      if (!std::isnan(threshold[k]))
        add_target(b, {pos[0][k], pos[1][k], pos[2][k]}, tree.supports()[k], threshold[k]);
    if (holds_any(b)) boxes.push_back(b);
    i = node.next;
  }
  return boxes;
}

TargetBox enclosing_box(std::span<const TargetBox> boxes) {
  TargetBox e = empty_box();
  for (const TargetBox& b : boxes) {
    for (int a = 0; a < 3; ++a) e.lo[a] = std::min(e.lo[a], b.lo[a]), e.hi[a] = std::max(e.hi[a], b.hi[a]);
    e.h_max = std::max(e.h_max, b.h_max);
    e.threshold = std::min(e.threshold, b.threshold);
    e.geometric = e.geometric || b.geometric;
  }
  return e;
}

}  // namespace psph::gravity
