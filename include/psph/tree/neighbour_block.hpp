#pragma once
// The neighbour candidates of a whole leaf, gathered by one tree walk (Octree::gather_near) and
// scanned by each of the leaf's particles: positions, h and particle index in contiguous arrays
// (structure of arrays, tree order), so a particle's scan is a plain loop the compiler vectorises.
// Selections are branch-free: every entry is written, the count advances by the test's outcome,
// so that a hit rate of 1/3 or 1/6 costs no mispredicted branches.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/vec3.hpp"
#include "psph/core/vector_clones.hpp"

namespace psph {

struct NeighbourBlock {
  double reach = 0.0;  // complete for every point of the leaf's box and search radius <= reach
  bool wrap = false;  // separations need the minimum image (else entries are stored at their
                     // image nearest the leaf, Octree::gather_near)
  // Entries [0, size()) are the candidates; the arrays may be longer (kept capacity).
  std::vector<std::uint32_t> index;  // particle index (as the query callbacks report it)
  std::vector<double> x, y, z, h;
  mutable std::vector<double> r2;           // scratch of the scans (a block is private to one
  mutable std::vector<std::uint32_t> hits;  // thread): squared distances, selected entries and
  mutable std::vector<std::uint8_t> keeps;  // each entry's test (0 or 1)

  std::size_t size() const { return count_; }
  void clear(double new_reach, bool new_wrap) {
    reach = new_reach;
    wrap = new_wrap;
    count_ = 0;
  }
  // Room for `extra` more appends.
  void make_room(std::size_t extra) {
    const std::size_t need = count_ + extra;
    if (index.size() >= need) return;
    const std::size_t n = std::max(need, 2 * index.size());
    index.resize(n), x.resize(n), y.resize(n), z.resize(n), h.resize(n);
  }
  // Writes j at the end and keeps it iff keep (no branch); needs room for one more entry.
  void append_if(bool keep, std::uint32_t j, double xj, double yj, double zj, double hj) {
    index[count_] = j, x[count_] = xj, y[count_] = yj, z[count_] = zj, h[count_] = hj;
    count_ += keep ? 1 : 0;
  }
  void push(std::uint32_t j, double xj, double yj, double zj, double hj) {
    make_room(1);
    append_if(true, j, xj, yj, zj, hj);
  }
  // Room in the scratch for a selection's scan (block_detail::select): distances of every entry,
  // and tests and hits for their count rounded up to 8, the padding's tests 0 (compact_hits);
  // returns the padded count.
  std::size_t prepare_selection() const {
    const std::size_t padded = (count_ + 7) / 8 * 8;
    if (r2.size() < count_) r2.resize(count_);
    if (keeps.size() < padded) keeps.resize(padded), hits.resize(padded);
    std::fill(keeps.begin() + static_cast<std::ptrdiff_t>(count_),
              keeps.begin() + static_cast<std::ptrdiff_t>(padded), std::uint8_t{0});
    return padded;
  }

 private:
  std::size_t count_ = 0;
};

// The neighbours of one particle selected from a block: particle index, separation x_i - x_j
// and its square (structure of arrays, block order). Entries [0, size()); longer arrays are kept
// capacity.
struct NeighbourList {
  std::vector<std::uint32_t> index;
  std::vector<double> dx, dy, dz, r2;

