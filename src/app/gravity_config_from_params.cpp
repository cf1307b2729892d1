#include "psph/app/gravity_config_from_params.hpp"

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/gravity/gravitational_constant.hpp"

namespace psph {

void check_gravity_params(const params::ParamSet& params, int num_ranks) {
  if (!params.flag("SelfGravity")) return;
  const std::string where = params.key_location("SelfGravity");
  if (params.flag("PeriodicBoundariesOn"))
    throw InputError(fmt::format("{}: SelfGravity: self-gravity needs an open box "
                                 "(PeriodicBoundariesOn 0): periodic gravity (TreePM) does not "
                                 "exist yet",
                                 where));
  if (!params.has("SofteningGas"))
    throw InputError(fmt::format("{}: SofteningGas: required with SelfGravity 1", where));
  if (num_ranks > 1)
    throw InputError(fmt::format("{}: SelfGravity: self-gravity runs on one MPI rank only for "
                                 "now (the tree walk does not import other ranks' particles); "
                                 "got {} ranks",
                                 where, num_ranks));
}

gravity::GravityConfig gravity_config_from_params(const params::ParamSet& params,
                                                  const Units& units) {
  gravity::GravityConfig c;
  c.on = params.flag("SelfGravity");
  if (!c.on) return c;
  check_gravity_params(params, 1);
  c.softening_gas = params.real("SofteningGas");
  const double g = params.real("GravityConstantInternal");
  c.options.g = g > 0.0 ? g : gravity::gravitational_constant(units);
  c.options.criterion =  // a code in the registry's range of the enum's values
      static_cast<gravity::OpeningCriterion>(params.integer("TypeOfOpeningCriterion"));
  c.options.opening_angle = params.real("ErrTolTheta");
  c.options.err_tol_force_acc = params.real("ErrTolForceAcc");
  return c;
}

}  // namespace psph
