#include "psph/timestep/timestep_criteria.hpp"

#include <cmath>
#include <limits>

#include "psph/hydro/leapfrog.hpp"

namespace psph {

double particle_timestep(const Particles& p, std::uint32_t i, const TimestepConfig& c) {
  const double h = p.h[i];
  const CourantStep courant{courant_dt(c.courant_fac, h, p.vsig_max[i]), i};  // vsig_max >= c_i > 0
  const double a = std::hypot(p.acc[0][i], p.acc[1][i], p.acc[2][i]);
  // Springel (2005) eq. 34: dt = sqrt(2 eta eps / |a|), without self-gravity with eps -> h.
  const double eps = c.softening > 0.0 ? c.softening : h;
  const double dt_acc =
      a > 0.0 ? std::sqrt(2.0 * c.accuracy * eps / a) : std::numeric_limits<double>::infinity();
  const CourantStep step = dt_acc < courant.dt ? CourantStep{dt_acc, i} : courant;
  return limit_timestep(step, c.max_dt, c.min_dt, p);
}

}  // namespace psph
