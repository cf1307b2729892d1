#pragma once
// SPH formulations as policy types (Hopkins 2012, §2.2): the thermodynamic-volume weight x_i
// (dV_i = x_i / y_i, y_i = sum_j x_j W_ij(h_i)), the smoothing-length weight xtilde_i of the
// constraint (eq. 3) and the pressure-gradient form. The loops are templates over Formulation<>.
// The formulation owns its thermodynamics (FormulationThermodynamics): rho_bar, P, c, u and A in
// its own volume, the conversion of a heating du into the evolved variable, and which field of
// Particles it evolves (EvolvedField, what the integrator advances). dispatch_volume() is the
// one run-time switch from the SphFormulation of the parameter file to these types.
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/hydro/gas_law.hpp"
#include "psph/hydro/hydro_config.hpp"

namespace psph {

// The evolved thermal variable as the integrator sees it: the field of Particles that the kicks
// advance and synchronize_predicted() copies into thermal_pred, its name for messages, and the
// power of it that a kick advances linearly: a kick over tau sets v^e <- v^e + dthermal_dt tau,
// so Particles::dthermal_dt is the rate of v^e (e = 1: of v itself). Pressure-entropy kicks
// A^(1/gamma) = x / m, in which its thermal energy is linear to the order of the neighbours'
// y^(gamma-1) (docs/equations.md, "The kicked variable").
struct EvolvedField {
  ThermalVariable variable;
  std::vector<double> Particles::*values;
  std::string_view name;
  double kick_exponent = 1.0;

  std::vector<double>& of(Particles& p) const { return p.*values; }
  const std::vector<double>& of(const Particles& p) const { return p.*values; }
};

// What the conversion of a heating rate into the rate of the kicked variable k (A, or A^(1/gamma)
// for pressure-entropy) needs to know of particle k: the thermal energy
// E_th = sum_i P_i dV_i / (gamma - 1) changes by (dE_th/dk_k) dk_k when k_k changes at fixed
// positions, and m_k du_k = (dE_th/dk_k) dk_k conserves energy exactly.
struct HeatingState {
  double m, x, y;        // mass, volume weight, kernel sum
  double a;              // grad-h factor
  double neighbour_sum;  // sum_i g_i W_ik(h_i) (EntropyVolume; includes i = k)
  double gamma;
};

// The thermodynamics of a formulation that evolves T, in its own volume dV = x / y (Hopkins
// 2012 eq. 8) for a particle of mass m, volume weight x and kernel sum y (§2.1; gas_law.hpp for
// the equation of state).
template <ThermalVariable T>
struct FormulationThermodynamics {
  static constexpr ThermalVariable evolves = T;
  static constexpr EvolvedField evolved_field =
      T == ThermalVariable::entropy
          ? EvolvedField{T, &Particles::entropy, "entropy"}
          : EvolvedField{T, &Particles::internal_energy, "internal energy"};

