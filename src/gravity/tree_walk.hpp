#pragma once
// The gravity walks over a GravityTree, one code path for every interaction law: the open-box
// Newtonian one (tree_gravity.cpp) and the periodic short-range one of TreePM
// (short_range_gravity.cpp). An Interaction provides
//   offset(x, s)          x - s (the minimum image in a periodic box),
//   skip(node, x)         true if no particle of the node can reach x (beyond the cut-off),
//   must_open(node, to_cell)  an extra reason to open a node (to_cell: the offset to its cube's
//                         centre),
//   pair(gm, r2, h)       the softened particle-particle term,
//   node(g, node, y, r2, quadrupole)  the node's multipole term.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "psph/gravity/gravity_tree.hpp"
#include "psph/gravity/multipole.hpp"
#include "psph/gravity/softened_pair.hpp"
#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity::walk_detail {

// What one target needs to decide on a node: its position, support, and the opening threshold.
struct Target {
  std::array<double, 3> x;
  std::uint32_t self;  // tree position, skipped in leaf sums (no_self: not in the tree)
  double h;
  double acc_threshold;  // alpha |a_old| / G (relative criterion) or 0 (geometric)
};

inline constexpr std::uint32_t no_self = 0xffffffffu;

struct Field {
  std::array<double, 3> acc{};
  double potential = 0.0;
  std::uint64_t nodes = 0, particles = 0;
};

// A node must be opened if the target lies in its cube enlarged by 20% (Springel 2005, sec. 3.1),
// or within the spline support of the target or of any of its particles (the expansion assumes
// unsoftened sources), or if the opening criterion rejects it: geometric l^2 > theta^2 r^2
// (Barnes & Hut 1986), relative G M l^2 > alpha |a_old| r^4 (Springel 2005, eq. 18).
template <class Interaction>
bool must_open(const GravityNode& node, const Target& t, double r2, const GravityOptions& o,
               const Interaction& in) {
  const std::array<double, 3> to_cell = in.offset(t.x, node.cell_centre);
  bool inside = true;
  for (int a = 0; a < 3; ++a) inside = inside && std::abs(to_cell[a]) < 0.6 * node.cell_side;
  const double hs = std::max(t.h, node.h_max);
  if (inside || r2 < hs * hs || in.must_open(node, to_cell)) return true;
  const double l2 = node.cell_side * node.cell_side;
  if (t.acc_threshold > 0.0) return node.mass * l2 > t.acc_threshold * r2 * r2;
  return l2 > o.opening_angle * o.opening_angle * r2;
}

template <class Interaction>
void add_leaf(const GravityTree& tree, const GravityNode& node, const Target& t, double g,
              const Interaction& in, Field& f) {
  const Vec3Field& pos = tree.positions();
  const auto mass = tree.masses();
  const auto h = tree.supports();
  for (std::uint32_t k = node.begin; k < node.end; ++k) {
    if (k == t.self) continue;
    const std::array<double, 3> d = in.offset(t.x, {pos[0][k], pos[1][k], pos[2][k]});
    const PairTerm p = in.pair(g * mass[k], d[0] * d[0] + d[1] * d[1] + d[2] * d[2],
                               std::max(t.h, h[k]));
    f.acc[0] -= p.factor * d[0];
    f.acc[1] -= p.factor * d[1];
    f.acc[2] -= p.factor * d[2];
    f.potential += p.potential;
  }
  f.particles += node.end - node.begin - (t.self >= node.begin && t.self < node.end ? 1 : 0);
}

// Stackless walk, adding to f: an accepted node contributes its multipoles and its subtree is
// skipped. A pruned node (an import whose subtree was not sent) is accepted whole.
template <class Interaction>
void walk(const GravityTree& tree, const Target& t, const GravityOptions& o,
          const Interaction& in, Field& f) {
  const auto nodes = tree.nodes();
  for (std::uint32_t i = 0; i < nodes.size();) {
    const GravityNode& node = nodes[i];
    if (in.skip(node, t.x)) {
      i = node.next;
      continue;
    }
    const std::array<double, 3> y = in.offset(t.x, node.centre_of_mass);
    const double r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    if (node.mass > 0.0 && (node.pruned || !must_open(node, t, r2, o, in))) {
      const MultipoleTerm m = in.node(o.g, node, y, r2, o.quadrupole);
      for (int a = 0; a < 3; ++a) f.acc[a] += m.acc[a];
      f.potential += m.potential;
      ++f.nodes;
      i = node.next;
    } else if (!node.leaf) {
      ++i;
    } else {
      add_leaf(tree, node, t, o.g, in, f);
      i = node.next;
    }
  }
}

// The opening threshold of the target i: alpha |a_old| / G with the relative criterion and an
// old acceleration, else 0 (the geometric criterion).
inline double opening_threshold(const GravityOptions& options,
                                std::span<const double> old_acc_magnitude, std::uint32_t i) {
  const bool relative =
      options.criterion == OpeningCriterion::relative && !old_acc_magnitude.empty();
  return relative ? options.err_tol_force_acc * old_acc_magnitude[i] / options.g : 0.0;
}

// Targets as (tree position, result row), in tree order: neighbouring walks share the cache.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> targets_in_tree_order(
    const GravityTree& tree, std::span<const std::uint32_t> targets) {
  const auto order = tree.order();
  std::vector<std::uint32_t> position(order.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) position[order[k]] = k;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> walks(targets.size());
  for (std::uint32_t row = 0; row < targets.size(); ++row) {
    if (targets[row] >= order.size())
      throw std::invalid_argument("tree_gravity: target index beyond the tree's particles");
    walks[row] = {position[targets[row]], row};
  }
  std::sort(walks.begin(), walks.end());
  return walks;
}

// Every target's walk (OpenMP over targets) of the tree and then of the imports (if any: the
// other ranks' sources, none of them a target), rows following targets; the contract of
// tree_gravity() (tree_gravity.hpp) for the interaction `in`.
template <class Interaction>
GravityResult walk_targets(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude,
                           std::span<const std::uint32_t> targets, const Interaction& in,
                           const GravityTree* imports = nullptr) {
  if (!old_acc_magnitude.empty() && old_acc_magnitude.size() != tree.size())
    throw std::invalid_argument("tree_gravity: old accelerations differ in length from the tree");
  const auto walks = targets_in_tree_order(tree, targets);
  const Vec3Field& pos = tree.positions();
  GravityResult out;
  for (auto& a : out.acc) a.assign(targets.size(), 0.0);
  out.potential.assign(targets.size(), 0.0);
  std::uint64_t node_count = 0, particle_count = 0;
  const auto num = static_cast<std::int64_t>(walks.size());
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : node_count, particle_count)
  for (std::int64_t w = 0; w < num; ++w) {
    const auto [k, row] = walks[w];
    const double threshold = opening_threshold(options, old_acc_magnitude, targets[row]);
    Target t{{pos[0][k], pos[1][k], pos[2][k]}, k, tree.supports()[k], threshold};
    Field f;
    walk(tree, t, options, in, f);
    if (imports) {
      t.self = no_self;
      walk(*imports, t, options, in, f);
    }
    for (int a = 0; a < 3; ++a) out.acc[a][row] = f.acc[a];
    out.potential[row] = f.potential;
    node_count += f.nodes;
    particle_count += f.particles;
  }
  out.node_interactions = node_count;
  out.particle_interactions = particle_count;
  return out;
}

}  // namespace psph::gravity::walk_detail
