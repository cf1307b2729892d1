#pragma once
// Where a rank's targets of a force computation are, as the other ranks see them when they choose
// what of their trees to send (tree_import.hpp): the bounding boxes of the active targets in the
// coarse nodes of the rank's gravity tree (at most 1/64 of its particles each, so about 64-512
// boxes that follow the particles), each with what the walks of its targets accept: their largest
// spline support, the smallest opening threshold of those walked with the relative criterion and
// whether some target is walked with the geometric one.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

struct TargetBox {
  std::array<double, 3> lo, hi;
  double h_max;      // largest spline support of its targets
  double threshold;  // smallest alpha |a_old| / G of its relative-criterion targets (inf: none)
  bool geometric;    // some target has no old |a| (or the criterion is geometric)
};

// The boxes of `targets` (indices in the tree's constructor order, as tree_gravity()); none for
// no targets. old_acc_magnitude as for tree_gravity().
std::vector<TargetBox> target_boxes(const GravityTree& tree, const GravityOptions& options,
                                    std::span<const double> old_acc_magnitude,
                                    std::span<const std::uint32_t> targets);

// One box around all of boxes: the smallest holding them, the largest support, the smallest
// threshold, geometric if any is (what is accepted from it is accepted from each of them).
TargetBox enclosing_box(std::span<const TargetBox> boxes);

}  // namespace psph::gravity
