#pragma once
// The timestep a particle asks for, from its own state after the force loop.
#include <cstdint>

#include "psph/core/particles.hpp"
#include "psph/timestep/timestep_config.hpp"

namespace psph {

// dt_i = min(2 C h_i / v_sig,i, sqrt(2 eta eps_i / |a_i|), MaxSizeTimestep): the Courant condition
// on the largest signal velocity with any neighbour and the acceleration criterion of GADGET-2
// (Springel 2005, §5, eq. 34) with the Plummer-equivalent softening eps (self-gravity) or, without
// gravity, the kernel support radius h_i in its place. |a_i| is the whole acceleration (hydro,
// gravity, driving). Throws RunError naming the particle if dt_i < MinSizeTimestep.
double particle_timestep(const Particles& p, std::uint32_t i, const TimestepConfig& c);

}  // namespace psph
