#include "psph/io/io_ranks.hpp"

#include <new>
#include <stdexcept>
#include <string>

#include "psph/core/error.hpp"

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

IoRanks::IoRanks(MPI_Comm comm) : comm_(std::make_shared<MPI_Comm>(comm)) {
  MPI_Comm_rank(comm, &rank_);
  MPI_Comm_size(comm, &size_);
}

void IoRanks::all_or_none(const std::function<void()>& step) const {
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

std::uint64_t IoRanks::sum(std::uint64_t value) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UINT64_T, MPI_SUM, comm());
  return value;
}

std::uint64_t IoRanks::sum_below(std::uint64_t value) const {
  std::uint64_t below = 0;
  if (size_ > 1) MPI_Exscan(&value, &below, 1, MPI_UINT64_T, MPI_SUM, comm());
  return rank_ == 0 ? 0 : below;  // MPI_Exscan leaves rank 0's result undefined
}

std::uint64_t IoRanks::min(std::uint64_t value) const {
  if (size_ > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_UINT64_T, MPI_MIN, comm());
  return value;
}

std::uint64_t IoRanks::from_root(std::uint64_t value) const {
  if (size_ > 1) MPI_Bcast(&value, 1, MPI_UINT64_T, 0, comm());
  return value;
}

void IoRanks::barrier() const {
  if (size_ > 1) MPI_Barrier(comm());
}

std::optional<IoRanks> IoRanks::subgroup(bool member) const {
  if (!comm_) return member ? std::optional<IoRanks>(*this) : std::nullopt;
  MPI_Comm part = MPI_COMM_NULL;
  MPI_Comm_split(comm(), member ? 0 : MPI_UNDEFINED, rank_, &part);
  if (!member) return std::nullopt;
  IoRanks group(part);
  group.comm_ = std::shared_ptr<MPI_Comm>(new MPI_Comm(part), free_communicator);
  return group;
}

}  // namespace psph
