#pragma once
// Settings of the hierarchical timesteps and of the timestep limiter.
#include "psph/params/param_set.hpp"

namespace psph {

struct TimestepConfig {
  bool individual = true;   // IndividualTimesteps; false: every particle in the smallest bin
  double courant_fac = 0.075;  // CourantFac: dt = 2 courant_fac h / v_sig (h = support radius)
  double accuracy = 0.025;    // ErrTolIntAccuracy eta of dt = sqrt(2 eta h / |a|)
  double softening = 0.0;     // with self-gravity SofteningGas, eps in place of h there; 0: h
  double max_dt = 1.0;        // MaxSizeTimestep
  double min_dt = 0.0;        // MinSizeTimestep: a smaller step stops the run
  bool limiter = true;        // TimestepLimiter (Durier & Dalla Vecchia 2012)
  int limiter_bins = 2;       // log2 of TimestepLimiterFactor: bins differ by at most this
};

// From IndividualTimesteps, CourantFac, ErrTolIntAccuracy, TimestepLimiter and
// TimestepLimiterFactor (rounded down to a power of two), SofteningGas with SelfGravity 1;
// max_dt and min_dt as resolved by the run setup.
TimestepConfig timestep_config_from_params(const params::ParamSet& params, double max_dt,
                                           double min_dt);

}  // namespace psph
