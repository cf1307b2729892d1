#include "psph/app/hydro_config_from_params.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "psph/core/error.hpp"

namespace psph {
namespace {

// EquationOfState and IsothermalSoundSpeed: the sound speed given iff the gas is isothermal (and
// GammaAdiabatic then not), an isothermal gas only where it is defined (check_equation_of_state)
// and never heated.
void read_equation_of_state(const params::ParamSet& params, HydroConfig& cfg) {
  cfg.eos = params.choice("EquationOfState", equation_of_state_choices);
  const bool isothermal = cfg.eos == EquationOfState::isothermal;
  const bool given = params.has("IsothermalSoundSpeed");
  if (isothermal && !given)
    throw InputError(fmt::format("{}: IsothermalSoundSpeed: required with EquationOfState "
                                 "isothermal", params.key_location("EquationOfState")));
  if (!isothermal && given)
    throw InputError(fmt::format("{}: IsothermalSoundSpeed: only used with EquationOfState "
                                 "isothermal (here adiabatic)",
                                 params.key_location("IsothermalSoundSpeed")));
  if (!isothermal) return;
  if (params.given("GammaAdiabatic"))
    throw InputError(fmt::format("{}: GammaAdiabatic: not used by isothermal gas (EquationOfState "
                                 "isothermal; P = c_s^2 rho)",
                                 params.key_location("GammaAdiabatic")));
  cfg.isothermal_sound_speed = params.real("IsothermalSoundSpeed");
  try {
    check_equation_of_state(cfg);
  } catch (const std::invalid_argument& e) {
    throw InputError(
        fmt::format("{}: EquationOfState: {}", params.key_location("EquationOfState"), e.what()));
  }
  if (params.real("InjectionEnergy") != 0.0)
    throw InputError(fmt::format("{}: InjectionEnergy: isothermal gas cannot be heated "
                                 "(EquationOfState isothermal)",
                                 params.key_location("InjectionEnergy")));
}

}  // namespace

HydroConfig hydro_config_from_params(const params::ParamSet& params) {
  HydroConfig cfg;
  const FormulationChoice formulation = params.choice("SphFormulation", sph_formulation_choices);
  cfg.formulation = formulation.formulation;
  cfg.pressure_gradient = formulation.pressure_gradient;
  cfg.h_weight = params.choice("SmoothingLengthWeight", smoothing_length_weight_choices);
  cfg.grad_h_terms = params.flag("GradHTerms");
  cfg.kernel = parse_kernel_type(params.text("KernelType"));
  cfg.num_ngb = params.has("DesNumNgb") ? params.real("DesNumNgb")
                                         : kernel_default_num_ngb(cfg.kernel);
  cfg.max_ngb_deviation = params.real("MaxNumNgbDeviation");
  cfg.gamma = params.real("GammaAdiabatic");
  cfg.viscosity.scheme = params.choice("ArtViscScheme", viscosity_scheme_choices);
  cfg.viscosity.alpha = params.real("ArtBulkViscConst");
  cfg.viscosity.alpha_min = params.real("ArtViscAlphaMin");
  cfg.viscosity.decay_factor = params.real("ArtViscDecayTime");
  cfg.viscosity.balsara = params.flag("BalsaraSwitch");
  cfg.conduction.scheme = params.choice("ArtCondScheme", conduction_scheme_choices);
  cfg.conduction.alpha = params.real("ArtCondConst");
  read_equation_of_state(params, cfg);
  return cfg;
}

}  // namespace psph
