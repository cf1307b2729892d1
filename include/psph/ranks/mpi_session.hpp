#pragma once
// MPI for the lifetime of a program (psph's main and the MPI test programs): chooses the MPI-IO
// components (mpi_io_components.hpp), then MPI_Init; MPI_Finalize at the end of the scope.
#include <mpi.h>

namespace psph {

class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  MPI_Comm world() const { return MPI_COMM_WORLD; }
  int world_rank() const { return rank_; }

 private:
  int rank_ = 0;
};

}  // namespace psph
