#include "psph/app/run_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "psph/app/driving_config_from_params.hpp"
#include "psph/app/gravity_config_from_params.hpp"
#include "psph/app/hydro_config_from_params.hpp"
#include "psph/core/error.hpp"

namespace psph {

namespace {

// Extent of the particles, for the BoxSize of an open box that gave none.
std::array<double, 3> particle_extent(const Particles& p) {
  std::array<double, 3> extent{};
  for (int a = 0; a < 3; ++a) {
    if (p.size() == 0) continue;
    const auto [lo, hi] = std::minmax_element(p.pos[a].begin(), p.pos[a].end());
    extent[a] = *hi - *lo;
  }
  return extent;
}

// PowerSpectrumGrid: even (the r2c layout's Nyquist plane), and only on a periodic cube.
int power_spectrum_grid(const params::ParamSet& params, const Box& box) {
  const auto n = static_cast<int>(params.integer("PowerSpectrumGrid"));
  if (n == 0) return 0;
  const std::string where = params.key_location("PowerSpectrumGrid");
  if (n % 2 != 0)
    throw InputError(fmt::format("{}: PowerSpectrumGrid: must be even, got {}", where, n));
  if (!box.periodic || box.size[1] != box.size[0] || box.size[2] != box.size[0])
    throw InputError(fmt::format("{}: PowerSpectrumGrid: power spectra need a periodic cubic box",
                                 where));
  return n;
}

}  // namespace

Box resolve_box(const params::ParamSet& params, const InitialConditions& ic) {
  Box box;
  box.periodic = params.flag("PeriodicBoundariesOn");
  if (params.has("BoxSize")) {
    const auto v = params.reals("BoxSize");
    box.size = v.size() == 1 ? std::array{v[0], v[0], v[0]} : std::array{v[0], v[1], v[2]};
  } else if (ic.box_size) {
    box.size = *ic.box_size;
  } else if (box.periodic) {
    throw InputError(fmt::format(
        "{}: BoxSize: not given, and the IC file {} has no Header BoxSize; a periodic run needs one",
        params.source(), ic.file));
  } else {
    box.size = particle_extent(ic.particles);
  }
  return box;
}

RunSetup make_run_setup(const params::ParamSet& params, const InitialConditions& ic) {
  return make_run_setup(params, resolve_box(params, ic));
}

RunSetup make_run_setup(const params::ParamSet& params, const Box& box) {
  RunSetup s{};
  s.params = &params;
  s.units = Units{params.real("UnitLength_in_cm"), params.real("UnitMass_in_g"),
                  params.real("UnitVelocity_in_cm_per_s")};
  s.box = box;
  s.hydro = hydro_config_from_params(params);
  s.driving = driving_config_from_params(params, box);
  s.gravity = gravity_config_from_params(params, s.units);
  s.output_dir = params.text("OutputDir");
  s.snapshot_base = params.text("SnapshotFileBase");
  s.time_begin = params.real("TimeBegin");
  s.time_max = params.real("TimeMax");
  s.time_between_snapshots = params.real("TimeBetSnapshot");
  s.max_dt = params.has("MaxSizeTimestep") ? params.real("MaxSizeTimestep")
                                            : std::max(s.time_max - s.time_begin,
                                                       std::numeric_limits<double>::min());
  s.min_dt = params.real("MinSizeTimestep");
  s.output_accelerations = params.flag("OutputAccelerations");
  s.power_spectrum_grid = power_spectrum_grid(params, box);
  return s;
}

}  // namespace psph
