#include "psph/ranks/mpi_session.hpp"

#include "psph/ranks/mpi_io_components.hpp"

namespace psph {

MpiSession::MpiSession(int& argc, char**& argv) {
  choose_mpi_io_components();
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

}  // namespace psph
