#pragma once
// The ranks layer: the processes of one MPI communicator, or a single process that makes no MPI
// call at all (the serial readers and writers, which work before MPI_Init and in programs without
// MPI). Every MPI call of psph is here or in mpi_session.hpp; io, domain and analysis stand on
// it (docs/architecture.md, "Parallelism"). Collectives take trivially copyable values and move
// them as bytes, so they need no MPI datatype per C++ type.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <type_traits>
#include <vector>

namespace psph {

class Ranks {
 public:
  Ranks() = default;              // one process, no MPI
  // Every rank of comm (the caller keeps comm alive); MPI_COMM_NULL: one process, no MPI.
  explicit Ranks(MPI_Comm comm);

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }
  // The communicator, MPI_COMM_NULL for a single process without MPI (for HDF5's and FFTW's
  // MPI drivers, which take it).
  MPI_Comm comm() const { return comm_ ? *comm_ : MPI_COMM_NULL; }
  // The communicator for a library that needs one even on one process (FFTW's MPI interface:
  // the PM mesh, the power spectra): comm() on several ranks, else MPI_COMM_SELF, starting MPI
  // first in a process that runs without it (mpi_session.hpp).
  MPI_Comm communicator() const;

  // Runs step on every rank. If it throws on any rank, every rank throws the exception of the
  // lowest failing rank: InputError, RunError or std::bad_alloc as such, anything else as
  // std::runtime_error, with its message. On a single rank, step's exception goes through unchanged.
  void all_or_none(const std::function<void()>& step) const;

  // --- reductions (every rank gets the result) ---
  std::uint64_t sum(std::uint64_t value) const;
  std::uint64_t sum_below(std::uint64_t value) const;  // the sum of value over the lower ranks
  std::uint64_t min(std::uint64_t value) const;
  std::uint64_t from_root(std::uint64_t value) const;  // the root rank's value, on every rank
  double min(double value) const;
  double max(double value) const;
  // Element by element: the sum over ranks (MPI's reduction order), or the maximum.
  void sum_each(std::span<std::uint64_t> values) const;
  void sum_each(std::span<double> values) const;
  void max_each(std::span<double> values) const;
  // Element by element: the sum of every rank's values added in rank order, so that the result is
  // the same bits on every rank and for every MPI implementation.
  void ordered_sum_each(std::span<double> values) const;
  // The root rank's values, on every rank.
  void broadcast(std::span<double> values) const;
  // Element by element, the sum over ranks delivered to rank `to` only (recv ignored elsewhere).
  void sum_to(std::span<const double> send, std::span<double> recv, int to) const;
  void barrier() const;

  // --- gathers and all-to-all exchanges ---
  // Every rank's bytes, concatenated in rank order; counts, if given, receives each rank's byte count.
  std::vector<std::byte> all_gather_bytes(std::span<const std::byte> mine,
                                          std::vector<int>* counts = nullptr) const;
  template <class T>
  std::vector<T> all_gather(std::span<const T> mine, std::vector<int>* counts = nullptr) const;
  template <class T>
  std::vector<T> all_gather(const T& mine) const {
    return all_gather(std::span<const T>(&mine, 1));
  }
  // One value to each rank (one_each[r] to rank r); returns the value from each rank.
  template <class T>
  std::vector<T> all_to_all_each(std::span<const T> one_each) const;
  // Records of `unit` bytes grouped by destination rank, send_counts[r] of them to rank r; returns
  // those received, grouped by source rank, recv_counts[r] from rank r (counts in records).
  std::vector<std::byte> all_to_all_bytes(std::span<const std::byte> out, std::size_t unit,
                                          std::span<const int> send_counts,
                                          std::span<const int> recv_counts) const;
  template <class T>
  std::vector<T> all_to_all(std::span<const T> out, std::span<const int> send_counts,
                            std::span<const int> recv_counts) const;

  // Collective: the ranks for which member is true, as a group of their own (with a communicator
  // of their own, freed with the last copy); nullopt on the others.
  std::optional<Ranks> subgroup(bool member) const;

 private:
  std::shared_ptr<MPI_Comm> comm_;  // empty without MPI
  int rank_ = 0;
  int size_ = 1;
};

template <class T>
std::vector<T> from_bytes(std::span<const std::byte> bytes) {
  static_assert(std::is_trivially_copyable_v<T>);
  std::vector<T> values(bytes.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), bytes.data(), values.size() * sizeof(T));
  return values;
}

template <class T>
std::span<const std::byte> as_bytes_of(std::span<const T> values) {
  static_assert(std::is_trivially_copyable_v<T>);
  return std::as_bytes(values);
}

template <class T>
std::vector<T> Ranks::all_gather(std::span<const T> mine, std::vector<int>* counts) const {
  std::vector<T> all = from_bytes<T>(all_gather_bytes(as_bytes_of(mine), counts));
  if (counts)
    for (int& c : *counts) c /= static_cast<int>(sizeof(T));
  return all;
}

template <class T>
std::vector<T> Ranks::all_to_all_each(std::span<const T> one_each) const {
  const std::vector<int> ones(static_cast<std::size_t>(size_), 1);
  return all_to_all(one_each, ones, ones);
}

template <class T>
std::vector<T> Ranks::all_to_all(std::span<const T> out, std::span<const int> send_counts,
                                 std::span<const int> recv_counts) const {
  return from_bytes<T>(all_to_all_bytes(as_bytes_of(out), sizeof(T), send_counts, recv_counts));
}

}  // namespace psph
