#pragma once
// The hierarchical KDK leapfrog over one timeline segment (an output interval), as in GADGET-2
// (Springel 2005, §5): each particle steps in its own power-of-two time bin; between two
// synchronisation points every particle drifts (positions, predictions, h and kernel sums), and
// at each one the particles whose steps end there (the active set) get density and forces from
// the caller, their closing half kicks, new bins and their opening half kicks. With
// IndividualTimesteps 0 every particle takes the smallest requested bin (one global step).
//
// Use per segment [t0, t1], with forces of every particle known at t0:
//   begin_segment(t0, t1); start_steps(all)
//   while (!segment_done()) {
//     drift_to_next(); [tree; density and forces of active()];
//     finish_steps(active);
//     if (!segment_done()) start_steps(active);
//   }
// At the segment end every particle has been kicked to t1: the state is synchronised.
//
// On several ranks (domain layer) p holds this rank's particles, then ghosts at [owned, p.size())
// described by a GhostSteps; drifts and kicks concern the owned particles (drift with the ghosts
// removed), the next synchronisation time and a global step are reduced over ranks.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/hydro/hydro_solver.hpp"
#include "psph/timestep/ghost_steps.hpp"
#include "psph/timestep/particle_steps.hpp"
#include "psph/timestep/timeline.hpp"
#include "psph/timestep/timestep_config.hpp"
#include "psph/timestep/timestep_limiter.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

class HierarchicalStepper {
 public:
  HierarchicalStepper(const TimestepConfig& steps, const HydroConfig& hydro, const Box& box,
                      std::size_t n, const Reductions& reductions = serial_reductions());

  void begin_segment(double t0, double t1);
  bool segment_done() const { return now_ == Timeline::ticks; }
  double time() const { return timeline_.time(now_); }
  Tick now() const { return now_; }
  const ParticleSteps& steps() const { return steps_; }
  // The step state itself, for the domain layer to move with the particles.
  ParticleSteps& steps_to_move() { return steps_; }
  const Timeline& timeline() const { return timeline_; }
  // Continues exactly where timeline(), now() and steps() were saved (a restart set): the
  // segment, the current tick and every particle's step. steps holds this rank's particles as
  // the caller restores them (owned and ghosts, or a new decomposition's), whatever n was.
  void restore(const Timeline& timeline, Tick now, ParticleSteps steps);
  // Reorder the step state like Particles::permute(order).
  void permute(std::span<const std::uint32_t> order) { steps_.permute(order); }

  // New steps for the particles `active` now (their forces just computed; the tree built at
  // the current positions with h refreshed): requested bins, limiter, opening half kicks and the
  // wake-ups of slow neighbours. No bin exceeds max_bin (TreePM's PM step, long_range_stepper.hpp;
  // with a global step, the collisionless particles' smallest: collisionless_stepper.hpp).
  // Throws RunError for a step below MinSizeTimestep or one tick. The limiter reads the
  // neighbourhoods `kept` holds (from the force loop just run) instead of searching them.
  void start_steps(Particles& p, const Octree& tree, std::span<const std::uint32_t> active,
                   GhostSteps ghosts = {}, int max_bin = Timeline::max_bin,
                   const KeptNeighbourhoods* kept = nullptr);
  // Drifts every particle of p (no ghosts) to the next synchronisation point of all ranks, the
  // earlier of their next step end and other_end (the collisionless particles'); returns the time
  // step taken.
  double drift_to_next(Particles& p, HydroSolver& hydro, Tick other_end = Timeline::ticks);
  // Whether the force loop over `active` of `owned` particles should keep its neighbourhoods
  // for the limiter of the next start_steps: where the limiter read most active particles'
  // neighbourhoods at its last call (a blast, not a shock tube), and with at most half of the
  // particles active, so that the lists (4 bytes a neighbour, ~280 bytes a particle with 48
  // neighbours) add at most a fraction of the particle arrays to the peak memory (with every
  // particle active the Sod run's peak rose by 18 MB).
  bool keeps_force_neighbourhoods(std::size_t active, std::size_t owned) const {
    return cfg_.individual && cfg_.limiter && limiter_.searched_share() >= 0.5 &&
           2 * active <= owned;
  }
  // The particles woken by the last start_steps() (their step was cut short).
  const std::vector<std::uint32_t>& woken() const { return woken_; }
  // The owned particles whose steps end now, in increasing index order.
  std::vector<std::uint32_t> active(std::size_t owned = GhostSteps{}.owned) const;
  // The ghosts whose steps end now (all of them at the start of a segment).
  std::vector<std::uint32_t> active_ghosts(std::size_t owned) const;
  // Closing half kicks of `active` (after their density and forces at the current time); their
  // predictions and density fields then describe the kicked state.
  void finish_steps(Particles& p, HydroSolver& hydro, std::span<const std::uint32_t> active);

 private:
  std::vector<int> requested_bins(const Particles& p, std::span<const std::uint32_t> active,
                                  int max_bin, std::string& error) const;
  OwnSteps own_steps(Particles& p, std::span<const std::uint32_t> active,
                     const GhostSteps& ghosts) const;

  TimestepConfig cfg_;
  ViscosityConfig viscosity_;  // of the alpha evolution in the kicks
  EvolvedField evolved_;       // the formulation's thermal variable, which the kicks advance
  Box box_;
  Timeline timeline_{0.0, 0.0};
  Tick now_ = Timeline::ticks;
  ParticleSteps steps_;
  TimestepLimiter limiter_;
  const Reductions* reductions_;
  std::vector<std::uint32_t> woken_;
};

}  // namespace psph
