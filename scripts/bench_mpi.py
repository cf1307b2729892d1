"""`scripts/bench mpi`: the domain layer on the small Sedov blast (ics/make_sedov.py --size small,
64^3 = 262,144 particles, params/sedov.param with adaptive steps) over a short fixed interval.

1. Strong scaling: 1 and 2 ranks of one thread each; wall time of the steps (the sum of the
   step lines, without start-up and snapshots), particle updates per second of stepping,
   speed-up; and the CPU time (user + system, start-up included) of the busiest rank, with MPI
   told to yield while it waits (mpi_yield_when_idle), which a loaded machine does not distort
   as it does wall time.
2. Communication per step for 1..8 ranks (more ranks than cores are oversubscribed, which slows
   them but does not change what is sent): halo builds and steps that kept the halo, ghosts per
   build (all ranks), halo fraction = ghosts / N, bytes per step of ghost records (builds),
   of ghost field updates and of changed records (kicked and woken particles on kept halos),
   bytes moved by the decompositions. These come from the `domain:` line of psph's run summary
   (the Domain's counters).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
from psph_tools.mpirun import mpirun_flags  # noqa: E402


def mpirun(ranks):
    if ranks == 1:
        return []
    return ["mpirun", *mpirun_flags(ranks), "-np", str(ranks)]


def timed(command, cpu_file):
    """command under /usr/bin/time, each rank writing its CPU seconds to cpu_file.<rank>."""
    script = f'exec /usr/bin/time -f "%U %S" -o "{cpu_file}.${{OMPI_COMM_WORLD_RANK:-0}}" "$@"'
    return ["sh", "-c", script, "sh", *command]


def busiest_rank_cpu(cpu_file, ranks):
    times = []
    for r in range(ranks):
        user, system = Path(f"{cpu_file}.{r}").read_text().split()[-2:]
        times.append(float(user) + float(system))
    return max(times)


def run(psph, ic, workdir, ranks, time_max):
    from psph_tools.param_file import physics_parameters

    params = physics_parameters(ROOT / "params" / "sedov.param")
    params |= {"TimeMax": time_max, "TimeBetSnapshot": time_max}
    out = workdir / f"out{ranks}"
    lines = [f"InitCondFile {ic}", f"OutputDir {out}"] + [f"{k} {v}" for k, v in params.items()]
    (workdir / f"r{ranks}.param").write_text("\n".join(lines) + "\n")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    cpu_file = workdir / f"cpu{ranks}"
    command = timed([str(psph), str(workdir / f"r{ranks}.param")], cpu_file)
    text = subprocess.run([*mpirun(ranks), *command], env=env, check=True, capture_output=True,
                          text=True).stdout
    steps = [(int(m.group(1)), float(m.group(2))) for m in
             re.finditer(r"^step +\d+ .* active (\d+) +wall ([\d.]+) s", text, re.M)]
    total = re.search(r"^psph [^:]*: (\d+) particles", text, re.M)
    domain = re.search(r"halo builds ([\d.]+) \(widened \d+, kept (\d+) steps\), ghosts per build "
                       r"(\d+) \(halo fraction ([\d.]+)\), per step: record bytes (\d+), field "
                       r"update bytes (\d+), changed-record bytes (\d+); exchanges (\d+) moving "
                       r"(\d+) particles \((\d+) bytes\)", text)
    return {"cpu": busiest_rank_cpu(cpu_file, ranks), "n": int(total.group(1)),
            "steps": len(steps), "updates": sum(a for a, _ in steps),
            "wall": sum(w for _, w in steps), "domain": domain}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--psph", default=str(ROOT / "build" / "psph"))
    ap.add_argument("--size", default="small", choices=("ci", "small"))
    ap.add_argument("--time-max", type=float, default=0.001)
    ap.add_argument("--max-ranks", type=int, default=8)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        ic = tmp / "sedov_ic.hdf5"
        subprocess.run([sys.executable, ROOT / "ics" / "make_sedov.py", ic, "--size", args.size,
                        "--energy", "0"], check=True, stdout=subprocess.DEVNULL)
        results = {r: run(args.psph, ic, tmp, r, args.time_max) for r in range(1, args.max_ranks + 1)}
    base = results[1]
    print(f"sedov {args.size}, adaptive steps to t = {args.time_max}: {base['steps']} steps, "
          f"{base['updates']} particle updates")
    print("strong scaling (1 thread per rank):")
    for r in (1, 2):
        res = results[r]
        print(f"  {r} rank(s): stepping wall {res['wall']:.2f} s, {res['updates'] / res['wall']:.4g} "
              f"updates per second, speed-up {base['wall'] / res['wall']:.2f}; busiest rank CPU "
              f"{res['cpu']:.2f} s, CPU speed-up {base['cpu'] / res['cpu']:.2f}")
    print("communication per step (halo, all ranks) and of the decompositions (exchange):")
    print("  ranks  N/rank  builds  kept  ghosts/build  halo fraction  records/step  fields/step"
          "  changed/step  exchange bytes")
    for r, res in results.items():
        d = res["domain"]
        if d is None:
            print(f"  {r:5d}  {res['n']:6d}  (one rank: no halo)")
            continue
        g = [int(float(x)) for x in d.groups()]
        print(f"  {r:5d}  {res['n'] // r:6d}  {g[0]:6d}  {g[1]:4d}  {g[2]:12d}  {float(d.group(4)):13.4f}"
              f"  {g[4]:12d}  {g[5]:11d}  {g[6]:12d}  {g[9]:14d}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