  std::size_t size() const { return count_; }
  void clear() { count_ = 0; }
  void resize(std::size_t n) {  // keeps the first entries; new ones are to be written
    if (index.size() < n) {
      const std::size_t cap = std::max(n, 2 * index.size());
      index.resize(cap), dx.resize(cap), dy.resize(cap), dz.resize(cap), r2.resize(cap);
    }
    count_ = n;
  }
  void push(std::uint32_t j, const Vec3& d, double r2_j) {
    const std::size_t k = count_;
    resize(k + 1);
    index[k] = j, dx[k] = d.x, dy[k] = d.y, dz[k] = d.z, r2[k] = r2_j;
  }
 private:
  std::size_t count_ = 0;
};

namespace block_detail {

// For each 8-bit mask, the positions of its set bits in increasing order (the rest 0) and their
// count: compact_hits() moves eight entries at a time with them.
struct CompactionTable {
  std::array<std::array<std::uint32_t, 8>, 256> offset{};  // 8 KiB: no widening in the loop
  std::array<std::uint8_t, 256> count{};
};

constexpr CompactionTable make_compaction_table() {
  CompactionTable t;
  for (unsigned mask = 0; mask < 256; ++mask)
    for (unsigned bit = 0; bit < 8; ++bit)
      if (mask >> bit & 1u) t.offset[mask][t.count[mask]++] = bit;
  return t;
}

inline constexpr CompactionTable compaction_table = make_compaction_table();

// Writes to hits, in order, every m < n with keeps[m] = 1, and returns how many; n is a multiple
// of 8, and hits has room for n entries (the eight written for the entries from m on land below
// m + 8, as at most m were kept before them). Eight entries a step:
// their tests packed into a mask (the low bit of each byte, gathered by one multiplication),
// their positions from the table, written eight at once (the count, not the writes, decides
// what is kept), so that no branch depends on a test and the writes vectorise.
inline std::size_t compact_hits(const std::uint8_t* keeps, std::size_t n, std::uint32_t* hits) {
  static_assert(std::endian::native == std::endian::little, "the mask reads byte m + j as bit j");
  std::size_t k = 0;
  for (std::size_t m = 0; m < n; m += 8) {
    std::uint64_t bytes = 0;
    std::memcpy(&bytes, keeps + m, 8);
    const auto mask = static_cast<unsigned>((bytes * 0x0102040810204080ull) >> 56);
    const std::array<std::uint32_t, 8>& offset = compaction_table.offset[mask];
    const auto base = static_cast<std::uint32_t>(m);
    std::array<std::uint32_t, 8> at;  // in a local first, so that no store can alias the table
    for (int j = 0; j < 8; ++j) at[j] = base + offset[j];
    std::memcpy(hits + k, at.data(), sizeof at);
    k += compaction_table.count[mask];
  }
  return k;
}

// Minimum-image separation along one axis without branches (the arithmetic of Box::wrap), so that
// a loop over the block vectorises; `half` is half the side L.
inline double wrap(double d, double L, double half) {
  return d > half ? d - L : (d < -half ? d + L : d);
}

// Separation of block entries from x along one axis (minimum image with Wrap).
template <bool Wrap>
struct Separation {
  std::array<double, 3> x, L, half;
  double along(double xm, int a) const {
    const double d = x[a] - xm;
    if constexpr (Wrap) return wrap(d, L[a], half[a]);
    return d;
  }
};

// Fills `out`, in block order, with every entry m with keep(m, r2_m), r2_m = |x - x_m|^2. The
// distances and tests are one vectorised pass (scratch b.r2, b.keeps), the selection a
// branch-free one (compact_hits), the copy of the hits another vectorised pass.
template <bool Wrap, class Keep>
PSPH_VECTOR_CLONES
void select(const NeighbourBlock& b, const Separation<Wrap>& s, Keep keep, NeighbourList& out) {
  const std::size_t n = b.size(), padded = b.prepare_selection();
  double* const d2 = b.r2.data();
  std::uint8_t* const keeps = b.keeps.data();
  const double *const bx = b.x.data(), *const by = b.y.data(), *const bz = b.z.data();
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    const double dx = s.along(bx[m], 0), dy = s.along(by[m], 1), dz = s.along(bz[m], 2);
    d2[m] = dx * dx + dy * dy + dz * dz;
    keeps[m] = keep(m, d2[m]) ? 1 : 0;
  }
  std::uint32_t* const hits = b.hits.data();
  const std::size_t k = compact_hits(keeps, padded, hits);
  out.resize(k);
  const std::uint32_t* const bi = b.index.data();
  std::uint32_t* const oi = out.index.data();
  double *const ox = out.dx.data(), *const oy = out.dy.data(), *const oz = out.dz.data();
  double* const o2 = out.r2.data();
#pragma omp simd
  for (std::size_t t = 0; t < k; ++t) {
    const std::uint32_t m = hits[t];
    oi[t] = bi[m];
    ox[t] = s.along(bx[m], 0), oy[t] = s.along(by[m], 1), oz[t] = s.along(bz[m], 2);
    o2[t] = d2[m];
  }
}

// select() with the minimum image where the block needs it.
template <class Keep>
void select(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& x, Keep keep,
            NeighbourList& out) {
  std::array<double, 3> half{};
  for (int a = 0; a < 3; ++a) half[a] = 0.5 * box.size[a];
  if (b.wrap && box.periodic)
    select(b, Separation<true>{x, box.size, half}, keep, out);
  else
    select(b, Separation<false>{x, box.size, half}, keep, out);
}

// The squared distances from the box centre c +- half to the n points (x, y, z), each axis less
// the margin and clamped at 0, under the minimum image where a separation exceeds wrap_at
// (HUGE_VAL per axis: none), into d2: one vectorised pass (narrow_block, Octree::gather_walk).
// The wide copy may fuse a multiply-add, which moves a value by an ulp, far less than the
// margin: a point so decided lies beyond the limit from every point of the box.
PSPH_VECTOR_CLONES
inline void box_distances2(const double* x, const double* y, const double* z, std::size_t n,
                           const std::array<double, 3>& centre, const std::array<double, 3>& half,
                           double margin, const std::array<double, 3>& side,
                           const std::array<double, 3>& wrap_at, double* d2) {
  const std::array<double, 3> c = centre, w = half, L = side, at = wrap_at;  // d2 aliases none
#pragma omp simd
  for (std::size_t m = 0; m < n; ++m) {
    const double p[3] = {x[m], y[m], z[m]};
    double sum = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double d = std::abs(wrap(p[a] - c[a], L[a], at[a])) - w[a] - margin;
      const double dd = std::max(d, 0.0);
      sum += dd * dd;
    }
    d2[m] = sum;
  }
}

}  // namespace block_detail

