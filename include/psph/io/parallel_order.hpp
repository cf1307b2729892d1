#pragma once
// Global ParticleIDs order across ranks, by an MPI sample sort: every rank sorts its IDs, regular
// samples of all of them choose size - 1 splitters, and one all-to-all exchange per field moves each
// particle to the rank of its splitter interval. Afterwards rank r holds a contiguous run of the
// sorted IDs, all below those of rank r + 1, so that [first(), first() + size()) is its share of
// the global order whatever the rank count. Balance: every rank samples the middle of each
// stride of its sorted IDs, one stride for all, about 32 size^2 samples in all (at most 2^20), so
// a rank holds at most about N / size + (size + 1) strides: within 3% of N / size up to 4 ranks,
// within a factor 2 at 1000 ranks.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "psph/ranks/ranks.hpp"

namespace psph {

class IdOrder {
 public:
  // Collective. ids: the IDs of this rank's particles, in any order. Throws psph::RunError when a
  // rank would send or receive 2^31 particles or more (MPI's int counts).
  IdOrder(std::span<const std::uint64_t> ids, const Ranks& ranks);

  std::size_t size() const { return ids_.size(); }  // particles held here after the exchange
  std::uint64_t first() const { return first_; }    // global position of the first of them
  std::uint64_t total() const { return total_; }    // particles on all ranks
  const std::vector<std::uint64_t>& ids() const { return ids_; }  // the held IDs, ascending

  // Collective: per-particle values given in the order of the constructor's ids, returned for the
  // held particles in ID order (values.size() must be the number of ids given).
  std::vector<double> apply(std::span<const double> values) const;
  std::vector<std::uint64_t> apply(std::span<const std::uint64_t> values) const;

  // Collective: the smallest ID that occurs more than once on all ranks together, if any.
  std::optional<std::uint64_t> smallest_duplicate() const;

 private:
  template <class T>
  std::vector<T> exchange(std::span<const T> values) const;

  Ranks ranks_;
  std::vector<std::size_t> send_order_;  // local indices, by destination rank, each run by ID
  std::vector<int> send_counts_, recv_counts_;
  std::vector<std::size_t> held_order_;  // received position of each held particle, by ID
  std::vector<std::uint64_t> ids_;
  std::uint64_t first_ = 0;
  std::uint64_t total_ = 0;
};

}  // namespace psph
