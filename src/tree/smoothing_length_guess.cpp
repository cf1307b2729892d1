#include "psph/tree/smoothing_length_guess.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "psph/core/constants.hpp"

namespace psph {

namespace {

// Radius enclosing k particles around x: doubles the trial volume until at least k particles lie
// within it (so at most about 2k are sorted), then takes the midpoint of the k-th and (k+1)-th
// distances (or the trial radius).
double enclosing_radius(const Octree& tree, const std::array<double, 3>& x, std::size_t k,
                        double radius, std::vector<double>& r2) {
  for (;; radius *= std::cbrt(2.0)) {
    r2.clear();
    tree.for_each_within(x, radius, [&r2](std::uint32_t, const Vec3&, double d2) {
      r2.push_back(d2);
    });
    if (r2.size() >= k) break;
  }
  std::nth_element(r2.begin(), r2.begin() + (k - 1), r2.end());
  const double d_k = std::sqrt(r2[k - 1]);
  const double d_next =
      r2.size() > k ? std::sqrt(*std::min_element(r2.begin() + k, r2.end())) : radius;
  return 0.5 * (d_k + d_next);
}

// Radius of the sphere expected to hold k particles at the mean density of a leaf's cell,
// enlarged by 10% (33% in volume) so that the first query usually finds k.
double leaf_radius(const OctreeNode& node, const OctreeCell& cell, std::size_t k) {
  const double side = 2.0 * cell.half_width;
  const double density = (node.end - node.begin) / (side * side * side);
  // (4 pi / 3) h^3 n = N_ngb, the neighbour-number constraint of Hopkins 2012 eq. 3.
  return 1.1 * std::cbrt(3.0 * k / (4.0 * constants::pi * density));
}

}  // namespace

std::vector<double> guess_smoothing_lengths(const Octree& tree, const Vec3Field& pos,
                                            double num_ngb) {
  std::vector<double> h(tree.size());
  if (h.empty()) return h;
  const auto k = static_cast<std::size_t>(
      std::clamp<long>(std::lround(num_ngb), 1, static_cast<long>(tree.size())));
  const auto nodes = tree.nodes();
  const auto cells = tree.cells();
  const auto order = tree.order();
#pragma omp parallel
  {
    std::vector<double> r2;
#pragma omp for schedule(dynamic, 16)
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      if (!nodes[i].leaf) continue;
      const double radius = leaf_radius(nodes[i], cells[i], k);
      for (std::uint32_t t = nodes[i].begin; t < nodes[i].end; ++t) {
        const std::uint32_t j = order[t];
        h[j] = enclosing_radius(tree, {pos[0][j], pos[1][j], pos[2][j]}, k, radius, r2);
      }
    }
  }
  return h;
}

}  // namespace psph
