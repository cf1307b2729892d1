#pragma once
// Reordering one field of a structure of arrays: new index k holds old index order[k].
#include <cstdint>
#include <span>
#include <vector>

namespace psph {

template <class T>
void reorder(std::vector<T>& field, std::span<const std::uint32_t> order) {
  std::vector<T> sorted(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = field[order[k]];
  field.swap(sorted);
}

}  // namespace psph
