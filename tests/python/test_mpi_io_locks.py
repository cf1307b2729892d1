"""Runs side by side never wait on each other's MPI-IO locks (docs/reliability.md, "MPI-IO
components").

Open MPI's OMPIO guards every file it opens with a machine-wide POSIX semaphore named after the
file's basename (/dev/shm/sem.OMPIO_<basename>); one left locked by a killed run used to block
every later psph run writing a file of that name, forever. psph now selects ROMIO for MPI-IO
before MPI_Init (unless the user chose the components) and writes each snapshot under a
temporary name carrying its root rank's process ID. These tests lock the semaphores of every name
psph uses, run several psph jobs at once, and check that a run stuck inside a write all the same
(the OMPIO semaphore forced back on by the user's environment) ends on a second SIGTERM.

A glibc sem_t is 32 bytes whose first word is the count: 32 zero bytes are a locked semaphore.
Each test removes only the semaphore files it created.
"""
import os
import signal
import subprocess
import time
from contextlib import contextmanager
from pathlib import Path

import pytest
from conftest import psph_binary
from psph_tools.mpirun import mpirun_command
from test_psph_run import perturbed_bcc_ic

SHM = Path("/dev/shm")
# 3456 particles, fixed steps of 5e-4 and a snapshot after each: 10 steps, 11 snapshots, about
# half a second of wall time per run on one core (several times that when the machine is shared).
# Every snapshot opens a file of a new name, so each is one more chance for a locked semaphore
# to block; with 11 a run, the 5 trials of jobs side by side still open 110-220 files (at 20
# steps this file's two slowest cases took 77 s of the 920 s of all pytest cases, adding only
# more of the same opens).
STEPS = 10
PARAMS = dict(TimeMax=STEPS * 5e-4, TimeBetSnapshot=5e-4, MaxSizeTimestep=5e-4,
              IndividualTimesteps=0, UnitLength_in_cm=1, UnitMass_in_g=1,
              UnitVelocity_in_cm_per_s=1)
# A run takes seconds on a quiet machine; several minutes were measured with a CI run and
# four builds beside it (load average 18 on 2 cores). Five minutes each still fails a hang, which
# never ends, within minutes.
RUN_TIMEOUT_S = 300
# The bound for the second SIGTERM to end a run stuck in a write.
FORCED_STOP_S = 5
EXIT_FORCED_STOP = 5  # restart_signals.hpp

pytestmark = pytest.mark.skipif(not SHM.is_dir(), reason="no /dev/shm: POSIX semaphores live there")


def legacy_names(ranks):
    """The basenames psph opened before: snapshot_NNN.hdf5.tmp, and the restart files."""
    return [f"snapshot_{k:03d}.hdf5.tmp" for k in range(STEPS + 1)] + \
           [f"restart.{r}" for r in range(ranks)]


def own_names(pid):
    """The temporary snapshot names of a run whose root rank has process ID pid."""
    return [f"snapshot_{k:03d}.hdf5.{pid}.tmp" for k in range(STEPS + 1)]


@contextmanager
def locked_semaphores():
    """lock(names) creates a locked OMPIO semaphore for each basename; all removed on exit."""
    made = []

    def lock(names):
        for name in names:
            path = SHM / f"sem.OMPIO_{name}"
            if not path.exists():
                path.write_bytes(bytes(32))
                made.append(path)

    try:
        yield lock
    finally:
        for path in made:
            path.unlink(missing_ok=True)


def prepare(workdir, ic):
    """A run directory with relative paths, so that every run's snapshots (which echo the
    parameters) are comparable byte for byte."""
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "ic.hdf5").write_bytes(ic.read_bytes())
    lines = ["InitCondFile ic.hdf5", "OutputDir out"] + [f"{k} {v}" for k, v in PARAMS.items()]
    (workdir / "run.param").write_text("\n".join(lines) + "\n")
    return workdir


def start(workdir, ranks, env=None, direct_single_rank=True):
    """ranks psph processes under mpirun; one rank runs psph itself unless direct_single_rank is
    False (psph started without mpirun makes no MPI call, so it opens no MPI-IO file)."""
    command = mpirun_command(ranks, [str(psph_binary()), "run.param"],
                             direct_single_rank=direct_single_rank)
    return subprocess.Popen(command, cwd=workdir, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True, env=dict(env or os.environ, OMP_NUM_THREADS="1"))


