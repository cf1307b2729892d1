#pragma once
// Run-time choices of the SPH hydrodynamics (Hopkins 2012, §2-3). The run setup fills this from
// the parameter file; each enum's *_choices table holds its parameter-file names.
#include <string_view>

#include "psph/core/named_choice.hpp"
#include "psph/core/thermal_variable.hpp"
#include "psph/hydro/gas_law.hpp"
#include "psph/kernels/kernel.hpp"

namespace psph {

// The formulation of the equations of motion (SphFormulation; formulation.hpp): its volume
// weight x and evolved variable.
enum class SphFormulation {
  density_entropy,   // x = m, evolves A (Hopkins 2012 eq. 14)
  pressure_energy,   // x = (gamma-1) m u, evolves u (eq. 15-18)
  pressure_entropy,  // x = m A^(1/gamma), evolves A (eq. 19-22)
};

// The pressure-gradient term: the general Lagrangian EOM (docs/equations.md), or the
// non-conservative (P_j - P_i) / (rho_i rho_j) form of Morris (1996), which uses the
// density-entropy volume ("SphFormulation morris96" in the parameter file).
enum class PressureGradient { lagrangian, morris96 };

// A value of SphFormulation: the formulation and its pressure gradient ("morris96" is
// density-entropy with the Morris 1996 gradient).
struct FormulationChoice {
  SphFormulation formulation;
  PressureGradient pressure_gradient;
  bool operator==(const FormulationChoice&) const = default;
};
inline constexpr ChoiceTable<FormulationChoice, 4> sph_formulation_choices{{
    {"density-entropy", {SphFormulation::density_entropy, PressureGradient::lagrangian}},
    {"pressure-energy", {SphFormulation::pressure_energy, PressureGradient::lagrangian}},
    {"pressure-entropy", {SphFormulation::pressure_entropy, PressureGradient::lagrangian}},
    {"morris96", {SphFormulation::density_entropy, PressureGradient::morris96}},
}};

// xtilde of the smoothing-length constraint (SmoothingLengthWeight): "same" = x, "number" = 1.
enum class SmoothingLengthWeight { same, number };
inline constexpr ChoiceTable<SmoothingLengthWeight, 2> smoothing_length_weight_choices{{
    {"number", SmoothingLengthWeight::number},
    {"same", SmoothingLengthWeight::same},
}};

// EquationOfState: ideal gas P = (gamma - 1) rho u with its thermal energy evolved, or isothermal
// gas P = c_s^2 rho with no thermal evolution (gas_law.hpp).
enum class EquationOfState { adiabatic, isothermal };
inline constexpr ChoiceTable<EquationOfState, 2> equation_of_state_choices{{
    {"adiabatic", EquationOfState::adiabatic},
    {"isothermal", EquationOfState::isothermal},
}};

// ArtViscScheme: per-particle alpha with the source max(-div v, 0) (Morris & Monaghan 1997) or
// with the shock indicator d(div v)/dt (Cullen & Dehnen 2010, viscosity_switch.hpp), or
// constant alpha (GADGET-2).
enum class ViscosityScheme { morris_monaghan, cullen_dehnen, constant };
inline constexpr ChoiceTable<ViscosityScheme, 3> viscosity_scheme_choices{{
    {"morris-monaghan", ViscosityScheme::morris_monaghan},
    {"cullen-dehnen", ViscosityScheme::cullen_dehnen},
    {"constant", ViscosityScheme::constant},
}};

struct ViscosityConfig {
  ViscosityScheme scheme = ViscosityScheme::morris_monaghan;
  double alpha = 1.0;       // ArtBulkViscConst: alpha (constant scheme) or alpha_max (M&M97, CD10)
  double alpha_min = 0.05;  // ArtViscAlphaMin
  // ArtViscDecayTime: tau = decay_factor * h / c, h the kernel support radius (W = 0 at r >= h).
  // Morris & Monaghan's tau = h_s / (l c) with h_s ~ h / 2 gives decay_factor = 1 / (2 l).
  double decay_factor = 5.0;
  bool balsara = true;  // BalsaraSwitch
};

// ArtCondScheme: artificial thermal conduction, off or after Price (2008, J. Comput. Phys. 227,
// 10040; pair_terms.hpp), which smooths u across contact discontinuities.
enum class ConductionScheme { none, price08 };
inline constexpr ChoiceTable<ConductionScheme, 2> conduction_scheme_choices{{
    {"none", ConductionScheme::none},
    {"price08", ConductionScheme::price08},
}};

struct ConductionConfig {
  ConductionScheme scheme = ConductionScheme::none;
  double alpha = 1.0;  // ArtCondConst: alpha_u
};

struct HydroConfig {
  SphFormulation formulation = SphFormulation::pressure_entropy;
  PressureGradient pressure_gradient = PressureGradient::lagrangian;
  SmoothingLengthWeight h_weight = SmoothingLengthWeight::number;
  bool grad_h_terms = true;  // GradHTerms; false sets f_ij = 1
  KernelType kernel = KernelType::cubic_spline;
  double num_ngb = 32.0;             // DesNumNgb
  double max_ngb_deviation = 1e-6;   // MaxNumNgbDeviation: |N(h) - N_ngb| accepted
  double gamma = 5.0 / 3.0;          // GammaAdiabatic (adiabatic gas only)
  EquationOfState eos = EquationOfState::adiabatic;  // EquationOfState
  double isothermal_sound_speed = 0.0;               // IsothermalSoundSpeed (isothermal gas)
  ViscosityConfig viscosity;
  ConductionConfig conduction;

  // The equation of state of these settings (gas_law.hpp): gamma = 1 and A = c_s^2 for
  // isothermal gas.
  GasLaw gas() const {
    if (eos == EquationOfState::isothermal)
      return {.gamma = 1.0, .isothermal_c2 = isothermal_sound_speed * isothermal_sound_speed};
    return {.gamma = gamma, .isothermal_c2 = 0.0};
  }
};

// Throws std::invalid_argument (one line) for an equation of state the settings cannot use:
// isothermal gas with pressure-energy (its x = (gamma - 1) m u has no isothermal limit), with
// price08 conduction (no thermal energy to conduct) or with IsothermalSoundSpeed <= 0.
void check_equation_of_state(const HydroConfig& cfg);

// The SphFormulation value of cfg's formulation and pressure gradient, e.g. "pressure-entropy".
inline std::string_view formulation_name(const HydroConfig& cfg) {
  return choice_name(sph_formulation_choices,
                     FormulationChoice{cfg.formulation, cfg.pressure_gradient});
}

}  // namespace psph
