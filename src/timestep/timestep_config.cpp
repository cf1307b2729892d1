#include "psph/timestep/timestep_config.hpp"

#include <cmath>

namespace psph {

TimestepConfig timestep_config_from_params(const params::ParamSet& params, double max_dt,
                                           double min_dt) {
  TimestepConfig c;
  c.individual = params.flag("IndividualTimesteps");
  c.courant_fac = params.real("CourantFac");
  c.accuracy = params.real("ErrTolIntAccuracy");
  if (params.flag("SelfGravity") && params.has("SofteningGas"))
    c.softening = params.real("SofteningGas");
  c.max_dt = max_dt;
  c.min_dt = min_dt;
  c.limiter = params.flag("TimestepLimiter");
  c.limiter_bins = static_cast<int>(std::floor(std::log2(params.real("TimestepLimiterFactor"))));
  return c;
}

}  // namespace psph
