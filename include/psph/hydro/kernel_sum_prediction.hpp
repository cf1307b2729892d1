#pragma once
// Kernel sums of particles outside the density loop, carried to the current drift time so that
// active neighbours see a consistent state (as GADGET-2 predicts density and pressure; Springel
// 2005, §5). Motion: the volume follows the continuity equation, d ln dV / dt = div v, as
// h ~ dV^(1/3) does in drift(), so y, the kernel density rho and ytilde scale by
// exp(-div v dt). Heating: y_i = sum_j x_j W_ij also changes with the neighbours' x_j, at the
// rate y_rate = sum_j (dx_j/dt) W_ij of the last density loop (x_j is linear in time between
// kicks: EvolvedField). The weight x follows the predicted thermal variable; ytilde = y for
// xtilde = x; the grad-h factor a scales like y / ytilde. From them the pressure and sound
// speed consistent with the predicted state (Hopkins 2012 §2.1). With dt = 0 (after a kick)
// this re-expresses P and c for the kicked thermal variable at fixed y.
// A particle at rest (div v = 0) whose thermal variable and y have zero rates is left as it
// is after a drift (its fields are already those of its state).
#include <cmath>
#include <cstdint>
#include <span>

#include "psph/core/particles.hpp"
#include "psph/hydro/formulation.hpp"
#include "psph/hydro/parallel_threshold.hpp"

namespace psph {

template <class Form>
void predict_kernel_sums(Particles& p, std::span<const std::uint32_t> which, double dt,
                         const HydroConfig& cfg) {
  const auto n = static_cast<std::int64_t>(which.size());
  const GasLaw gas = cfg.gas();
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = which[k];
    // A drift that moved neither dV (div v = 0), y (zero y_rate) nor the thermal variable (zero
    // rate) changed nothing here: every factor below would be exactly 1, so they are skipped.
    if (dt > 0.0 && p.div_v[i] == 0.0 && p.y_rate[i] == 0.0 && p.dthermal_dt[i] == 0.0) continue;
    const double compression = std::exp(-p.div_v[i] * dt);  // dV(t) / dV(t + dt)
    const double moved = p.y[i] * compression;
    const double y = moved + p.y_rate[i] * dt;
    p.weight[i] = Form::volume::weight(p.mass[i], p.thermal_pred[i], gas.gamma);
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
}

}  // namespace psph
