#include "psph/hydro/viscosity_alpha.hpp"

#include <algorithm>
#include <cmath>

#include "psph/hydro/parallel_threshold.hpp"

namespace psph {

void evolve_alpha(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
                  const ViscosityConfig& visc) {
  if (visc.scheme == ViscosityScheme::constant) return;
  // Cullen & Dehnen (2010): decay only, the density loop raises alpha (viscosity_switch.hpp).
  const bool source_term = visc.scheme == ViscosityScheme::morris_monaghan;
  const auto n = static_cast<std::int64_t>(active.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = active[k];
    // Morris & Monaghan (1997) for frozen S, tau: relaxation at rate k = 1/tau + S towards
    // alpha_eq = (alpha_min / tau + S alpha_max) / k.
    const double inv_tau = p.sound_speed[i] / (visc.decay_factor * p.h[i]);
    const double source = source_term ? std::max(-p.div_v[i], 0.0) : 0.0;
    const double rate = inv_tau + source;
    if (!(rate > 0.0)) continue;
    const double equilibrium = (visc.alpha_min * inv_tau + source * visc.alpha) / rate;
    p.alpha[i] = equilibrium + (p.alpha[i] - equilibrium) * std::exp(-rate * dt[k]);
  }
}

void initialize_alpha(Particles& p, const ViscosityConfig& visc) {
  // alpha (constant), alpha_max (Morris & Monaghan: its source comes too late in strong shocks),
  // alpha_min (Cullen & Dehnen: the shock indicator raises alpha before the shock arrives).
  const double a = visc.scheme == ViscosityScheme::cullen_dehnen ? visc.alpha_min : visc.alpha;
  std::fill(p.alpha.begin(), p.alpha.end(), a);
}

}  // namespace psph
