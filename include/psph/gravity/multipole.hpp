#pragma once
// Node-particle interaction of the tree: monopole plus traceless quadrupole of the node about its
// centre of mass (the multipole expansion of the Newtonian potential to second order; Hernquist
// 1987, ApJS 64, 715, sec. II.b, whose quadrupole tree codes GADGET follows).
#include <array>
#include <cmath>

namespace psph::gravity {

// Traceless quadrupole Q_ab = sum m (3 x_a x_b - |x|^2 delta_ab) about the centre of mass,
// stored as xx, yy, zz, xy, xz, yz.
using Quadrupole = std::array<double, 6>;

struct MultipoleTerm {
  std::array<double, 3> acc;
  double potential;
};

// Field at y = x - centre_of_mass of a node of mass m and quadrupole q, times G (g):
// phi = -G [M / r + y.Q.y / (2 r^5)],
// a = -G M y / r^3 + G [Q y / r^5 - 5 (y.Q.y) y / (2 r^7)]  (the gradient of phi).
inline MultipoleTerm multipole_field(double g, double m, const Quadrupole& q,
                                     const std::array<double, 3>& y, double r2) {
  const double inv_r2 = 1.0 / r2;
  const double inv_r = std::sqrt(inv_r2);
  const double inv_r3 = inv_r * inv_r2;
  const double inv_r5 = inv_r3 * inv_r2;
  const std::array<double, 3> qy{q[0] * y[0] + q[3] * y[1] + q[4] * y[2],
                                 q[3] * y[0] + q[1] * y[1] + q[5] * y[2],
                                 q[4] * y[0] + q[5] * y[1] + q[2] * y[2]};
  const double yqy = y[0] * qy[0] + y[1] * qy[1] + y[2] * qy[2];
  const double radial = -m * inv_r3 - 2.5 * yqy * inv_r5 * inv_r2;
  MultipoleTerm t{};
  for (int a = 0; a < 3; ++a) t.acc[a] = g * (radial * y[a] + qy[a] * inv_r5);
  t.potential = -g * (m * inv_r + 0.5 * yqy * inv_r5);
  return t;
}

}  // namespace psph::gravity