// Fills `out` with the entries of `b` (in order) within reach of some point of the box [lo, hi]
// (Symmetric: within max(reach, h_m)). For [lo, hi] inside the box of b's leaf and reach <=
// b.reach, `out` keeps b's guarantee for the points of [lo, hi]. The margin (about 500 ulp of the
// coordinates) absorbs the roundoff of the box centre and of the distances. The distances are
// one vectorised pass (box_distances2, scratch b.r2), the copy a branch-free one that writes every entry
// (append_if). Here that measured faster than compact_hits with a gather of the kept entries
// (docs/performance.md).
template <bool Symmetric>
PSPH_VECTOR_CLONES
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
  if (b.r2.size() < n) b.r2.resize(n);
  double* const d2 = b.r2.data();
  block_detail::box_distances2(b.x.data(), b.y.data(), b.z.data(), n, c, half, margin, L, wrap_at,
                               d2);
  out.clear(reach, b.wrap);
  out.make_room(n);
  const double reach2 = reach * reach;
  for (std::size_t m = 0; m < n; ++m) {
    const double lim2 = Symmetric ? std::max(reach2, b.h[m] * b.h[m]) : reach2;
    out.append_if(d2[m] < lim2, b.index[m], b.x[m], b.y[m], b.z[m], b.h[m]);
  }
}

// The entries of Octree::for_each_within(x, radius) for x in the block's leaf and radius <=
// b.reach: the same particles, separations and order.
inline void select_within(const Box& box, const NeighbourBlock& b, const std::array<double, 3>& x,
                          double radius, NeighbourList& out) {
  const double limit2 = radius * radius;
  block_detail::select(box, b, x, [limit2](std::size_t, double r2) { return r2 < limit2; }, out);
}

// The entries of Octree::for_each_symmetric(x, h_i) for x in the block's leaf and h_i <= b.reach.
inline void select_symmetric(const Box& box, const NeighbourBlock& b,
                             const std::array<double, 3>& x, double h_i, NeighbourList& out) {
  const double h2 = h_i * h_i;
  const double* const h = b.h.data();
  block_detail::select(box, b, x,
                       [h, h2](std::size_t m, double r2) { return r2 < std::max(h2, h[m] * h[m]); },
                       out);
}

}  // namespace psph
