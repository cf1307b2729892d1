#include "psph/app/gravity_config_from_params.hpp"

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/gravity/gravitational_constant.hpp"

namespace psph {

void check_gravity_params(const params::ParamSet& params) {
  if (!params.flag("SelfGravity")) return;
  const std::string where = params.key_location("SelfGravity");
  if (params.flag("PeriodicBoundariesOn") && !params.has("PMGridSize"))
    throw InputError(fmt::format("{}: PMGridSize: required with SelfGravity 1 in a periodic box "
                                 "(TreePM's mesh)",
                                 where));
  bool any_softening = false;
  for (const char* key : gravity::softening_keys) any_softening = any_softening || params.has(key);
  if (!any_softening)
    throw InputError(fmt::format("{}: SofteningGas: required with SelfGravity 1 (with the "
                                 "Softening<Type> of every other particle type the ICs hold)",
                                 where));
}

void check_particle_types(const params::ParamSet& params, const TypeCounts& counts) {
  const bool gravity = params.flag("SelfGravity");
  for (int k = 0; k < gravity::num_particle_types; ++k) {
    if (counts[k] == 0) continue;
    if (k > 0 && !gravity)
      throw InputError(fmt::format("{}: SelfGravity: the ICs hold {} collisionless particles of "
                                   "type {}, which feel gravity only: set SelfGravity 1",
                                   params.key_location("SelfGravity"), counts[k], k));
    if (gravity && !params.has(gravity::softening_keys[k]))
      throw InputError(fmt::format("{}: {}: required with SelfGravity 1: the ICs hold {} "
                                   "particles of type {}",
                                   params.key_location("SelfGravity"),
                                   gravity::softening_keys[k], counts[k], k));
  }
}

namespace {

// TreePM's settings in a periodic box: a cube, and r_cut within half of it (one image in reach).
gravity::TreePmSettings tree_pm_settings(const params::ParamSet& params, const Box& box) {
  const std::string where = params.key_location("PMGridSize");
  if (box.size[1] != box.size[0] || box.size[2] != box.size[0])
    throw InputError(fmt::format("{}: PMGridSize: TreePM needs a cubic box, got {} x {} x {}",
                                 where, box.size[0], box.size[1], box.size[2]));
  gravity::TreePmSettings s;
  s.grid = static_cast<int>(params.integer("PMGridSize"));
  s.asmth = params.real("TreePMSplitScale");
  s.rcut = params.real("TreePMCutoff");
  s.max_rms_displacement = params.real("MaxRMSDisplacementFac");
  if (!(s.asmth * s.rcut <= 0.5 * s.grid))
    throw InputError(fmt::format("{}: PMGridSize: the cut-off TreePMSplitScale x TreePMCutoff = "
                                 "{} cells exceeds half the mesh ({} cells)",
                                 where, s.asmth * s.rcut, 0.5 * s.grid));
  return s;
}

}  // namespace

gravity::GravityConfig gravity_config_from_params(const params::ParamSet& params,
                                                  const Units& units, const Box& box) {
  gravity::GravityConfig c;
  c.on = params.flag("SelfGravity");
  if (!c.on) return c;
  check_gravity_params(params);
  for (int k = 0; k < gravity::num_particle_types; ++k)
    if (params.has(gravity::softening_keys[k]))
      c.softening[k] = params.real(gravity::softening_keys[k]);
  const double g = params.real("GravityConstantInternal");
  c.options.g = g > 0.0 ? g : gravity::gravitational_constant(units);
  c.options.criterion =  // a code in the registry's range of the enum's values
      static_cast<gravity::OpeningCriterion>(params.integer("TypeOfOpeningCriterion"));
  c.options.opening_angle = params.real("ErrTolTheta");
  c.options.err_tol_force_acc = params.real("ErrTolForceAcc");
  if (box.periodic) c.tree_pm = tree_pm_settings(params, box);
  return c;
}

}  // namespace psph