def finish(proc, context):
    """Wait for a run; a hang fails here instead of stalling the suite."""
    try:
        _, err = proc.communicate(timeout=RUN_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        pytest.fail(f"{context}: psph still running after {RUN_TIMEOUT_S} s (a hang)")
    assert proc.returncode == 0, f"{context}: psph failed ({proc.returncode}):\n{err}"


def rank_pids(proc, ranks):
    """The process IDs of a job's psph ranks: proc itself, or the psph children of mpirun."""
    if proc.args[0] != "mpirun":
        return [proc.pid]
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        children = Path(f"/proc/{proc.pid}/task/{proc.pid}/children").read_text().split()
        psph = [int(c) for c in children if b"psph" in Path(f"/proc/{c}/cmdline").read_bytes()]
        if len(psph) == ranks:
            return psph
        time.sleep(0.001)
    return []


def snapshots(out):
    return {p.name: p.read_bytes() for p in sorted(out.glob("snapshot_*.hdf5"))}


@pytest.fixture(scope="module")
def small_ic(tmp_path_factory):
    path = tmp_path_factory.mktemp("ic") / "ic.hdf5"
    perturbed_bcc_ic(path)
    return path


@pytest.mark.parametrize("ranks", [1, 2])
def test_locked_semaphores_of_every_name_do_not_stop_a_run(tmp_path, small_ic, ranks):
    """Locked semaphores for the old temporary names, the restart files and (as soon as the ranks
    exist) the run's own temporary names: the run finishes, and its snapshots are byte-identical
    to those of a run without them."""
    reference = prepare(tmp_path / "reference", small_ic)
    finish(start(reference, ranks), "reference run")
    expected = snapshots(reference / "out")
    assert len(expected) == STEPS + 1

    locked = prepare(tmp_path / "locked", small_ic)
    with locked_semaphores() as lock:
        lock(legacy_names(ranks))
        proc = start(locked, ranks)
        for pid in rank_pids(proc, ranks):
            lock(own_names(pid))
        finish(proc, f"run on {ranks} rank(s) with locked semaphores")
    assert snapshots(locked / "out") == expected
    assert not list((locked / "out").glob("*.tmp"))


@pytest.mark.parametrize("ranks,jobs", [(1, 4), (2, 2)])
def test_jobs_side_by_side_writing_the_same_names_all_finish(tmp_path, small_ic, ranks, jobs):
    """jobs runs at once in different directories, each writing snapshot_000 ... snapshot_010
    (a snapshot every step), five times over: every run finishes with all its snapshots."""
    for trial in range(5):
        dirs = [prepare(tmp_path / f"trial{trial}" / f"job{j}", small_ic) for j in range(jobs)]
        procs = [start(d, ranks) for d in dirs]
        for j, proc in enumerate(procs):
            finish(proc, f"trial {trial}, job {j} of {jobs} ({ranks} rank(s) each)")
        for d in dirs:
            assert len(snapshots(d / "out")) == STEPS + 1


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_second_signal_ends_a_run_stuck_in_a_write(tmp_path, small_ic, sig):
    """The user's environment forces OMPIO and its semaphore component back on, and the first
    snapshot's semaphore is locked: psph (one rank under mpirun, so that it writes through MPI-IO)
    blocks inside the write. The first signal to the rank only asks for a restart set at the next
    step boundary (which never comes); the second ends the run within FORCED_STOP_S with exit
    status 5 and one line naming the signal."""
    workdir = prepare(tmp_path / "stuck", small_ic)
    env = dict(os.environ, OMPI_MCA_io="ompio", OMPI_MCA_sharedfp="sm")
    with locked_semaphores() as lock:
        proc = start(workdir, 1, env, direct_single_rank=False)
        (rank,) = rank_pids(proc, 1)
        lock(own_names(rank)[:1])
        temporary = workdir / "out" / own_names(rank)[0]
        deadline = time.monotonic() + RUN_TIMEOUT_S
        while not temporary.exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        time.sleep(1.0)  # well inside the open by now: it waits on the semaphore
        try:
            assert proc.poll() is None, f"psph did not block in the write:\n{proc.communicate()[1]}"
            os.kill(rank, sig)
            time.sleep(1.0)
            assert proc.poll() is None, "the first signal ended the run at once"
            os.kill(rank, sig)
            sent = time.monotonic()
            _, err = proc.communicate(timeout=FORCED_STOP_S)
            assert time.monotonic() - sent < FORCED_STOP_S
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.communicate()
    assert proc.returncode == EXIT_FORCED_STOP
    assert f"psph: second {signal.Signals(sig).name}: ended at once" in err
    assert not list((workdir / "out").glob("snapshot_*.hdf5")), "no snapshot under a final name"
