#include "psph/hydro/thermal_state.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/hydro/anderson_mixing.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/parallel_threshold.hpp"

namespace psph {
namespace {

// The residual f_i = ln(u_i^IC / u_i(A)) of the current density fields; returns max_i |f_i|.
template <class Volume>
double energy_residual(const Particles& p, const GasLaw& gas, std::vector<double>& f) {
  double worst = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i] = std::log(p.internal_energy[i] / Volume::internal_energy_of(p, i, gas));
    worst = std::max(worst, std::abs(f[i]));
  }
  return worst;
}

// A_i such that u_i(A) = u_i^IC (initialize_thermal_state) for an entropy formulation.
template <class Volume>
int solve_entropy(Particles& p, const HydroConfig& cfg, const std::function<void()>& update_density,
                  const Reductions& reductions, std::size_t owned,
                  const ThermalInitOptions& options) {
  std::vector<double> z(owned), f(owned);
  for (std::size_t i = 0; i < owned; ++i)
    z[i] = std::log((cfg.gamma - 1.0) * p.internal_energy[i]);
  AndersonMixing mixing(options.anderson_memory,
                        [&](std::span<double> v) { reductions.sum_each(v); });
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    for (std::size_t i = 0; i < owned; ++i) p.entropy[i] = std::exp(z[i]);
    p.thermal_pred = p.entropy;
    update_density();
    const double residual = reductions.max(energy_residual<Volume>(p, cfg.gas(), f));
    if (residual <= options.tolerance) return iteration;
    mixing.step(z, f);
  }
  throw RunError(fmt::format(
      "converting the initial internal energy to entropy did not converge in {} iterations "
      "(tolerance {:g} on ln u)", options.max_iterations, options.tolerance));
}

// initialize_thermal_state() of adiabatic gas for the formulation of Volume: the IC's u is the
// state of a u formulation; an entropy formulation solves for A.
template <class Volume>
int initialize_adiabatic(Particles& p, const HydroConfig& cfg,
                         const std::function<void()>& update_density,
                         const Reductions& reductions, std::size_t owned,
                         const ThermalInitOptions& options) {
  if constexpr (Volume::evolves == ThermalVariable::energy) {
    p.thermal_pred = p.internal_energy;
    update_density();
    update_thermal_bookkeeping(p, cfg);
    return 1;
  } else {
    return solve_entropy<Volume>(p, cfg, update_density, reductions, owned, options);
  }
}

}  // namespace

void require_positive_internal_energy(const Particles& p, std::size_t owned) {
  owned = std::min(owned, p.size());
  for (std::size_t i = 0; i < owned; ++i)
    if (!(p.internal_energy[i] > 0.0))
      throw RunError(fmt::format("initial internal energy of particle ID {} is {} (must be > 0)",
                                 p.id[i], p.internal_energy[i]));
}

int initialize_thermal_state(Particles& p, const HydroConfig& cfg,
                             const std::function<void()>& update_density,
                             const Reductions& reductions, std::size_t owned,
                             const ThermalInitOptions& options) {
  owned = std::min(owned, p.size());
  if (cfg.eos == EquationOfState::isothermal) {  // A = c_s^2 (gas_law.hpp); the IC's u is unused
    std::fill(p.entropy.begin(), p.entropy.end(), cfg.gas().isothermal_c2);
    p.thermal_pred = p.entropy;
    update_density();
    update_thermal_bookkeeping(p, cfg);
    return 1;
  }
  require_positive_internal_energy(p, owned);
  return dispatch_volume(cfg.formulation, [&](auto volume) {
    return initialize_adiabatic<typename decltype(volume)::type>(p, cfg, update_density,
                                                                 reductions, owned, options);
  });
}

namespace {

// update_thermal_bookkeeping() of particle index(k) for k < n.
template <class Volume, class Index>
void bookkeep_each(Particles& p, const GasLaw& gas, std::int64_t n, Index index) {
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::size_t i = index(k);
    // Isothermal gas: u = P / rho_bar = c_s^2, the temperature's measure (docs/snapshot-format.md)
    if (gas.isothermal()) p.internal_energy[i] = gas.isothermal_c2;
    else Volume::set_unevolved(p, i, gas);
  }
}

template <class Index>
void bookkeep(Particles& p, const HydroConfig& cfg, std::int64_t n, Index index) {
  dispatch_volume(cfg.formulation, [&](auto volume) {
    bookkeep_each<typename decltype(volume)::type>(p, cfg.gas(), n, index);
  });
}

}  // namespace

void update_thermal_bookkeeping(Particles& p, const HydroConfig& cfg) {
  bookkeep(p, cfg, static_cast<std::int64_t>(p.size()),
           [](std::int64_t k) { return static_cast<std::size_t>(k); });
}

void update_thermal_bookkeeping(Particles& p, const HydroConfig& cfg,
                                std::span<const std::uint32_t> which) {
  bookkeep(p, cfg, static_cast<std::int64_t>(which.size()),
           [which](std::int64_t k) { return static_cast<std::size_t>(which[k]); });
}

}  // namespace psph
