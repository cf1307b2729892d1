#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "psph/core/particles.hpp"

namespace psph {

// Collisionless particles (GADGET types 1-5: halo, disk, bulge, stars, boundary) in
// structure-of-arrays form, apart from the gas (Particles): they feel and exert gravity only, so
// the hydro loops never see them (docs/architecture.md, "Collisionless particles"). The same
// interface as Particles: every field is listed once in for_each_slot(), with its name in
// field_names (restart files), and resize(), permute() and append() act on all it holds.
struct Collisionless {
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> type;  // GADGET particle type, 1..5
  Vec3Field pos, vel;
  std::vector<double> mass;
  Vec3Field acc;  // gravitational acceleration of the last force computation (TreePM: short range)
  std::vector<double> potential;     // phi then, without the self-energy
  std::vector<double> grav_acc_old;  // |acc + acc_pm| then: the relative criterion's |a_old|
  Vec3Field acc_pm;                  // TreePM: the mesh's field of the last PM step (Particles)
  std::vector<double> potential_pm;  // its part of potential (both only with TreePM)

  // Of the optional fields (core/optional_fields.hpp) only long_range applies: acc_pm and
  // potential_pm exist with TreePM alone; the gravity fields always (these particles need it).
  OptionalFields optional;

  std::size_t size() const { return id.size(); }

  // Calls f(field, held) for every field in field_names order (Particles::for_each_slot).
  template <class F>
  void for_each_slot(F&& f) {
    f(id, true);
    f(type, true);
    for (auto* v : {&pos, &vel, &acc})
      for (auto& c : *v) f(c, true);
    for (auto& c : acc_pm) f(c, optional.long_range);
    for (auto* s : {&mass, &potential, &grav_acc_old}) f(*s, true);
    f(potential_pm, optional.long_range);
  }
  template <class F>
  void for_each_slot(F&& f) const {
    const_cast<Collisionless&>(*this).for_each_slot(
        [&f](auto& field, bool held) { f(std::as_const(field), held); });
  }
  template <class F>
  void for_each_field(F&& f) {
    for_each_slot([&f](auto& field, bool held) {
      if (held) f(field);
    });
  }
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<Collisionless&>(*this).for_each_field(
        [&f](auto& field) { f(std::as_const(field)); });
  }
  static constexpr std::array<const char*, 18> field_names{
      "id",       "type",     "pos.x",    "pos.y", "pos.z",     "vel.x",
      "vel.y",    "vel.z",    "acc.x",    "acc.y", "acc.z",     "acc_pm.x",
      "acc_pm.y", "acc_pm.z", "mass",     "potential", "grav_acc_old", "potential_pm"};

  void resize(std::size_t n) {
    for_each_field([n](auto& field) { field.resize(n); });
  }
  // Appends every particle of other, field by field.
  void append(const Collisionless& other);
  // The particles rows[0], rows[1], ... in that order.
  Collisionless select(std::span<const std::size_t> rows) const;
  // Reorder every field so that new index k holds old index order[k] (size order.size()).
  void permute(std::span<const std::uint32_t> order);
  // The particles of one type, in their order here.
  Collisionless of_type(int t) const;
};

}  // namespace psph
