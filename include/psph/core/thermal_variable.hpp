#pragma once
namespace psph {

// Which thermal variable a formulation integrates in time, or an IC file holds: the entropic
// function A (P = A rho_bar^gamma) or the specific internal energy u.
enum class ThermalVariable { entropy, energy };

}  // namespace psph
