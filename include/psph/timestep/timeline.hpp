#pragma once
// The integer timeline of hierarchical timesteps, as in GADGET-2 (Springel 2005, MNRAS 364,
// 1105, §5): the interval between two outputs (a segment) is divided into 2^max_bin ticks, and
// a particle in time bin b takes steps of 2^b ticks that start and end on multiples of 2^b.
// Bins are therefore nested: when bin b is synchronised, so is every smaller bin. At the end of
// a segment every bin is synchronised, so outputs see every particle at the same time.
#include <algorithm>
#include <cstdint>
#include <string>

#include "psph/core/error.hpp"

namespace psph {

using Tick = std::int64_t;

class Timeline {
 public:
  // 2^50 ticks: steps down to 1e-15 of the segment, with integer arithmetic that cannot overflow.
  static constexpr int max_bin = 50;
  static constexpr Tick ticks = Tick{1} << max_bin;

  Timeline(double t_begin, double t_end) : t_begin_(t_begin), t_end_(t_end) {}

  double begin() const { return t_begin_; }
  double end() const { return t_end_; }
  // Physical time of tick ti in [0, ticks]; the last tick is exactly the segment end.
  double time(Tick ti) const;
  // Physical length of the ticks [a, b].
  double duration(Tick a, Tick b) const { return time(b) - time(a); }

  static constexpr Tick step(int bin) { return Tick{1} << bin; }
  // Physical length of one tick.
  double tick() const { return (t_end_ - t_begin_) / static_cast<double>(ticks); }
  // Largest bin whose step is at most dt; -1 if dt is shorter than one tick.
  int bin_for(double dt) const;
  // Largest bin synchronised at ti (ti a multiple of its step); max_bin at ti = 0.
  static int synchronised_bin(Tick ti);
  // The bin a particle asking for a step dt at tick ti gets: bin_for(dt), no larger than the
  // bins synchronised at ti. Throws RunError "timestep <dt> of <who()> is below the timeline
  // resolution ..." if dt is shorter than one tick (who names the particle, called only then).
  template <class Who>
  int requested_bin(double dt, Tick ti, Who&& who) const {
    const int bin = bin_for(dt);
    if (bin < 0) throw below_resolution(dt, who());
    return std::min(bin, synchronised_bin(ti));
  }
  RunError below_resolution(double dt, const std::string& who) const;

 private:
  double t_begin_, t_end_;
};

}  // namespace psph
