#pragma once
#include <string>
#include <utility>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/units.hpp"
#include "psph/core/thermal_variable.hpp"
#include "psph/io/snapshot_format.hpp"

namespace psph {

// Everything a snapshot records besides the particles.
struct SnapshotInfo {
  SnapshotFormat format = SnapshotFormat::gadget;  // SnapshotFormat: layout and dataset names
  double time = 0.0;  // internal time units
  Box box;            // BoxSize (gadget: a scalar for a cube; swift: always a 3-vector)
  Units units = default_units();
  double gamma = 5.0 / 3.0;
  std::string formulation;  // SphFormulation, e.g. "pressure-entropy"
  std::string kernel;       // KernelType, e.g. "cubic-spline"
  double num_ngb = 32.0;    // DesNumNgb
  std::vector<std::pair<std::string, std::string>> parameters;  // every parameter used, as text

  // Optional PartType0 datasets: Acceleration, the rate of the evolved thermal variable
  // (RateOfChangeOfEntropy dA/dt or RateOfChangeOfInternalEnergy du/dt, from `evolved`) and
  // the gravitational Potential.
  ThermalVariable evolved = ThermalVariable::entropy;
  double kick_exponent = 1.0;  // EvolvedField: Particles::dthermal_dt is the rate of A^this
  bool write_acceleration = false;
  bool write_thermal_rate = false;
  bool write_potential = false;  // PartType0 Potential (self-gravity)
  bool write_long_range = false;  // LongRangeAcceleration (OutputAccelerations 1, TreePM)
};

}  // namespace psph
