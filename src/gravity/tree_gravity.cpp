#include "psph/gravity/tree_gravity.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include "psph/core/index_range.hpp"
#include "psph/gravity/multipole.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "tree_walk.hpp"

namespace psph::gravity {
namespace {

// The open box: plain separations, every node within reach, the Newtonian softened pair and
// multipoles (multipole.hpp).
struct NewtonianInteraction {
  static std::array<double, 3> offset(const std::array<double, 3>& x,
                                      const std::array<double, 3>& s) {
    return {x[0] - s[0], x[1] - s[1], x[2] - s[2]};
  }
  static bool skip(const GravityNode&, const std::array<double, 3>&) { return false; }
  static bool must_open(const GravityNode&, const std::array<double, 3>&) { return false; }
  static PairTerm pair(double gm, double r2, double h) { return softened_pair(gm, r2, h); }
  static MultipoleTerm node(double g, const GravityNode& n, const std::array<double, 3>& y,
                            double r2, bool quadrupole) {
    static const Quadrupole no_quadrupole{};
    return multipole_field(g, n.mass, quadrupole ? n.quadrupole : no_quadrupole, y, r2);
  }
};

}  // namespace

GravityResult tree_gravity(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude) {
  return tree_gravity(tree, options, old_acc_magnitude, first_indices(tree.size()));
}

GravityResult tree_gravity(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude,
                           std::span<const std::uint32_t> targets,
                           const RemoteSources& remote) {
  return walk_detail::walk_targets(tree, options, old_acc_magnitude, targets,
                                   NewtonianInteraction{}, remote.tree);
}

}  // namespace psph::gravity
