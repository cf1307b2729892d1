#pragma once
// The gravity tree walk across MPI ranks (docs/gravity.md, "On several ranks"): each rank
// all-gathers the target boxes of every rank (target_boxes.hpp), sends each other rank the part
// of its own tree that rank's targets need (essential_tree.hpp: nodes accepted for every point of
// its boxes as pruned nodes, opened leaves with their particles), and receives theirs, put
// together into one tree (a forest, one root per sender) that its targets walk after their own
// (tree_gravity.hpp's RemoteSources). Every source particle of another rank then counts for
// each target exactly once, through the one sent node on its path that the target accepts, or
// as a particle, or not at all where TreePM's cut-off leaves it out for every target.
#include <cstdint>
#include <span>

#include "psph/gravity/essential_tree.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/target_boxes.hpp"
#include "psph/gravity/tree_gravity.hpp"
#include "psph/ranks/ranks.hpp"

namespace psph::gravity {

struct TreeImport {
  GravityTree tree;  // what the other ranks sent, in one tree
  std::uint64_t nodes = 0, pruned = 0, particles = 0;  // received: all nodes, pruned, particles
  std::uint64_t bytes = 0;                             // received
};

// Collective: sends to every other rank the part of `tree` its boxes need, given this rank's own
// boxes `mine`, and returns what this rank received.
TreeImport import_tree(const Ranks& ranks, const GravityTree& tree,
                       std::span<const TargetBox> mine, const GravityOptions& options,
                       const WalkGeometry& geometry);

}  // namespace psph::gravity
