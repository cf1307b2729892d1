#pragma once
// The parameter-file names of an enum's values: a table kept beside the enum, from which the
// parameter registry lists a choice key's values (params/registry.cpp) and the run setup reads
// it (ParamSet::choice), so that each name is written once.
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace psph {

template <class E>
struct NamedChoice {
  std::string_view name;
  E value;
};

template <class E, std::size_t N>
using ChoiceTable = std::array<NamedChoice<E>, N>;

// Every name of the table, in its order (a registry key's Spec::choices).
template <class E, std::size_t N>
std::vector<std::string> choice_names(const ChoiceTable<E, N>& table) {
  std::vector<std::string> names;
  for (const NamedChoice<E>& c : table) names.emplace_back(c.name);
  return names;
}

template <class E, std::size_t N>
std::string_view choice_name(const ChoiceTable<E, N>& table, E value) {
  for (const NamedChoice<E>& c : table)
    if (c.value == value) return c.name;
  throw std::logic_error("an enum value without a name in its table");
}

// The value named `name`; std::invalid_argument "unknown <what> '<name>' (valid: a, b)" if none.
template <class E, std::size_t N>
E parse_choice(const ChoiceTable<E, N>& table, std::string_view name, std::string_view what) {
  for (const NamedChoice<E>& c : table)
    if (c.name == name) return c.value;
  std::string valid;
  for (const NamedChoice<E>& c : table)
    valid += fmt::format("{}{}", valid.empty() ? "" : ", ", c.name);
  throw std::invalid_argument(fmt::format("unknown {} '{}' (valid: {})", what, name, valid));
}

}  // namespace psph
