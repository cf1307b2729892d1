#!/usr/bin/env python3
"""Fig. 9 of Hopkins (2012) from psph runs: E(k) k^(5/3) of each run's volume-weighted velocity
spectrum averaged over the snapshots at t >= --t-start, the Kolmogorov level C_K eps^(2/3) with
eps the measured driving power (slope of E_in in conservation.txt of the first run), and the
mean h of each run.

  scripts/plot_turbulence.py out.png OUTPUT_DIR [OUTPUT_DIR ...] --t-start 10
"""
import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from psph_tools import turbulence  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("figure", type=Path)
    p.add_argument("runs", type=Path, nargs="+",
                   help="psph OutputDirs (label: the directory name, or its parent's for .../out)")
    p.add_argument("--t-start", type=float, default=0.0, help="start of the averaging window")
    args = p.parse_args(argv)
    runs = {}
    for out in args.runs:
        spectra = [turbulence.load_spectra(f) for f in turbulence.spectra_files(out)]
        window = [s for s in spectra if s.time >= args.t_start]
        if not window:
            print(f"{out}: no spectra at t >= {args.t_start}", file=sys.stderr)
            return 2
        runs[out.parent.name if out.name == "out" else out.name] = turbulence.mean_spectra(window)
    eps, _ = turbulence.injection_rate(turbulence.run_conservation(args.runs[0]), args.t_start)
    turbulence.plot_compensated(runs, eps, args.figure)
    print(f"{args.figure}: eps = {eps:.4g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
