#include <algorithm>

#include "psph/params/edit_distance.hpp"
#include "psph/params/registry.hpp"

namespace psph::params {

const Spec* find_spec(std::string_view name) {
  const auto& table = registry();
  const auto it = std::find_if(table.begin(), table.end(),
                               [name](const Spec& s) { return s.name == name; });
  return it == table.end() ? nullptr : &*it;
}

const Spec& nearest_spec(std::string_view name) {
  const auto& table = registry();
  // min_element returns the first of equal elements, so ties go to the earlier key.
  return *std::min_element(table.begin(), table.end(), [name](const Spec& a, const Spec& b) {
    return edit_distance_icase(name, a.name) < edit_distance_icase(name, b.name);
  });
}

}  // namespace psph::params
