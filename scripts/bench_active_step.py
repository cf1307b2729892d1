"""The 1%-active step of `scripts/bench hydro`: what one step costs when about 1% of the particles
are active, against a step with every particle active, on a 63^3 = 250,047-particle Sedov blast
(ics/make_sedov.py --n 63 --energy 0, params/sedov.param: adaptive steps, the limiter on).

The adaptive run goes to twice --time-max, with a snapshot at --time-max (the blast's shell, where
the smallest bins are, then holds about 1% of the particles); its steps with 0.5-2% of the
particles active are the 1%-active steps. The same IC with IndividualTimesteps 0 (every particle
active in every step) for a few steps gives the all-active step. Each figure is the median of the
steps' own wall times, as psph prints them (the whole step: drift, tree, density, forces, kicks,
the conservation row, the new steps and the limiter), so start-up and snapshots are not counted.
The ratio of the two medians is the figure; ideally it is the active fraction, as every phase
then scales with the active particles and their neighbours.

Two figures, one per output interval. Before the snapshot the gas outside the blast is the IC's
lattice at rest: its forces and rates are exactly zero, and a drift skips the predictions of such
particles. At the snapshot every particle is synchronised and gets forces again, which leave
roundoff-sized rates everywhere, as any gas that moves has; from then on a drift predicts every
particle. The second figure is the one that stands for a real run.
"""
import argparse
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CELLS = 63
STEP = re.compile(r"^step +\d+ +t (\S+) +dt (\S+) +active (\d+) +wall ([\d.]+) s", re.M)


def run_psph(psph, workdir, name, ic, **params):
    """Runs psph on params/sedov.param with ic and params; returns [(t, dt, active, wall)]."""
    text = (ROOT / "params" / "sedov.param").read_text()
    params = {"InitCondFile": ic, "OutputDir": workdir / name} | params
    for key, value in params.items():
        text, found = re.subn(rf"(?m)^{key} .*$", f"{key} {value}", text)
        if not found:
            text += f"\n{key} {value}\n"
    path = workdir / f"{name}.param"
    path.write_text(text)
    out = subprocess.run([psph, path], check=True, capture_output=True, text=True).stdout
    return [(float(t), float(dt), int(active), float(wall))
            for t, dt, active, wall in STEP.findall(out)]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--psph", default=str(ROOT / "build" / "psph"))
    p.add_argument("--time-max", type=float, default=0.005,
                   help="the snapshot of the adaptive run (which goes to twice this time)")
    p.add_argument("--global-steps", type=int, default=6, help="all-active steps to time")
    args = p.parse_args(argv)
    n = CELLS ** 3
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        ic = work / "sedov_ic.hdf5"
        subprocess.run([sys.executable, ROOT / "ics" / "make_sedov.py", ic, "--n", str(CELLS),
                        "--energy", "0"], check=True, stdout=subprocess.DEVNULL)
        adaptive = run_psph(args.psph, work, "adaptive", ic, TimeMax=2 * args.time_max,
                            TimeBetSnapshot=args.time_max)
        # The global step is the smallest requested one, that of the hot centre at the start.
        first_dt = adaptive[0][1]
        everyone = run_psph(args.psph, work, "global", ic, IndividualTimesteps=0,
                            TimeMax=args.global_steps * first_dt, TimeBetSnapshot=0)
    full = [w for _, _, a, w in everyone if a == n]
    if not full:
        raise SystemExit("bench_active_step: no all-active step; adjust --global-steps")
    full_wall = statistics.median(full)
    before = [(a, w) for t, _, a, w in adaptive if t < args.time_max]
    after = [(a, w) for t, _, a, w in adaptive if t > args.time_max]
    for label, steps in (("before the first synchronisation", before), ("after it", after)):
        few = [(a, w) for a, w in steps if 0.005 * n <= a <= 0.02 * n]
        if not few:
            raise SystemExit(f"bench_active_step: no step with 0.5-2% active ({label}); adjust "
                             f"--time-max")
        fraction = statistics.median(a for a, _ in few) / n
        few_wall = statistics.median(w for _, w in few)
        print(f"sedov {n} particles, 1%-active step {label}: {len(few)} steps with 0.5-2% active "
              f"(median {100 * fraction:.2f}%), median wall {1e3 * few_wall:.1f} ms; all active: "
              f"median wall {1e3 * full_wall:.1f} ms over {len(full)} steps; cost "
              f"{100 * few_wall / full_wall:.2f}% of an all-active step")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
