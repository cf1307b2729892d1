#pragma once
// Morton (Z-order) keys: 21 bits per axis interleaved into a 63-bit key, x in the most
// significant bit of each triple. Sorting by key puts every octree cell on a contiguous range.
#include <cstdint>

namespace psph {

inline constexpr int morton_bits_per_axis = 21;
inline constexpr std::uint32_t morton_grid_size = 1u << morton_bits_per_axis;

// Spreads the low 21 bits of v so that bit b moves to bit 3b.
constexpr std::uint64_t morton_spread(std::uint64_t v) {
  v &= 0x1fffffULL;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

constexpr std::uint64_t morton_key(std::uint32_t ix, std::uint32_t iy, std::uint32_t iz) {
  return morton_spread(ix) << 2 | morton_spread(iy) << 1 | morton_spread(iz);
}

// Octant (0..7, bit 2 = x, bit 1 = y, bit 0 = z) of the child at depth level + 1 that holds key.
constexpr unsigned morton_octant(std::uint64_t key, int level) {
  return static_cast<unsigned>(key >> (3 * (morton_bits_per_axis - 1 - level))) & 7u;
}

// Grid cell index of coordinate x on a grid of morton_grid_size cells starting at origin with
// cell width 1 / inv_width; out-of-range (and NaN) coordinates are clamped to the edge cells.
constexpr std::uint32_t morton_grid_index(double x, double origin, double inv_width) {
  const double u = (x - origin) * inv_width;
  const double top = morton_grid_size - 1;
  return u >= 0.0 ? static_cast<std::uint32_t>(u < top ? u : top) : 0u;
}

}  // namespace psph
