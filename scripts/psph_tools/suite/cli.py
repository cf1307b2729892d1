"""scripts/suite: generate ICs, run psph with mpirun on all cores, post-process into PNGs and a
metrics.json per test, and write DIR/index.html.

    scripts/suite {sod,sedov,kh,kh-fig5,kh-fig6,blob,turbulence,evrard,all} [--size ci|small|paper]
                  [--formulation F ...] [--out DIR] [--ranks N] [--psph PATH] [--resume]

Each test gets DIR/<test>/ with its figures and metrics.json, and DIR/<test>/runs/<run>/ with
ic.hdf5, run.param, psph.log, psph.err and psph's output folder out/. The index page lists
every test in DIR, so tests run separately into one DIR share a page. Exit status 1 if a run
failed. With --resume, runs already finished in DIR are not rerun and runs that were stopped or
killed after writing a restart set continue from it (psph -r; psph_tools.suite.runner), so the
same command run again after an interruption completes the test and its analysis.
"""

import argparse
import os
import sys
from pathlib import Path

from psph_tools.suite import paths
from psph_tools.suite.blob import Blob
from psph_tools.suite.evrard import Evrard
from psph_tools.suite.kh import KelvinHelmholtz
from psph_tools.suite.problem import SIZES
from psph_tools.suite.report import write_index, write_metrics
from psph_tools.suite.runner import run
from psph_tools.suite.sedov import Sedov
from psph_tools.suite.sod import Sod
from psph_tools.suite.turbulence import Turbulence

PROBLEMS = {"sod": Sod, "sedov": Sedov, "kh": lambda: KelvinHelmholtz("wengen"),
            "kh-fig5": lambda: KelvinHelmholtz("fig5"), "kh-fig6": lambda: KelvinHelmholtz("fig6"),
            "blob": Blob, "turbulence": Turbulence, "evrard": Evrard}


def parse_args(argv):
    """The command line (module docstring)."""
    p = argparse.ArgumentParser(prog="scripts/suite", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("test", choices=[*PROBLEMS, "all"], help="test to run, or all of them")
    p.add_argument("--size", choices=SIZES, default="ci", help="problem size (default ci)")
    p.add_argument("--formulation", nargs="+", metavar="F",
                   help="SphFormulation values to run (default: each test's own list)")
    p.add_argument("--out", type=Path, default=Path("suite-output"), help="output folder")
    p.add_argument("--ranks", type=int, default=os.cpu_count() or 1, help="MPI ranks (default: all cores)")
    p.add_argument("--psph", type=Path,
                   default=Path(os.environ.get("PSPH_BINARY", paths.ROOT / "build" / "psph")),
                   help="psph executable (default $PSPH_BINARY, else build/psph)")
    p.add_argument("--resume", action="store_true",
                   help="keep finished runs in DIR and continue interrupted ones from their restart set")
    return p.parse_args(argv)


def run_test(problem, args):
    """Run and analyse one test; returns True if every run succeeded."""
    test_dir = args.out / problem.name
    test_dir.mkdir(parents=True, exist_ok=True)
    specs = problem.runs(args.size, tuple(args.formulation or problem.default_formulations))
    if not specs:
        print(f"{problem.name}: no runs for formulations {args.formulation}", file=sys.stderr)
        return False
    results = [run(s, test_dir / "runs" / s.label, args.psph.resolve(),
                   min(args.ranks, s.max_ranks or args.ranks), f"{problem.name}/{s.label}",
                   resume=args.resume) for s in specs]
    for r in results:
        if not r.ok:
            print(f"{problem.name}/{r.spec.label}: {r.error} (see {r.directory}/psph.err)", file=sys.stderr)
    metrics, figures = problem.analyse(results, test_dir)
    status = {r.spec.label: {"ok": r.ok, "wall_seconds": r.wall_seconds, "error": r.error,
                             "params": r.spec.params} for r in results}
    write_metrics(test_dir, {"test": problem.name, "title": problem.title, "size": args.size,
                             "status": status, "figures": figures, **metrics})
    return all(r.ok for r in results)


def main(argv=None):
    """Run the chosen tests, then write the index page; exit status 1 if a run failed."""
    args = parse_args(argv)
    if not args.psph.exists():
        print(f"scripts/suite: psph binary {args.psph} not found: run scripts/build", file=sys.stderr)
        return 2
    names = list(PROBLEMS) if args.test == "all" else [args.test]
    args.out.mkdir(parents=True, exist_ok=True)
    ok = True
    for name in names:
        ok &= run_test(PROBLEMS[name](), args)
        index = write_index(args.out)
    print(f"wrote {index}")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
