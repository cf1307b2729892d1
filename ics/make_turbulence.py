#!/usr/bin/env python3
"""Initial conditions of the driven sub-sonic turbulence of Hopkins (2012), section 4.5.

After Bauer & Springel (2012) as the paper describes it: a periodic box of unit length, density
and sound speed, gas at rest, n^3 equal-mass particles on a cell-centred cubic lattice
(--layout lattice) or a glass (--layout glass, ics/make_glass.py, cached). The driving
(TurbDrive* parameters) then stirs it to Mach ~0.3. The gas is isothermal as in the paper
(params/turbulence.param: EquationOfState isothermal, IsothermalSoundSpeed 1), which ignores the
file's u; for an adiabatic run the specific energy u = c^2 / (gamma (gamma - 1)) gives the sound
speed c at the start.

Sizes: ci 16^3, small 64^3, paper 128^3 (the paper's resolution).
"""
import argparse

import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.cube_layout import add_layout_arguments, glass_options, layout_positions  # noqa: E402
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import support_radius  # noqa: E402

SIZES = {"ci": 16, "small": 64, "paper": 128}


def turbulence_particles(n, sound_speed=1.0, gamma=5.0 / 3.0, num_ngb=32.0, layout="lattice",
                         glass_options=None):
    """Positions, velocities (zero), masses, u and h of n^3 particles in the unit box."""
    pos = layout_positions(layout, n, 1.0, glass_options)
    count = pos.shape[0]
    u = sound_speed**2 / (gamma * (gamma - 1.0))
    return {"pos": pos, "vel": np.zeros_like(pos), "mass": np.full(count, 1.0 / count),
            "u": np.full(count, u), "h": np.full(count, support_radius(float(count), num_ngb))}


def parse_args(argv):
    """Command line: output path, size or --n, layout, sound speed."""
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--size", choices=SIZES, default="small", help="preset n (ci 16, small 64, paper 128)")
    p.add_argument("--n", type=int, help="particles per side (overrides --size)")
    p.add_argument("--sound-speed", type=float, default=1.0, help="initial sound speed")
    p.add_argument("--gamma", type=float, default=5.0 / 3.0,
                   help="adiabatic index that u is computed for (an isothermal run ignores u)")
    p.add_argument("--num-ngb", type=float, default=32.0, help="neighbour number for the h guess")
    add_layout_arguments(p)
    return p.parse_args(argv)


def main(argv=None):
    """Write the IC file and print N."""
    args = parse_args(argv)
    n = SIZES[args.size] if args.n is None else args.n
    ic = turbulence_particles(n, args.sound_speed, args.gamma, args.num_ngb, args.layout,
                              glass_options(args))
    count = write_ic(args.output, ic["pos"], ic["vel"], ic["mass"], ic["u"], 1.0, ic["h"])
    print(f"N = {count} ({n}^3), {args.layout}, m = {ic['mass'][0]:.6e}, u = {ic['u'][0]:.6e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
