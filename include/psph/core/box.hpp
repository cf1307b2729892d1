#pragma once
#include <array>
#include <cmath>

namespace psph {

// The simulation volume [0, L_x) x [0, L_y) x [0, L_z). Periodic or open; side lengths may differ.
// Minimum-image separation of d along a periodic side L (|d| < 1.5 L).
inline double minimum_image(double d, double L) {
  if (d > 0.5 * L) return d - L;
  if (d < -0.5 * L) return d + L;
  return d;
}

// For an open box, size is the extent used only to build the tree (the particles' bounding box).
struct Box {
  std::array<double, 3> size{1.0, 1.0, 1.0};
  bool periodic = false;

  // Minimum-image separation along one axis (identity for an open box).
  double wrap(double dx, int axis) const {
    return periodic ? minimum_image(dx, size[axis]) : dx;
  }
  // Map a coordinate into [0, L) (identity for an open box).
  double into_box(double x, int axis) const {
    if (!periodic) return x;
    const double L = size[axis];
    // Within one side of the box (every drift) one subtraction is exact and equals fmod's result;
    // fmod (exact too) only for positions further out.
    if (!(x > -L && x < 2.0 * L)) x = std::fmod(x, L);
    return x < 0.0 ? x + L : (x >= L ? x - L : x);
  }
};

}  // namespace psph
