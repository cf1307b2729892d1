#include "psph/ranks/ranks.hpp"

#include <algorithm>
#include <new>
#include <numeric>
#include <stdexcept>
#include <string>

#include "psph/core/error.hpp"
#include "psph/ranks/mpi_session.hpp"

namespace psph {

namespace {

enum ErrorKind : int {
  no_error = 0, input_error = 1, run_error = 2, out_of_memory = 3, other_error = 4
};

void free_communicator(MPI_Comm* comm) {
  MPI_Comm_free(comm);
  delete comm;
}

}  // namespace

Ranks::Ranks(MPI_Comm comm) {
  if (comm == MPI_COMM_NULL) return;  // the single process without MPI
  comm_ = std::make_shared<MPI_Comm>(comm);
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
}

MPI_Comm Ranks::communicator() const { return size_ > 1 ? comm() : self_communicator(); }

void Ranks::all_or_none(const std::function<void()>& step) const {
  if (size_ == 1) return step();
  int kind = no_error;
  std::string message;
  try {
    step();
  } catch (const InputError& e) {
    kind = input_error, message = e.what();
  } catch (const RunError& e) {
    kind = run_error, message = e.what();
  } catch (const std::bad_alloc& e) {  // kept apart: run.cpp names the phase that ran out
    kind = out_of_memory, message = e.what();
  } catch (const std::exception& e) {
    kind = other_error, message = e.what();
  }
  int failing = kind != no_error ? rank_ : size_;
  MPI_Allreduce(MPI_IN_PLACE, &failing, 1, MPI_INT, MPI_MIN, comm());
  if (failing == size_) return;
  int length = static_cast<int>(message.size());
  MPI_Bcast(&kind, 1, MPI_INT, failing, comm());
  MPI_Bcast(&length, 1, MPI_INT, failing, comm());
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, failing, comm());
  if (kind == input_error) throw InputError(message);
  if (kind == run_error) throw RunError(message);
  if (kind == out_of_memory) throw std::bad_alloc();
  throw std::runtime_error(message);
}

std::uint64_t Ranks::sum(std::uint64_t value) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UINT64_T, MPI_SUM, comm());
  return value;
}

std::uint64_t Ranks::sum_below(std::uint64_t value) const {
  std::uint64_t below = 0;
  if (size_ > 1) MPI_Exscan(&value, &below, 1, MPI_UINT64_T, MPI_SUM, comm());
  return rank_ == 0 ? 0 : below;  // MPI_Exscan leaves rank 0's result undefined
}

std::uint64_t Ranks::min(std::uint64_t value) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UINT64_T, MPI_MIN, comm());
  return value;
}

std::uint64_t Ranks::from_root(std::uint64_t value) const {
  if (size_ > 1) MPI_Bcast(&value, 1, MPI_UINT64_T, 0, comm());
  return value;
}

void Ranks::barrier() const {
  if (size_ > 1) MPI_Barrier(comm());
}

double Ranks::min(double value) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MIN, comm());
  return value;
}

double Ranks::max(double value) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm());
  return value;
}

void Ranks::sum_each(std::span<std::uint64_t> values) const {
  if (size_ > 1 && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_UINT64_T,
                  MPI_SUM, comm());
}

void Ranks::sum_each(std::span<double> values) const {
  if (size_ > 1 && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                  MPI_SUM, comm());
}

void Ranks::max_each(std::span<double> values) const {
  if (size_ > 1 && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE,
                  MPI_MAX, comm());
}

void Ranks::ordered_sum_each(std::span<double> values) const {
  if (size_ == 1 || values.empty()) return;
  const std::size_t n = values.size();
  const std::vector<double> parts = all_gather(std::span<const double>(values));
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0.0;
    for (std::size_t r = 0; r < static_cast<std::size_t>(size_); ++r) s += parts[r * n + k];
    values[k] = s;
  }
}

void Ranks::broadcast(std::span<double> values) const {
  if (size_ > 1 && !values.empty())
    MPI_Bcast(values.data(), static_cast<int>(values.size()), MPI_DOUBLE, 0, comm());
}

void Ranks::sum_to(std::span<const double> send, std::span<double> recv, int to) const {
  if (size_ == 1) {
    std::copy(send.begin(), send.end(), recv.begin());
    return;
  }
  MPI_Reduce(send.data(), rank_ == to ? recv.data() : nullptr, static_cast<int>(send.size()),
             MPI_DOUBLE, MPI_SUM, to, comm());
}

std::vector<std::byte> Ranks::all_gather_bytes(std::span<const std::byte> mine,
                                               std::vector<int>* counts) const {
  const int bytes = static_cast<int>(mine.size());
  if (size_ == 1) {
    if (counts) counts->assign(1, bytes);
    return {mine.begin(), mine.end()};
  }
  std::vector<int> sizes(static_cast<std::size_t>(size_)), displs(sizes.size(), 0);
  MPI_Allgather(&bytes, 1, MPI_INT, sizes.data(), 1, MPI_INT, comm());
  std::exclusive_scan(sizes.begin(), sizes.end(), displs.begin(), 0);
  std::vector<std::byte> all(static_cast<std::size_t>(displs.back() + sizes.back()));
  MPI_Allgatherv(mine.data(), bytes, MPI_BYTE, all.data(), sizes.data(), displs.data(), MPI_BYTE,
                 comm());
  if (counts) *counts = std::move(sizes);
  return all;
}

std::vector<std::byte> Ranks::all_to_all_bytes(std::span<const std::byte> out, std::size_t unit,
                                               std::span<const int> send_counts,
                                               std::span<const int> recv_counts) const {
  if (size_ == 1) return {out.begin(), out.end()};
  std::vector<int> send_displs(send_counts.size(), 0), recv_displs(recv_counts.size(), 0);
  std::exclusive_scan(send_counts.begin(), send_counts.end(), send_displs.begin(), 0);
  std::exclusive_scan(recv_counts.begin(), recv_counts.end(), recv_displs.begin(), 0);
  std::vector<std::byte> in(static_cast<std::size_t>(recv_displs.back() + recv_counts.back()) *
                            unit);
  MPI_Datatype record;
  MPI_Type_contiguous(static_cast<int>(unit), MPI_BYTE, &record);
  MPI_Type_commit(&record);
  MPI_Alltoallv(out.data(), send_counts.data(), send_displs.data(), record, in.data(),
                recv_counts.data(), recv_displs.data(), record, comm());
  MPI_Type_free(&record);
  return in;
}

std::optional<Ranks> Ranks::subgroup(bool member) const {
  if (!comm_) return member ? std::optional<Ranks>(*this) : std::nullopt;
  MPI_Comm part = MPI_COMM_NULL;
  MPI_Comm_split(comm(), member ? 0 : MPI_UNDEFINED, rank_, &part);
  if (!member) return std::nullopt;
  Ranks group(part);
  group.comm_ = std::shared_ptr<MPI_Comm>(new MPI_Comm(part), free_communicator);
  return group;
}

}  // namespace psph
