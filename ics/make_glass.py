"""A periodic unit-cube glass of N equal-mass particles, settled by psph itself, and its cache.

Procedure (the settling-with-damping glass method: White 1996, Les Houches lectures "Formation
and evolution of galaxies", where GADGET's glasses come from a run with reversed gravity and
damping; for SPH the particles settle under their own pressure forces, Price 2012, J. Comput.
Phys. 231, 759):
1. N positions uniform at random in [0, 1)^3 (numpy generator seeded with `seed`), masses 1/N
   (mean density 1), velocities 0 and one entropic function A = c^2 / gamma for all particles
   (c = 1 at the mean density, gamma = 5/3), written as a GADGET-HDF5 IC.
2. psph runs the IC for one cycle of `crossings` sound-crossing times of the mean spacing
   N^(-1/3) (global timesteps, constant viscosity alpha = 1, density-entropy equations).
3. The last snapshot gives the kernel density of every particle; its relative scatter
   std/mean is recorded. The positions (and smoothing lengths) become the next IC with the
   velocities set to zero (the damping: the kinetic energy gained from the pressure
   imbalances is removed each cycle) and A reset to the uniform value (viscous heating removed).
4. Repeat until the scatter is at most `target`, or it fell by less than the fraction
   `min_fall` of its previous value in the last cycle, or after `max_cycles` cycles.

The glass is cached under a directory (--cache, else $PSPH_GLASS_CACHE, else
$XDG_CACHE_HOME/psph/glass, else ~/.cache/psph/glass) in a file named by N, seed, kernel and
neighbour number; a later call with the same key returns that file without running psph. The
file is a psph IC (unit box, masses 1/N, Entropy A) with a /GlassSettle group recording the
scatter per cycle (entry 0: the random start), the cycle count and the CPU seconds of the psph
runs. It is written to a temporary file in the cache directory and renamed, so an interrupted
settle leaves no entry under the final name.
"""

import argparse
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import wrap_into_box  # noqa: E402
from ics.tiling import tile_region  # noqa: E402
from psph_tools.snapshot import load_snapshot  # noqa: E402
from psph_tools.mpirun import mpirun_command  # noqa: E402
from psph_tools.param_file import write_param_file  # noqa: E402

GAMMA = 5.0 / 3.0
SOUND_SPEED = 1.0


@dataclass(frozen=True)
class GlassSpec:
    """What names a glass (the cache key) and how it is settled."""

    n: int
    seed: int = 1
    kernel: str = "cubic-spline"
    num_ngb: float = 32.0
    crossings: float = 1.6  # cycle length in sound-crossing times of the mean spacing
    target: float = 5e-3  # stop once std/mean of the density is at most this
    min_fall: float = 0.02  # ... or once a cycle lowers it by less than this fraction
    max_cycles: int = 60

    @property
    def key(self):
        """The cache file name: N, seed, kernel and neighbour number."""
        return f"glass_n{self.n}_seed{self.seed}_{self.kernel}_ngb{self.num_ngb:g}.hdf5"

    @property
    def cycle_time(self):
        """Length of one settle run: crossings * N^(-1/3) / c."""
        return self.crossings * self.n ** (-1.0 / 3.0) / SOUND_SPEED


@dataclass
class SettleHistory:
    """Density scatter after each cycle (entry 0: the random start) and the cost."""

    scatter: list
    cpu_seconds: float = 0.0
    wall_seconds: float = 0.0


