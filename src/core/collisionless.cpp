#include "psph/core/collisionless.hpp"

#include <stdexcept>
#include <type_traits>

#include "psph/core/reorder.hpp"

namespace psph {

void Collisionless::append(const Collisionless& other) {
  if (other.optional.long_range != optional.long_range)
    throw std::logic_error("Collisionless::append: the sets hold different fields");
  std::array<const void*, field_names.size()> sources{};
  std::size_t k = 0;
  other.for_each_field([&](const auto& field) { sources[k++] = &field; });
  k = 0;
  for_each_field([&](auto& field) {
    using Field = std::remove_reference_t<decltype(field)>;
    const Field& from = *static_cast<const Field*>(sources[k++]);
    field.insert(field.end(), from.begin(), from.end());
  });
}

Collisionless Collisionless::select(std::span<const std::size_t> rows) const {
  Collisionless out;
  out.optional = optional;
  out.resize(rows.size());
  std::array<void*, field_names.size()> targets{};
  std::size_t k = 0;
  out.for_each_field([&](auto& field) { targets[k++] = &field; });
  k = 0;
  for_each_field([&](const auto& field) {
    using Field = std::remove_cvref_t<decltype(field)>;
    Field& to = *static_cast<Field*>(targets[k++]);
    for (std::size_t r = 0; r < rows.size(); ++r) to[r] = field[rows[r]];
  });
  return out;
}

void Collisionless::permute(std::span<const std::uint32_t> order) {
  for_each_field([order](auto& field) { reorder(field, order); });
}

Collisionless Collisionless::of_type(int t) const {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < size(); ++i)
    if (type[i] == t) rows.push_back(i);
  return select(rows);
}

}  // namespace psph
