#include "psph/io/parallel_order.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "psph/core/error.hpp"

namespace psph {

namespace {

// About oversampling * size^2 samples in all, at most max_samples (8 MB of IDs gathered on every
// rank).
constexpr std::uint64_t oversampling = 32;
constexpr std::uint64_t max_samples = std::uint64_t{1} << 20;

// Indices of ids in ascending ID order (ties by index, so the order is deterministic).
// (Sorting (ID, index) pairs in place is several times faster than sorting indices by ids[i].)
std::vector<std::size_t> sorted_order(std::span<const std::uint64_t> ids) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) keyed[i] = {ids[i], i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order(ids.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = keyed[k].second;
  return order;
}

// The one sampling stride of all ranks: about oversampling * size^2 samples in all.
std::uint64_t sampling_stride(std::uint64_t total, int size) {
  const std::uint64_t wanted =
      std::min(oversampling * static_cast<std::uint64_t>(size) * size, max_samples);
  return std::max<std::uint64_t>(1, total / wanted);
}

// The middle ID of every stride of this rank's sorted IDs, so that each rank contributes in
// proportion to its count.
std::vector<std::uint64_t> regular_samples(const std::vector<std::uint64_t>& sorted,
                                           std::uint64_t stride) {
  std::vector<std::uint64_t> samples;
  for (std::uint64_t k = stride / 2; k < sorted.size(); k += stride) samples.push_back(sorted[k]);
  return samples;
}

// size - 1 splitters s: rank d receives the IDs x with s[d - 1] <= x < s[d].
std::vector<std::uint64_t> choose_splitters(const std::vector<std::uint64_t>& samples,
                                            const Ranks& ranks) {
  const int size = ranks.size();
  std::vector<std::uint64_t> all = ranks.all_gather(std::span<const std::uint64_t>(samples));
  std::sort(all.begin(), all.end());
  std::vector<std::uint64_t> splitters(size - 1, 0);
  for (int d = 1; d < size && !all.empty(); ++d) splitters[d - 1] = all[d * all.size() / size];
  return splitters;
}

// How many of the sorted IDs go to each rank.
std::vector<int> destination_counts(const std::vector<std::uint64_t>& sorted,
                                    const std::vector<std::uint64_t>& splitters) {
  std::vector<int> counts(splitters.size() + 1);
  std::size_t begin = 0;
  for (std::size_t d = 0; d < counts.size(); ++d) {
    const std::size_t end =
        d < splitters.size()
            ? std::lower_bound(sorted.begin(), sorted.end(), splitters[d]) - sorted.begin()
            : sorted.size();
    counts[d] = static_cast<int>(end - begin);
    begin = end;
  }
  return counts;
}

void check_mpi_count(std::uint64_t n, const char* what) {
  if (n > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    throw RunError("ParticleIDs order: " + std::to_string(n) + " particles to " + what +
                   " on one rank; MPI counts stop at 2^31 - 1 (use more ranks)");
}

}  // namespace

IdOrder::IdOrder(std::span<const std::uint64_t> ids, const Ranks& ranks) : ranks_(ranks) {
  send_order_ = sorted_order(ids);
  std::vector<std::uint64_t> sorted(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) sorted[k] = ids[send_order_[k]];
  total_ = ranks.sum(ids.size());
  if (ranks.size() == 1) {
    held_order_.resize(ids.size());
    std::iota(held_order_.begin(), held_order_.end(), std::size_t{0});
    ids_ = std::move(sorted);
    return;
  }
  ranks.all_or_none([&] { check_mpi_count(ids.size(), "send"); });
  const std::uint64_t stride = sampling_stride(total_, ranks.size());
  send_counts_ = destination_counts(sorted, choose_splitters(regular_samples(sorted, stride), ranks));
  recv_counts_ = ranks.all_to_all_each(std::span<const int>(send_counts_));
  ranks.all_or_none([&] {
    check_mpi_count(std::accumulate(recv_counts_.begin(), recv_counts_.end(), std::uint64_t{0}),
                    "receive");
  });
  const std::vector<std::uint64_t> received =
      ranks.all_to_all(std::span<const std::uint64_t>(sorted), send_counts_, recv_counts_);
  held_order_ = sorted_order(received);
  ids_.resize(received.size());
  for (std::size_t k = 0; k < ids_.size(); ++k) ids_[k] = received[held_order_[k]];
  first_ = ranks.sum_below(ids_.size());
}

template <class T>
std::vector<T> IdOrder::exchange(std::span<const T> values) const {
  std::vector<T> packed(values.size());
  for (std::size_t k = 0; k < packed.size(); ++k) packed[k] = values[send_order_[k]];
  if (ranks_.size() == 1) return packed;
  const std::vector<T> received =
      ranks_.all_to_all(std::span<const T>(packed), send_counts_, recv_counts_);
  std::vector<T> held(received.size());
  for (std::size_t k = 0; k < held.size(); ++k) held[k] = received[held_order_[k]];
  return held;
}

std::vector<double> IdOrder::apply(std::span<const double> values) const {
  return exchange(values);
}

std::vector<std::uint64_t> IdOrder::apply(std::span<const std::uint64_t> values) const {
  return exchange(values);
}

// Equal IDs always go to the same rank (the destination depends on the value alone), so every
// duplicate shows as two neighbours in some rank's sorted run.
std::optional<std::uint64_t> IdOrder::smallest_duplicate() const {
  const auto dup = std::adjacent_find(ids_.begin(), ids_.end());
  const bool found = dup != ids_.end();
  if (ranks_.sum(found ? 1 : 0) == 0) return std::nullopt;
  return ranks_.min(found ? *dup : std::numeric_limits<std::uint64_t>::max());
}

}  // namespace psph
