#include "psph/app/driving_config_from_params.hpp"

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/turbulence/driving_modes.hpp"

namespace psph {

DrivingConfig driving_config_from_params(const params::ParamSet& params, const Box& box) {
  DrivingConfig c;
  c.acceleration = params.real("TurbDriveAcceleration");
  c.k_min = params.real("TurbDriveKMin");
  c.k_max = params.real("TurbDriveKMax");
  c.solenoidal_weight = params.real("TurbDriveSolenoidalWeight");
  c.correlation_time = params.real("TurbDriveCorrelationTime");
  c.update_time = params.has("TurbDriveUpdateTime") ? params.real("TurbDriveUpdateTime")
                                                    : c.correlation_time / 20.0;
  c.seed = static_cast<std::uint64_t>(params.integer("TurbDriveSeed"));
  if (!c.on()) return c;
  if (!box.periodic)
    throw InputError(fmt::format("{}: TurbDriveAcceleration: driving needs a periodic box",
                                 params.key_location("TurbDriveAcceleration")));
  if (driven_modes(c.k_min, c.k_max).empty())
    throw InputError(fmt::format("{}: TurbDriveKMax: no integer wavevector with {} <= |n| <= {}",
                                 params.key_location("TurbDriveKMax"), c.k_min, c.k_max));
  return c;
}

}  // namespace psph
