"""Evrard (1988, MNRAS 235, 911) adiabatic collapse of a cold gas sphere, gas only (PartType0).

A sphere of mass M and radius R with rho(r) = M / (2 pi R^2 r) (so M(<r) = M r^2 / R^2), at rest,
with uniform specific internal energy u = 0.05 G M / R and gamma = 5/3; in the units
G = M = R = 1 of the paper (psph: GravityConstantInternal 1). Its potential energy is
W = -2/3 G M^2 / R (the integral of -G M(<r) dm / r), its thermal energy 0.05 M^2 G / R, so the
total energy is -0.6167 G M^2 / R.

Equal-mass particles: a simple cubic lattice cut to the sphere of radius R, then stretched
radially, r -> R (r / R)^(3/2), which turns the uniform M(<r) ~ r^3 into M(<r) ~ r^2 (the
usual lattice construction of this test; a lattice has no Poisson noise). The sphere is centred
at (2 R, 2 R, 2 R) in a box of side 4 R (psph's writer keeps coordinates in [0, BoxSize)); the
run's box is open (PeriodicBoundariesOn 0), so BoxSize only states the extent. IDs 1..N.
"""

import argparse

import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import cubic_lattice  # noqa: E402

SIZES = {"ci": 10_000, "small": 100_000, "paper": 1_000_000}
THERMAL_ENERGY = 0.05  # u in units of G M / R (Evrard 1988)


def lattice_cells(particles):
    """Cells per side of a lattice over [-R, R]^3 whose inscribed sphere holds about `particles`
    points: the sphere fills pi / 6 of the cube."""
    return max(2, int(round((6.0 * particles / np.pi) ** (1.0 / 3.0))))


def evrard_positions(particles, radius=1.0):
    """Positions (centred on the origin) of about `particles` points with rho ~ 1 / r inside
    radius: the lattice sphere stretched by r -> R (r / R)^(3/2)."""
    n = lattice_cells(particles)
    pos = cubic_lattice(n, lo=(-radius,) * 3, hi=(radius,) * 3)
    r = np.sqrt(np.einsum("ij,ij->i", pos, pos))
    pos, r = pos[r < radius], r[r < radius]
    return pos * np.sqrt(r / radius)[:, None]  # |x| -> R (|x| / R)^(3/2)


def evrard_sphere(particles, mass=1.0, radius=1.0, g=1.0):
    """The IC arrays: pos (centred at 2 R), vel, mass, u, and the box side 4 R."""
    pos = evrard_positions(particles, radius) + 2.0 * radius
    n = pos.shape[0]
    return {"pos": pos, "vel": np.zeros_like(pos), "mass": np.full(n, mass / n),
            "u": np.full(n, THERMAL_ENERGY * g * mass / radius), "box": 4.0 * radius}


def potential_energy(mass=1.0, radius=1.0, g=1.0):
    """W = -2/3 G M^2 / R of the continuous profile."""
    return -2.0 / 3.0 * g * mass**2 / radius


def main(argv=None):
    """Write the sphere and print N and its energies."""
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--size", choices=SIZES, default="ci", help="particle count by name")
    p.add_argument("--particles", type=int, help="about this many particles (overrides --size)")
    args = p.parse_args(argv)
    ic = evrard_sphere(args.particles or SIZES[args.size])
    n = write_ic(args.output, ic["pos"], ic["vel"], ic["mass"], ic["u"], ic["box"])
    print(f"N = {n}, M = R = G = 1, u = {THERMAL_ENERGY}, W = {potential_energy():.6f} "
          f"(continuous profile), E = {potential_energy() + THERMAL_ENERGY:.6f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
