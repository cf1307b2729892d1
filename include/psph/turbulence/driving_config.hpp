#pragma once
// The parameters of the large-scale turbulence driving (TurbDrive* keys, src/params/registry.cpp).
#include <cstdint>

namespace psph {

struct DrivingConfig {
  double acceleration = 0.0;       // TurbDriveAcceleration: rms of the field; 0: no driving
  double k_min = 1.0, k_max = 3.0;  // TurbDriveKMin/KMax: driven |k| L / (2 pi), inclusive
  double solenoidal_weight = 1.0;  // TurbDriveSolenoidalWeight zeta: 1 solenoidal, 0 compressive
  double correlation_time = 1.0;   // TurbDriveCorrelationTime T of the OU process
  double update_time = 0.05;       // TurbDriveUpdateTime: the field changes every this much time
  std::uint64_t seed = 42;         // TurbDriveSeed

  bool on() const { return acceleration > 0.0; }
};

}  // namespace psph
