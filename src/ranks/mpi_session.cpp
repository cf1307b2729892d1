#include "psph/ranks/mpi_session.hpp"

#include <array>
#include <cstdlib>

#include "psph/ranks/mpi_io_components.hpp"

namespace psph {

namespace {

bool mpi_running() {
  int initialized = 0, finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized && !finalized;
}

}  // namespace

bool launched_as_mpi_rank() {
  constexpr std::array<const char*, 7> variables{
      "OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "PMI_FD",
      "MV2_COMM_WORLD_SIZE", "MPI_LOCALNRANKS"};
  for (const char* v : variables)
    if (std::getenv(v) != nullptr) return true;
  return false;
}

MpiSession::MpiSession(int& argc, char**& argv, Start start) {
  if (start == Start::when_launched && !launched_as_mpi_rank()) return;
  choose_mpi_io_components();
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  started_ = true;
}

MpiSession::~MpiSession() {
  if (mpi_running()) MPI_Finalize();
}

MPI_Comm self_communicator() {
  if (!mpi_running()) {
    choose_mpi_io_components();
    MPI_Init(nullptr, nullptr);
  }
  return MPI_COMM_SELF;
}

}  // namespace psph
