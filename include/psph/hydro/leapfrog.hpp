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
// The same with a step per particle: dt[k] for active[k] (hierarchical timesteps).
void kick(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
          ThermalVariable evolved);

// Every particle: pos += vel dt (wrapped into a periodic box), vel_pred += acc dt,
// thermal_pred += dthermal_dt dt, and h scaled by exp(div_v dt / 3) (h ~ rho^(-1/3)): the
// prediction for inactive particles and the first guess of the h solve. Throws RunError if a
// predicted thermal variable becomes <= 0.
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
// The same with a step per particle: dt[k] for active[k].
void evolve_alpha(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
                  const ViscosityConfig& visc);

// Initial alpha: ArtBulkViscConst, i.e. alpha (constant scheme) or alpha_max (Morris-Monaghan),
// for every particle. The Morris-Monaghan source max(-div v, 0) (alpha_max - alpha) only builds
// alpha while a particle is being compressed, which in a strong shock is too late: starting at
// alpha_min, cold gas ahead of a blast meets the shock with alpha ~ 0.05 and is penetrated
// (Sedov, 32^3: particles at 40 km/s ahead of a 23 km/s shock). Starting at alpha_max, alpha
// relaxes to alpha_min on the decay time tau = ArtViscDecayTime h / c wherever the flow is smooth.
void initialize_alpha(Particles& p, const ViscosityConfig& visc);

// Courant step dt_i = 2 courant_fac h_i / vsig_max_i, with h_i the kernel support radius
// (GADGET-2's Hsml) and vsig_max_i = max_j (c_i + c_j - 3 w_ij): the convention of GADGET-2 and
// SWIFT (2 C_CFL gamma_K h / v_sig with gamma_K h the support radius), so that their
// CourantFac / CFL_condition gives the same step here.
inline double courant_dt(double courant_fac, double h, double vsig_max) {
  return 2.0 * courant_fac * h / vsig_max;
}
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
