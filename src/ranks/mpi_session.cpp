#include "psph/ranks/mpi_session.hpp"

#include <algorithm>
#include <cstdlib>

#include "psph/ranks/mpi_io_components.hpp"

namespace psph {

namespace {

// MPI_Init after the choice of the MPI-IO components (mpi_io_components.hpp).
void start_mpi(int* argc, char*** argv) {
  choose_mpi_io_components();
  MPI_Init(argc, argv);
}

bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

}  // namespace

bool launched_as_mpi_rank() {
  return std::any_of(launcher_variables.begin(), launcher_variables.end(),
                     [](const char* v) { return std::getenv(v) != nullptr; });
}

MpiSession::MpiSession(int& argc, char**& argv, Start start) {
  if (start == Start::when_launched && !launched_as_mpi_rank()) return;
  start_mpi(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  started_ = true;
}

MpiSession::~MpiSession() {
  if (mpi_running()) MPI_Finalize();
}

MPI_Comm self_communicator() {
  if (!mpi_running()) start_mpi(nullptr, nullptr);
  return MPI_COMM_SELF;
}

}  // namespace psph
