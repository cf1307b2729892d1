#pragma once
// Kernel sums of particles outside the density loop, carried to the current drift time so that
// active neighbours see a consistent state (as GADGET-2 predicts density and pressure; Springel
// 2005, §5). The thermodynamic volume dV = x / y follows the continuity equation,
// d ln dV / dt = div v, as h ~ dV^(1/3) does in drift(); the weight x follows the predicted
// thermal variable. From them: y = x / dV, ytilde, the kernel density rho, and the pressure and
// sound speed consistent with the predicted state (Hopkins 2012 §2.1). The grad-h factor a scales
// like y / ytilde: with x for xtilde = 1, unchanged for xtilde = x. With dt = 0 this re-expresses
// the fields for a kicked thermal variable at fixed volume. A particle at rest (div v = 0) whose
// thermal variable has a zero rate is left as it is after a drift (its fields are already those
// of its state).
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
    // A drift that moved neither dV (div v = 0) nor the thermal variable (zero rate) changed
    // nothing here: every factor below would be exactly 1, so the transcendentals are skipped.
    if (dt > 0.0 && p.div_v[i] == 0.0 && p.dthermal_dt[i] == 0.0) continue;
    const double x_old = p.weight[i];
    const double x = Form::volume::weight(p.mass[i], p.thermal_pred[i], gas.gamma);
    const double compression = std::exp(-p.div_v[i] * dt);  // dV(t) / dV(t + dt)
    const double ratio = x / x_old;
    p.weight[i] = x;
    p.y[i] *= compression * ratio;
    p.ytilde[i] *= compression * (Form::h_weight::tilde(x) / Form::h_weight::tilde(x_old));
    p.density[i] *= compression;
    if constexpr (!Form::h_weight::tracks_x) p.gradh[i] *= ratio;
    Form::set_pressure(p, i, gas);
  }
}

}  // namespace psph
