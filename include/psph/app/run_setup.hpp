#pragma once
// Everything a run needs from its parameter file and IC header, validated before any work.
#include <filesystem>
#include <string>

#include "psph/core/box.hpp"
#include "psph/core/units.hpp"
#include "psph/gravity/gravity_config.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/params/param_set.hpp"
#include "psph/turbulence/driving_config.hpp"

namespace psph {

struct RunSetup {
  const params::ParamSet* params;  // the file's values, echoed into every snapshot
  Units units;
  Box box;
  HydroConfig hydro;
  DrivingConfig driving;  // TurbDrive*
  gravity::GravityConfig gravity;  // SelfGravity and its settings
  std::filesystem::path output_dir;
  std::string snapshot_base;   // SnapshotFileBase
  double time_begin, time_max;
  double time_between_snapshots;  // 0: snapshots only at TimeBegin and TimeMax
  double max_dt, min_dt;
  bool output_accelerations;
  int power_spectrum_grid;  // PowerSpectrumGrid: N of the N^3 spectra grid, 0: no spectra
};

// The box from BoxSize (one value: a cube; three: x y z) or, when BoxSize is absent, from the IC
// header; throws InputError if neither gives one for a periodic run.
Box resolve_box(const params::ParamSet& params, const InitialConditions& ic);

RunSetup make_run_setup(const params::ParamSet& params, const InitialConditions& ic);
// The same with a known box (a run continued from a restart set, which records it).
RunSetup make_run_setup(const params::ParamSet& params, const Box& box);

}  // namespace psph
