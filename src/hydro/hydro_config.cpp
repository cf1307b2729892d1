#include "psph/hydro/hydro_config.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

namespace psph {
namespace {

template <class E, std::size_t N>
E parse_choice(std::string_view name, const std::array<std::pair<std::string_view, E>, N>& table,
               std::string_view what) {
  for (const auto& [text, value] : table)
    if (text == name) return value;
  std::string valid;
  for (const auto& [text, value] : table)
    valid += fmt::format("{}{}", valid.empty() ? "" : ", ", text);
  throw std::invalid_argument(fmt::format("unknown {} '{}' (valid: {})", what, name, valid));
}

template <class E, std::size_t N>
std::string_view choice_name(E value, const std::array<std::pair<std::string_view, E>, N>& table) {
  for (const auto& [text, v] : table)
    if (v == value) return text;
  return "?";
}

constexpr auto lagrangian = PressureGradient::lagrangian;
constexpr std::array<std::pair<std::string_view, FormulationChoice>, 4> formulations{{
    {"density-entropy", {SphFormulation::density_entropy, lagrangian}},
    {"pressure-energy", {SphFormulation::pressure_energy, lagrangian}},
    {"pressure-entropy", {SphFormulation::pressure_entropy, lagrangian}},
    {"morris96", {SphFormulation::density_entropy, PressureGradient::morris96}},
}};
constexpr std::array<std::pair<std::string_view, SmoothingLengthWeight>, 2> h_weights{{
    {"number", SmoothingLengthWeight::number},
    {"same", SmoothingLengthWeight::same},
}};
constexpr std::array<std::pair<std::string_view, ViscosityScheme>, 3> viscosity_schemes{{
    {"morris-monaghan", ViscosityScheme::morris_monaghan},
    {"cullen-dehnen", ViscosityScheme::cullen_dehnen},
    {"constant", ViscosityScheme::constant},
}};
constexpr std::array<std::pair<std::string_view, ConductionScheme>, 2> conduction_schemes{{
    {"none", ConductionScheme::none},
    {"price08", ConductionScheme::price08},
}};
constexpr std::array<std::pair<std::string_view, EquationOfState>, 2> equations_of_state{{
    {"adiabatic", EquationOfState::adiabatic},
    {"isothermal", EquationOfState::isothermal},
}};

}  // namespace

void check_equation_of_state(const HydroConfig& cfg) {
  if (cfg.eos != EquationOfState::isothermal) return;
  if (cfg.formulation == SphFormulation::pressure_energy)
    throw std::invalid_argument(
        "isothermal gas needs an entropy formulation: pressure-energy's volume weight "
        "x = (gamma - 1) m u has no isothermal limit (use density-entropy or pressure-entropy)");
  if (cfg.conduction.scheme != ConductionScheme::none)
    throw std::invalid_argument(
        "isothermal gas has no thermal energy to conduct: use ArtCondScheme none");
  if (!(cfg.isothermal_sound_speed > 0.0) || !std::isfinite(cfg.isothermal_sound_speed))
    throw std::invalid_argument(fmt::format("isothermal sound speed must be > 0, got {}",
                                            cfg.isothermal_sound_speed));
}

FormulationChoice parse_sph_formulation(std::string_view name) {
  return parse_choice(name, formulations, "SphFormulation");
}
SmoothingLengthWeight parse_smoothing_length_weight(std::string_view name) {
  return parse_choice(name, h_weights, "SmoothingLengthWeight");
}
ViscosityScheme parse_viscosity_scheme(std::string_view name) {
  return parse_choice(name, viscosity_schemes, "ArtViscScheme");
}
ConductionScheme parse_conduction_scheme(std::string_view name) {
  return parse_choice(name, conduction_schemes, "ArtCondScheme");
}
EquationOfState parse_equation_of_state(std::string_view name) {
  return parse_choice(name, equations_of_state, "EquationOfState");
}
std::string_view formulation_name(const HydroConfig& cfg) {
  return choice_name(FormulationChoice{cfg.formulation, cfg.pressure_gradient}, formulations);
}

}  // namespace psph
