#pragma once
// The neighbour candidates of a whole leaf, gathered by one tree walk (Octree::gather_near) and
// scanned by each of the leaf's particles: positions, h and particle index in contiguous arrays
// (structure of arrays, tree order), so a particle's scan is a plain loop the compiler vectorises.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "psph/core/box.hpp"

namespace psph {

struct NeighbourBlock {
  double reach = 0.0;  // complete for every point of the leaf's box and search radius <= reach
  bool wrap = false;   // separations need the minimum image (the reach crosses a periodic face)
  std::vector<std::uint32_t> index;  // particle index (as the query callbacks report it)
  std::vector<double> x, y, z, h;
  mutable std::vector<double> r2;  // scratch of the scans (a block is private to one thread)

  std::size_t size() const { return index.size(); }
  void clear(double new_reach, bool new_wrap) {
    reach = new_reach;
    wrap = new_wrap;
    index.clear(), x.clear(), y.clear(), z.clear(), h.clear();
  }
  void push(std::uint32_t j, double xj, double yj, double zj, double hj) {
    index.push_back(j), x.push_back(xj), y.push_back(yj), z.push_back(zj), h.push_back(hj);
  }
};

namespace block_detail {

// Minimum-image separation along one axis without branches (the arithmetic of Box::wrap), so that
// a loop over the block vectorises; `half` is half the side L.
inline double wrap(double d, double L, double half) {
  return d > half ? d - L : (d < -half ? d + L : d);
}

// Calls f(j, dx, dy, dz, r2) for every m of the block with r2 < limit2(m), dx = x - x_m (minimum
// image with Wrap), in block order: the numbers and the order of the tree walk. The squared
// distances are computed in one vectorised pass into r2 (scratch), the few hits then reported.
template <bool Wrap, class Limit2, class F>
void scan(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& x, Limit2 limit2,
          std::vector<double>& r2, F& f) {
  const double Lx = box.size[0], Ly = box.size[1], Lz = box.size[2];
  const double hx = 0.5 * Lx, hy = 0.5 * Ly, hz = 0.5 * Lz;
  const auto sep = [&](std::size_t m) {
    if constexpr (Wrap)
      return std::array<double, 3>{wrap(x[0] - b.x[m], Lx, hx), wrap(x[1] - b.y[m], Ly, hy),
                                   wrap(x[2] - b.z[m], Lz, hz)};
    else
      return std::array<double, 3>{x[0] - b.x[m], x[1] - b.y[m], x[2] - b.z[m]};
  };
  const std::size_t n = b.size();
  r2.resize(n);
  double* const out = r2.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    const std::array<double, 3> d = sep(m);
    out[m] = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  }
  for (std::size_t m = 0; m < n; ++m) {
    if (!(out[m] < limit2(m))) continue;
    const std::array<double, 3> d = sep(m);
    f(b.index[m], d[0], d[1], d[2], out[m]);
  }
}

template <class Limit2, class F>
void scan(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& x, Limit2 limit2,
          F& f) {
  if (b.wrap && box.periodic)
    scan<true>(box, b, x, limit2, b.r2, f);
  else
    scan<false>(box, b, x, limit2, b.r2, f);
}

}  // namespace block_detail

// Fills `out` with the entries of `b` (in order) within reach of some point of the box [lo, hi]
// (Symmetric: within max(reach, h_m)). For [lo, hi] inside the box of b's leaf and reach <=
// b.reach, `out` keeps b's guarantee for the points of [lo, hi]. The margin (about 500 ulp of the
// coordinates) absorbs the roundoff of the box centre and of the distances. The distances are
// one vectorised pass (scratch b.r2), as in scan().
template <bool Symmetric>
void narrow_block(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& lo,
                  const std::array<double, 3>& hi, double reach, NeighbourBlock& out) {
  std::array<double, 3> c{}, half{}, L{}, wrap_at{};
  double scale = reach;
  for (int a = 0; a < 3; ++a) {
    c[a] = 0.5 * (lo[a] + hi[a]), half[a] = 0.5 * (hi[a] - lo[a]);
    scale = std::max({scale, std::abs(lo[a]), std::abs(hi[a])});
    const bool wraps = b.wrap && box.periodic;  // else no separation reaches wrap_at
    L[a] = box.size[a], wrap_at[a] = wraps ? 0.5 * box.size[a] : HUGE_VAL;
  }
  const double margin = 1e-13 * scale;
  const std::size_t n = b.size();
  b.r2.resize(n);
  double* const d2 = b.r2.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    const double x[3] = {b.x[m], b.y[m], b.z[m]};
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = std::abs(block_detail::wrap(x[a] - c[a], L[a], wrap_at[a])) - half[a] - margin;
      sum += d > 0.0 ? d * d : 0.0;
    }
    d2[m] = sum;
  }
  out.clear(reach, b.wrap);
  for (std::size_t m = 0; m < n; ++m) {
    const double lim = Symmetric ? std::max(reach, b.h[m]) : reach;
    if (d2[m] < lim * lim) out.push(b.index[m], b.x[m], b.y[m], b.z[m], b.h[m]);
  }
}

// Octree::for_each_within(x, radius, f) for x in the block's leaf and radius <= b.reach.
template <class F>
void scan_block(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& x,
                double radius, F&& f) {
  const double limit2 = radius * radius;
  block_detail::scan(box, b, x, [limit2](std::size_t) { return limit2; }, f);
}

// Octree::for_each_symmetric(x, h_i, f) for x in the block's leaf and h_i <= b.reach.
template <class F>
void scan_block_symmetric(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& x,
                          double h_i, F&& f) {
  block_detail::scan(box, b, x,
                     [&b, h_i](std::size_t m) {
                       const double hm = std::max(h_i, b.h[m]);
                       return hm * hm;
                     },
                     f);
}

}  // namespace psph
