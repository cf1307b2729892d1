"""The Sod benchmark of `scripts/bench hydro`: a full psph run of the paper-size Sod tube
(ics/make_sod.py --size paper: 62,208 particles, cubic spline, 48 neighbours, CourantFac 0.1,
params/sod.param) to t = 0.2, reporting particle updates per CPU-second.

CPU time is the user + system time of the psph process and all its threads (getrusage of the
child), so the figure is per core, whatever OMP_NUM_THREADS is; it includes start-up (IC read,
thermal initialisation), so it is a lower bound for the stepping itself.

--ranks-vs-threads N: the same run as N MPI ranks of one thread each and as one rank of N
threads, each twice in alternation; prints the stepping wall time of each (psph's run summary,
without start-up) and the ratio of the best of each (ranks / threads). A loaded machine
distorts wall times: run it on a quiet one.
"""
import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from psph_tools.mpirun import mpirun_command  # noqa: E402


def run(psph, size, formulation, workdir, ranks=1, threads=None):
    """Run psph on a fresh Sod IC as `ranks` MPI ranks of `threads` OpenMP threads each (None:
    OMP_NUM_THREADS as it is); returns (particle updates, CPU seconds, wall seconds, steps)."""
    ic = workdir / "sod_ic.hdf5"
    subprocess.run([sys.executable, ROOT / "ics" / "make_sod.py", "--size", size, ic,
                    "--num-ngb", "48", "--kernel-consistent-u"], check=True,  # as params/sod.param
                   stdout=subprocess.DEVNULL)
    text = (ROOT / "params" / "sod.param").read_text()
    text = re.sub(r"(?m)^InitCondFile .*$", f"InitCondFile {ic}", text)
    text = re.sub(r"(?m)^OutputDir .*$", f"OutputDir {workdir / 'out'}", text)
    text = re.sub(r"(?m)^SphFormulation .*$", f"SphFormulation {formulation}", text)
    (workdir / "sod.param").write_text(text)
    env = dict(os.environ) if threads is None else dict(os.environ, OMP_NUM_THREADS=str(threads))
    command = mpirun_command(ranks, [str(psph), str(workdir / "sod.param")],
                             direct_single_rank=True)
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run(command, check=True, capture_output=True, text=True, env=env)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    summary = re.search(r"run summary: steps (\d+), particle updates (\d+), wall ([\d.e+-]+) s",
                        out.stdout)
    if not summary:
        raise RuntimeError("psph printed no run summary:\n" + out.stdout[-2000:])
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return int(summary.group(2)), cpu, float(summary.group(3)), int(summary.group(1))


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--psph", default=str(ROOT / "build" / "psph"))
    p.add_argument("--size", default="paper", choices=("ci", "small", "paper"))
    p.add_argument("--formulation", default="pressure-entropy")
    p.add_argument("--ranks-vs-threads", type=int, metavar="N",
                   help="compare N ranks x 1 thread with 1 rank x N threads (wall time)")
    args = p.parse_args(argv)
    if args.ranks_vs_threads:
        return compare_ranks_and_threads(args)
    with tempfile.TemporaryDirectory() as tmp:
        updates, cpu, wall, steps = run(args.psph, args.size, args.formulation, Path(tmp))
    print(f"sod {args.size} ({args.formulation}): steps {steps}, particle updates {updates}, "
          f"cpu {cpu:.2f} s, wall {wall:.2f} s, updates per CPU-second {updates / cpu:.4g}")
    return 0


def compare_ranks_and_threads(args):
    n = args.ranks_vs_threads
    walls = {"ranks": [], "threads": []}
    for _ in range(2):
        for layout, (ranks, threads) in (("ranks", (n, 1)), ("threads", (1, n))):
            with tempfile.TemporaryDirectory() as tmp:
                walls[layout].append(run(args.psph, args.size, args.formulation, Path(tmp),
                                         ranks, threads)[2])
    for layout, label in (("ranks", f"{n} ranks x 1 thread"), ("threads", f"1 rank x {n} threads")):
        print(f"sod {args.size} ({args.formulation}), {label}: stepping wall "
              + ", ".join(f"{w:.2f}" for w in walls[layout]) + " s")
    print(f"ranks / threads (best of each): {min(walls['ranks']) / min(walls['threads']):.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
