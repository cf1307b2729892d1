#!/usr/bin/env python3
"""The seeded mode of a KH run from its snapshots, measured as scripts/suite does it, for any
code's GADGET-HDF5 snapshots of a suite IC (psph's, or another code's run on the same ic.hdf5,
e.g. SWIFT's: psph_tools.snapshot reads its field names): per snapshot t / tau_KH, the mode
amplitude / dv_y of all particles and of each phase; then the growth rate fitted over
0.5-1.5 tau_KH against linear theory and against linear theory's curve for the IC's seed
(psph_tools.suite.kh.run_measures has the same definitions).

  scripts/kh_mode.py --target kh --size small RUN/ic.hdf5 SNAPSHOT [SNAPSHOT ...] [--json OUT]
"""
import argparse
import json
import sys
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from psph_tools.suite import kh  # noqa: E402


def measure(target, size, seed, ic, snapshots, num_ngb):
    """Series and fitted rates of the snapshots (a dict, as run_measures's metrics)."""
    variant = {name: v for v, name in kh.NAMES.items()}[target]
    setup = replace(kh.kh_setup(variant, size), seed=seed)
    t, amplitude, dense_amplitude, light_amplitude = kh.measure_series(
        snapshots, setup, kh.dense_ids(ic), num_ngb)[:4]
    return {"t_over_tau": t.tolist(), "mode_amplitude": amplitude.tolist(),
            "mode_amplitude_dense": dense_amplitude.tolist(),
            "mode_amplitude_light": light_amplitude.tolist(),
            **kh.growth_metrics(t, amplitude, setup)}


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("ic", type=Path, help="the run's ic.hdf5 (the phases' IDs)")
    p.add_argument("snapshots", type=Path, nargs="+")
    p.add_argument("--target", default="kh", choices=sorted(kh.NAMES.values()))
    p.add_argument("--size", default="small", choices=("ci", "small", "paper"))
    p.add_argument("--seed", default="wengen", choices=kh.SEEDS)
    p.add_argument("--num-ngb", type=int, default=128, help="neighbours of the mixing measure")
    p.add_argument("--json", type=Path, help="write the measures here too")
    args = p.parse_args(argv)
    m = measure(args.target, args.size, args.seed, args.ic, args.snapshots, args.num_ngb)
    for row in zip(m["t_over_tau"], m["mode_amplitude"], m["mode_amplitude_dense"],
                   m["mode_amplitude_light"]):
        print("t/tau %.3f  M/dv_y %.4f  dense %.4f  light %.4f" % row)
    print(f"growth over {kh.FIT_WINDOW[0]}-{kh.FIT_WINDOW[1]} tau_KH: "
          f"{m['growth_rate_over_linear']:.3f} +- {m['growth_rate_error']:.3f} of linear, "
          f"{m['growth_rate_over_seed_linear']:.3f} of the seed's linear theory")
    if args.json:
        args.json.write_text(json.dumps(m, indent=1))


if __name__ == "__main__":
    main()
