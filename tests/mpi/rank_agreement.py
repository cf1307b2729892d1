"""ctest driver: a ci-size problem run on 1 rank and on several, compared particle by particle.

Usage: rank_agreement.py PSPH SOURCE_DIR {sod|sedov} RANKS... [--time-max T] [--rtol R]
                          [--adaptive] [--segments N] [--set KEY=VALUE ...] [--expect-rebalance]

Global step (IndividualTimesteps 0) for a fixed end time: every particle's position, velocity,
u and A must agree with the 1-rank run to 1e-10 relative, and so must the conserved totals (each
relative to its own scale, psph_tools.rank_comparison). The runs differ only in the order of the
floating-point sums over neighbours (another tree) and over ranks: each sum then differs by a few
ulp (1e-16 relative), which the step-to-step dynamics amplifies; 10-20 steps of these problems
stay far below 1e-10 (measured: about 1e-12), while any missing neighbour or wrong ghost changes
a density by O(1 / N_ngb) = 1e-2.
With --adaptive the problem's own individual steps and limiter are kept: the wake-ups of the
limiter then cross ranks, and the same tolerance shows that every rank count takes the same
steps and wakes the same particles as the serial run (one different bin would change a
particle's trajectory at first order in dt). With --segments N the run has N output intervals
(every particle synchronised, its density recomputed and a snapshot written at each end) and
the last snapshot is compared: a field left stale on the ghosts at a segment end shows in the
steps after it. With --expect-rebalance (e.g. an off-centre blast,
--set "InjectionCentre=1.5 1.5 1.5", whose work gathers on few ranks) every many-rank run must
also have redistributed its particles during the run (more than the first decomposition).
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path


def make_ic(source, problem, path):
    script = source / "ics" / f"make_{problem}.py"
    extra = ["--energy", "0"] if problem == "sedov" else []
    subprocess.run([sys.executable, str(script), str(path), "--size", "ci", *extra], check=True,
                   capture_output=True)


def run(psph, source, problem, ic, out, ranks, overrides):
    sys.path.insert(0, str(source / "scripts"))
    from psph_tools.mpirun import mpirun_command
    from psph_tools.param_file import physics_parameters

    params = physics_parameters(source / "params" / f"{problem}.param") | overrides
    lines = [f"InitCondFile {ic}", f"OutputDir {out}"] + [f"{k} {v}" for k, v in params.items()]
    param_file = out.parent / f"{out.name}.param"
    param_file.write_text("\n".join(lines) + "\n")
    env = dict(os.environ, OMP_NUM_THREADS="1")
    # ctest stops the whole script after 900 s; one run hanging fails here first, with its name.
    result = subprocess.run(mpirun_command(ranks, [str(psph), str(param_file)], direct_single_rank=True), env=env,
                            capture_output=True, text=True, timeout=600)
    if result.returncode != 0:
        raise SystemExit(f"psph on {ranks} ranks failed ({result.returncode}):\n{result.stderr}")
    return result.stdout


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("psph", type=Path)
    ap.add_argument("source", type=Path)
    ap.add_argument("problem", choices=["sod", "sedov"])
    ap.add_argument("ranks", type=int, nargs="+")
    ap.add_argument("--time-max", type=float, default=None)
    ap.add_argument("--rtol", type=float, default=1e-10)
    ap.add_argument("--adaptive", action="store_true")
    ap.add_argument("--segments", type=int, default=1)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--expect-rebalance", action="store_true")
    args = ap.parse_args(argv)
    sys.path.insert(0, str(args.source / "scripts"))
    from psph_tools.rank_comparison import compare_runs

    time_max = args.time_max or {"sod": 0.05, "sedov": 0.003}[args.problem]
    overrides = {"TimeMax": time_max, "TimeBetSnapshot": time_max / args.segments}
    last = f"snapshot_{args.segments:03d}.hdf5"
    if not args.adaptive:
        overrides["IndividualTimesteps"] = 0
    overrides |= dict(item.split("=", 1) for item in args.set)
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        ic = tmp / "ic.hdf5"
        make_ic(args.source, args.problem, ic)
        run(args.psph, args.source, args.problem, ic, tmp / "r1", 1, overrides)
        for ranks in args.ranks:
            out = tmp / f"r{ranks}"
            stdout = run(args.psph, args.source, args.problem, ic, out, ranks, overrides)
            fields, totals = compare_runs(tmp / "r1", out, last)
            worst_field = max(fields.values())
            worst_total = max(totals.values())
            domain = [line for line in stdout.splitlines() if line.startswith("domain:")]
            print(f"{args.problem} {ranks} ranks: max field difference {worst_field:.3e} "
                  f"({max(fields, key=fields.get)}), max conserved-total difference "
                  f"{worst_total:.3e} ({max(totals, key=totals.get)})")
            print("  " + (domain[0] if domain else "(no domain line)"))
            ok &= worst_field <= args.rtol and worst_total <= args.rtol
            if args.expect_rebalance:
                exchanges = int(re.search(r"exchanges (\d+)", domain[0]).group(1)) if domain else 0
                ok &= exchanges > 1
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
