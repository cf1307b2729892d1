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
using Vector = Vec3Field Particles::*;

// Particles::for_each_field() visits the fields without naming them: these are their names.
constexpr std::array<std::pair<Vector, const char*>, 6> vector_names{{
    {&Particles::pos, "pos"}, {&Particles::vel, "vel"}, {&Particles::acc, "acc"},
    {&Particles::vel_pred, "vel_pred"}, {&Particles::drive_acc, "drive_acc"},
    {&Particles::acc_pm, "acc_pm"}}};
constexpr std::array<std::pair<Scalar, const char*>, 23> scalar_names{{
    {&Particles::mass, "mass"}, {&Particles::entropy, "entropy"},
    {&Particles::internal_energy, "internal_energy"}, {&Particles::h, "h"},
    {&Particles::density, "density"}, {&Particles::num_ngb, "num_ngb"},
    {&Particles::weight, "weight"}, {&Particles::y, "y"}, {&Particles::ytilde, "ytilde"},
    {&Particles::y_rate, "y_rate"}, {&Particles::gradh, "gradh"},
    {&Particles::pressure, "pressure"},
    {&Particles::sound_speed, "sound_speed"}, {&Particles::div_v, "div_v"},
    {&Particles::curl_v, "curl_v"}, {&Particles::alpha, "alpha"},
    {&Particles::dthermal_dt, "dthermal_dt"}, {&Particles::vsig_max, "vsig_max"},
    {&Particles::thermal_pred, "thermal_pred"}, {&Particles::heat_removed, "heat_removed"},
    {&Particles::potential, "potential"}, {&Particles::grav_acc_old, "grav_acc_old"},
    {&Particles::potential_pm, "potential_pm"}}};

// Fields that must be strictly positive: h, mass, A, u and the predicted A or u.
constexpr std::array<Scalar, 5> positive_fields{&Particles::h, &Particles::mass,
                                                &Particles::entropy, &Particles::internal_energy,
                                                &Particles::thermal_pred};

std::string name_of(const Particles& p, const std::vector<double>& field, std::size_t k) {
  for (const auto& [member, name] : scalar_names)
    if (&(p.*member) == &field) return name;
  for (const auto& [member, name] : vector_names)
    for (int c = 0; c < 3; ++c)
      if (&(p.*member)[c] == &field) return fmt::format("{}.{}", name, "xyz"[c]);
  return fmt::format("field #{}", k);
}

// Calls f(field, k) for the k-th double field of p in for_each_field() order.
template <class F>
void for_each_double_field(const Particles& p, F&& f) {
  std::size_t k = 0;
  // for_each_field() has no const overload; the fields are only read here.
  const_cast<Particles&>(p).for_each_field([&](auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::vector<double>>)
      f(std::as_const(field), k++);
  });
}

// The first bad value found so far: idx position, field (k-th in for_each_field order) and rule.
struct Finding {
  std::size_t pos;
  const std::vector<double>* field = nullptr;
  std::size_t k = 0;
  const char* rule = "";
};

// Records in worst the first position before worst.pos at which bad(field[idx[pos]]) holds.
template <class Bad>
void scan(const std::vector<double>& field, std::size_t k, std::span<const std::uint32_t> idx,
          Bad bad, const char* rule, Finding& worst) {
  for (std::size_t pos = 0; pos < worst.pos; ++pos)
    if (bad(field[idx[pos]])) {
      worst = {pos, &field, k, rule};
      return;
    }
}

}  // namespace

void check_particle_state(const Particles& p, std::span<const std::uint32_t> idx, long step,
                          double time) {
  Finding worst{idx.size()};
  for_each_double_field(p, [&](const std::vector<double>& field, std::size_t k) {
    scan(field, k, idx, [](double v) { return !std::isfinite(v); }, "must be finite", worst);
  });
  for (const Scalar member : positive_fields)
    scan(p.*member, 0, idx, [](double v) { return v <= 0.0; }, "must be > 0", worst);
  if (worst.pos == idx.size()) return;
  const std::uint32_t i = idx[worst.pos];
  throw RunError(fmt::format("step {}, time {}: particle ID {}: {} = {} ({})", step, time, p.id[i],
                             name_of(p, *worst.field, worst.k), (*worst.field)[i], worst.rule));
}

std::vector<std::string> particle_field_names(const Particles& p) {
  std::vector<std::string> names;
  for_each_double_field(p, [&](const std::vector<double>& field, std::size_t k) {
    names.push_back(name_of(p, field, k));
  });
  return names;
}

}  // namespace psph
