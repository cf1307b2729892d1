#include "psph/core/optional_fields.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace psph {

namespace {

constexpr std::array<std::pair<bool OptionalFields::*, std::string_view>, 4> flag_names{{
    {&OptionalFields::driving, "driving"},
    {&OptionalFields::isothermal, "isothermal"},
    {&OptionalFields::gravity, "gravity"},
    {&OptionalFields::long_range, "long_range"}}};

}  // namespace

std::string to_text(OptionalFields fields) {
  std::string text;
  for (const auto& [flag, name] : flag_names) {
    if (!(fields.*flag)) continue;
    if (!text.empty()) text += ' ';
    text += name;
  }
  return text;
}

std::optional<OptionalFields> optional_fields_from_text(std::string_view text) {
  OptionalFields fields;
  while (!text.empty()) {
    const std::size_t end = std::min(text.find(' '), text.size());
    const std::string_view word = text.substr(0, end);
    text.remove_prefix(std::min(end + 1, text.size()));
    const auto* it = std::find_if(flag_names.begin(), flag_names.end(),
                                  [word](const auto& entry) { return entry.second == word; });
    if (it == flag_names.end()) return std::nullopt;
    fields.*(it->first) = true;
  }
  return fields;
}

}  // namespace psph
