// A process that no process manager launched runs without MPI (ranks/mpi_session.hpp): it is
// told apart by the launchers' environment variables, and its Ranks make no MPI call.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "psph/ranks/mpi_session.hpp"
#include "psph/ranks/ranks.hpp"

namespace psph {
namespace {

// Unsets every launcher variable for one test and puts back what the process had.
class LauncherEnvironment : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* name : launcher_variables) {
      const char* value = std::getenv(name);
      saved_.push_back(value ? std::optional<std::string>(value) : std::nullopt);
      unsetenv(name);
    }
  }
  void TearDown() override {
    for (std::size_t k = 0; k < launcher_variables.size(); ++k) {
      if (saved_[k]) setenv(launcher_variables[k], saved_[k]->c_str(), 1);
      else unsetenv(launcher_variables[k]);
    }
  }

 private:
  std::vector<std::optional<std::string>> saved_;
};

TEST_F(LauncherEnvironment, NoVariableMeansNoLauncher) { EXPECT_FALSE(launched_as_mpi_rank()); }

TEST_F(LauncherEnvironment, AnyOneVariableMeansALauncher) {
  for (const char* name : launcher_variables) {
    setenv(name, "0", 1);
    EXPECT_TRUE(launched_as_mpi_rank()) << name;
    unsetenv(name);
  }
}

TEST(RanksWithoutMpi, TheNullCommunicatorIsOneProcessThatMakesNoMpiCall) {
  const Ranks ranks(MPI_COMM_NULL);
  EXPECT_EQ(ranks.size(), 1);
  EXPECT_EQ(ranks.rank(), 0);
  EXPECT_EQ(ranks.comm(), MPI_COMM_NULL);
  EXPECT_EQ(ranks.sum(std::uint64_t{7}), 7u);
  EXPECT_EQ(ranks.max(2.5), 2.5);
  std::vector<double> values{1.0, 2.0};
  ranks.ordered_sum_each(values);
  EXPECT_EQ(values, (std::vector<double>{1.0, 2.0}));
  int initialized = 1;
  MPI_Initialized(&initialized);  // allowed before MPI_Init
  EXPECT_EQ(initialized, 0);
}

}  // namespace
}  // namespace psph
