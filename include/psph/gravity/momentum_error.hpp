#pragma once
// Momentum error of one force evaluation, |sum m a| / sum m |a|: zero for pairwise antisymmetric
// forces (direct summation, to roundoff), of the order of the force error for a tree.
#include <array>
#include <cmath>
#include <span>

#include "psph/gravity/tree_gravity.hpp"

namespace psph::gravity {

inline double momentum_error(const GravityResult& r, std::span<const double> mass) {
  std::array<double, 3> total{};
  double scale = 0.0;
  for (std::size_t i = 0; i < mass.size(); ++i) {
    for (int a = 0; a < 3; ++a) total[a] += mass[i] * r.acc[a][i];
    scale += mass[i] * std::hypot(r.acc[0][i], r.acc[1][i], r.acc[2][i]);
  }
  return std::hypot(total[0], total[1], total[2]) / scale;
}

}  // namespace psph::gravity
