#include "psph/tree/leaf_groups.hpp"

#include <algorithm>
#include <utility>

namespace psph {

LeafGroups group_by_leaf(const Octree& tree, std::span<const std::uint32_t> which) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> keyed(which.size());
  for (std::size_t k = 0; k < which.size(); ++k) keyed[k] = {tree.leaf_of(which[k]), which[k]};
  std::sort(keyed.begin(), keyed.end());
  LeafGroups g;
  g.members.reserve(which.size());
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    if (k == 0 || keyed[k].first != keyed[k - 1].first) {
      g.leaf.push_back(keyed[k].first);
      g.start.push_back(static_cast<std::uint32_t>(k));
    }
    g.members.push_back(keyed[k].second);
  }
  g.start.push_back(static_cast<std::uint32_t>(keyed.size()));
  return g;
}

}  // namespace psph
