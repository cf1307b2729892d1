#pragma once
#include <cstdint>

namespace psph {

// Loops over fewer particles than these run on the calling thread (OpenMP `if` clause): a
// parallel region costs microseconds of fork/join and spin-waiting (far more on an oversubscribed
// node), more than the work it would share out, and small active sets are common.
// Per-particle loops of a few flops (kick, drift, weights): ~10-50 ns a particle.
inline constexpr std::int64_t min_parallel_particles = 16384;
// Neighbour loops (density, forces): ~5 us a particle.
inline constexpr std::int64_t min_parallel_neighbour_loop = 1024;

}  // namespace psph
