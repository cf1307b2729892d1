#pragma once
// Kick and drift of the KDK leapfrog with predicted quantities, as in GADGET-2 (Springel 2005,
// MNRAS 364, 1105); the hierarchical step schedule that calls them is hierarchical_stepper.hpp.
// State: pos, vel and the evolved thermal variable (entropy or internal_energy, the field the
// formulation names in its EvolvedField) are the kicked values; vel_pred and thermal_pred are
// their predictions at the current drift time, which the density and force loops read.
// Invariant at synchronisation points: pred == kicked.
// One global step dt:
//   kick(dt/2) [v_n -> v_{n+1/2}], drift(dt) [x_{n+1}, pred = v_n + a_n dt],
//   density + forces at t_{n+1}, kick(dt/2) [v_{n+1}], synchronize_predicted().
#include <cstdint>
#include <span>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/formulation.hpp"

namespace psph {

// v += acc dt[k] and thermal^e += dthermal_dt dt[k] (e = evolved.kick_exponent, usually 1) for
// each active[k] (hierarchical timesteps: a step per particle). Throws RunError (naming the particle) if the thermal variable would
// become <= 0: energy is never changed silently.
void kick(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
          const EvolvedField& evolved);

// Every particle: pos += vel dt (wrapped into a periodic box), vel_pred += acc dt,
// thermal_pred^e += dthermal_dt dt, and h scaled by exp(div_v dt / 3) (h ~ rho^(-1/3)): the
// prediction for inactive particles and the first guess of the h solve. Throws RunError if a
// predicted thermal variable becomes <= 0.
void drift(Particles& p, double dt, const Box& box, const EvolvedField& evolved);

// vel_pred = vel and thermal_pred = the evolved variable, for the active particles.
void synchronize_predicted(Particles& p, std::span<const std::uint32_t> active,
                           const EvolvedField& evolved);

}  // namespace psph
