#pragma once
// Consistency between the IC/snapshot internal energy u and the evolved thermal variable.
// The u that the EOM conserves is u_i = P_i dV_i / ((gamma - 1) m_i) with the formulation's own
// volume dV_i = x_i / y_i (docs/equations.md); for the entropy formulations dV depends on A
// itself (pressure-entropy: x = m A^(1/gamma)), so converting u to A needs an iteration.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>

#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/hydro/hydro_config.hpp"

namespace psph {

struct ThermalInitOptions {
  double tolerance = 1e-10;  // on max_i |ln(u_i(A) / u_i^IC)|
  int max_iterations = 100;
  std::size_t anderson_memory = 5;
};

// Sets the evolved variable and thermal_pred from the IC's p.internal_energy. Isothermal gas:
// A = c_s^2 for every particle, whatever the IC holds (one density update). pressure-energy:
// thermal_pred = u. Entropy formulations: A_i such that u_i(A) = u_i^IC for every particle,
// solving ln u_i(A) = ln u_i^IC for z = ln A by the fixed-point map z <- z + ln(u^IC / u(z))
// (exact in one step for density-entropy, where rho does not depend on A) with Anderson
// acceleration (pressure-entropy couples A_i to its neighbours' A and, for xtilde = x, to h),
// from A_i = (gamma - 1) u_i. update_density() must run the density loop on the current
// thermal_pred (tree, ghosts: the caller's business). With MPI, this rank's particles are
// [0, owned) (ghosts behind them get their thermal_pred from their owners in update_density), and
// the residual's maximum and the acceleration's dot products are reduced through `reductions`.
// Returns the number of density updates; throws RunError for u <= 0 or no convergence.
int initialize_thermal_state(Particles& p, const HydroConfig& cfg,
                             const std::function<void()>& update_density,
                             const Reductions& reductions = serial_reductions(),
                             std::size_t owned = SIZE_MAX, const ThermalInitOptions& options = {});

// Throws RunError naming the first of the particles [0, owned) whose internal energy is not > 0
// (initialize_thermal_state() checks it first; call it alone to check before collective work).
void require_positive_internal_energy(const Particles& p, std::size_t owned = SIZE_MAX);

// Bookkeeping of the variable that is not evolved, from the density-loop fields (call after
// density() at a synchronisation point, e.g. before writing a snapshot): entropy formulations
// set internal_energy = P dV / ((gamma - 1) m); pressure-energy sets entropy = P (dV / m)^gamma;
// isothermal gas sets internal_energy = c_s^2 (P = u rho_bar; not the energy the EOM conserves,
// which conserved_totals() sums).
void update_thermal_bookkeeping(Particles& p, const HydroConfig& cfg);
// The same for the particles `which` only (those whose state a step checks).
void update_thermal_bookkeeping(Particles& p, const HydroConfig& cfg,
                                std::span<const std::uint32_t> which);

}  // namespace psph
