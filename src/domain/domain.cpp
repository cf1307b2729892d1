#include "psph/domain/domain.hpp"

#include <algorithm>
#include <stdexcept>

#include "psph/core/error.hpp"

namespace psph {

Domain::Domain(MPI_Comm comm) : comm_(comm) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
}

Domain::Range Domain::owned_range(std::size_t n) const {
  auto bound = [&](int r) { return static_cast<std::uint32_t>(n * r / size_); };
  return {bound(rank_), bound(rank_ + 1)};
}

std::vector<std::uint32_t> Domain::owned_subset(std::span<const std::uint32_t> active,
                                                std::size_t n) const {
  const Range r = owned_range(n);
  auto first = std::lower_bound(active.begin(), active.end(), r.begin);
  auto last = std::lower_bound(first, active.end(), r.end);
  return {first, last};
}

void Domain::share(std::size_t n, std::initializer_list<std::vector<double>*> fields) const {
  if (size_ == 1) return;
  std::vector<int> counts(size_), displs(size_);
  for (int r = 0; r < size_; ++r) {
    displs[r] = static_cast<int>(n * r / size_);
    counts[r] = static_cast<int>(n * (r + 1) / size_) - displs[r];
  }
  for (auto* field : fields)
    MPI_Allgatherv(MPI_IN_PLACE, 0, MPI_DATATYPE_NULL, field->data(), counts.data(),
                   displs.data(), MPI_DOUBLE, comm_);
}

double Domain::min(double value) const {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return value;
}
double Domain::max(double value) const {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return value;
}
long long Domain::sum(long long value) const {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  return value;
}

namespace {
enum ErrorKind : int { no_error = 0, input_error = 1, run_error = 2, other_error = 3 };
}

void Domain::collectively(const std::function<void()>& phase) const {
  if (size_ == 1) return phase();
  int kind = no_error;
  std::string message;
  try {
    phase();
  } catch (const InputError& e) {
    kind = input_error, message = e.what();
  } catch (const RunError& e) {
    kind = run_error, message = e.what();
  } catch (const std::exception& e) {
    kind = other_error, message = e.what();
  }
  // Lowest failing rank, its error kind and its message, agreed by every rank.
  int failing = kind != no_error ? rank_ : size_;
  MPI_Allreduce(MPI_IN_PLACE, &failing, 1, MPI_INT, MPI_MIN, comm_);
  if (failing == size_) return;
  int length = static_cast<int>(message.size());
  MPI_Bcast(&kind, 1, MPI_INT, failing, comm_);
  MPI_Bcast(&length, 1, MPI_INT, failing, comm_);
  message.resize(length);
  MPI_Bcast(message.data(), length, MPI_CHAR, failing, comm_);
  if (kind == input_error) throw InputError(message);
  if (kind == run_error) throw RunError(message);
  throw std::runtime_error(message);
}

}  // namespace psph
