#pragma once
// The short-range half of TreePM in a periodic cube (Springel 2005, MNRAS 364, 1105, sec. 3.2):
// the tree walk of tree_gravity.hpp (same opening criteria) with the minimum image, the
// interaction erfc(r / 2 r_s) / r (short_range_terms.hpp, eq. 21) for particles and for node
// multipoles (monopole, quadrupole and the second moment's trace), nodes whose cube lies beyond
// the cut-off r_cut skipped and particles beyond it left out. A node is also opened where its
// cube reaches beyond r_cut, so that exactly the particles within r_cut count, whatever the
// opening criterion; the potential adds the part beyond r_cut of the mean density, a constant
// (force_split.hpp), so that E_pot does not jump with the criterion and is Ewald's on average.
// Added to the mesh's long-range field
// (pm_mesh.hpp) it is the periodic softened field up to the tree's and the mesh's errors and the
// part of erfc beyond r_cut.
#include <cstdint>
#include <span>

#include "psph/gravity/force_split.hpp"
#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

// The tree must have been built over a periodic cube of side `side` (positions in [0, L)).
// Rows follow targets, as tree_gravity(); remote: the other ranks' sources (tree_gravity.hpp).
// Throws std::invalid_argument unless
// 0 < r_s and r_cut <= L / 2 (one image within reach), or for tree_gravity()'s reasons.
GravityResult short_range_gravity(const GravityTree& tree, const GravityOptions& options,
                                  double side, const ForceSplit& split,
                                  std::span<const double> old_acc_magnitude,
                                  std::span<const std::uint32_t> targets,
                                  const RemoteSources& remote = {});

}  // namespace psph::gravity
