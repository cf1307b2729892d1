#pragma once
// Index lists: 0, 1, ..., n-1 ("every particle" where a function takes the particles to work on)
// and first, ..., n-1 (e.g. the ghosts behind a rank's owned particles).
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace psph {

inline std::vector<std::uint32_t> indices_from(std::size_t first, std::size_t n) {
  std::vector<std::uint32_t> range(n > first ? n - first : 0);
  std::iota(range.begin(), range.end(), static_cast<std::uint32_t>(first));
  return range;
}

inline std::vector<std::uint32_t> first_indices(std::size_t n) { return indices_from(0, n); }

}  // namespace psph
