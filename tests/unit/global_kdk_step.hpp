#pragma once
// Test helpers: one global kick-drift-kick step over every particle, and the smallest Courant
// step of a set, for the unit tests that integrate without the hierarchical stepper.
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/hydro_solver.hpp"
#include "psph/hydro/viscosity_alpha.hpp"
#include "psph/timestep/kick_drift.hpp"
#include "psph/timestep/timestep_criteria.hpp"

namespace psph::test {

// The smallest Courant step 2 courant_fac h_i / vsig_max_i over `active` (infinity if none has
// a signal velocity), and the particle where it is attained.
inline StepRequest courant_timestep(const Particles& p, std::span<const std::uint32_t> active,
                                    double courant_fac) {
  StepRequest best{std::numeric_limits<double>::infinity(), StepCriterion::courant, 0};
  for (const std::uint32_t i : active) {
    if (!(p.vsig_max[i] > 0.0)) continue;
    const double dt = courant_dt(courant_fac, p.h[i], p.vsig_max[i]);
    if (dt < best.dt) best = {dt, StepCriterion::courant, i};
  }
  return best;
}

// One global KDK step of size dt over `all` particles, predicted as the hierarchical stepper
// predicts; compute_forces() must run the density and force loops (with tree rebuild/refresh)
// on the drifted state.
template <class ComputeForces>
void kdk_step(Particles& p, const Box& box, const HydroConfig& cfg,
              std::span<const std::uint32_t> all, double dt, ComputeForces&& compute_forces) {
  const EvolvedField evolved = evolved_field(cfg);
  const std::unique_ptr<HydroSolver> hydro = make_hydro_solver(cfg);
  const std::vector<double> half(all.size(), 0.5 * dt);
  kick(p, all, half, evolved);
  evolve_alpha(p, all, half, cfg.viscosity);
  drift(p, dt, box);
  if (hydro->predict(p, dt) < p.size())
    throw std::runtime_error("kdk_step: a predicted thermal variable became <= 0");
  compute_forces();
  kick(p, all, half, evolved);
  evolve_alpha(p, all, half, cfg.viscosity);
  synchronize_predicted(p, all, evolved);
  hydro->express_kicked(p, all);
}

}  // namespace psph::test
