#include "psph/gravity/tree_gravity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "psph/core/vec3.hpp"
#include "psph/gravity/multipole.hpp"
#include "psph/gravity/softened_pair.hpp"

namespace psph::gravity {
namespace {

// What one target needs to decide on a node: its position, support, and the opening threshold.
struct Target {
  std::array<double, 3> x;
  std::uint32_t self;  // tree position, skipped in leaf sums
  double h;
  double acc_threshold;  // alpha |a_old| / G (relative criterion) or 0 (geometric)
};

struct Field {
  std::array<double, 3> acc{};
  double potential = 0.0;
  std::uint64_t nodes = 0, particles = 0;
};

// A node must be opened if the target lies in its cube enlarged by 20% (Springel 2005, sec. 3.1),
// or within the spline support of the target or of any of its particles (the expansion assumes
// unsoftened sources), or if the opening criterion rejects it: geometric l^2 > theta^2 r^2
// (Barnes & Hut 1986), relative G M l^2 > alpha |a_old| r^4 (Springel 2005, eq. 18).
bool must_open(const GravityNode& node, const Target& t, double r2, const GravityOptions& o) {
  bool inside = true;
  for (int a = 0; a < 3; ++a)
    inside = inside && std::abs(t.x[a] - node.cell_centre[a]) < 0.6 * node.cell_side;
  const double hs = std::max(t.h, node.h_max);
  if (inside || r2 < hs * hs) return true;
  const double l2 = node.cell_side * node.cell_side;
  if (t.acc_threshold > 0.0) return node.mass * l2 > t.acc_threshold * r2 * r2;
  return l2 > o.opening_angle * o.opening_angle * r2;
}

void add_leaf(const GravityTree& tree, const GravityNode& node, const Target& t, double g,
              Field& f) {
  const Vec3Field& pos = tree.positions();
  const auto mass = tree.masses();
  const auto h = tree.supports();
  for (std::uint32_t k = node.begin; k < node.end; ++k) {
    if (k == t.self) continue;
    const Vec3 d{t.x[0] - pos[0][k], t.x[1] - pos[1][k], t.x[2] - pos[2][k]};
    const PairTerm p = softened_pair(g * mass[k], dot(d, d), std::max(t.h, h[k]));
    f.acc[0] -= p.factor * d.x;
    f.acc[1] -= p.factor * d.y;
    f.acc[2] -= p.factor * d.z;
    f.potential += p.potential;
  }
  f.particles += node.end - node.begin - (t.self >= node.begin && t.self < node.end ? 1 : 0);
}

// Stackless walk: an accepted node contributes its multipoles and its subtree is skipped.
Field walk(const GravityTree& tree, const Target& t, const GravityOptions& o) {
  static const Quadrupole no_quadrupole{};
  const auto nodes = tree.nodes();
  Field f;
  for (std::uint32_t i = 0; i < nodes.size();) {
    const GravityNode& node = nodes[i];
    const std::array<double, 3> y{t.x[0] - node.centre_of_mass[0],
                                  t.x[1] - node.centre_of_mass[1],
                                  t.x[2] - node.centre_of_mass[2]};
    const double r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
    if (node.mass > 0.0 && !must_open(node, t, r2, o)) {
      const MultipoleTerm m = multipole_field(
          o.g, node.mass, o.quadrupole ? node.quadrupole : no_quadrupole, y, r2);
      for (int a = 0; a < 3; ++a) f.acc[a] += m.acc[a];
      f.potential += m.potential;
      ++f.nodes;
      i = node.next;
    } else if (!node.leaf) {
      ++i;
    } else {
      add_leaf(tree, node, t, o.g, f);
      i = node.next;
    }
  }
  return f;
}

// Targets as (tree position, result row), in tree order: neighbouring walks share the cache.
std::vector<std::pair<std::uint32_t, std::uint32_t>> targets_in_tree_order(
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

}  // namespace

GravityResult tree_gravity(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude) {
  std::vector<std::uint32_t> all(tree.size());
  std::iota(all.begin(), all.end(), 0u);
  return tree_gravity(tree, options, old_acc_magnitude, all);
}

GravityResult tree_gravity(const GravityTree& tree, const GravityOptions& options,
                           std::span<const double> old_acc_magnitude,
                           std::span<const std::uint32_t> targets) {
  if (!old_acc_magnitude.empty() && old_acc_magnitude.size() != tree.size())
    throw std::invalid_argument("tree_gravity: old accelerations differ in length from the tree");
  const bool relative =
      options.criterion == OpeningCriterion::relative && !old_acc_magnitude.empty();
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
    const double threshold =
        relative ? options.err_tol_force_acc * old_acc_magnitude[targets[row]] / options.g : 0.0;
    const Target t{{pos[0][k], pos[1][k], pos[2][k]}, k, tree.supports()[k], threshold};
    const Field f = walk(tree, t, options);
    for (int a = 0; a < 3; ++a) out.acc[a][row] = f.acc[a];
    out.potential[row] = f.potential;
    node_count += f.nodes;
    particle_count += f.particles;
  }
  out.node_interactions = node_count;
  out.particle_interactions = particle_count;
  return out;
}

}  // namespace psph::gravity
