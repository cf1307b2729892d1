#pragma once
#include <cstddef>
#include <string_view>

namespace psph::params {

// Levenshtein distance (insertions, deletions, substitutions each cost 1), ignoring ASCII case.
std::size_t edit_distance_icase(std::string_view a, std::string_view b);

}  // namespace psph::params
