#pragma once
// TreePM gravity in a periodic cube (Springel 2005, MNRAS 364, 1105, sec. 3.2): the mesh's
// long-range field (pm_mesh.hpp) plus the tree's short-range one (short_range_gravity.hpp), with
// the settings of tree_pm_settings.hpp (docs/gravity.md).
#include <cstdint>
#include <span>

#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/pm_mesh.hpp"
#include "psph/gravity/short_range_gravity.hpp"
#include "psph/gravity/tree_gravity.hpp"
#include "psph/gravity/tree_pm_settings.hpp"

namespace psph::gravity {

inline PmSettings pm_settings(const TreePmSettings& s, double side) {
  return {s.grid, side, force_split(s, side).split_scale, s.assignment, s.interlace};
}

// The targets' whole TreePM field, mesh and walk summed (the benches' and tests' field; the run
// keeps the two apart, kicking the mesh's on the PM step: self_gravity.hpp). The tree is over
// this rank's pos, mass and supports in that order (GravityTree), remote the other ranks'
// sources (none on one rank); the mesh, over the same box, spans the ranks (collective). Rows
// follow targets.
GravityResult tree_pm_gravity(PmMesh& mesh, const GravityTree& tree,
                              const GravityOptions& options, double side,
                              const ForceSplit& split, const Vec3Field& pos,
                              std::span<const double> mass,
                              std::span<const double> old_acc_magnitude,
                              std::span<const std::uint32_t> targets,
                              const RemoteSources& remote = {});

}  // namespace psph::gravity
