#pragma once
// The time evolution of the per-particle viscosity coefficient alpha: its initial value and its
// update over a kick (the Cullen & Dehnen shock indicator that raises it is viscosity_switch.hpp).
#include <cstdint>
#include <span>

#include "psph/core/particles.hpp"
#include "psph/hydro/hydro_config.hpp"

namespace psph {

// Morris & Monaghan (1997):
//   d alpha/dt = -(alpha - alpha_min) / tau + max(-div v, 0) (alpha_max - alpha),
// tau = decay_factor h / c (h = kernel support radius), integrated exactly over dt for frozen
// div v, h, c (unconditionally stable), over dt[k] for each active[k]. No-op for the constant
// scheme.
void evolve_alpha(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
                  const ViscosityConfig& visc);

// Initial alpha: ArtBulkViscConst, i.e. alpha (constant scheme) or alpha_max (Morris-Monaghan),
// for every particle. The Morris-Monaghan source max(-div v, 0) (alpha_max - alpha) only builds
// alpha while a particle is being compressed, which in a strong shock is too late: starting at
// alpha_min, cold gas ahead of a blast meets the shock with alpha ~ 0.05 and is penetrated
// (Sedov, 32^3: particles at 40 km/s ahead of a 23 km/s shock). Starting at alpha_max, alpha
// relaxes to alpha_min on the decay time tau = ArtViscDecayTime h / c wherever the flow is smooth.
void initialize_alpha(Particles& p, const ViscosityConfig& visc);

}  // namespace psph
