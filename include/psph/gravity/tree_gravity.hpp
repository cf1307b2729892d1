#pragma once
// Tree gravity for open boxes: acceleration and potential of every particle from a GravityTree,
// nodes accepted by the Barnes & Hut (1986) geometric criterion or the relative criterion of
// GADGET-2 (Springel 2005, MNRAS 364, 1105, eq. 18), evaluated to monopole or quadrupole order.
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/opening_criterion.hpp"

namespace psph::gravity {

struct GravityOptions {
  double g = 1.0;  // gravitational constant in internal units (gravitational_constant)
  // relative: ErrTolForceAcc with the old accelerations; without them (the first force
  // computation) the geometric criterion with opening_angle is used, as GADGET-2 does.
  OpeningCriterion criterion = OpeningCriterion::relative;
  double opening_angle = 0.5;        // theta of l / r > theta
  double err_tol_force_acc = 0.005;  // alpha of G M l^2 / r^4 > alpha |a_old|
  bool quadrupole = true;
};

struct GravityResult {
  Vec3Field acc;                 // rows follow the targets (all: the tree's constructor order)
  std::vector<double> potential; // without the particle's self-energy
  std::uint64_t node_interactions = 0;
  std::uint64_t particle_interactions = 0;
};

// What the other ranks' particles contribute (runs on several ranks, tree_import.hpp): the parts
// of their trees this rank's targets need, walked after the local tree by the same walk, and the
// mass of every rank together (the mean density of TreePM's potential). No tree: one rank.
struct RemoteSources {
  const GravityTree* tree = nullptr;
  double mass = 0.0;
};

// old_acc_magnitude: |a| of every particle from the last force computation (constructor order), or
// empty; a particle whose entry is 0 (no earlier force) is walked with the geometric criterion.
// Throws std::invalid_argument if it is non-empty and of another length than the tree.
// Every particle of the tree is a target.
GravityResult tree_gravity(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude);
// The same for the particles `targets` only (indices in constructor order; the sources are
// still every particle, and those of remote): rows follow targets. Throws std::invalid_argument
// for an index out of range.
GravityResult tree_gravity(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude,
                           std::span<const std::uint32_t> targets,
                           const RemoteSources& remote = {});

}  // namespace psph::gravity
