"""pytest setup: make psph_tools (scripts/) and the package ics (the repository root) importable."""

import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
for folder in (ROOT / "scripts", ROOT):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

from psph_tools.mpirun import mpirun_command  # noqa: E402


def _write_snapshot(path, time, box, pos, vel, mass, u, units=None, **datasets):
    """A psph-style snapshot: an IC file plus Time, /Units and extra PartType0 datasets."""
    from ics.gadget_hdf5 import write_ic

    write_ic(path, pos, vel, mass, u, box)
    with h5py.File(path, "a") as f:
        f["Header"].attrs["Time"] = np.float64(time)
        if units is not None:
            g = f.create_group("Units")
            for name, value in zip(("UnitLength_in_cm", "UnitMass_in_g", "UnitVelocity_in_cm_per_s"), units):
                g.attrs[name] = np.float64(value)
            g.attrs["UnitTime_in_s"] = np.float64(units[0] / units[2])
        for name, values in datasets.items():
            f["PartType0"].create_dataset(name, data=np.asarray(values, dtype=np.float64))
    return path


@pytest.fixture
def write_snapshot():
    """Factory fixture: write_snapshot(path, time, box, pos, vel, mass, u, units=None, **datasets)."""
    return _write_snapshot


def psph_binary():
    """The psph executable under test: $PSPH_BINARY, else build/psph."""
    import os

    path = Path(os.environ.get("PSPH_BINARY", ROOT / "build" / "psph")).resolve()
    if not path.exists():
        pytest.fail(f"psph binary {path} not found: run scripts/build (or set PSPH_BINARY)")
    return path


# The limit of one run_psph run. The longest, the global-step pressure-energy Sedov run of
# test_sedov_run.py (32^3 particles, ~2000 steps), takes about 5 minutes on a quiet core and was
# measured over 10 minutes with the machine shared (scripts/test beside a suite loop): a run
# still going after 20 minutes has hung.
RUN_TIMEOUT_S = 1200


def _run_psph(workdir, ic, ranks=1, threads=1, timeout=RUN_TIMEOUT_S, env=None,
              under_mpirun=False, **params):
    """Run psph on `ic` with the given parameters (Key=value) in workdir; returns the output dir
    (its standard output is kept in workdir/psph.out). One rank runs psph itself (without MPI)
    unless under_mpirun; env: extra environment variables.

    Raises AssertionError with psph's stderr if the run fails or is not done within timeout
    seconds (then it is killed).
    """
    import os
    import subprocess

    workdir = Path(workdir)
    out = workdir / "out"
    lines = [f"InitCondFile {ic}", f"OutputDir {out}"]
    lines += [f"{key} {value}" for key, value in params.items()]
    param_file = workdir / "run.param"
    param_file.write_text("\n".join(lines) + "\n")
    cmd = [str(psph_binary()), str(param_file)]
    cmd = mpirun_command(ranks, cmd, direct_single_rank=not under_mpirun)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), **(env or {}))
    try:
        result = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=env,
                                timeout=timeout)
    except subprocess.TimeoutExpired as e:
        raise AssertionError(f"psph still running after {timeout} s (hung?):\n{e.stderr}") from e
    assert result.returncode == 0, f"psph failed ({result.returncode}):\n{result.stderr}"
    (workdir / "psph.out").write_text(result.stdout)  # the progress lines and the run summary
    return out


@pytest.fixture(scope="session")
def run_psph():
    """Factory fixture: run_psph(workdir, ic, ranks=1, threads=1, timeout=RUN_TIMEOUT_S, env=None,
    under_mpirun=False, **params) -> output directory."""
    return _run_psph


def continue_psph_run(workdir, time_max_before, time_max_after):
    """Continue the run_psph run in workdir (TimeMax time_max_before, a restart set written at its
    end) to time_max_after with psph -r, one rank and one thread; asserts it succeeds."""
    import subprocess

    param_file = Path(workdir) / "run.param"
    param_file.write_text(param_file.read_text().replace(f"TimeMax {time_max_before}",
                                                         f"TimeMax {time_max_after}"))
    cmd = mpirun_command(1, [str(psph_binary()), str(param_file), "-r"], direct_single_rank=True)
    result = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True,
                            env={"OMP_NUM_THREADS": "1", "PATH": "/usr/bin:/bin",
                                 "OMPI_MCA_sharedfp": "^sm"})
    assert result.returncode == 0, result.stderr


@pytest.fixture(scope="session")
def turbulence_ic(tmp_path_factory):
    """The ics/make_turbulence.py lattice of 12^3 particles at rest (c = 1 for gamma 5/3)."""
    from ics.gadget_hdf5 import write_ic
    from ics.make_turbulence import turbulence_particles

    path = tmp_path_factory.mktemp("turb_ic") / "ic.hdf5"
    p = turbulence_particles(12)
    write_ic(path, p["pos"], p["vel"], p["mass"], p["u"], 1.0, p["h"])
    return path


@pytest.fixture(scope="session")
def sedov_ci_ic(tmp_path_factory):
    """The cold 32^3 Sedov lattice (ics/make_sedov.py --size ci --energy 0; psph injects E)."""
    from ics import make_sedov

    path = tmp_path_factory.mktemp("sedov_ci_ic") / "sedov_ic.hdf5"
    assert make_sedov.main([str(path), "--size", "ci", "--energy", "0"]) == 0
    return path
