// choose_mpi_io_components (ranks/mpi_io_components.hpp): psph asks for ROMIO unless the user chose
// Open MPI's io or sharedfp components, whose choice is left as it is.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "psph/ranks/mpi_io_components.hpp"

namespace psph {
namespace {

std::optional<std::string> read(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

void assign(const char* name, const std::optional<std::string>& value) {
  if (value) setenv(name, value->c_str(), 1);
  else unsetenv(name);
}

// Sets the two variables for one test and puts back what the process had.
class McaEnvironment : public ::testing::Test {
 protected:
  void SetUp() override {
    io_ = read(mpi_io_component_variable), sharedfp_ = read(shared_file_pointer_variable);
    unsetenv(mpi_io_component_variable), unsetenv(shared_file_pointer_variable);
  }
  void TearDown() override {
    assign(mpi_io_component_variable, io_), assign(shared_file_pointer_variable, sharedfp_);
  }

 private:
  std::optional<std::string> io_, sharedfp_;
};

TEST_F(McaEnvironment, WithoutAUserChoiceEveryIoComponentButOmpio) {
  choose_mpi_io_components();
  EXPECT_EQ(read(mpi_io_component_variable), "^ompio");
  EXPECT_EQ(read(shared_file_pointer_variable), std::nullopt);
}

TEST_F(McaEnvironment, TheUsersIoComponentWins) {
  setenv(mpi_io_component_variable, "ompio", 1);
  choose_mpi_io_components();
  EXPECT_EQ(read(mpi_io_component_variable), "ompio");
}

TEST_F(McaEnvironment, AUserWhoChoseASharedFilePointerComponentKeepsOmpio) {
  setenv(shared_file_pointer_variable, "sm", 1);
  choose_mpi_io_components();
  EXPECT_EQ(read(mpi_io_component_variable), std::nullopt);
  EXPECT_EQ(read(shared_file_pointer_variable), "sm");
}

}  // namespace
}  // namespace psph
