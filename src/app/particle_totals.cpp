#include "psph/app/particle_totals.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <span>
#include <vector>

#include "psph/core/error.hpp"

namespace psph {

namespace {

// Neumaier's compensated summation (Neumaier 1974, ZAMM 54, 39): the running error c keeps the
// low-order bits each addition loses, whichever operand is larger.
struct CompensatedSum {
  double sum = 0.0, c = 0.0;
  void add(double m) {
    const double t = sum + m;
    c += std::abs(sum) >= std::abs(m) ? (sum - t) + m : (m - t) + sum;
    sum = t;
  }
};

CompensatedSum mass_sum(std::span<const double> mass) {
  CompensatedSum s;
  for (const double m : mass) s.add(m);
  return s;
}

// Count and mass of the particles of every rank whose masses on this rank are `mass`.
ParticleTotals totals_over_ranks(std::span<const double> mass, const Reductions& ranks) {
  const CompensatedSum mine = mass_sum(mass);
  const std::array<double, 2> part{mine.sum, mine.c};
  const std::vector<std::byte> all = ranks.all_gather(std::as_bytes(std::span(part)));
  std::vector<double> parts(all.size() / sizeof(double));
  std::memcpy(parts.data(), all.data(), parts.size() * sizeof(double));
  CompensatedSum total;
  for (const double x : parts) total.add(x);  // sum_r, c_r of rank 0, then rank 1, ...
  const long long count = ranks.sum(static_cast<long long>(mass.size()));
  return {static_cast<std::uint64_t>(count), total.sum + total.c};
}

}  // namespace

ParticleTotals particle_totals(const Particles& p) {
  const CompensatedSum s = mass_sum(p.mass);
  return {p.size(), s.sum + s.c};
}

ParticleTotals particle_totals(const Particles& p, std::size_t owned, const Reductions& ranks) {
  return totals_over_ranks(std::span(p.mass).first(owned), ranks);
}

ParticleTotals particle_totals(const Collisionless& c, const Reductions& ranks) {
  return totals_over_ranks(c.mass, ranks);
}

bool same_total_mass(double a, double b) {
  return std::abs(a - b) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(a);
}

void check_particle_totals(const ParticleTotals& start, const ParticleTotals& now, long step,
                           double time) {
  if (now.count != start.count)
    throw RunError(fmt::format("step {}, time {}: particle count changed from {} to {}", step,
                               time, start.count, now.count));
  if (!same_total_mass(start.mass, now.mass))
    throw RunError(fmt::format("step {}, time {}: total mass changed from {:.17g} to {:.17g}",
                               step, time, start.mass, now.mass));
}

}  // namespace psph
