#pragma once
// The two invariants of a run without sources or sinks: the particle count and the total mass.
// Checked at every step boundary against the start of the run (a change means a bug: a lost or
// duplicated particle, a corrupted mass), and recorded in every restart set.
#include <cstddef>
#include <cstdint>

#include "psph/core/collisionless.hpp"
#include "psph/core/particles.hpp"
#include "psph/core/reductions.hpp"

namespace psph {

struct ParticleTotals {
  std::uint64_t count = 0;
  double mass = 0.0;
};

// Count and compensated (Neumaier) sum of the masses of p.
ParticleTotals particle_totals(const Particles& p);
// The same over the first `owned` particles of every rank: each rank's compensated sum and its
// running error, gathered and summed again with compensation in rank order, alike on every
// rank. Each partial is within (2u + n u^2) M_r of its exact sum and the second sum adds at most
// 2u M, so the total stays within the bound same_total_mass() allows for; on one rank it is
// bitwise particle_totals(p). Collective.
ParticleTotals particle_totals(const Particles& p, std::size_t owned, const Reductions& ranks);
// The same for the collisionless particles of every rank (on one rank, bitwise the serial sum).
ParticleTotals particle_totals(const Collisionless& c, const Reductions& ranks);

// Whether two Neumaier sums of the same positive masses, in any order, agree to their roundoff:
// each is within (2u + N u^2) M of the exact sum (u = 2^-53), so they differ by less than
// 4 eps M for any N below 1e15.
bool same_total_mass(double a, double b);

// Throws psph::RunError "step <n>, time <t>: particle count changed from <a> to <b>" or
// "... total mass changed from <a> to <b>" when now differs from start.
void check_particle_totals(const ParticleTotals& start, const ParticleTotals& now, long step,
                           double time);

}  // namespace psph
