#pragma once
// TreePM's long-range step (Springel 2005, MNRAS 364, 1105, sec. 5, eq. 31): the Hamiltonian is
// split into the long-range (mesh) part and the rest (short-range tree, hydro, driving), and one
// PM step of length dt_PM is K_long(dt_PM / 2) [the hierarchical KDK of the rest] K_long(dt_PM / 2).
// The PM step is a power-of-two step of the integer timeline (timeline.hpp) that every
// particle's bin nests in (no bin above it), so at its end every particle is synchronised; there
// the mesh is evaluated once for all particles (acc_pm, potential_pm), the step closes with half
// a kick of that field over the step just ended, and the next opens with half a kick of the same
// field over the step beginning (GADGET-2's split: both halves use the field at the sync point's
// positions, the leapfrog's kick). Between its ends the stored acc_pm only enters the
// predictions: vel_pred += acc_pm dt in the drift, and a particle synchronised inside the step
// has v(t) = vel + acc_pm (t - t_mid), t_mid the PM step's middle (its opening kick ran there).
//
// The PM step asks for (docs/gravity.md, "Time integration")
//   dt_PM = min(sqrt(2 eta / (4 pi G rho_bar)), min_i sqrt(2 eta r_s / |a_pm,i|),
//               f r_s / v_rms, MaxSizeTimestep),
// eta = ErrTolIntAccuracy, r_s the split scale, f = MaxRMSDisplacementFac, v_rms the mass-weighted
// rms velocity about the mean: eq. 34 with the long-range field's scale r_s for eps, the same
// with the displacement of a collective mode for the scale (its growth rate is at most
// sqrt(4 pi G rho_bar)), and GADGET-2's rms displacement criterion.
#include <cstdint>
#include <span>

#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"
#include "psph/timestep/timeline.hpp"

namespace psph {

struct LongRangeStepConfig {
  double accuracy = 0.025;     // ErrTolIntAccuracy eta
  double split_scale = 0.0;    // r_s of TreePM (length units)
  double displacement = 0.2;   // MaxRMSDisplacementFac f
  double g = 0.0;              // G in internal units
  double volume = 1.0;         // of the periodic box
  double max_dt = 1.0;         // MaxSizeTimestep
  double min_dt = 0.0;         // MinSizeTimestep: a shorter PM step stops the run
};

// The long-range step's three criteria and which is smallest (before MaxSizeTimestep).
struct LongRangeStepRequest {
  double growth = 0.0, acceleration = 0.0, displacement = 0.0;
  double dt() const;
  const char* criterion() const;  // "growth", "acceleration" or "displacement"
};

// The criteria of the header from the totals of every particle of every rank: the mass, the
// largest |a_pm|, and the sums of m v and m v^2 (velocities at the sync point).
LongRangeStepRequest long_range_step_request(const LongRangeStepConfig& cfg, double mass,
                                             double max_acc_pm, const double (&momentum)[3],
                                             double twice_kinetic);

class LongRangeStepper {
 public:
  LongRangeStepper(const LongRangeStepConfig& cfg, const Reductions& reductions);

  Tick begin() const { return begin_; }
  Tick end() const { return end_; }
  // A step is open between its opening and its closing kick.
  bool open() const { return end_ > begin_; }
  // The mesh is due at tick now: the current PM step ends there (or none has begun yet).
  bool due(Tick now) const { return now == end_; }
  // The bin of the open step; max_bin between steps.
  int bin() const;
  // Continues a saved step [begin, end] (a restart set; begin == end: between steps).
  void restore(Tick begin, Tick end);
  // New segment, new ticks: the step ended at the old segment's end is closed and starts at 0.
  void begin_segment() { begin_ = end_ = 0; }

  // At the end of the open step, with acc_pm just computed there: v += acc_pm (end - begin) / 2
  // for the gas [0, owned) (vel_pred too: both are of the sync point) and every particle of c.
  void close(Particles& p, std::size_t owned, Collisionless& c, const Timeline& timeline);
  // At tick now, between steps: the next step's bin by the criteria over all particles of every
  // rank (collective), no larger than the bins synchronised at now, and its opening half kick
  // (vel only). Throws RunError, alike on every rank, for a step below MinSizeTimestep.
  int start(Particles& p, std::size_t owned, Collisionless& c, const Timeline& timeline, Tick now);
  // vel_pred of gas particles synchronised at tick now inside the step: + acc_pm (t - t_mid).
  void predict(Particles& p, std::span<const std::uint32_t> which, const Timeline& timeline,
               Tick now) const;
  // vel_pred += acc_pm dt for every particle of p (owned and ghosts, like kick_drift.hpp's drift).
  void drift(Particles& p, double dt) const;
  // The long-range part of the collisionless velocities at tick now: v += acc_pm (t - t_mid).
  void add_to_velocities(Vec3Field& v, const Collisionless& c, const Timeline& timeline,
                         Tick now) const;

 private:
  double since_middle(const Timeline& timeline, Tick now) const;
  int requested_bin(const Particles& p, std::size_t owned, const Collisionless& c,
                    const Timeline& timeline, Tick now) const;

  LongRangeStepConfig cfg_;
  const Reductions* reductions_;
  Tick begin_ = Timeline::ticks, end_ = Timeline::ticks;  // before the first step: due at once
};

}  // namespace psph
