#pragma once
// The kicks of the hierarchical KDK leapfrog (Springel 2005, §5): the step [t_b, t_e] of a
// particle is an opening half kick with its forces at t_b, drifts together with every other
// particle, and a closing half kick with its forces at t_e, each of (t_e - t_b) / 2. With one bin
// for all particles this is the global KDK of kick_drift.hpp.
#include <cstdint>
#include <span>
#include <vector>

#include "psph/core/box.hpp"
#include "psph/core/particles.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/hydro_config.hpp"
#include "psph/timestep/particle_steps.hpp"
#include "psph/timestep/timestep_limiter.hpp"

namespace psph {

// Half the length of the current step of each particle in `which`.
std::vector<double> half_steps(const ParticleSteps& steps, const Timeline& timeline,
                               std::span<const std::uint32_t> which);

// v, the evolved thermal variable and alpha of which[k] advanced over half[k].
void half_kicks(Particles& p, std::span<const std::uint32_t> which, std::span<const double> half,
                const EvolvedField& evolved, const ViscosityConfig& viscosity);

// Cuts the step [b, e] of each woken particle to [b, w.end] at tick `now` (b <= now < w.end < e).
// Its opening kick was made for (e - b) / 2 with the rates of b; a kick of (w.end - e) / 2 with
// the same rates makes it (w.end - b) / 2, and the position moves by the velocity change times
// (now - b). The particle is then exactly where a KDK step [b, w.end] would have put it: the
// correction creates neither momentum nor energy. alpha keeps its longer opening update.
void apply_wake_ups(Particles& p, ParticleSteps& steps, const Timeline& timeline, Tick now,
                    std::span<const WakeUp> wake_ups, const Box& box, const EvolvedField& evolved);

}  // namespace psph
