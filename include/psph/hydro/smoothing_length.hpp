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
#include "psph/core/vector_clones.hpp"
#include "psph/tree/neighbour_block.hpp"

namespace psph {

// Neighbour candidates of one particle: every j with r_ij < radius (complete for h <= radius), as
// contiguous arrays (structure of arrays) so that the sums over them vectorise: index j,
// separation r_i - r_j and its square (NeighbourList), distance, smoothing-length weight xtilde_j.
struct NeighbourCandidates {
  double radius = 0.0;
  NeighbourList list;
  std::vector<double> r, xtilde;

  std::size_t size() const { return list.size(); }
  // The distances and weights of the list's entries, once it is complete; xtilde_of(j) = xtilde_j.
  template <class Xtilde>
  void finish(Xtilde xtilde_of) {
    const std::size_t n = list.size();
    if (r.size() < n) r.resize(n), xtilde.resize(n);
    const std::uint32_t* const index = list.index.data();
    const double* const r2 = list.r2.data();
    double *const out_r = r.data(), *const out_xtilde = xtilde.data();
#pragma omp simd
    for (std::size_t m = 0; m < n; ++m) {
      out_r[m] = std::sqrt(r2[m]);
      out_xtilde[m] = xtilde_of(index[m]);
    }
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
PSPH_VECTOR_CLONES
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
    const double w = inside ? K::w(qk) : 0.0, dw = inside ? K::dw_dq(qk) : 0.0;
    s += xtilde[m] * w;  // the loads outside the masks (a masked load would not vectorise)
    sq += xtilde[m] * qk * dw;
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
