#include "psph/app/state_check.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include "psph/core/error.hpp"

namespace psph {

namespace {

using Scalar = std::vector<double> Particles::*;

// Fields that must be strictly positive: h, mass, A, u and the predicted A or u.
constexpr std::array<std::pair<Scalar, const char*>, 5> positive_fields{{
    {&Particles::h, "h"}, {&Particles::mass, "mass"}, {&Particles::entropy, "entropy"},
    {&Particles::internal_energy, "internal_energy"}, {&Particles::thermal_pred, "thermal_pred"}}};

// Calls f(field, name) for every double field p holds, in for_each_field() order.
template <class F>
void for_each_double_field(const Particles& p, F&& f) {
  std::size_t k = 0;
  p.for_each_slot([&](const auto& field, bool held) {
    const char* name = Particles::field_names.at(k++);
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::vector<double>>)
      if (held) f(field, name);
  });
}

// The first bad value found so far: idx position, field (with its name) and rule.
struct Finding {
  std::size_t pos;
  const std::vector<double>* field = nullptr;
  const char* name = "";
  const char* rule = "";
};

// Records in worst the first position before worst.pos at which bad(field[idx[pos]]) holds.
template <class Bad>
void scan(const std::vector<double>& field, const char* name, std::span<const std::uint32_t> idx,
          Bad bad, const char* rule, Finding& worst) {
  for (std::size_t pos = 0; pos < worst.pos; ++pos)
    if (bad(field[idx[pos]])) {
      worst = {pos, &field, name, rule};
      return;
    }
}

}  // namespace

void check_particle_state(const Particles& p, std::span<const std::uint32_t> idx, long step,
                          double time) {
  Finding worst{idx.size()};
  for_each_double_field(p, [&](const std::vector<double>& field, const char* name) {
    scan(field, name, idx, [](double v) { return !std::isfinite(v); }, "must be finite", worst);
  });
  for (const auto& [member, name] : positive_fields)
    scan(p.*member, name, idx, [](double v) { return v <= 0.0; }, "must be > 0", worst);
  if (worst.pos == idx.size()) return;
  const std::uint32_t i = idx[worst.pos];
  throw RunError(fmt::format("step {}, time {}: particle ID {}: {} = {} ({})", step, time, p.id[i],
                             worst.name, (*worst.field)[i], worst.rule));
}

std::vector<std::string> particle_field_names(const Particles& p) {
  std::vector<std::string> names;
  for_each_double_field(p, [&](const std::vector<double>&, const char* name) {
    names.emplace_back(name);
  });
  return names;
}

}  // namespace psph
