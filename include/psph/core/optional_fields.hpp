#pragma once
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace psph {

// Which of the fields that only some physics uses a particle set holds (issue 16: a run pays
// only for what it uses). Decided once from the run's options (RunSetup::fields) and stored
// with the particles (Particles::optional, Collisionless::optional): a field held has size()
// rows, one not held has none and is not visited by for_each_field(), so resize(), permute(),
// the MPI records, the halo and restart files leave it out (docs/architecture.md, "Optional
// fields").
struct OptionalFields {
  bool driving = false;     // drive_acc: turbulence driving (TurbDriveAcceleration)
  bool isothermal = false;  // heat_removed: the isothermal gas law
  bool gravity = false;     // potential, grav_acc_old of the gas: SelfGravity 1
  bool long_range = false;  // acc_pm, potential_pm: TreePM (SelfGravity 1 in a periodic box)

  static constexpr OptionalFields all() { return {true, true, true, true}; }
  bool operator==(const OptionalFields&) const = default;
};

// The names of the flags set, space-separated ("driving isothermal gravity long_range"; "" for
// none): restart files' /Header OptionalFields and the messages about it.
std::string to_text(OptionalFields fields);
// The inverse of to_text(); nullopt if a word names no flag.
std::optional<OptionalFields> optional_fields_from_text(std::string_view text);

// Makes p (Particles or Collisionless) hold the optional fields `fields` selects, zero-filled to
// p.size() rows where p did not hold them yet, and releases the memory of the others.
template <class P>
void hold_optional_fields(P& p, OptionalFields fields) {
  const std::size_t n = p.size();
  p.optional = fields;
  p.for_each_slot([n](auto& field, bool held) {
    if (held)
      field.resize(n);
    else
      std::remove_reference_t<decltype(field)>().swap(field);
  });
}

// P::field_names of the fields p holds, in for_each_field() order.
template <class P>
std::vector<const char*> held_field_names(const P& p) {
  std::vector<const char*> names;
  std::size_t k = 0;
  p.for_each_slot([&](const auto&, bool held) {
    if (held) names.push_back(P::field_names.at(k));
    ++k;
  });
  if (k != P::field_names.size())
    throw std::logic_error("field_names lists " + std::to_string(P::field_names.size()) +
                           " names for " + std::to_string(k) + " fields");
  return names;
}

}  // namespace psph
