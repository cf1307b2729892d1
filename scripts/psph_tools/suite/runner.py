"""Run psph for one RunSpec: write the IC and parameter file into the run directory, start psph
under mpirun on all cores (psph_tools.mpirun: the flags of scripts/lib.sh psph_mpirun), follow
its step lines with a progress bar, and keep stdout and stderr in psph.log / psph.err.

Resuming (run(..., resume=True)): a run directory holding FINISHED (written when psph exits 0)
is not rerun; one without it but with a restart set (out/restart or out/restart.old, written
every CpuTimeBetRestartFile seconds, RestartEveryNSteps steps and on SIGTERM) is continued with
psph -r, its logs appended to and its wall time the sum of its legs; any other starts from its
IC. psph -r itself refuses a set whose physics parameters differ from the spec's
(docs/reliability.md)."""

import os
import re
import subprocess
import time
from pathlib import Path

from psph_tools.mpirun import mpirun_command
from psph_tools.param_file import write_param_file
from psph_tools.suite.problem import RunResult
from psph_tools.suite.progress import ProgressBar, parse_step

FINISHED = "FINISHED"  # in a run directory: psph finished there (an empty marker)
LEGS_WALL = "wall_seconds"  # in a run directory: wall seconds of all its legs so far
SUMMARY = re.compile(r"run summary: steps (\d+), particle updates (\d+), wall ([0-9.eE+-]+) s")


def prepare(spec, directory, write_ic=True):
    """Write run.param of spec and (write_ic) its IC into directory; returns the parameter file."""
    directory.mkdir(parents=True, exist_ok=True)
    ic = directory / "ic.hdf5"
    if write_ic:
        spec.write_ic(ic)
    params = {"InitCondFile": str(ic), "OutputDir": str(directory / "out"), **spec.params}
    param_file = directory / "run.param"
    write_param_file(param_file, params)
    return param_file


def run_state(directory):
    """"finished", "restartable" (a restart set and no FINISHED) or "new" (module docstring)."""
    directory = Path(directory)
    if (directory / FINISHED).is_file():
        return "finished"
    if any((directory / "out" / name).is_dir() for name in ("restart", "restart.old")):
        return "restartable"
    return "new"


def run(spec, directory, psph, ranks, label, stream=None, resume=False):
    """Run spec in directory with the psph binary on ranks MPI ranks; returns a RunResult. With
    resume, a finished run is taken as it is and a restartable one continued (module docstring).
    A relative directory is taken from the current one (psph runs inside it)."""
    directory = Path(directory).resolve()
    state = run_state(directory) if resume else "new"
    legs = directory / LEGS_WALL
    earlier = float(legs.read_text()) if state != "new" and legs.is_file() else 0.0
    if state == "finished":
        return RunResult(spec, directory, directory / "out", True, earlier)
    (directory / FINISHED).unlink(missing_ok=True)
    restart = state == "restartable"
    param_file = prepare(spec, directory, write_ic=not restart)
    command = [str(psph), *(["-r"] if restart else []), str(param_file)]
    start = time.monotonic()
    status = _follow(command, directory, ranks, "a" if restart else "w",
                     ProgressBar(label, spec.time_begin, spec.time_max, stream,
                                 resumed=restart))
    wall = earlier + time.monotonic() - start
    legs.write_text(f"{wall:.3f}\n")
    ok = status == 0
    if ok:
        (directory / FINISHED).touch()
    error = "" if ok else _error_text(directory / "psph.err", status)
    return RunResult(spec, directory, directory / "out", ok, wall, error)


def _follow(command, directory, ranks, mode, bar):
    """Run command under mpirun in directory, stdout to psph.log (through the progress bar) and
    stderr to psph.err, both opened with mode; returns the exit status. The cores not given a
    rank (a problem limited to fewer ranks: RunSpec.max_ranks) go to OpenMP threads."""
    threads = max(1, (os.cpu_count() or 1) // max(ranks, 1))
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMPI_MCA_rmaps_base_oversubscribe="1")
    log_path, err_path = directory / "psph.log", directory / "psph.err"
    with open(log_path, mode, buffering=1) as log, open(err_path, mode) as err:  # log: per line
        proc = subprocess.Popen(mpirun_command(ranks, command), cwd=directory,
                                stdout=subprocess.PIPE, stderr=err, text=True, env=env)
        for line in proc.stdout:
            log.write(line)
            step = parse_step(line)
            if step:
                bar.update(*step)
        status = proc.wait()
    bar.finish(status == 0)
    return status


def _error_text(path, status):
    """The first psph error line of the run's stderr, or the exit status."""
    for line in Path(path).read_text(errors="replace").splitlines():
        if line.startswith("psph:"):
            return line
    return f"psph exited with status {status}"


def run_summary(log_path):
    """(steps, particle updates, psph's own wall seconds) of the whole run from psph.log: the sum
    over its legs' run summary lines (a resumed run appends one per leg, each counting its own
    steps). A leg ended by SIGKILL prints none: its steps are missing here (its time is in the
    suite's wall_seconds, which every leg adds to)."""
    legs = list(SUMMARY.finditer(log_path.read_text(errors="replace")))
    if not legs:
        return None, None, None
    return (sum(int(m.group(1)) for m in legs), sum(int(m.group(2)) for m in legs),
            sum(float(m.group(3)) for m in legs))
