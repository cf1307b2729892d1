#include "psph/gravity/short_range_gravity.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "psph/core/box.hpp"
#include "psph/core/constants.hpp"
#include "psph/gravity/force_split.hpp"
#include "psph/gravity/short_range_table.hpp"
#include "psph/gravity/short_range_terms.hpp"
#include "tree_walk.hpp"

namespace psph::gravity {
namespace {

// The periodic cube: minimum-image separations, the erfc kernel, the cut-off.
struct PeriodicShortRange {
  double side, alpha, cutoff;
  ShortRangeTable factors{alpha * cutoff};  // what the walk meets: u <= alpha r_cut

  double wrap(double d) const { return minimum_image(d, side); }
  std::array<double, 3> offset(const std::array<double, 3>& x,
                               const std::array<double, 3>& s) const {
    return {wrap(x[0] - s[0]), wrap(x[1] - s[1]), wrap(x[2] - s[2])};
  }
  // The node's cube lies beyond r_cut of x (nearest image).
  bool skip(const GravityNode& node, const std::array<double, 3>& x) const {
    const std::array<double, 3> c = offset(x, node.cell_centre);
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double gap = std::max(0.0, std::abs(c[a]) - 0.5 * node.cell_side);
      d2 += gap * gap;
    }
    return d2 >= cutoff * cutoff;
  }
  // Part of the cube lies beyond r_cut: its particles are summed one by one, so that exactly
  // those within r_cut count whatever the opening criterion (and, r_cut <= L / 2, every point of
  // an accepted cube is nearest in this image).
  bool must_open(const GravityNode& node, const std::array<double, 3>& to_cell) const {
    double far2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double far = std::abs(to_cell[a]) + 0.5 * node.cell_side;
      far2 += far * far;
    }
    return far2 > cutoff * cutoff;
  }
  PairTerm pair(double gm, double r2, double h) const {
    if (r2 >= cutoff * cutoff) return {0.0, 0.0};
    return short_range_pair(gm, r2, h, alpha, factors);
  }
  MultipoleTerm node(double g, const GravityNode& n, const std::array<double, 3>& y, double r2,
                     bool quadrupole) const {
    static const Quadrupole no_quadrupole{};
    return short_range_multipole(g, n.mass, quadrupole ? n.quadrupole : no_quadrupole,
                                 quadrupole ? n.second_moment : 0.0, y, r2, alpha, factors);
  }
};

}  // namespace

GravityResult short_range_gravity(const GravityTree& tree, const GravityOptions& options,
                                  double side, const ForceSplit& split,
                                  std::span<const double> old_acc_magnitude,
                                  std::span<const std::uint32_t> targets,
                                  const RemoteSources& remote) {
  if (!(split.split_scale > 0.0) || !(split.cutoff <= 0.5 * side))
    throw std::invalid_argument(
        "short_range_gravity: the split scale must be positive and the cut-off at most half the "
        "box");
  const PeriodicShortRange in{side, 0.5 / split.split_scale, split.cutoff};
  GravityResult r =
      walk_detail::walk_targets(tree, options, old_acc_magnitude, targets, in, remote.tree);
  // The part beyond r_cut at the mean density (force_split.hpp), the same for every particle.
  const double mass = remote.tree ? remote.mass
                      : tree.nodes().empty() ? 0.0
                                             : tree.nodes()[0].mass;
  const double rho = mass / (side * side * side);
  const double beyond = -4.0 * constants::pi * options.g * rho *
                        erfc_tail_moment(in.alpha * split.cutoff) / (in.alpha * in.alpha);
  for (double& phi : r.potential) phi += beyond;
  return r;
}

}  // namespace psph::gravity
