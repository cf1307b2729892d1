#pragma once
#include "psph/core/box.hpp"
#include "psph/params/param_set.hpp"
#include "psph/turbulence/driving_config.hpp"

namespace psph {

// The TurbDrive* settings of a validated parameter file; InputError (naming the key) if driving
// is on in an open box or the band [TurbDriveKMin, TurbDriveKMax] holds no wavevector.
DrivingConfig driving_config_from_params(const params::ParamSet& params, const Box& box);

}  // namespace psph
