#pragma once
// Smoothing-length solve of one particle: find h with N(h) = N_ngb, where
//   N(h) = (4 pi / 3) h^3 ytilde_i(h) / xtilde_i = (4 pi / 3) sum_j xtilde_j w(r_ij / h) / xtilde_i
// is the effective neighbour number of the constraint (Hopkins 2012 eq. 3). N is continuous and
// non-decreasing in h. Safeguarded Newton iteration in ln h with a bisection fallback inside a
// bracket [lo, hi], on a candidate list gathered once for a radius somewhat larger than h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "psph/core/constants.hpp"

namespace psph {

// Neighbour candidates of one particle: every j with r_ij < radius (complete for h <= radius), as
// contiguous arrays (structure of arrays) so that the sums over them vectorise: index j,
// separation r_i - r_j, distance, smoothing-length weight xtilde_j.
struct NeighbourCandidates {
  double radius = 0.0;
  std::vector<std::uint32_t> index;
  std::vector<double> dx, dy, dz, r, xtilde;

  std::size_t size() const { return index.size(); }
  void clear(double new_radius) {
    radius = new_radius;
    index.clear(), dx.clear(), dy.clear(), dz.clear(), r.clear(), xtilde.clear();
  }
  void push(std::uint32_t j, double dx_j, double dy_j, double dz_j, double r2, double xtilde_j) {
    index.push_back(j), dx.push_back(dx_j), dy.push_back(dy_j), dz.push_back(dz_j);
    r.push_back(std::sqrt(r2)), xtilde.push_back(xtilde_j);
  }
};

struct NeighbourNumber {
  double n;           // N(h)
  double dlnn_dlnh;   // d ln N / d ln h = -sum xtilde q w'(q) / sum xtilde w(q)
};

// N(h) and its logarithmic slope over the candidate list (Hopkins 2012 eq. 3). One vectorised
// pass (the sums in SIMD lanes: the order of the additions differs from a sequential sum by
// roundoff only); candidates beyond h are masked, their kernel evaluated at q = 0 and dropped.
template <class K>
NeighbourNumber neighbour_number(const NeighbourCandidates& c, double h, double xtilde_i) {
  const double h_inv = 1.0 / h;
  const double* const r = c.r.data();
  const double* const xtilde = c.xtilde.data();
  const std::size_t n = c.size();
  double s = 0.0, sq = 0.0;
#pragma omp simd reduction(+ : s, sq)
  for (std::size_t m = 0; m < n; ++m) {
    const double q = r[m] * h_inv;
    const bool inside = q < 1.0;
    const double qk = inside ? q : 0.0;
    const double w = K::w(qk), dw = K::dw_dq(qk);
    s += inside ? xtilde[m] * w : 0.0;
    sq += inside ? xtilde[m] * qk * dw : 0.0;
  }
  return {4.0 * constants::pi / 3.0 * s / xtilde_i, s > 0.0 ? -sq / s : 0.0};
}

enum class HStatus { converged, needs_wider_search, failed };

// State of one solve; survives a re-gather of the candidates (needs_wider_search).
struct SmoothingLengthSearch {
  static constexpr int max_iterations = 150;

  double h;  // current iterate (the solution once converged)
  double lo = 0.0;                                      // N(lo) < N_ngb (or lo = 0)
  double hi = std::numeric_limits<double>::infinity();  // N(hi) > N_ngb
  double n = 0.0;                                       // N(h) at the last evaluation
  int iterations = 0;

  // Iterates while h stays within the candidate radius.
  template <class K>
  HStatus iterate(const NeighbourCandidates& c, double xtilde_i, double target, double tolerance) {
    for (; iterations < max_iterations; ++iterations) {
      if (h > c.radius) return HStatus::needs_wider_search;
      const NeighbourNumber nn = neighbour_number<K>(c, h, xtilde_i);
      n = nn.n;
      if (std::abs(n - target) <= tolerance) return HStatus::converged;
      (n < target ? lo : hi) = h;
      if (hi - lo <= 4.0 * std::numeric_limits<double>::epsilon() * hi && std::isfinite(hi))
        return HStatus::failed;  // the bracket collapsed onto a jump of N(h)
      h = next_h(nn, target);
    }
    return HStatus::failed;
  }

 private:
  // Newton step in ln h (exact for N ~ h^3), limited to a factor 2 and kept inside the bracket;
  // bisection when it would leave it.
  double next_h(const NeighbourNumber& nn, double target) const {
    double h_new = nn.n < target ? 2.0 * h : 0.5 * h;
    if (nn.dlnn_dlnh > 1e-3) {
      const double factor = std::exp(-std::log(nn.n / target) / nn.dlnn_dlnh);
      h_new = h * std::clamp(factor, 0.5, 2.0);
    }
    if (h_new > lo && h_new < hi) return h_new;
    return std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * h;
  }
};

}  // namespace psph
