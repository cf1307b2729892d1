#pragma once
// Shared set-up of the hydro tests: disordered particle sets, the six exact schemes, and one
// density + force evaluation through the public interface (Octree + make_hydro_solver).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "psph/core/box.hpp"
#include "psph/core/constants.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/hydro_solver.hpp"
#include "psph/hydro/viscosity_alpha.hpp"
#include "psph/timestep/kick_drift.hpp"
#include "psph/tree/octree.hpp"

namespace psph::test {

struct Scheme {
  SphFormulation formulation;
  SmoothingLengthWeight h_weight;
  std::string name;
  EquationOfState eos = EquationOfState::adiabatic;
  PressureGradient pressure_gradient = PressureGradient::lagrangian;
};

// c_s of the isothermal schemes: not 1, so that a c_s^2 lost or doubled shows.
inline constexpr double isothermal_test_sound_speed = 0.7;

inline std::vector<Scheme> exact_schemes() {
  using F = SphFormulation;
  using W = SmoothingLengthWeight;
  return {{F::density_entropy, W::same, "density_entropy_same"},
          {F::density_entropy, W::number, "density_entropy_number"},
          {F::pressure_energy, W::same, "pressure_energy_same"},
          {F::pressure_energy, W::number, "pressure_energy_number"},
          {F::pressure_entropy, W::same, "pressure_entropy_same"},
          {F::pressure_entropy, W::number, "pressure_entropy_number"}};
}

// The entropy formulations with isothermal gas (gamma = 1, A = c_s^2; gas_law.hpp).
inline std::vector<Scheme> isothermal_schemes() {
  using F = SphFormulation;
  using W = SmoothingLengthWeight;
  const EquationOfState iso = EquationOfState::isothermal;
  return {{F::density_entropy, W::same, "isothermal_density_entropy_same", iso},
          {F::density_entropy, W::number, "isothermal_density_entropy_number", iso},
          {F::pressure_entropy, W::same, "isothermal_pressure_entropy_same", iso},
          {F::pressure_entropy, W::number, "isothermal_pressure_entropy_number", iso}};
}

inline void PrintTo(const Scheme& s, std::ostream* os) { *os << s.name; }

inline std::string scheme_name(const testing::TestParamInfo<Scheme>& info) {
  return info.param.name;
}

inline HydroConfig config_for(const Scheme& s) {
  HydroConfig cfg;
  cfg.formulation = s.formulation;
  cfg.h_weight = s.h_weight;
  cfg.pressure_gradient = s.pressure_gradient;
  cfg.kernel = KernelType::cubic_spline;
  cfg.num_ngb = 32.0;
  cfg.max_ngb_deviation = 1e-10;
  cfg.eos = s.eos;
  if (s.eos == EquationOfState::isothermal) cfg.isothermal_sound_speed = isothermal_test_sound_speed;
  return cfg;
}

inline HydroConfig inviscid(HydroConfig cfg) {
  cfg.viscosity.scheme = ViscosityScheme::constant;
  cfg.viscosity.alpha = 0.0;
  return cfg;
}

inline std::vector<std::uint32_t> all_indices(const Particles& p) {
  std::vector<std::uint32_t> all(p.size());
  std::iota(all.begin(), all.end(), 0u);
  return all;
}

// The step dt for each of n particles, as kick() and evolve_alpha() take it.
inline std::vector<double> equal_steps(std::size_t n, double dt) {
  return std::vector<double>(n, dt);
}

inline Particles make_gas(std::size_t n) {
  Particles p;
  p.resize(n);
  std::iota(p.id.begin(), p.id.end(), std::uint64_t{1});
  return p;
}

// n^3 particles in the periodic unit box: a lattice stretched along x so that the number
// density varies by (1 + s) / (1 - s), displaced randomly by `jitter` lattice spacings.
inline Particles stretched_lattice(int n, double s, double jitter, std::mt19937_64& rng) {
  Particles p = make_gas(static_cast<std::size_t>(n) * n * n);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double d = 1.0 / n;
  std::size_t k = 0;
  for (int ix = 0; ix < n; ++ix)
    for (int iy = 0; iy < n; ++iy)
      for (int iz = 0; iz < n; ++iz, ++k) {
        const double xi = (ix + 0.5 + jitter * u(rng)) * d;  // dx/dxi = 1 + s cos(2 pi xi)
        const double x = xi + s * std::sin(2.0 * constants::pi * xi) / (2.0 * constants::pi);
        const std::array<double, 3> r{x, (iy + 0.5 + jitter * u(rng)) * d,
                                      (iz + 0.5 + jitter * u(rng)) * d};
        for (int a = 0; a < 3; ++a) p.pos[a][k] = r[a] - std::floor(r[a]);
      }
  return p;
}

// Masses 2^U(-1,1) (a factor 4 range, total 1) and thermal state 2^U(-1/2,1/2) (a factor 2):
// A for the entropy formulations, u for pressure-energy (both fields set).
inline void vary_masses_and_thermal(Particles& p, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double total = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) total += (p.mass[i] = std::exp2(u(rng)));
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.mass[i] /= total;
    p.entropy[i] = p.internal_energy[i] = std::exp2(0.5 * u(rng));
  }
}

// First-guess h from the mean number density (the density loop solves it).
inline void guess_h(Particles& p, double volume, double num_ngb) {
  const double h = std::cbrt(3.0 * num_ngb * volume / (4.0 * constants::pi * p.size()));
  for (double& hi : p.h) hi = h;
}

// Tree, density loop, refresh of the tree's h, force loop: one full evaluation.
inline void evaluate(HydroSolver& solver, Particles& p, Octree& tree, const Box& box) {
  const std::vector<std::uint32_t> all = all_indices(p);
  tree.build(p.pos, p.h, p.mass, box);
  solver.density(p, tree, box, all);
  tree.refresh_h(p.h);
  solver.forces(p, tree, box, all);
}

// Prepares a particle set whose entropy/internal_energy fields hold the state to evolve
// (isothermal gas: A = c_s^2 whatever they hold).
inline void start_state(Particles& p, const HydroConfig& cfg) {
  hold_optional_fields(p, {.isothermal = cfg.eos == EquationOfState::isothermal});  // as a run
  if (cfg.eos == EquationOfState::isothermal)
    std::fill(p.entropy.begin(), p.entropy.end(), cfg.gas().isothermal_c2);
  initialize_alpha(p, cfg.viscosity);
  synchronize_predicted(p, all_indices(p), evolved_field(cfg));
}

}  // namespace psph::test
