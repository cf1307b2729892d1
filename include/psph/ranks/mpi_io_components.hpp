#pragma once
// Which Open MPI components carry psph's MPI-IO (docs/reliability.md, "MPI-IO components").
// Open MPI's own MPI-IO (OMPIO) opens a shared-file-pointer component with every file, and its
// default one guards each file with a POSIX named semaphore called after the file's basename
// alone: one name for the whole machine. A run killed inside an open leaves it locked, and every
// later run that opens a file of that basename then waits forever. psph uses no shared file
// pointers, so it asks for ROMIO, which opens nothing beside the file itself.

namespace psph {

// The environment variables that choose the components; a user who sets either (directly or
// through `mpirun --mca`, which sets them for the ranks) makes the choice, and psph keeps out.
inline constexpr const char* mpi_io_component_variable = "OMPI_MCA_io";
inline constexpr const char* shared_file_pointer_variable = "OMPI_MCA_sharedfp";

// Before MPI_Init: unless the user chose io or sharedfp components, set OMPI_MCA_io to "^ompio"
// (every io component but OMPIO: ROMIO under Open MPI 4 and 5). Other MPI libraries ignore it.
void choose_mpi_io_components();

}  // namespace psph
