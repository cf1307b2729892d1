#pragma once
// MPI for the lifetime of a program (psph's main and the MPI test programs): chooses the MPI-IO
// components (mpi_io_components.hpp), then MPI_Init; MPI_Finalize at the end of the scope.
//
// psph's main starts MPI only when a process manager (mpirun, srun, Hydra) launched it. A single
// process started without one makes no MPI call (its Ranks are the MPI-free single process), which
// saves Open MPI's start-up and the ~10 MB of resident memory MPI_Init costs
// (docs/performance.md, "Memory"); the parts that need a communicator all the same (the FFTs of
// the PM mesh and of the power spectra, Ranks::communicator()) start MPI then, through
// self_communicator().
#include <mpi.h>

#include <array>

namespace psph {

class MpiSession {
 public:
  enum class Start { always, when_launched };

  MpiSession(int& argc, char**& argv, Start start = Start::always);
  ~MpiSession();  // MPI_Finalize, if MPI was started (here or by self_communicator())
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // MPI_COMM_WORLD, or MPI_COMM_NULL where MPI was not started (Ranks(MPI_COMM_NULL) is then the
  // single process without MPI).
  MPI_Comm world() const { return started_ ? MPI_COMM_WORLD : MPI_COMM_NULL; }
  int world_rank() const { return rank_; }

 private:
  bool started_ = false;
  int rank_ = 0;
};

// The environment variables a process manager sets for its ranks: Open MPI, PMIx, PMI-1/2 of
// MPICH's Hydra and Slurm, MVAPICH2, MPICH.
inline constexpr std::array<const char*, 7> launcher_variables{
    "OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE", "PMI_FD",
    "MV2_COMM_WORLD_SIZE", "MPI_LOCALNRANKS"};

// Whether a process manager launched this process as an MPI rank: one of launcher_variables set.
bool launched_as_mpi_rank();

// MPI_COMM_SELF, after starting MPI (as MpiSession would) if this process has not: for a part that
// needs a communicator in a run without MPI. The MpiSession of main() finalises it.
MPI_Comm self_communicator();

}  // namespace psph
