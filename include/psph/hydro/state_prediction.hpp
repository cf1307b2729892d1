#pragma once
// The state of the gas particles between their kicks, carried to the current drift time so that
// active neighbours see a consistent state (as GADGET-2 predicts density and pressure; Springel
// 2005, §5). The drift (kick_drift.hpp) moves positions and velocities; this carries the rest.
// Thermal variable: the kicked variable (A or u, or A^(1/gamma) = x / m for pressure-entropy)
// advances linearly at its rate, and the weight x with it (EvolvedField; predict_thermal).
// Motion: the volume follows the continuity equation, d ln dV / dt = div v, so h ~ dV^(1/3) grows
// by exp(div v dt / 3) and y, the kernel density rho and ytilde scale by its inverse cube,
// exp(-div v dt). Heating: y_i = sum_j x_j W_ij also changes with the
// neighbours' x_j, at the rate y_rate = sum_j (dx_j/dt) W_ij of the last density loop (x_j is
// linear in time between kicks). ytilde = y for xtilde = x; the grad-h factor a scales like
// y / ytilde. From them the pressure and sound speed consistent with the predicted state
// (Hopkins 2012 §2.1). After a kick, express_kicked_state re-expresses x, P and c for the kicked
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

// The kicked variable of particle i advanced by its rate over dt (EvolvedField: A or u, or
// s = A^(1/gamma) = x / m where the volume kicks its weight, which then needs no power of A taken
// and undone), with thermal_pred and x from it. False, with nothing changed, if it would be <= 0.
template <class Volume>
bool predict_thermal(Particles& p, std::uint32_t i, double dt, double gamma) {
  if (p.dthermal_dt[i] == 0.0) return true;
  const double m = p.mass[i];
  const double kicked = Volume::kicks_weight ? p.weight[i] / m : p.thermal_pred[i];
  const double next = kicked + p.dthermal_dt[i] * dt;
  if (!(next > 0.0)) return false;
  if constexpr (Volume::kicks_weight) {
    p.weight[i] = m * next;
    p.thermal_pred[i] = std::pow(next, gamma);
  } else {
    p.thermal_pred[i] = next;
    p.weight[i] = Volume::weight(m, next, gamma);
  }
  return true;
}

// Predicts h, the thermal variable, x and the kernel sums of every particle of p over a drift of
// dt; returns the first particle whose thermal variable would become <= 0 (left unpredicted),
// p.size() if none.
template <class Form>
std::size_t predict_state(Particles& p, double dt, const HydroConfig& cfg) {
  const auto n = static_cast<std::int64_t>(p.size());
  const GasLaw gas = cfg.gas();
  std::int64_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= min_parallel_particles)
  for (std::int64_t i = 0; i < n; ++i) {
    // A drift that moved neither dV (div v = 0), y (zero y_rate) nor the thermal variable (zero
    // rate) changed nothing here: every factor below would be exactly 1, so they are skipped.
    if (p.div_v[i] == 0.0 && p.y_rate[i] == 0.0 && p.dthermal_dt[i] == 0.0) continue;
    if (!predict_thermal<typename Form::volume>(p, static_cast<std::uint32_t>(i), dt, gas.gamma)) {
      bad = std::min(bad, i);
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
    Form::set_pressure(p, static_cast<std::size_t>(i), gas);
  }
  return static_cast<std::size_t>(bad);
}

// x, P and c of the particles `which` for the thermal_pred a kick has just set, at fixed kernel
// sums.
template <class Form>
void express_kicked_state(Particles& p, std::span<const std::uint32_t> which,
                          const HydroConfig& cfg) {
  const auto n = static_cast<std::int64_t>(which.size());
  const GasLaw gas = cfg.gas();
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = which[k];
    p.weight[i] = Form::volume::weight(p.mass[i], p.thermal_pred[i], gas.gamma);
    Form::set_pressure(p, i, gas);
  }
}

}  // namespace psph
