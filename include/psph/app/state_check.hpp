#pragma once
// Failure detection between steps: a particle state that cannot be evolved further stops the run
// with one line naming step, time, particle ID and field, instead of spreading NaNs silently.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "psph/core/particles.hpp"

namespace psph {

// Checks the particles idx (indices into p, each < p.size()) and throws psph::RunError
// "step <step>, time <time>: particle ID <id>: <field> <problem>" for the first bad one in idx
// order: a NaN or Inf in any double field, or h <= 0, mass <= 0, entropy (A) <= 0,
// internal_energy (u) <= 0 or thermal_pred <= 0. Within one particle a non-finite value is
// reported before a sign problem, and fields in Particles::for_each_field() order. Both A and u
// must be set: call it after update_thermal_bookkeeping() (hydro/thermal_state.hpp) has filled
// the variable that is not evolved, e.g. once snapshot 000 or a conservation row is written.
void check_particle_state(const Particles& p, std::span<const std::uint32_t> idx, long step,
                          double time);

// The name check_particle_state() uses for each double field p holds, in for_each_field() order
// (its Particles::field_names: "pos.x", "mass", ...).
std::vector<std::string> particle_field_names(const Particles& p);

}  // namespace psph
