#pragma once
// The one table of every run-time parameter psph knows (src/params/registry.cpp).
#include <string_view>
#include <vector>

#include "psph/params/spec.hpp"

namespace psph::params {

// Every key, in the order of the table (which is the order of docs and --print-params).
const std::vector<Spec>& registry();

// The spec of a key (exact, case-sensitive name), or nullptr if the key is not registered.
const Spec* find_spec(std::string_view name);

// The registered key nearest to name by case-insensitive edit distance (first one on a tie).
const Spec& nearest_spec(std::string_view name);

}  // namespace psph::params
