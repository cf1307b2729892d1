#include "psph/timestep/timestep_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "psph/core/error.hpp"

namespace psph {

double acceleration_dt(double accuracy, double eps, double acceleration) {
  return acceleration > 0.0 ? std::sqrt(2.0 * accuracy * eps / acceleration)
                            : std::numeric_limits<double>::infinity();
}

double limit_timestep(const StepRequest& step, double max_dt, double min_dt, const Particles& p) {
  const double dt = std::min(step.dt, max_dt);
  if (dt >= min_dt) return dt;
  const std::uint32_t i = step.particle;
  const std::string why =
      step.criterion == StepCriterion::courant
          ? fmt::format("Courant step: h = {:.6g}, v_sig = {:.6g}", p.h[i], p.vsig_max[i])
          : fmt::format("acceleration step: |a| = {:.6g}, h = {:.6g}",
                        std::hypot(p.acc[0][i], p.acc[1][i], p.acc[2][i]), p.h[i]);
  throw RunError(fmt::format(
      "timestep {:.6g} of particle ID {} at ({:.9g}, {:.9g}, {:.9g}) is below MinSizeTimestep "
      "{:.6g} ({})",
      dt, p.id[i], p.pos[0][i], p.pos[1][i], p.pos[2][i], min_dt, why));
}

namespace {

StepRequest step_request(const Particles& p, std::uint32_t i, const TimestepConfig& c) {
  const double h = p.h[i];
  const double courant = courant_dt(c.courant_fac, h, p.vsig_max[i]);  // vsig_max >= c_i > 0
  const double a = std::hypot(p.acc[0][i], p.acc[1][i], p.acc[2][i]);
  // Without self-gravity the softening eps of eq. 34 is h.
  const double eps = c.softening > 0.0 ? c.softening : h;
  const double dt_acc = acceleration_dt(c.accuracy, eps, a);
  return dt_acc < courant ? StepRequest{dt_acc, StepCriterion::acceleration, i}
                          : StepRequest{courant, StepCriterion::courant, i};
}

}  // namespace

double particle_timestep(const Particles& p, std::uint32_t i, const TimestepConfig& c) {
  return limit_timestep(step_request(p, i, c), c.max_dt, c.min_dt, p);
}

double unchecked_timestep(const Particles& p, std::uint32_t i, const TimestepConfig& c) {
  return std::min(step_request(p, i, c).dt, c.max_dt);
}

}  // namespace psph
