#pragma once
// The timestep limiter of Durier & Dalla Vecchia (2012, MNRAS 419, 465, §3; Hopkins 2012 §3.2):
// no particle may take a step more than TimestepLimiterFactor = 2^L times that of a neighbour,
// neighbours being those of the force loop (r_ij < max(h_i, h_j)). When an active particle
// takes a short step, or its signal velocity exceeds a neighbour's (from that neighbour's last
// force computation) by more than the same factor, slow neighbours are woken: their current
// step is cut to end with it. Neighbours whose own steps are within a factor 2 share the lower
// bin (OwnSteps).
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/timestep/ghost_steps.hpp"
#include "psph/timestep/particle_steps.hpp"
#include "psph/timestep/timeline.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

class KeptNeighbourhoods;

// Inactive particle `particle` must end its current step at tick `end` (earlier than planned).
struct WakeUp {
  std::uint32_t particle;
  Tick end;
};

// The step each particle (owned and ghost) asked for by its own criteria when its current step
// began, dt (Particles::own_dt, the ghosts' shared from their owners), and the bin of that step
// on the timeline, bin(j) (-1 below one tick). An active particle i whose dt_i is below 2 dt_j
// of a neighbour j takes at most bin_j: the power-of-two bins would otherwise put two particles with
// nearly equal steps a factor 2 apart, so that the interaction of a pair whose forces change
// together is sampled at different times by its two sides (the energy error of mixed bins,
// docs/sedov.md). A particle so moves at most one bin below its own, and a lowered bin lowers no
// other: nothing cascades.
struct OwnSteps {
  std::span<const double> dt;
  Timeline timeline;

  int bin(std::size_t j) const { return timeline.bin_for(dt[j]); }
};

class TimestepLimiter {
 public:
  // bins[k] holds the bin requested by active[k] (active at tick ti, increasing indices) and is
  // lowered in place: first to at most L above every neighbour's bin (the requested bin of an
  // active neighbour, the current bin of an inactive one) and to the own bin of every neighbour
  // whose own step is within a factor 2 of its own (OwnSteps), then any active neighbour still more
  // than L above a particle's bin down to that limit. Returns the wake-ups: every inactive
  // neighbour j of an active i with bin_j > bin_i + L, or with vsig_max_i > 2^L vsig_max_j,
  // whose step ends after ti + 2^bin_i is to end then. Results do not depend on thread count or order (minima only).
  // With ghosts (active: the owned ones, ghosts.active: the ghosts active at ti), the compared and
  // the gathered bins reach the ghosts through ghosts.share, the active ghosts lower the bins of
  // their owned neighbours and wake them as an owned particle would, and wake-ups are returned
  // for owned particles only: each owner finds its own, the same as on one rank. The active
  // particles whose neighbourhoods `kept` holds (from this step's force loop) are not searched.
  std::vector<WakeUp> apply(const Octree& tree, const Particles& p, const ParticleSteps& steps,
                            std::span<const std::uint32_t> active, Tick ti, int L,
                            std::span<int> bins, const OwnSteps& own,
                            const GhostSteps& ghosts = {},
                            const KeptNeighbourhoods* kept = nullptr);
  // The share of the active particles whose neighbourhoods the last apply() read (searched or
  // kept): in a flow with a narrow range of bins (a shock tube) few, in a blast most.
  double searched_share() const { return searched_share_; }

 private:
  void gather(const Octree& tree, const Particles& p, std::span<const int> compared,
              std::span<const double> vsig, const OwnSteps& own,
              std::span<const std::uint32_t> active, int L, std::span<int> bins,
              const KeptNeighbourhoods* kept);
  void scatter_from_ghosts(const Octree& tree, const Particles& p, const ParticleSteps& steps,
                           const GhostSteps& ghosts, std::span<const int> gathered,
                           std::span<const double> vsig, Tick ti, int L, std::span<int> bins,
                           std::span<Tick> wake) const;
  // Whether the scatter pass of a particle with gathered bin g and signal velocity v can change
  // anything: some bin more than L above g, or some signal velocity below v / 2^L, is present.
  bool scatter_acts(int g, double v, int L) const { return g + L < highest_ || v > wakes_by_vsig_; }

  std::vector<int> slot_;  // position of each particle in the active list, -1 if inactive
  int highest_ = 0;        // largest bin compared with, over owned and ghosts
  double wakes_by_vsig_ = 0.0;  // 2^L times the smallest signal velocity, owned and ghosts
  double searched_share_ = 1.0;
  // The neighbourhoods (i included) of the active particles whose scatter pass acts (scatters_),
  // unless `kept` holds them; reused.
  std::vector<std::vector<std::uint32_t>> neighbours_;
  std::vector<std::uint8_t> scatters_;
};

}  // namespace psph
