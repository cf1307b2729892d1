#pragma once
#include "psph/hydro/hydro_config.hpp"
#include "psph/params/param_set.hpp"

namespace psph {

// The hydro settings named in a validated parameter file (SphFormulation, KernelType, ...).
HydroConfig hydro_config_from_params(const params::ParamSet& params);

}  // namespace psph
