#pragma once
// Turning the value tokens of one key into its typed value.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "psph/params/param_set.hpp"
#include "psph/params/spec.hpp"

namespace psph::params {

// The whitespace-separated words of text (space, tab, carriage return, ...).
std::vector<std::string> split_words(std::string_view text);

// Checks number of values, type, range and choices of the tokens given for spec's key.
// Throws std::invalid_argument saying what is wrong, without file, line or key (the caller
// knows those and prefixes them).
TypedValue parse_value(const Spec& spec, std::span<const std::string> tokens);

// The registry default of spec as a Value with line 0. Throws std::logic_error if the registry
// default itself does not parse (a bug in the table, caught by the unit tests).
Value default_of(const Spec& spec);

}  // namespace psph::params
