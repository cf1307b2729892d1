#pragma once
// Injection of a thermal energy E into the N particles nearest a point (a point blast, feedback),
// exact for every formulation: the total thermal energy the EOM conserves,
// E_th = sum_i P_i dV_i / (gamma-1) (docs/equations.md), rises by E to the tolerance of its solve.
// The energy is shared equally (top hat) or by the kernel weight; each particle's share e_k
// changes its evolved variable:
//   u formulations: u_k += e_k / m_k, exact since E_th = sum m u;
//   A formulations: A_k += lambda (gamma - 1) e_k / (m_k rho_bar_k^(gamma-1)), with lambda solved
//   (GSL Brent) so that E_th rises by exactly E. For density-entropy lambda = 1 (rho does not
//   depend on A); for pressure-entropy the new A_k also raise the kernel pressures
//   P_i^(1/gamma) = y_i = sum_j m_j A_j^(1/gamma) W_ij of the neighbours and lower their own
//   rho_bar, which lambda != 1 accounts for. Neighbours keep their A.
#include <array>
#include <cstdint>
#include <functional>
#include <string_view>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/injection_shape.hpp"

namespace psph {

struct Injection {
  std::array<double, 3> centre{};
  std::size_t count = 64;
  double energy = 0.0;
  InjectionShape shape = InjectionShape::tophat;
};

struct InjectionResult {
  std::vector<std::uint32_t> particles;  // the heated particles, nearest first
  double lambda = 1.0;                   // scale of the A changes (1 for u formulations)
  double relative_error = 0.0;           // (E_th,after - E_th,before - E) / E
  int density_updates = 0;
};

// Adds inj.energy as described above to the inj.count particles nearest inj.centre (minimum
// image in a periodic box). Distances equal to 1e-12 of the box diagonal tie and go to the
// smaller max-norm offset, then the smaller ID, so that a lattice around a symmetry point gives a
// symmetric set (the central 4^3 cube of a cell-centred cubic lattice for 64 around a cell
// corner). Throws InputError if inj.count exceeds the particle count, or if no particle lies
// beyond them for the kernel shape. The density fields must describe the current state on
// entry; update_density() must run the density loop on every particle (tree and sharing are the
// caller's business). They describe the heated state on return. Throws RunError if the solve for
// lambda does not converge.
// With MPI, this rank's particles are [0, owned) (ghosts behind them take their state from their
// owners in update_density): the nearest particles are chosen among all ranks' (each rank's
// nearest inj.count gathered through `reductions`, the same order on every rank), and the
// energy sums are reduced; `particles` lists the heated particles owned here.
InjectionResult inject_energy(Particles& p, const HydroConfig& cfg, const Box& box,
                              const Injection& inj, const std::function<void()>& update_density,
                              const Reductions& reductions = serial_reductions(),
                              std::size_t owned = SIZE_MAX);

}  // namespace psph
