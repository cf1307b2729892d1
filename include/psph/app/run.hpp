#pragma once
#include <mpi.h>

#include <string>

namespace psph {

// Runs the parameter file on the ranks of comm: validates parameters and ICs (InputError
// before anything is written), then evolves and writes snapshots (RunError if the run fails).
void run_parameter_file(const std::string& param_file, MPI_Comm comm);

}  // namespace psph
