#pragma once
// Kick-drift-kick leapfrog with predicted quantities, as in GADGET-2 (Springel 2005, MNRAS 364,
// 1105).
// State: pos, vel and the evolved thermal variable (entropy or internal_energy) are the kicked
// values; vel_pred and thermal_pred are their predictions at the current drift time, which the
// density and force loops read. Invariant at synchronisation points: pred == kicked.
// One global step dt (kdk_step below):
//   kick(dt/2) [v_n -> v_{n+1/2}], drift(dt) [x_{n+1}, pred = v_n + a_n dt],
//   density + forces at t_{n+1}, kick(dt/2) [v_{n+1}], synchronize_predicted().
#include <cstdint>
#include <span>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/hydro_config.hpp"

namespace psph {

// v += acc dt and thermal += dthermal_dt dt for the active particles. Throws RunError (naming the
// particle) if the thermal variable would become <= 0: energy is never changed silently.
void kick(Particles& p, std::span<const std::uint32_t> active, double dt, ThermalVariable evolved);

// Every particle: pos += vel dt (wrapped into a periodic box), vel_pred += acc dt,
// thermal_pred += dthermal_dt dt, and h scaled by exp(div_v dt / 3) as the next first guess
// (h ~ rho^(-1/3)). Throws RunError if a predicted thermal variable becomes <= 0.
void drift(Particles& p, double dt, const Box& box, ThermalVariable evolved);

// vel_pred = vel and thermal_pred = the evolved variable, for the active particles.
void synchronize_predicted(Particles& p, std::span<const std::uint32_t> active,
                           ThermalVariable evolved);

// Morris & Monaghan (1997):
//   d alpha/dt = -(alpha - alpha_min) / tau + max(-div v, 0) (alpha_max - alpha),
// tau = decay_factor h / c (h = kernel support radius), integrated exactly over dt for frozen
// div v, h, c (unconditionally stable). No-op for the constant scheme.
void evolve_alpha(Particles& p, std::span<const std::uint32_t> active, double dt,
                  const ViscosityConfig& visc);

// Initial alpha: alpha (constant scheme) or alpha_min (Morris-Monaghan), for every particle.
void initialize_alpha(Particles& p, const ViscosityConfig& visc);

// Courant step dt_i = courant_fac h_i / vsig_max_i, with h_i the kernel support radius (GADGET's
// Hsml; GADGET-2 uses 2 courant_fac h / v_sig, so this is the more cautious half of it).
struct CourantStep {
  double dt;               // min over the active particles (infinity if none)
  std::uint32_t particle;  // index where the minimum is attained
};
CourantStep courant_timestep(const Particles& p, std::span<const std::uint32_t> active,
                             double courant_fac);

// min(step.dt, max_dt); throws RunError naming the particle if that is below min_dt.
double limit_timestep(const CourantStep& step, double max_dt, double min_dt, const Particles& p);

// One global KDK step of size dt over `all` particles; compute_forces() must run the density and
// force loops (with tree rebuild/refresh) on the drifted state.
template <class ComputeForces>
void kdk_step(Particles& p, const Box& box, const HydroConfig& cfg,
              std::span<const std::uint32_t> all, double dt, ComputeForces&& compute_forces) {
  const ThermalVariable evolved = evolved_variable(cfg.formulation);
  kick(p, all, 0.5 * dt, evolved);
  evolve_alpha(p, all, 0.5 * dt, cfg.viscosity);
  drift(p, dt, box, evolved);
  compute_forces();
  kick(p, all, 0.5 * dt, evolved);
  evolve_alpha(p, all, 0.5 * dt, cfg.viscosity);
  synchronize_predicted(p, all, evolved);
}

}  // namespace psph
