"""The mpirun command line of psph's scripts and tests, the Python twin of scripts/lib.sh
psph_mpirun: --allow-run-as-root as root, --oversubscribe when more ranks than cores are asked
for, and --bind-to none. Open MPI binds the ranks of every job to cores counted from core 0, so
two single-rank jobs started side by side (ctest -j2, two suite runs) would share core 0 while
the other cores idle (seen on this 2-core machine: three 1-rank psph runs, all bound to core 0,
at 33% of a core each). And the ranks yield the core while they wait for a message
(mpi_yield_when_idle): Open MPI's ranks otherwise spin, so that with jobs side by side on few
cores a rank burns the time slice its partner needs to send (measured: two 2-rank jobs of
test_mpi_io_locks.py at load average 11 on 2 cores, 231 s spinning, 54 s yielding). A cluster
job script that wants binding or spinning passes its own mpirun flags."""

import os


def mpirun_flags(ranks):
    """The flags for ranks processes on this machine (module docstring)."""
    flags = ["--allow-run-as-root"] if os.geteuid() == 0 else []
    if ranks > (os.cpu_count() or 1):
        flags.append("--oversubscribe")
    return [*flags, "--bind-to", "none", "--mca", "mpi_yield_when_idle", "1"]


def mpirun_command(ranks, command, direct_single_rank=False):
    """command under mpirun on ranks processes; with direct_single_rank, one rank runs command
    itself (psph then runs without MPI)."""
    if direct_single_rank and ranks == 1:
        return list(command)
    return ["mpirun", *mpirun_flags(ranks), "-np", str(ranks), *command]
