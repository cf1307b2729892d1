#pragma once
// Everything a run needs from its parameter file and IC header, validated before any work: the
// Simulation reads its options here, never from the parameter set.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/optional_fields.hpp"
#include "psph/core/reductions.hpp"
#include "psph/core/units.hpp"
#include "psph/gravity/gravity_config.hpp"
#include "psph/hydro/energy_injection.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/io/initial_conditions.hpp"
#include "psph/io/snapshot_format.hpp"
#include "psph/params/param_set.hpp"
#include "psph/timestep/timestep_config.hpp"
#include "psph/turbulence/driving_config.hpp"

namespace psph {

struct RunSetup {
  std::string param_file;   // the parameter file as given (psph -r <param_file> continues)
  std::string physics_keys;  // the keys a continued run must not change (restart_keys.hpp)
  Units units;
  Box box;
  HydroConfig hydro;
  TimestepConfig timestep;
  Injection injection;  // Injection*: energy 0 for none
  DrivingConfig driving;  // TurbDrive*
  gravity::GravityConfig gravity;  // SelfGravity and its settings
  std::filesystem::path output_dir;
  std::string snapshot_base;   // SnapshotFileBase
  SnapshotFormat snapshot_format;
  int files_per_snapshot;  // NumFilesPerSnapshot
  std::vector<std::pair<std::string, std::string>> parameters;  // echoed into every snapshot
  double time_begin, time_max;
  double time_between_snapshots;  // 0: snapshots only at TimeBegin and TimeMax
  bool output_accelerations;
  int power_spectrum_grid;  // PowerSpectrumGrid: N of the N^3 spectra grid, 0: no spectra
  OptionalFields fields;    // the particle fields its physics needs beyond the common ones
};

// The box from BoxSize (one value: a cube; three: x y z) or, when BoxSize is absent, from the IC
// header; throws InputError if neither gives one for a periodic run. An open box given by neither
// is the extent of the particles of every rank (ranks: those the ICs are spread over).
// Collective.
Box resolve_box(const params::ParamSet& params, const InitialConditions& ic,
                const Reductions& ranks);

// From initial conditions: also throws InputError if their thermal variable cannot start the
// formulation (entropy A for one that evolves u). Collective.
RunSetup make_run_setup(const params::ParamSet& params, const InitialConditions& ic,
                        const Reductions& ranks);
// The same with a known box (a run continued from a restart set, which records it).
RunSetup make_run_setup(const params::ParamSet& params, const Box& box);

}  // namespace psph
