#pragma once
// The equation of state as the formulations use it: every thermodynamic answer (P, c, u, the A
// an isothermal particle has) from one object, so that the loops carry no EOS branches.
// Hopkins (2012) §2.1: P_i = A_i rho_bar_i^gamma, rho_bar_i = m_i / dV_i, with the formulation's
// own volume dV_i = x_i / y_i (eq. 8), or P_i = (gamma - 1) u_i rho_bar_i.
//
// Adiabatic gas: gamma = GammaAdiabatic; the first law m_i du_i = -P_i d(dV_i) gives
// u_i = P_i dV_i / ((gamma - 1) m_i).
// Isothermal gas (P = c_s^2 rho): the limit gamma = 1 of the entropy formulations with every
// A_i = c_s^2 for ever; then m_i du_i = -c_s^2 m_i d ln dV_i, so the thermal energy the EOM
// conserves is u_i = c_s^2 ln(rho_bar_i) (up to a constant), and c_i = c_s. Dissipation does not
// heat it: the heat bath that keeps T fixed takes the viscous heating (docs/equations.md).
#include <cmath>

#include "psph/core/thermal_variable.hpp"

namespace psph {

struct GasLaw {
  double gamma = 5.0 / 3.0;    // exponent of P = A rho_bar^gamma (1 for isothermal gas)
  double isothermal_c2 = 0.0;  // c_s^2 of an isothermal gas; 0 for adiabatic gas

  bool isothermal() const { return isothermal_c2 > 0.0; }

  // Pressure consistent with the evolved variable (entropy A or energy u) at rho_bar.
  template <ThermalVariable T>
  double pressure(double rho_bar, double thermal) const {
    if constexpr (T == ThermalVariable::entropy) return thermal * std::pow(rho_bar, gamma);
    else return (gamma - 1.0) * thermal * rho_bar;
  }
  // c^2 = gamma P / rho_bar (ideal gas; c_s for isothermal gas, where gamma = 1 and P = c_s^2 rho).
  double sound_speed(double pressure, double rho_bar) const {
    return std::sqrt(gamma * pressure / rho_bar);
  }
  // The specific energy the EOM conserves, for a particle of mass m, volume dV and pressure P.
  double specific_energy(double pressure, double dV, double m) const {
    if (isothermal()) return isothermal_c2 * std::log(m / dV);
    return pressure * dV / ((gamma - 1.0) * m);
  }
};

}  // namespace psph
