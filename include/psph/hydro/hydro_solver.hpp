#pragma once
// The SPH hydrodynamics of Hopkins (2012): one run-time dispatch (make_hydro_solver) to a
// template instantiation over formulation and kernel; virtual calls per loop, never per pair.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/hydro_config.hpp"

namespace psph {

class Octree;
class KeptNeighbourhoods;

class HydroSolver {
 public:
  virtual ~HydroSolver() = default;

  // Density loop (density_loop.hpp) over the active particles: weight, h from the constraint
  // (starting from p.h), y, ytilde, gradh, density, num_ngb, pressure, sound_speed, div_v,
  // curl_v. Reads pos, mass, vel_pred, thermal_pred, and the weight of every other particle,
  // which must describe its thermal_pred: predict() and express_kicked() keep it so (and
  // pressure-entropy's prediction advances it); where thermal_pred changed otherwise (ghosts
  // that received it), call update_weights() first. Throws RunError if h fails. Returns the
  // largest radius of its neighbour searches (what a halo must cover).
  virtual double density(Particles& p, const Octree& tree, const Box& box,
                       std::span<const std::uint32_t> active) = 0;
  // Force loop (force_loop.hpp) over the active particles: acc, dthermal_dt, vsig_max. Needs the
  // density fields of every neighbour, and the tree's h refreshed (Octree::refresh_h) after
  // density(). The neighbourhoods of the particles `keep` wants are kept in it (if not null).
  virtual void forces(Particles& p, const Octree& tree, const Box& box,
                      std::span<const std::uint32_t> active,
                      KeptNeighbourhoods* keep = nullptr) = 0;
  // Carries h, thermal_pred, the weight and the density fields of every particle of p (owned
  // and ghosts) over a drift of dt (state_prediction.hpp). Returns the first particle whose
  // thermal variable would become <= 0 (its prediction not made), p.size() if none.
  virtual std::size_t predict(Particles& p, double dt) = 0;
  // The weight, P and c of the particles `which` for the thermal_pred a kick has just set
  // (synchronize_predicted), at fixed kernel sums.
  virtual void express_kicked(Particles& p, std::span<const std::uint32_t> which) = 0;
  // The weight x of the particles `which` from their thermal_pred, nothing else.
  virtual void update_weights(Particles& p, std::span<const std::uint32_t> which) = 0;
};

// Throws std::invalid_argument for a kernel type that has no implementation, or an equation of
// state the formulation cannot use (check_equation_of_state).
std::unique_ptr<HydroSolver> make_hydro_solver(const HydroConfig& cfg);

}  // namespace psph
