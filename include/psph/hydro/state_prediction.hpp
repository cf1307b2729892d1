#pragma once
// The state of the gas particles between their kicks, carried to the current drift time so that
// active neighbours see a consistent state (as GADGET-2 predicts density and pressure; Springel
// 2005, §5). The drift (kick_drift.hpp) moves positions and velocities; this carries the rest.
// Thermal variable: the kicked variable (A or u, or A^(1/gamma) = x / m for pressure-entropy)
// advances linearly at its rate, and the weight x with it (EvolvedField; formulation.hpp,
// advance_prediction). Motion: the volume follows the continuity equation, d ln dV / dt = div v,
// so h ~ dV^(1/3) grows by exp(div v dt / 3) and y, the kernel density rho and ytilde scale by
// its inverse cube, exp(-div v dt). Heating: y_i = sum_j x_j W_ij also changes with the
// neighbours' x_j, at the rate y_rate = sum_j (dx_j/dt) W_ij of the last density loop (x_j is
// linear in time between kicks). ytilde = y for xtilde = x; the grad-h factor a scales like
// y / ytilde. From them the pressure and sound speed consistent with the predicted state
// (Hopkins 2012 §2.1). With dt = 0 (after a kick) this re-expresses x, P and c for the kicked
// thermal variable at fixed y.
// A particle at rest (div v = 0) whose thermal variable and y have zero rates is left as it
// is after a drift (its fields are already those of its state).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "psph/core/particles.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/parallel_threshold.hpp"

namespace psph {

// The thermal variable and weight of particle i over a drift of dt (with dt = 0: the weight of
// the thermal_pred a kick has just set). False, with nothing changed, if it would become <= 0.
template <class Form>
bool predict_thermal(Particles& p, std::uint32_t i, double dt, double gamma) {
  if (dt == 0.0) {
    p.weight[i] = Form::volume::weight(p.mass[i], p.thermal_pred[i], gamma);
    return true;
  }
  return p.dthermal_dt[i] == 0.0 || Form::volume::advance_prediction(p, i, dt, gamma);
}

// Predicts h, the thermal variable and the kernel sums of the particles `which` over a drift of
// dt; returns the position in `which` of the first particle whose thermal variable would become
// <= 0 (left unpredicted), which.size() if none.
template <class Form>
std::size_t predict_state(Particles& p, std::span<const std::uint32_t> which, double dt,
                                const HydroConfig& cfg) {
  const auto n = static_cast<std::int64_t>(which.size());
  const GasLaw gas = cfg.gas();
  std::int64_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = which[k];
    // A drift that moved neither dV (div v = 0), y (zero y_rate) nor the thermal variable (zero
    // rate) changed nothing here: every factor below would be exactly 1, so they are skipped.
    if (dt > 0.0 && p.div_v[i] == 0.0 && p.y_rate[i] == 0.0 && p.dthermal_dt[i] == 0.0) continue;
    if (!predict_thermal<Form>(p, i, dt, gas.gamma)) {
      bad = std::min(bad, k);
      continue;
    }
    const double grow = std::exp(p.div_v[i] * dt / 3.0);  // h ~ dV^(1/3)
    const double compression = 1.0 / (grow * grow * grow);  // dV(t) / dV(t + dt)
    p.h[i] *= grow;
    const double moved = p.y[i] * compression;
    const double y = moved + p.y_rate[i] * dt;
    p.y[i] = y;
    if constexpr (Form::h_weight::tracks_x) {
      p.ytilde[i] = y;
    } else {
      p.ytilde[i] *= compression;
      p.gradh[i] *= y / moved;
    }
    p.density[i] *= compression;
    Form::set_pressure(p, i, gas);
  }
  return static_cast<std::size_t>(bad);
}

}  // namespace psph
