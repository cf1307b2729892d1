#include "psph/hydro/thermal_state.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/hydro/anderson_mixing.hpp"
#include "psph/hydro/conserved_totals.hpp"
#include "psph/hydro/parallel_threshold.hpp"

namespace psph {
namespace {

// The residual f_i = ln(u_i^IC / u_i(A)) of the current density fields; returns max_i |f_i|.
double energy_residual(const Particles& p, const GasLaw& gas, std::vector<double>& f) {
  double worst = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    f[i] = std::log(p.internal_energy[i] / consistent_internal_energy(p, i, gas));
    worst = std::max(worst, std::abs(f[i]));
  }
  return worst;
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
  if (evolved_variable(cfg.formulation) == ThermalVariable::energy) {
    p.thermal_pred = p.internal_energy;
    update_density();
    update_thermal_bookkeeping(p, cfg);
    return 1;
  }
  std::vector<double> z(owned), f(owned);
  for (std::size_t i = 0; i < owned; ++i)
    z[i] = std::log((cfg.gamma - 1.0) * p.internal_energy[i]);
  AndersonMixing mixing(options.anderson_memory,
                        [&](std::span<double> v) { reductions.sum_each(v); });
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    for (std::size_t i = 0; i < owned; ++i) p.entropy[i] = std::exp(z[i]);
    p.thermal_pred = p.entropy;
    update_density();
    const double residual = reductions.max(energy_residual(p, cfg.gas(), f));
    if (residual <= options.tolerance) return iteration;
    mixing.step(z, f);
  }
  throw RunError(fmt::format(
      "converting the initial internal energy to entropy did not converge in {} iterations "
      "(tolerance {:g} on ln u)", options.max_iterations, options.tolerance));
}

namespace {

// update_thermal_bookkeeping() of particle index(k) for k < n.
template <class Index>
void bookkeep_each(Particles& p, const HydroConfig& cfg, std::int64_t n, Index index) {
  const bool entropy_evolved = evolved_variable(cfg.formulation) == ThermalVariable::entropy;
  const GasLaw gas = cfg.gas();
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::size_t i = index(k);
    // Isothermal gas: u = P / rho_bar = c_s^2, the temperature's measure (docs/snapshot-format.md)
    if (gas.isothermal()) p.internal_energy[i] = gas.isothermal_c2;
    else if (entropy_evolved) p.internal_energy[i] = consistent_internal_energy(p, i, gas);
    else p.entropy[i] = p.pressure[i] * std::pow(p.weight[i] / (p.y[i] * p.mass[i]), gas.gamma);
  }
}

}  // namespace

void update_thermal_bookkeeping(Particles& p, const HydroConfig& cfg) {
  bookkeep_each(p, cfg, static_cast<std::int64_t>(p.size()),
                [](std::int64_t k) { return static_cast<std::size_t>(k); });
}

void update_thermal_bookkeeping(Particles& p, const HydroConfig& cfg,
                                std::span<const std::uint32_t> which) {
  bookkeep_each(p, cfg, static_cast<std::int64_t>(which.size()),
                [which](std::int64_t k) { return static_cast<std::size_t>(which[k]); });
}

}  // namespace psph
