#include "psph/hydro/hydro_config.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace psph {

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

}  // namespace psph
