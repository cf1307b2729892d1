#pragma once
// psph's OpenMP threads wait passively (sleep) between parallel regions unless the user chose
// otherwise. GNU libgomp's default lets an idle thread spin for a while at every barrier and
// between regions; in a step with serial parts (MPI exchanges, I/O, bookkeeping), or on a machine
// whose cores are shared, that spinning burns CPU time the run does not use (docs/performance.md,
// "Idle threads"). libgomp reads OMP_WAIT_POLICY once, when it is loaded, before main(), so the
// only way to choose it from inside the program is to set it and start the program again.

namespace psph {

// If OMP_WAIT_POLICY is unset: sets it to "passive" and re-executes this program with the same
// arguments (the process keeps its PID, so mpirun and batch systems see no difference). Returns
// (doing nothing) if the variable is set, whatever its value, or if the program cannot be
// re-executed. Call first in main(), before MPI or any OpenMP construct.
void choose_openmp_wait_policy(char** argv);

}  // namespace psph
