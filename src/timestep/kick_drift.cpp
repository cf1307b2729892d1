#include "psph/timestep/kick_drift.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "psph/core/error.hpp"
#include "psph/hydro/parallel_threshold.hpp"

namespace psph {
namespace {

// v^e, the kicked power of the evolved variable v (EvolvedField); power(w, 1 / e) undoes it.
double power(double v, double e) { return e == 1.0 ? v : std::pow(v, e); }

// v^e + rate dt.
double kicked_power(double value, double rate, double dt, double e) {
  return power(value, e) + rate * dt;
}

RunError non_positive_thermal(const Particles& p, std::uint32_t i, std::string_view what,
                              const EvolvedField& evolved, double old_value, double dt) {
  const double e = evolved.kick_exponent;
  const std::string kicked = e == 1.0 ? "" : fmt::format(" (its power {:.6g}, which kicks advance)", e);
  return RunError(fmt::format(
      "{}: {} of particle ID {} at ({:.9g}, {:.9g}, {:.9g}){} would become {:.6g} (from {:.6g} "
      "with rate {:.6g} over dt = {:.6g})",
      what, evolved.name, p.id[i], p.pos[0][i], p.pos[1][i], p.pos[2][i], kicked,
      kicked_power(old_value, p.dthermal_dt[i], dt, e), power(old_value, e), p.dthermal_dt[i], dt));
}

// Advances field[i]^e by rate[i] * dt[k] for i = active[k] (e = evolved.kick_exponent); returns
// the first position k whose result would be <= 0 (active.size() if none), leaving it unchanged.
// A zero rate leaves the field as it is (a cold medium at rest: no power taken and undone).
std::int64_t advance_thermal(std::vector<double>& field, const std::vector<double>& rate,
                             double e, std::span<const std::uint32_t> active,
                             std::span<const double> dt) {
  const auto n = static_cast<std::int64_t>(active.size());
  std::int64_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = active[k];
    if (rate[i] == 0.0) continue;
    const double next = kicked_power(field[i], rate[i], dt[k], e);
    if (next > 0.0) field[i] = power(next, 1.0 / e);
    else bad = std::min(bad, k);
  }
  return bad;
}

}  // namespace

void kick(Particles& p, std::span<const std::uint32_t> active, std::span<const double> dt,
          const EvolvedField& evolved) {
  const auto n = static_cast<std::int64_t>(active.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) p.vel[a][active[k]] += p.acc[a][active[k]] * dt[k];
  std::vector<double>& thermal = evolved.of(p);
  const auto bad = advance_thermal(thermal, p.dthermal_dt, evolved.kick_exponent, active, dt);
  if (bad < n)
    throw non_positive_thermal(p, active[bad], "kick", evolved, thermal[active[bad]], dt[bad]);
}

void drift(Particles& p, double dt, const Box& box) {
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      p.pos[a][i] = box.into_box(p.pos[a][i] + p.vel[a][i] * dt, a);
      p.vel_pred[a][i] += p.acc[a][i] * dt;
    }
}

RunError predicted_thermal_error(const Particles& p, std::uint32_t i, const EvolvedField& evolved,
                                 double dt) {
  return non_positive_thermal(p, i, "drift (prediction)", evolved, p.thermal_pred[i], dt);
}

void synchronize_predicted(Particles& p, std::span<const std::uint32_t> active,
                           const EvolvedField& evolved) {
  const std::vector<double>& thermal = evolved.of(p);
  const auto n = static_cast<std::int64_t>(active.size());
#pragma omp parallel for schedule(static) if (n >= min_parallel_particles)
  for (std::int64_t k = 0; k < n; ++k) {
    const std::uint32_t i = active[k];
    for (int a = 0; a < 3; ++a) p.vel_pred[a][i] = p.vel[a][i];
    p.thermal_pred[i] = thermal[i];
  }
}

}  // namespace psph