  // rho_bar = m / dV = m y / x (Hopkins 2012 eq. 8).
  static double rho_bar(double m, double x, double y) { return m * y / x; }
  // P = A rho_bar^gamma or (gamma - 1) u rho_bar, from the evolved variable.
  static double pressure(const GasLaw& gas, double rho_bar, double thermal) {
    return gas.pressure<T>(rho_bar, thermal);
  }
  // c^2 = gamma P / rho_bar.
  static double sound_speed(const GasLaw& gas, double pressure, double rho_bar) {
    return gas.sound_speed(pressure, rho_bar);
  }
  // The specific energy the EOM conserves: u = P dV / ((gamma - 1) m) for adiabatic gas.
  static double internal_energy(const GasLaw& gas, double pressure, double m, double x,
                                double y) {
    return gas.specific_energy(pressure, x / y, m);  // Hopkins 2012 eq. 8: dV = x / y
  }
  // The entropy function of the state: A = P (dV / m)^gamma.
  static double entropy(const GasLaw& gas, double pressure, double m, double x, double y) {
    return pressure * std::pow(x / (y * m), gas.gamma);
  }
  // P_i and c_i of particle i from its x_i, y_i and predicted thermal variable (the density
  // loop's and the kernel-sum prediction's last step).
  static void set_pressure(Particles& p, std::size_t i, const GasLaw& gas) {
    const double rho_bar_i = rho_bar(p.mass[i], p.weight[i], p.y[i]);
    p.pressure[i] = pressure(gas, rho_bar_i, p.thermal_pred[i]);
    p.sound_speed[i] = sound_speed(gas, p.pressure[i], rho_bar_i);
  }
  // A of particle i at the current drift time: its evolved (predicted) A, from which P_i was
  // computed, or for the u formulations the A of its state.
  static double entropy_of(const Particles& p, std::size_t i, const GasLaw& gas) {
    if constexpr (T == ThermalVariable::entropy) return p.thermal_pred[i];
    else return entropy(gas, p.pressure[i], p.mass[i], p.weight[i], p.y[i]);
  }
  // u of particle i from its density-loop fields (u_i = P_i dV_i / ((gamma - 1) m_i)).
  static double internal_energy_of(const Particles& p, std::size_t i, const GasLaw& gas) {
    return internal_energy(gas, p.pressure[i], p.mass[i], p.weight[i], p.y[i]);
  }
  // The variable not evolved, from the density-loop fields of particle i: u for the entropy
  // formulations, A for the u formulations.
  static void set_unevolved(Particles& p, std::size_t i, const GasLaw& gas) {
    if constexpr (T == ThermalVariable::entropy)
      p.internal_energy[i] = internal_energy_of(p, i, gas);
    else p.entropy[i] = entropy(gas, p.pressure[i], p.mass[i], p.weight[i], p.y[i]);
  }
  // The change of the evolved variable for a heating du at fixed volume: du itself, or
  // dA = (gamma - 1) du / rho_bar^(gamma - 1) (docs/equations.md, consistency rules; exact for
  // density-entropy, to first order where rho_bar depends on A).
  static double thermal_change(const GasLaw& gas, double du, double rho_bar) {
    if constexpr (T == ThermalVariable::energy) return du;
    else return (gas.gamma - 1.0) * du / std::pow(rho_bar, gas.gamma - 1.0);
  }
};

// x_i = m_i, evolves A: y_i = rho_i (Hopkins 2012 eq. 14).
struct DensityVolume : FormulationThermodynamics<ThermalVariable::entropy> {
  static constexpr bool heating_needs_neighbour_sum = false;
  static constexpr bool kicks_weight = false;  // kicks A: E_th is linear in it
  static double weight(double m, double /*A*/, double /*gamma*/) { return m; }
  // dx/dt = c m dthermal_dt with this c; weight_changes: whether c can be nonzero (x = m).
  static constexpr bool weight_changes = false;
  static constexpr double weight_rate_factor(double /*gamma*/) { return 0.0; }
  // E_th = sum A m rho^(gamma-1) / (gamma-1) with rho independent of A: dE/dA_k =
  // m_k rho_bar_k^(gamma-1) / (gamma-1), i.e. dA/dt = (gamma-1) du/dt / rho_bar^(gamma-1)
  // (docs/equations.md, consistency rules), exact here.
  template <class HWeight>
  static double energy_per_kicked_unit(const HeatingState& k) {
    return k.m * std::pow(rho_bar(k.m, k.x, k.y), k.gamma - 1.0) / (k.gamma - 1.0);
  }
};

// x_i = (gamma-1) m_i u_i, evolves u: y_i = P_i (Hopkins 2012 eq. 15).
struct EnergyVolume : FormulationThermodynamics<ThermalVariable::energy> {
  static constexpr bool heating_needs_neighbour_sum = false;
  static constexpr bool kicks_weight = false;  // kicks u
  static double weight(double m, double u, double gamma) { return (gamma - 1.0) * m * u; }
  static constexpr bool weight_changes = true;
  static constexpr double weight_rate_factor(double gamma) { return gamma - 1.0; }
};

// x_i = m_i A_i^(1/gamma), evolves A: y_i = P_i^(1/gamma) (Hopkins 2012 eq. 19).
struct EntropyVolume : FormulationThermodynamics<ThermalVariable::entropy> {
  static constexpr bool heating_needs_neighbour_sum = true;
  // Kicks s = A^(1/gamma) = x / m: m u = x y^(gamma-1) / (gamma-1) is linear in it at fixed y,
  // where it is proportional to A^(1/gamma) and a kick linear in A would heat a particle whose A
  // grows manyfold in one step by a fraction of the energy its rate carries (docs/equations.md).
  // Between kicks x / m is the predicted s, which the prediction advances (state_prediction.hpp).
  static constexpr bool kicks_weight = true;
  static double weight(double m, double A, double gamma) { return m * std::pow(A, 1.0 / gamma); }
  // x = m s with the kicked s = A^(1/gamma), whose rate dthermal_dt is.
  static constexpr bool weight_changes = true;
  static constexpr double weight_rate_factor(double /*gamma*/) { return 1.0; }
  // Weight g_i = x_i y_i^(gamma-2) (1 - s a_i) of particle i in neighbour_sum (s = 1 if
  // xtilde = x, i.e. HWeight::tracks_x, else 0), from dE_th/dx_k below.
  template <class HWeight>
  static double heating_weight(double x, double y, double a, double gamma) {
    const double s_a = HWeight::tracks_x ? a : 0.0;
    return x * std::pow(y, gamma - 2.0) * (1.0 - s_a);
  }
  // m_i u_i = x_i y_i^(gamma-1) / (gamma-1) and y_i = sum_j x_j W_ij(h_i) depend on x_k (and,
  // for xtilde = x, so does h_i through eq. 3: dy_i/dx_k = (1 - a_i) W_ik + a_i y_i delta_ik/x_i):
  //   dE_th/dx_k = y_k^(gamma-1) (1/(gamma-1) + s a_k) + sum_i g_i W_ik(h_i),
  //   dE_th/ds_k = m_k dE_th/dx_k for the kicked s_k = x_k / m_k = A_k^(1/gamma).
  // For a smooth field sum_i g_i W_ik ~ y_k^(gamma-1) (1 - s a_k), and dE_th/dA_k =
  // dE_th/dx_k x_k / (gamma A_k) is the (gamma-1) du/dt / rho_bar^(gamma-1), rho_bar =
  // y / A^(1/gamma), of docs/equations.md; the neighbour sum makes the viscous heating conserve
  // energy exactly rather than to O(noise).
  template <class HWeight>
  static double energy_per_kicked_unit(const HeatingState& k) {
    const double s_a = HWeight::tracks_x ? k.a : 0.0;
    const double self = std::pow(k.y, k.gamma - 1.0) * (1.0 / (k.gamma - 1.0) + s_a);
    return (self + k.neighbour_sum) * k.m;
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

// The formulation: its volume (and with it the thermodynamics), its xtilde and the form of its
// pressure gradient (hydro_config.hpp: the Lagrangian one, or Morris 1996 with the density-entropy
// volume).
template <class Volume, class HWeight, PressureGradient Gradient = PressureGradient::lagrangian>
struct Formulation : Volume {
  using volume = Volume;
  using h_weight = HWeight;
  static constexpr PressureGradient gradient = Gradient;
  static_assert(Gradient == PressureGradient::lagrangian ||
                    std::is_same_v<Volume, DensityVolume>,
                "Morris (1996) uses the density-entropy volumes");

  // g_i of the EntropyVolume heating sum (0 where the volume needs none).
  static double heating_weight(double x, double y, double a, double gamma) {
    if constexpr (Volume::heating_needs_neighbour_sum)
      return Volume::template heating_weight<HWeight>(x, y, a, gamma);
    else return 0.0;
  }
  // dE_th/dk_k of an entropy formulation for its kicked variable k (m_k du_k = (dE_th/dk_k) dk_k).
  static double energy_per_kicked_unit(const HeatingState& k) {
    return Volume::template energy_per_kicked_unit<HWeight>(k);
  }
};

// The one run-time switch from SphFormulation to its volume type: fn(std::type_identity<Volume>).
template <class F>
decltype(auto) dispatch_volume(SphFormulation f, F&& fn) {
  switch (f) {
    case SphFormulation::density_entropy: return fn(std::type_identity<DensityVolume>{});
    case SphFormulation::pressure_energy: return fn(std::type_identity<EnergyVolume>{});
    case SphFormulation::pressure_entropy: return fn(std::type_identity<EntropyVolume>{});
  }
  throw std::invalid_argument("unknown SphFormulation");
}

// The field the formulation of cfg evolves, with the power of it that its kicks advance
// (1 / gamma for pressure-entropy, else 1).
inline EvolvedField evolved_field(const HydroConfig& cfg) {
  const double gamma = cfg.gas().gamma;
  return dispatch_volume(cfg.formulation, [gamma](auto v) {
    using Volume = typename decltype(v)::type;
    EvolvedField e = Volume::evolved_field;
    if constexpr (Volume::kicks_weight) e.kick_exponent = 1.0 / gamma;
    return e;
  });
}

}  // namespace psph
