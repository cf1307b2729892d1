"""The interface between the suite driver and one test problem.

A Problem names its runs (RunSpec: an IC writer, psph parameters and a label) for a size and a
set of formulations, then analyses the finished runs (RunResult) into metrics and figures.
"""

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

SIZES = ("ci", "small", "paper")
RESTART_SECONDS = 900  # wall seconds between restart sets of the runs beyond ci


def restart_params(size):
    """The parameters that make a run beyond ci write a restart set every RESTART_SECONDS, so
    that `scripts/suite --resume` loses at most that much of an interrupted run."""
    return {} if size == "ci" else {"CpuTimeBetRestartFile": RESTART_SECONDS}


@dataclass
class RunSpec:
    """One psph run of a test: label (unique in the test, used as directory name), a function
    that writes the IC file to a path, and the parameters (InitCondFile and OutputDir are set
    by the runner)."""

    label: str
    write_ic: Callable[[Path], None]
    params: dict
    context: dict = field(default_factory=dict)  # whatever analyse() needs about the setup
    max_ranks: int | None = None  # at most this many MPI ranks (None: as many as asked for)

    @property
    def formulation(self):
        return self.params.get("SphFormulation", "pressure-entropy")

    @property
    def time_begin(self):
        return float(self.params.get("TimeBegin", 0.0))

    @property
    def time_max(self):
        return float(self.params["TimeMax"])


@dataclass
class RunResult:
    """A finished run: its spec, run directory, psph output directory, success and wall time."""

    spec: RunSpec
    directory: Path
    output: Path
    ok: bool
    wall_seconds: float
    error: str = ""

    def snapshots(self):
        """The run's snapshot files in time order."""
        return sorted(self.output.glob("*_[0-9][0-9][0-9].hdf5"))


class Problem:
    """Base of the suite's problems: name, title, default formulations, runs() and analyse()."""

    name = ""
    title = ""
    default_formulations = ("pressure-entropy", "density-entropy")

    def runs(self, size, formulations):
        """The RunSpecs of this test at size ("ci", "small", "paper") for the formulations."""
        raise NotImplementedError

    def analyse(self, results, out_dir):
        """Write figures into out_dir; return (metrics dict, list of figure file names)."""
        raise NotImplementedError
