#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "psph/core/optional_fields.hpp"

namespace psph {

using Vec3Field = std::array<std::vector<double>, 3>;

// Gas particles in structure-of-arrays form: one contiguous array per field, indexed 0..size()-1.
// Every field is listed once in for_each_slot(), which is what resize(), permute(), the MPI
// exchange and restart files use (through for_each_field(): the fields held), so adding a field
// here (and its name in field_names) is the only change they need.
struct Particles {
  // --- state read from ICs and evolved ---
  std::vector<std::uint64_t> id;
  Vec3Field pos, vel;
  std::vector<double> mass;
  std::vector<double> entropy;          // A, with P = A rho_bar^gamma
  std::vector<double> internal_energy;  // u, specific internal energy
  std::vector<double> h;                // kernel support radius (W = 0 for r >= h)

  // --- kernel sums and derived per-particle quantities (density loop) ---
  std::vector<double> density;   // kernel mass density rho = sum_j m_j W_ij(h_i)
  std::vector<double> num_ngb;   // effective neighbour number (4 pi/3) h^3 ytilde / xtilde
  std::vector<double> weight;    // x_i, thermodynamic-volume weight of the formulation
  std::vector<double> y;         // y_i = sum_j x_j W_ij(h_i)
  std::vector<double> ytilde;    // ytilde_i = sum_j xtilde_j W_ij(h_i)
  std::vector<double> y_rate;    // sum_j (dx_j/dt) W_ij(h_i): y_i's rate at fixed positions
  std::vector<double> gradh;     // a_i, the grad-h correction factor (docs/equations.md)
  std::vector<double> pressure;  // P_i consistent with the evolved variable
  std::vector<double> sound_speed;
  std::vector<double> div_v;
  std::vector<double> curl_v;  // |curl v|
  std::vector<double> alpha;   // artificial-viscosity coefficient

  // --- rates (force loop) ---
  Vec3Field acc;
  std::vector<double> dthermal_dt;  // rate of the kicked thermal variable: du/dt, dA/dt, or
                                    // d(A^(1/gamma))/dt for pressure-entropy (EvolvedField)
  std::vector<double> vsig_max;     // largest signal velocity with any neighbour
  Vec3Field drive_acc;              // the turbulence driving's share of acc (only with it)
  std::vector<double> heat_removed;  // du/dt of the dissipative heating an isothermal gas
                                     // gives its heat bath (only for isothermal gas)

  // --- self-gravity (only with it; gravity/self_gravity.hpp) ---
  std::vector<double> potential;     // phi_i of the last force computation, without self-energy
  std::vector<double> grav_acc_old;  // |a_grav| then: the relative opening criterion's |a_old|
  // TreePM in a periodic box: the mesh's long-range field of the last PM step (only then),
  // kicked at the PM steps' ends (timestep/long_range_stepper.hpp); acc holds the rest.
  Vec3Field acc_pm;
  std::vector<double> potential_pm;  // its part of potential

  // --- leapfrog predictions at the current drift time (read by the density and force loops) ---
  Vec3Field vel_pred;                // predicted velocity
  std::vector<double> thermal_pred;  // predicted A or u, whichever the formulation evolves

  // --- time steps ---
  std::vector<double> own_dt;  // the step its own criteria asked for when its step began (the
                               // limiter's shared bins: timestep/timestep_limiter.hpp)

  // Which of drive_acc, heat_removed, potential, grav_acc_old, acc_pm and potential_pm this set
  // holds (core/optional_fields.hpp); the others are empty. Set before the first resize() with
  // hold_optional_fields(), which also sizes them.
  OptionalFields optional;

  std::size_t size() const { return id.size(); }

  // Calls f(field, held) for every field in field_names order; held: whether this set holds it.
  template <class F>
  void for_each_slot(F&& f) {
    f(id, true);
    for (auto* v : {&pos, &vel, &acc, &vel_pred})
      for (auto& c : *v) f(c, true);
    for (auto& c : drive_acc) f(c, optional.driving);
    for (auto& c : acc_pm) f(c, optional.long_range);
    for (auto* s : {&mass, &entropy, &internal_energy, &h, &density, &num_ngb, &weight, &y,
                    &ytilde, &y_rate, &gradh, &pressure, &sound_speed, &div_v, &curl_v, &alpha,
                    &dthermal_dt, &vsig_max, &thermal_pred, &own_dt})
      f(*s, true);
    f(heat_removed, optional.isothermal);
    f(potential, optional.gravity);
    f(grav_acc_old, optional.gravity);
    f(potential_pm, optional.long_range);
  }
  template <class F>
  void for_each_slot(F&& f) const {
    const_cast<Particles&>(*this).for_each_slot(
        [&f](auto& field, bool held) { f(std::as_const(field), held); });
  }
  // Every field this set holds (the ones resize(), permute(), MPI records and restart files see).
  template <class F>
  void for_each_field(F&& f) {
    for_each_slot([&f](auto& field, bool held) {
      if (held) f(field);
    });
  }
  // The same visit, read-only (restart files, checks).
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<Particles&>(*this).for_each_field([&f](auto& field) { f(std::as_const(field)); });
  }
  // The name of each array for_each_slot() visits, in its order; vector fields per component.
  // A new field needs its name here too (restart files; test_restart_file checks the list).
  static constexpr std::array<const char*, 43> field_names{
      "id",
      "pos.x", "pos.y", "pos.z", "vel.x", "vel.y", "vel.z",
      "acc.x", "acc.y", "acc.z", "vel_pred.x", "vel_pred.y", "vel_pred.z",
      "drive_acc.x", "drive_acc.y", "drive_acc.z", "acc_pm.x", "acc_pm.y", "acc_pm.z",
      "mass", "entropy", "internal_energy", "h", "density", "num_ngb", "weight", "y", "ytilde",
      "y_rate", "gradh", "pressure", "sound_speed", "div_v", "curl_v", "alpha", "dthermal_dt",
      "vsig_max", "thermal_pred", "own_dt", "heat_removed", "potential", "grav_acc_old", "potential_pm"};

  void resize(std::size_t n) {
    for_each_field([n](auto& field) { field.resize(n); });
  }

  // Reorder every field so that new index k holds old index order[k] (size order.size()).
  void permute(std::span<const std::uint32_t> order);
};

}  // namespace psph
