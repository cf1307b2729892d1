#pragma once
// Conserved totals of the gas, with the thermal energy that the EOM conserves: from the
// formulation's own volume dV_i = x_i / y_i (docs/equations.md), not from the kernel density.
#include <array>
#include <cstdint>

#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/hydro/hydro_config.hpp"

namespace psph {

struct ConservedTotals {
  double kinetic = 0.0;  // sum m v^2 / 2
  double thermal = 0.0;  // sum m u_i, u_i the energy the EOM conserves (GasLaw::specific_energy)
  double potential = 0.0;  // sum m phi / 2 with self-gravity, set by the caller (else 0)
  double total = 0.0;    // kinetic + thermal + potential
  std::array<double, 3> momentum{};          // sum m v
  std::array<double, 3> angular_momentum{};  // sum m r x v, about the origin
  // sum m_i A_i with A_i = P_i (dV_i / m_i)^gamma: the evolved A for the entropy formulations,
  // the entropy function equivalent to (u_i, dV_i) for pressure-energy.
  double entropy = 0.0;
};

// Local sums over this rank's particles (the caller reduces over ranks; potential stays 0 and
// total = kinetic + thermal: the caller adds self-gravity's share) of the state at the
// current drift time: the predicted velocity vel_pred (= vel at a synchronisation point) and the
// density-loop fields (pressure, weight, y), which must describe thermal_pred: after density(),
// HydroSolver::predict() or express_kicked(). Particles [0, owned) (this rank's; ghosts follow
// them), summed in fixed blocks that threads share, so the sums do not depend on the number of
// threads.
ConservedTotals conserved_totals(const Particles& p, const HydroConfig& cfg,
                                 std::size_t owned = SIZE_MAX);
// Every component summed over ranks (ordered sums), total recomputed from the sums.
ConservedTotals summed_over_ranks(const ConservedTotals& local, const Reductions& reductions);

}  // namespace psph
