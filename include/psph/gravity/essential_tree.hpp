#pragma once
// What of a rank's gravity tree another rank's targets need (the locally essential tree of
// Salmon & Warren 1994, J. Comput. Phys. 111, 136): the tree walked against that rank's target
// boxes (target_boxes.hpp) instead of a point. A node is tested against every box with bounds
// that hold for each point of it: the distance from the box (minimum image in a periodic cube)
// to the centre of mass for r, the box's largest support, smallest relative threshold and
// geometric flag for the criterion, the box against the node's cube enlarged by 20%, and in
// TreePM's periodic cube the nearest and farthest points of box and cube against r_cut.
//  - skip: the cube lies beyond r_cut of every box: no target's walk would reach it;
//  - accept: every target of every box would accept the node (tree_walk.hpp's must_open fails
//    for each point of each box): it is sent alone, as a pruned node (its multipoles);
//  - open: some target might open it: it is sent with its children (a leaf with its particles).
// The part sent keeps the tree's depth-first layout, so the receiver walks it with the same walk
// and each of its targets decides at every sent node as it would in the whole tree: the result
// is that of walking the sender's tree (tree_import.hpp).
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/target_boxes.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

// The walk's geometry: an open box, or TreePM's periodic cube of side `side` with the cut-off.
struct WalkGeometry {
  bool periodic = false;
  double side = 0.0;
  double cutoff = std::numeric_limits<double>::infinity();
};

// Nodes in depth-first order with begin/end/next into its own particle arrays (tree order).
struct TreePart {
  std::vector<GravityNode> nodes;
  Vec3Field pos;
  std::vector<double> mass, h;
};

// The part of tree that the targets in boxes need (none for no boxes).
TreePart essential_part(const GravityTree& tree, std::span<const TargetBox> boxes,
                        const GravityOptions& options, const WalkGeometry& geometry);

}  // namespace psph::gravity
