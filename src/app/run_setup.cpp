#include "psph/app/run_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "psph/app/driving_config_from_params.hpp"
#include "psph/app/gravity_config_from_params.hpp"
#include "psph/app/hydro_config_from_params.hpp"
#include "psph/app/restart_keys.hpp"
#include "psph/core/error.hpp"
#include "psph/hydro/formulation.hpp"

namespace psph {

namespace {

// Extent of the gas and collisionless particles of all ranks, for the BoxSize of an open box
// that gave none. Collective.
std::array<double, 3> particle_extent(const InitialConditions& ic, const Reductions& ranks) {
  std::array<double, 3> extent{};
  for (int a = 0; a < 3; ++a) {
    std::vector<double> x = ic.particles.pos[a];
    x.insert(x.end(), ic.collisionless.pos[a].begin(), ic.collisionless.pos[a].end());
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    const double inf = std::numeric_limits<double>::infinity();
    const double low = ranks.min(x.empty() ? inf : *lo), high = ranks.max(x.empty() ? -inf : *hi);
    extent[a] = high >= low ? high - low : 0.0;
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

// InjectionEnergy, InjectionParticles, InjectionShape; InjectionCentre or the box centre.
Injection injection(const params::ParamSet& params, const Box& box) {
  Injection inj;
  inj.energy = params.real("InjectionEnergy");
  inj.count = static_cast<std::size_t>(params.integer("InjectionParticles"));
  inj.shape = params.choice("InjectionShape", injection_shape_choices);
  for (int a = 0; a < 3; ++a) inj.centre[a] = 0.5 * box.size[a];
  if (params.has("InjectionCentre")) {
    const std::vector<double> c = params.reals("InjectionCentre");
    for (int a = 0; a < 3; ++a) inj.centre[a] = c[c.size() == 1 ? 0 : a];
  }
  return inj;
}

// ICs that give entropy A cannot start a formulation that evolves u (an isothermal gas sets
// A = c_s^2 whatever the ICs hold).
void check_ic_thermal(const params::ParamSet& params, const HydroConfig& hydro,
                      ThermalVariable ic_thermal) {
  if (hydro.eos == EquationOfState::isothermal || ic_thermal != ThermalVariable::entropy ||
      evolved_field(hydro).variable == ThermalVariable::entropy)
    return;
  throw InputError(fmt::format("{}: SphFormulation: {} evolves u, but the ICs give entropy A; "
                               "give InternalEnergy (u) in the IC file",
                               params.key_location("SphFormulation"),
                               formulation_name(hydro)));
}

}  // namespace

Box resolve_box(const params::ParamSet& params, const InitialConditions& ic,
                const Reductions& ranks) {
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
    box.size = particle_extent(ic, ranks);
  }
  return box;
}

RunSetup make_run_setup(const params::ParamSet& params, const InitialConditions& ic,
                        const Reductions& ranks) {
  RunSetup s = make_run_setup(params, resolve_box(params, ic, ranks));
  check_ic_thermal(params, s.hydro, ic.thermal);
  return s;
}

RunSetup make_run_setup(const params::ParamSet& params, const Box& box) {
  RunSetup s{};
  s.param_file = params.source();
  s.physics_keys = physics_keys_text(params);
  s.units = Units{params.real("UnitLength_in_cm"), params.real("UnitMass_in_g"),
                  params.real("UnitVelocity_in_cm_per_s")};
  s.box = box;
  s.hydro = hydro_config_from_params(params);
  s.injection = injection(params, box);
  s.driving = driving_config_from_params(params, box);
  s.gravity = gravity_config_from_params(params, s.units, box);
  s.output_dir = params.text("OutputDir");
  s.snapshot_base = params.text("SnapshotFileBase");
  s.snapshot_format = params.choice("SnapshotFormat", snapshot_format_choices);
  s.files_per_snapshot = static_cast<int>(params.integer("NumFilesPerSnapshot"));
  s.parameters = params.used();
  s.time_begin = params.real("TimeBegin");
  s.time_max = params.real("TimeMax");
  s.time_between_snapshots = params.real("TimeBetSnapshot");
  const double span = std::max(s.time_max - s.time_begin, std::numeric_limits<double>::min());
  const double max_dt = params.has("MaxSizeTimestep") ? params.real("MaxSizeTimestep") : span;
  s.timestep = timestep_config_from_params(params, max_dt, params.real("MinSizeTimestep"));
  s.output_accelerations = params.flag("OutputAccelerations");
  s.power_spectrum_grid = power_spectrum_grid(params, box);
  s.fields = {.driving = s.driving.on(),
              .isothermal = s.hydro.eos == EquationOfState::isothermal,
              .gravity = s.gravity.on,
              .long_range = s.gravity.on && box.periodic};  // TreePM (gravity_config.hpp)
  return s;
}

}  // namespace psph
