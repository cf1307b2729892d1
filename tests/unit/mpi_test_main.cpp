// main() of the MPI unit tests (tests/unit/test_parallel_*.cpp, run by ctest under mpirun): every
// rank runs every test; rank 0 prints the usual GoogleTest report, the other ranks only their
// failed assertions, prefixed by the rank. A failure on any rank fails the mpirun.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdio>

#include "psph/ranks/mpi_session.hpp"

namespace {

class FailuresOnly : public ::testing::EmptyTestEventListener {
 public:
  explicit FailuresOnly(int rank) : rank_(rank) {}
  void OnTestPartResult(const ::testing::TestPartResult& result) override {
    if (!result.failed()) return;
    std::fprintf(stderr, "[rank %d] %s:%d: failure\n%s\n", rank_,
                 result.file_name() ? result.file_name() : "?", result.line_number(),
                 result.summary());
  }

 private:
  int rank_;
};

}  // namespace

int main(int argc, char** argv) {
  const psph::MpiSession mpi(argc, argv);  // as psph itself starts MPI
  ::testing::InitGoogleTest(&argc, argv);
  const int rank = mpi.world_rank();
  if (rank != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
    listeners.Append(new FailuresOnly(rank));
  }
  return RUN_ALL_TESTS();
}