def default_cache_dir():
    """$PSPH_GLASS_CACHE, else $XDG_CACHE_HOME/psph/glass, else ~/.cache/psph/glass."""
    if os.environ.get("PSPH_GLASS_CACHE"):
        return Path(os.environ["PSPH_GLASS_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "psph" / "glass"


def default_psph():
    """The psph executable: $PSPH_BINARY, else build/psph of this repository."""
    return Path(os.environ.get("PSPH_BINARY", ROOT / "build" / "psph"))


def uniform_entropy():
    """A with c^2 = gamma P / rho = gamma A rho^(gamma - 1) equal to SOUND_SPEED^2 at rho = 1."""
    return SOUND_SPEED**2 / GAMMA


def write_cycle_ic(path, pos, h=None):
    """An IC of the unit box: pos at rest, masses 1/N, uniform A (entropy=True), optional h."""
    n = pos.shape[0]
    write_ic(path, pos, np.zeros_like(pos), 1.0 / n, uniform_entropy(), 1.0, h, entropy=True)


def settle_params(spec, ic, out):
    """psph parameters of one settle cycle (all keys of psph --print-params-markdown)."""
    return {"InitCondFile": str(ic), "OutputDir": str(out), "TimeBegin": 0.0,
            "TimeMax": repr(spec.cycle_time), "TimeBetSnapshot": 0.0, "PeriodicBoundariesOn": 1,
            "BoxSize": 1.0, "SphFormulation": "density-entropy", "KernelType": spec.kernel,
            "DesNumNgb": repr(float(spec.num_ngb)), "GammaAdiabatic": repr(GAMMA),
            "CourantFac": 0.15, "IndividualTimesteps": 0, "ArtViscScheme": "constant",
            "ArtBulkViscConst": 1.0}


def run_psph(psph, param_file, directory, ranks):
    """Run psph on param_file in directory (under mpirun when ranks > 1); raise on failure."""
    command = [str(psph), str(param_file)]
    if ranks > 1:
        command = mpirun_command(ranks, command)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    with open(directory / "psph.log", "w") as log:
        result = subprocess.run(command, cwd=directory, stdout=log, stderr=subprocess.PIPE,
                                text=True, env=env)
    if result.returncode != 0:
        raise RuntimeError(f"glass settle: psph exited with {result.returncode}: "
                           f"{result.stderr.strip()[-2000:]}")


def density_scatter(snapshot):
    """Relative scatter std/mean of the kernel density of a snapshot."""
    return float(np.std(snapshot.density) / np.mean(snapshot.density))


def settle_cycle(spec, pos, h, directory, psph, ranks):
    """One psph run from pos at rest; returns (first snapshot, last snapshot)."""
    directory.mkdir(parents=True)
    ic = directory / "ic.hdf5"
    write_cycle_ic(ic, pos, h)
    param_file = directory / "settle.param"
    write_param_file(param_file, settle_params(spec, ic, directory / "out"))
    run_psph(psph, param_file, directory, ranks)
    snapshots = sorted((directory / "out").glob("snapshot_[0-9][0-9][0-9].hdf5"))
    return load_snapshot(snapshots[0]), load_snapshot(snapshots[-1])


def finished(spec, scatter):
    """True once the scatter reached the target, stopped falling, or the cycles ran out."""
    cycles = len(scatter) - 1
    fall = (scatter[-2] - scatter[-1]) / scatter[-2] if cycles >= 1 else 1.0
    return scatter[-1] <= spec.target or fall < spec.min_fall or cycles >= spec.max_cycles


def settle(spec, workdir, psph, ranks=1, log=None):
    """Settle a seeded random set into a glass; returns (positions, h, SettleHistory)."""
    pos = np.random.default_rng(spec.seed).random((spec.n, 3))
    h, history = None, SettleHistory([])
    cpu0, wall0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.monotonic()
    while not history.scatter or not finished(spec, history.scatter):
        cycle_dir = Path(workdir) / f"cycle_{len(history.scatter):03d}"
        first, last = settle_cycle(spec, pos, h, cycle_dir, psph, ranks)
        if not history.scatter:
            history.scatter.append(density_scatter(first))
        history.scatter.append(density_scatter(last))
        pos, h = wrap_into_box(last.pos, 1.0), last.h
        shutil.rmtree(cycle_dir)
        if log:
            print(f"cycle {len(history.scatter) - 1}: scatter {history.scatter[-1]:.4g}", file=log)
    cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    history.cpu_seconds = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
    history.wall_seconds = time.monotonic() - wall0
    return pos, h, history


def write_glass(path, spec, pos, h, history):
    """The glass IC plus its /GlassSettle record (key, procedure, scatter per cycle, cost)."""
    write_cycle_ic(path, pos, h)
    with h5py.File(path, "a") as f:
        g = f.create_group("GlassSettle")
        for name, value in (("N", spec.n), ("Seed", spec.seed), ("DesNumNgb", spec.num_ngb),
                            ("CycleTime", spec.cycle_time), ("SoundSpeed", SOUND_SPEED),
                            ("Gamma", GAMMA), ("Cycles", len(history.scatter) - 1),
                            ("CpuSeconds", history.cpu_seconds),
                            ("WallSeconds", history.wall_seconds)):
            g.attrs[name] = value
        g.attrs["KernelType"] = spec.kernel
        g.attrs["DensityScatterPerCycle"] = np.asarray(history.scatter, dtype=np.float64)


def glass(spec, cache=None, psph=None, ranks=1, log=None):
    """Path of the cached glass of spec, settling (and caching) it first if it is missing."""
    cache = Path(cache) if cache is not None else default_cache_dir()
    path = cache / spec.key
    if path.exists():
        return path
    psph = Path(psph) if psph is not None else default_psph()
    with tempfile.TemporaryDirectory(prefix="psph-glass-") as workdir:
        pos, h, history = settle(spec, workdir, psph, ranks, log)
    cache.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{spec.key}.", suffix=".tmp", dir=cache)
    os.close(fd)
    try:
        write_glass(tmp, spec, pos, h, history)
        os.replace(tmp, path)  # atomic: the final name only ever holds a complete glass
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path


def load_glass(path):
    """Positions (N, 3) in the unit cube and the /GlassSettle attributes of a glass file."""
    with h5py.File(path, "r") as f:
        return f["PartType0/Coordinates"][...], dict(f["GlassSettle"].attrs)


def fill_with_glass(lo, hi, number_density, block_points, glass_options=None):
    """Points filling the box [lo, hi) at number_density: the cached unit-cube glass of
    block_points points (settled on first use) tiled by tiling.tile_region; glass_options are
    glass()'s cache, psph and ranks."""
    points, _ = load_glass(glass(GlassSpec(int(block_points)), **(glass_options or {})))
    return tile_region(points, lo, hi, number_density)


def parse_args(argv):
    """Command line: the glass key, the settle controls, the cache and the psph binary."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    d = GlassSpec(1)
    p.add_argument("--n", type=int, default=32**3, help="particle number (default 32^3)")
    p.add_argument("--seed", type=int, default=d.seed, help="seed of the random start")
    p.add_argument("--kernel", default=d.kernel, help="psph KernelType")
    p.add_argument("--num-ngb", type=float, default=d.num_ngb, help="psph DesNumNgb")
    p.add_argument("--crossings", type=float, default=d.crossings, help="cycle length [N^(-1/3)/c]")
    p.add_argument("--target", type=float, default=d.target, help="stop at this std/mean of rho")
    p.add_argument("--min-fall", type=float, default=d.min_fall, help="stop when a cycle lowers it by less")
    p.add_argument("--max-cycles", type=int, default=d.max_cycles, help="most settle cycles")
    p.add_argument("--cache", type=Path, help="cache directory (default: $PSPH_GLASS_CACHE, ~/.cache/psph/glass)")
    p.add_argument("--psph", type=Path, help="psph executable (default: $PSPH_BINARY, build/psph)")
    p.add_argument("--ranks", type=int, default=1, help="MPI ranks of the settle runs (mpirun if > 1)")
    return p.parse_args(argv)


def main(argv=None):
    """Print the path of the (cached or new) glass and its scatter per cycle."""
    a = parse_args(argv)
    spec = GlassSpec(a.n, a.seed, a.kernel, a.num_ngb, a.crossings, a.target, a.min_fall, a.max_cycles)
    path = glass(spec, a.cache, a.psph, a.ranks, log=sys.stderr)
    _, info = load_glass(path)
    scatter = ", ".join(f"{s:.4g}" for s in info["DensityScatterPerCycle"])
    print(f"{path}\n{info['Cycles']} cycles, CPU {info['CpuSeconds']:.1f} s; "
          f"std/mean of rho per cycle: {scatter}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
