#include "psph/domain/domain.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>

namespace psph {

Domain::Domain(MPI_Comm comm, DomainOptions options)
    : ranks_(comm), rank_(ranks_.rank()), size_(ranks_.size()), options_(options),
      margin_(options.halo_margin) {
  if (options_.samples_per_rank <= 0) options_.samples_per_rank = 32;
}

// Ordered sums: every rank's part, added in rank order on every rank.
double Domain::sum(double value) const {
  ranks_.ordered_sum_each(std::span<double>(&value, 1));
  return value;
}

// Two's complement: the sum modulo 2^64 of the values as unsigned is the signed sum.
long long Domain::sum(long long value) const {
  return static_cast<long long>(ranks_.sum(static_cast<std::uint64_t>(value)));
}

void Domain::sum_each(std::span<double> values) const { ranks_.ordered_sum_each(values); }

double Domain::min(double value) const { return ranks_.min(value); }
double Domain::max(double value) const { return ranks_.max(value); }

std::vector<std::byte> Domain::all_gather(std::span<const std::byte> mine) const {
  return ranks_.all_gather_bytes(mine);
}

DomainCounters Domain::totals() const {
  static_assert(sizeof(DomainCounters) % sizeof(std::uint64_t) == 0);
  using Words = std::array<std::uint64_t, sizeof(DomainCounters) / sizeof(std::uint64_t)>;
  Words words = std::bit_cast<Words>(counters_);
  ranks_.sum_each(words);
  return std::bit_cast<DomainCounters>(words);
}

void Domain::collectively(const std::function<void()>& phase) const {
  ranks_.all_or_none(phase);
}

}  // namespace psph
