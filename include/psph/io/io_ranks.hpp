#pragma once
// The processes that read or write one file together: the ranks of an MPI communicator, or a
// single process that makes no MPI call at all (the serial readers and writers, which work before
// MPI_Init and in programs without MPI).
#include <mpi.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

namespace psph {

class IoRanks {
 public:
  IoRanks() = default;              // one process, no MPI
  explicit IoRanks(MPI_Comm comm);  // every rank of comm; the caller keeps comm alive

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  // The communicator, MPI_COMM_NULL for a single process without MPI.
  MPI_Comm comm() const { return comm_ ? *comm_ : MPI_COMM_NULL; }

  // Runs step on every rank. If it throws on any rank, every rank throws the exception of the
  // lowest failing rank: InputError, RunError or std::bad_alloc as such, anything else as
  // std::runtime_error, with its message. On a single rank, step's exception goes through unchanged.
  void all_or_none(const std::function<void()>& step) const;

  std::uint64_t sum(std::uint64_t value) const;
  std::uint64_t sum_below(std::uint64_t value) const;  // the sum of value over the lower ranks
  std::uint64_t min(std::uint64_t value) const;
  std::uint64_t from_root(std::uint64_t value) const;  // the root rank's value, on every rank
  void barrier() const;

  // Collective: the ranks for which member is true, as a group of their own (with a communicator
  // of their own, freed with the last copy); nullopt on the others.
  std::optional<IoRanks> subgroup(bool member) const;

 private:
  std::shared_ptr<MPI_Comm> comm_;  // empty without MPI
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace psph
