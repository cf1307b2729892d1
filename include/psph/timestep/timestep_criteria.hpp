#pragma once
// The timestep a particle asks for, from its own state after the force loop.
#include <cstdint>

#include "psph/core/particles.hpp"
#include "psph/timestep/timestep_config.hpp"

namespace psph {

// Courant step dt_i = 2 courant_fac h_i / vsig_max_i, with h_i the kernel support radius
// (GADGET-2's Hsml) and vsig_max_i = max_j (c_i + c_j - 3 w_ij): the convention of GADGET-2 and
// SWIFT (2 C_CFL gamma_K h / v_sig with gamma_K h the support radius), so that their
// CourantFac / CFL_condition gives the same step here.
inline double courant_dt(double courant_fac, double h, double vsig_max) {
  return 2.0 * courant_fac * h / vsig_max;
}

// Springel (2005) eq. 34: dt = sqrt(2 eta eps / |a|), with eta = ErrTolIntAccuracy and eps the
// softening length; infinity for |a| = 0.
double acceleration_dt(double accuracy, double eps, double acceleration);

// Which criterion sets a particle's step.
enum class StepCriterion { courant, acceleration };

// The step particle `particle` asks for, and the criterion that set it.
struct StepRequest {
  double dt;
  StepCriterion criterion;
  std::uint32_t particle;
};

// min(step.dt, max_dt); throws RunError naming the particle and its criterion if that is below
// min_dt.
double limit_timestep(const StepRequest& step, double max_dt, double min_dt, const Particles& p);

// dt_i = min(2 C h_i / v_sig,i, sqrt(2 eta eps_i / |a_i|), MaxSizeTimestep): the Courant condition
// on the largest signal velocity with any neighbour and the acceleration criterion of GADGET-2
// (Springel 2005, §5, eq. 34) with the Plummer-equivalent softening eps (self-gravity) or, without
// gravity, the kernel support radius h_i in its place. |a_i| is the whole acceleration (hydro,
// gravity, driving). Throws RunError naming the particle if dt_i < MinSizeTimestep.
double particle_timestep(const Particles& p, std::uint32_t i, const TimestepConfig& c);
// The same step, min(criteria, MaxSizeTimestep), without the MinSizeTimestep check: for a
// neighbour's step (the limiter's OwnSteps), which its own activity checks.
double unchecked_timestep(const Particles& p, std::uint32_t i, const TimestepConfig& c);

}  // namespace psph
