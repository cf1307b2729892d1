#include "psph/timestep/step_kicks.hpp"

#include "psph/hydro/viscosity_alpha.hpp"
#include "psph/timestep/kick_drift.hpp"

namespace psph {

std::vector<double> half_steps(const ParticleSteps& steps, const Timeline& timeline,
                               std::span<const std::uint32_t> which) {
  std::vector<double> half(which.size());
  for (std::size_t k = 0; k < which.size(); ++k) {
    const std::uint32_t i = which[k];
    half[k] = 0.5 * timeline.duration(steps.begin[i], steps.end[i]);
  }
  return half;
}

void half_kicks(Particles& p, std::span<const std::uint32_t> which, std::span<const double> half,
                const EvolvedField& evolved, const ViscosityConfig& viscosity) {
  kick(p, which, half, evolved);
  evolve_alpha(p, which, half, viscosity);
}

void apply_wake_ups(Particles& p, ParticleSteps& steps, const Timeline& timeline, Tick now,
                    std::span<const WakeUp> wake_ups, const Box& box, const EvolvedField& evolved) {
  std::vector<std::uint32_t> woken(wake_ups.size());
  std::vector<double> correction(wake_ups.size());
  for (std::size_t k = 0; k < wake_ups.size(); ++k) {
    const std::uint32_t j = wake_ups[k].particle;
    woken[k] = j;
    correction[k] = 0.5 * timeline.duration(steps.end[j], wake_ups[k].end);  // < 0
    steps.end[j] = wake_ups[k].end;
  }
  kick(p, woken, correction, evolved);
  for (std::size_t k = 0; k < woken.size(); ++k) {
    const std::uint32_t j = woken[k];
    const double elapsed = timeline.duration(steps.begin[j], now);
    for (int a = 0; a < 3; ++a)
      p.pos[a][j] = box.into_box(p.pos[a][j] + p.acc[a][j] * correction[k] * elapsed, a);
  }
}

}  // namespace psph
