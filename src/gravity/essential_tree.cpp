#include "psph/gravity/essential_tree.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "psph/core/box.hpp"

namespace psph::gravity {
namespace {

enum class Decision { skip, accept, open };

// The tests of tree_walk.hpp's walk, made to hold for every point of a target box.
class BoxTest {
 public:
  BoxTest(const GravityOptions& o, const WalkGeometry& g) : o_(o), g_(g) {}

  Decision decide(const GravityNode& n, const TargetBox& b) const {
    std::array<double, 3> centre{}, half{};
    for (int a = 0; a < 3; ++a) centre[a] = 0.5 * (b.lo[a] + b.hi[a]), half[a] = 0.5 * (b.hi[a] - b.lo[a]);
    const double l = n.cell_side;
    double gap2 = 0.0, far2 = 0.0, r2 = 0.0;
    bool overlaps = true;  // the box meets the cube enlarged by 20%
    for (int a = 0; a < 3; ++a) {
      const double to_cell = std::abs(wrap(centre[a] - n.cell_centre[a]));
      const double gap = std::max(0.0, to_cell - half[a] - 0.5 * l);
      const double far = to_cell + half[a] + 0.5 * l;
      const double r = std::max(0.0, std::abs(wrap(centre[a] - n.centre_of_mass[a])) - half[a]);
      gap2 += gap * gap, far2 += far * far, r2 += r * r;
      overlaps = overlaps && to_cell - half[a] < 0.6 * l;
    }
    const double rc2 = g_.cutoff * g_.cutoff;
    if (g_.periodic && gap2 >= rc2) return Decision::skip;
    const double hs = std::max(b.h_max, n.h_max);
    if (overlaps || (g_.periodic && far2 > rc2) || r2 < hs * hs) return Decision::open;
    const double l2 = l * l;
    if (b.geometric && l2 > o_.opening_angle * o_.opening_angle * r2) return Decision::open;
    if (b.threshold < std::numeric_limits<double>::infinity() &&
        n.mass * l2 > b.threshold * r2 * r2)
      return Decision::open;
    return Decision::accept;
  }

 private:
  double wrap(double d) const { return g_.periodic ? minimum_image(d, g_.side) : d; }
  GravityOptions o_;
  WalkGeometry g_;
};

class PartBuilder {
 public:
  PartBuilder(const GravityTree& tree, std::span<const TargetBox> boxes, const BoxTest& test)
      : tree_(tree), boxes_(boxes), bounds_(enclosing_box(boxes)), test_(test) {}

  // Appends node i (and what of its subtree is needed) to out.
  void add(std::uint32_t i, TreePart& out) const {
    const GravityNode& node = tree_.nodes()[i];
    const Decision d = decide(node);
    if (d == Decision::skip) return;
    const std::size_t index = out.nodes.size();
    const auto begin = static_cast<std::uint32_t>(out.mass.size());
    out.nodes.push_back(node);
    if (d == Decision::accept) {
      out.nodes[index].pruned = true;
    } else if (node.leaf) {
      for (std::uint32_t k = node.begin; k < node.end; ++k) add_particle(k, out);
    } else {
      for (std::uint32_t c = i + 1; c < node.next; c = tree_.nodes()[c].next) add(c, out);
    }
    GravityNode& sent = out.nodes[index];
    sent.begin = begin;
    sent.end = static_cast<std::uint32_t>(out.mass.size());
    sent.next = static_cast<std::uint32_t>(out.nodes.size());
  }

 private:
  // The bounds' decision holds for every box (each test is monotone in the box); else the boxes'
  // own: open if one opens it, skip if every box skips it.
  Decision decide(const GravityNode& node) const {
    if (!(node.mass > 0.0)) return Decision::skip;  // nothing to attract with
    const Decision whole = test_.decide(node, bounds_);
    if (whole != Decision::open) return whole;
    bool reached = false;
    for (const TargetBox& b : boxes_) {
      const Decision d = test_.decide(node, b);
      if (d == Decision::open) return d;
      reached = reached || d == Decision::accept;
    }
    return reached ? Decision::accept : Decision::skip;
  }
  void add_particle(std::uint32_t k, TreePart& out) const {
    for (int a = 0; a < 3; ++a) out.pos[a].push_back(tree_.positions()[a][k]);
    out.mass.push_back(tree_.masses()[k]);
    out.h.push_back(tree_.supports()[k]);
  }

  const GravityTree& tree_;
  std::span<const TargetBox> boxes_;
  TargetBox bounds_;
  const BoxTest& test_;
};

}  // namespace

TreePart essential_part(const GravityTree& tree, std::span<const TargetBox> boxes,
                        const GravityOptions& options, const WalkGeometry& geometry) {
  TreePart out;
  if (boxes.empty() || tree.nodes().empty()) return out;
  const BoxTest test(options, geometry);
  PartBuilder(tree, boxes, test).add(0, out);
  return out;
}

}  // namespace psph::gravity
