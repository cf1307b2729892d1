#pragma once
// The collisionless particles' share of the hierarchical KDK leapfrog (hierarchical_stepper.hpp
// for the gas): the same timeline, ticks and power-of-two bins, with steps of their own
// (ParticleSteps indexed like Collisionless). Each particle asks for the acceleration criterion
// dt = sqrt(2 eta eps / |a|) (Springel 2005, MNRAS 364, 1105, eq. 34) with the Plummer-equivalent
// softening eps of its type, capped by MaxSizeTimestep; no Courant condition and no limiter (they
// concern the gas). The run drifts both sets to the earlier of their next step ends.
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/collisionless.hpp"
#include "psph/gravity/softening.hpp"
#include "psph/timestep/particle_steps.hpp"
#include "psph/timestep/timeline.hpp"
#include "psph/timestep/timestep_config.hpp"

namespace psph {

class CollisionlessStepper {
 public:
  CollisionlessStepper(const TimestepConfig& steps, const gravity::SofteningTable& eps,
                       const Box& box, std::size_t n);

  const ParticleSteps& steps() const { return steps_; }
  // The step state itself, for the domain layer to move with the particles.
  ParticleSteps& steps_to_move() { return steps_; }
  void restore(ParticleSteps steps) { steps_ = std::move(steps); }
  // The particles whose steps end at tick now, in increasing index order.
  std::vector<std::uint32_t> active(Tick now) const { return steps_.active_at(now); }
  Tick next_end() const { return steps_.next_end(); }

  // The bin each of `active` asks for at tick now (below the bins synchronised then). Throws
  // RunError naming the particle for a step below MinSizeTimestep or one tick.
  std::vector<int> requested_bins(const Collisionless& c, std::span<const std::uint32_t> active,
                                  const Timeline& timeline, Tick now) const;
  // Steps [now, now + 2^bins[k]) for active[k] and their opening half kicks.
  void start_steps(Collisionless& c, std::span<const std::uint32_t> active,
                   std::span<const int> bins, const Timeline& timeline, Tick now);
  // Closing half kicks of `active`, whose forces were just computed at the end of their steps.
  void finish_steps(Collisionless& c, std::span<const std::uint32_t> active,
                    const Timeline& timeline) const;
  // pos += vel dt for every particle.
  void drift(Collisionless& c, double dt) const;
  // The velocities at tick now: vel for a particle whose step ends now (kicked to it), else the
  // opening kick's half step replaced by the time elapsed since the step began,
  // vel + acc ((now - begin) - (end - begin) / 2).
  Vec3Field velocities_at(const Collisionless& c, const Timeline& timeline, Tick now) const;

 private:
  void half_kicks(Collisionless& c, std::span<const std::uint32_t> active,
                  const Timeline& timeline) const;

  TimestepConfig cfg_;
  gravity::SofteningTable eps_;
  Box box_;
  ParticleSteps steps_;
};

}  // namespace psph
