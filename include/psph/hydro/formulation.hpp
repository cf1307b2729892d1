#pragma once
// SPH formulations as policy types (Hopkins 2012, §2.2): the thermodynamic-volume weight x_i
// (dV_i = x_i / y_i, y_i = sum_j x_j W_ij(h_i)), the smoothing-length weight xtilde_i of the
// constraint (eq. 3) and the pressure-gradient form. The loops are templates over Formulation<>.
#include <cmath>
#include <type_traits>

#include "psph/hydro/hydro_config.hpp"

namespace psph {

// What the conversion of a heating rate into dA/dt needs to know of particle k: the thermal
// energy E_th = sum_i P_i dV_i / (gamma - 1) changes by (dE_th/dA_k) dA_k when A_k changes at
// fixed positions, and m_k du_k = (dE_th/dA_k) dA_k conserves energy exactly.
struct HeatingState {
  double m, x, y, A;     // mass, volume weight, kernel sum, (predicted) entropy
  double a;              // grad-h factor
  double neighbour_sum;  // sum_i g_i W_ik(h_i) (EntropyVolume; includes i = k)
  double gamma;
  bool h_tracks_x;       // xtilde = x: h_i depends on x through the constraint
};

// x_i = m_i, evolves A: y_i = rho_i (Hopkins 2012 eq. 14).
struct DensityVolume {
  static constexpr ThermalVariable evolves = ThermalVariable::entropy;
  static constexpr bool heating_needs_neighbour_sum = false;
  static double weight(double m, double /*A*/, double /*gamma*/) { return m; }
  // E_th = sum A m rho^(gamma-1) / (gamma-1) with rho independent of A: dE/dA_k =
  // m_k rho_bar_k^(gamma-1) / (gamma-1), i.e. dA/dt = (gamma-1) du/dt / rho_bar^(gamma-1)
  // (docs/equations.md, consistency rules), exact here.
  static double energy_per_entropy(const HeatingState& k) {
    return k.m * std::pow(k.m * k.y / k.x, k.gamma - 1.0) / (k.gamma - 1.0);
  }
};

// x_i = (gamma-1) m_i u_i, evolves u: y_i = P_i (Hopkins 2012 eq. 15).
struct EnergyVolume {
  static constexpr ThermalVariable evolves = ThermalVariable::energy;
  static constexpr bool heating_needs_neighbour_sum = false;
  static double weight(double m, double u, double gamma) { return (gamma - 1.0) * m * u; }
};

// x_i = m_i A_i^(1/gamma), evolves A: y_i = P_i^(1/gamma) (Hopkins 2012 eq. 19).
struct EntropyVolume {
  static constexpr ThermalVariable evolves = ThermalVariable::entropy;
  static constexpr bool heating_needs_neighbour_sum = true;
  static double weight(double m, double A, double gamma) { return m * std::pow(A, 1.0 / gamma); }
  // Weight g_i = x_i y_i^(gamma-2) (1 - s a_i) of particle i in neighbour_sum (s = 1 if
  // xtilde = x, else 0), from dE_th/dx_k below.
  static double heating_weight(double x, double y, double a, double gamma, bool h_tracks_x) {
    return x * std::pow(y, gamma - 2.0) * (1.0 - (h_tracks_x ? a : 0.0));
  }
  // m_i u_i = x_i y_i^(gamma-1) / (gamma-1) and y_i = sum_j x_j W_ij(h_i) depend on x_k (and,
  // for xtilde = x, so does h_i through eq. 3: dy_i/dx_k = (1 - a_i) W_ik + a_i y_i delta_ik/x_i):
  //   dE_th/dx_k = y_k^(gamma-1) (1/(gamma-1) + s a_k) + sum_i g_i W_ik(h_i),
  //   dE_th/dA_k = dE_th/dx_k * x_k / (gamma A_k).
  // For a smooth field sum_i g_i W_ik ~ y_k^(gamma-1) (1 - s a_k), and this is the
  // (gamma-1) du/dt / rho_bar^(gamma-1), rho_bar = y / A^(1/gamma), of docs/equations.md; the
  // neighbour sum makes the viscous heating conserve energy exactly rather than to O(noise).
  static double energy_per_entropy(const HeatingState& k) {
    const double s_a = k.h_tracks_x ? k.a : 0.0;
    const double self = std::pow(k.y, k.gamma - 1.0) * (1.0 / (k.gamma - 1.0) + s_a);
    return (self + k.neighbour_sum) * k.x / (k.gamma * k.A);
  }
};

// xtilde_i = x_i: h from the thermodynamic volume itself (Hopkins 2012 eq. 14, 15, 20).
struct SameWeight {
  static constexpr bool tracks_x = true;
  static double tilde(double x) { return x; }
};

// xtilde_i = 1: h from the particle number density n_i = sum_j W_ij(h_i) (Hopkins 2012 eq. 17).
struct NumberWeight {
  static constexpr bool tracks_x = false;
  static double tilde(double /*x*/) { return 1.0; }
};

// Pressure gradient of the general Lagrangian EOM (docs/equations.md), or the non-conservative
// (P_j - P_i) / (rho_i rho_j) form of Morris (1996).
enum class PressureGradient { lagrangian, morris96 };

template <class Volume, class HWeight, PressureGradient Gradient = PressureGradient::lagrangian>
struct Formulation {
  using volume = Volume;
  using h_weight = HWeight;
  static constexpr PressureGradient gradient = Gradient;
  static constexpr ThermalVariable evolves = Volume::evolves;
  static_assert(Gradient == PressureGradient::lagrangian ||
                    std::is_same_v<Volume, DensityVolume>,
                "Morris (1996) uses the density-entropy volumes");
};

}  // namespace psph
