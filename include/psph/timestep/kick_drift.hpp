#pragma once
// Kick and drift of the KDK leapfrog with predicted quantities, as in GADGET-2 (Springel 2005,
// MNRAS 364, 1105); the hierarchical step schedule that calls them is hierarchical_stepper.hpp.
// State: pos, vel and the evolved thermal variable (entropy or internal_energy, the field the
// formulation names in its EvolvedField) are the kicked values; vel_pred and thermal_pred are
// their predictions at the current drift time, which the density and force loops read.
// Invariant at synchronisation points: pred == kicked.
// One global step dt:
//   kick(dt/2) [v_n -> v_{n+1/2}], drift(dt) [x_{n+1}, pred = v_n + a_n dt],
//   HydroSolver::predict(dt) [h, thermal_pred, kernel sums], density + forces at t_{n+1},
//   kick(dt/2) [v_{n+1}], synchronize_predicted() and HydroSolver::express_kicked().
#include <cstdint>
#include <span>

#include "psph/core/box.hpp"
#include "psph/core/error.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/formulation.hpp"

namespace psph {

// v += acc dt[k] and thermal^e += dthermal_dt dt[k] (e = evolved.kick_exponent, usually 1) for
// each active[k] (hierarchical timesteps: a step per particle). Throws RunError (naming the particle) if the thermal variable would
// become <= 0: energy is never changed silently.
void kick(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
          const EvolvedField& evolved);

// Every particle: pos += vel dt (wrapped into a periodic box), vel_pred += acc dt. The rest of
// the prediction (h, thermal_pred, the kernel sums) is the hydro solver's (HydroSolver::predict).
void drift(Particles& p, double dt, const Box& box);

// The error of a prediction over dt that would make particle i's thermal variable <= 0.
RunError predicted_thermal_error(const Particles& p, std::uint32_t i, const EvolvedField& evolved,
                                 double dt);

// vel_pred = vel and thermal_pred = the evolved variable, for the active particles.
void synchronize_predicted(Particles& p, std::span<const std::uint32_t> active,
                           const EvolvedField& evolved);

}  // namespace psph
