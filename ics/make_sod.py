"""3D Sod shock tube initial conditions for psph (periodic box 2 x 0.5 x 0.5, two interfaces).

Layout (dimensionless units; run psph with UnitLength_in_cm = UnitMass_in_g =
UnitVelocity_in_cm_per_s = 1):
  dense gas  rho = 1,     P = 1,   v = 0  for 0 <= x < 1
  light gas  rho = 0.125, P = 0.1, v = 0  for 1 <= x < 2
gamma = 5/3 by default. The main interface is at x = 1 (dense on the left); because the box is
periodic there is a second, mirrored interface at x = 0 = 2. The Riemann fan of the x = 1
interface fills 0.5 < x < 1.5 until the waves of the two interfaces meet (t ~ 0.27 for
gamma = 5/3; psph_tools.riemann.sod_tube_valid_until), which is the window plot_sod.py uses.

Particles have equal masses and sit on BCC lattices: n_left cells across the 0.5 width in the
dense region, n_left / 2 in the light one (spacing ratio 2, number density ratio 8). The dense
region holds 4 n_left^3 particles, the light region n_left^3 / 2.

--cross-section W makes the tube 2 x W x W with the same lattice spacings (n_left still counts
cells per 0.5; n_left W / 0.5 and half of it must be whole numbers). On a perfect lattice the
flow is planar, so a narrower tube gives the same per-particle profiles at a fraction of the
cost, as long as the largest kernel support (0.075 in the light gas at n_left 24) stays below
half the side W (docs/sod.md).

u is P / ((gamma - 1) rho) with rho the nominal density of each region, unless
--kernel-consistent-u: then rho is the density psph's kernel sum gives on the region's BCC
lattice (cubic spline, the --num-ngb neighbours; 0.69% below the nominal density at 48), so that
the code's P = (gamma - 1) u rho_kernel starts at the intended 1 and 0.1 instead of 0.69% low
(docs/sod.md). The thermal energy sum m u is then higher than the nominal P V / (gamma - 1) by
the same factor: the kernel volumes m / rho_kernel of the particles add up to more than the box.
"""

import argparse

import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import bcc_lattice, support_radius, wrap_into_box  # noqa: E402
from psph_tools.lattice_kernel_sums import bcc_kernel_density_ratio  # noqa: E402

BOX = (2.0, 0.5, 0.5)
INTERFACE_X = 1.0
DENSE = {"rho": 1.0, "p": 1.0}
LIGHT = {"rho": 0.125, "p": 0.1}
SIZES = {"ci": 8, "small": 16, "paper": 24}  # n_left; "paper": 55296 dense particles


def cross_section_cells(n_left, cross_section):
    """Dense-gas BCC cells across a cross-section side of the given width at the spacing of
    n_left cells per 0.5; raises unless the dense and the light lattice both fit a whole number
    of cells."""
    cells = n_left * cross_section / BOX[1]
    if n_left < 2 or n_left % 2:
        raise ValueError(f"n_left must be an even integer >= 2, got {n_left}")
    if cells < 2 or abs(cells - round(cells)) > 1e-9 or round(cells) % 2:
        raise ValueError(f"cross-section {cross_section} holds {cells} dense cells at n_left "
                         f"{n_left}: it must be an even whole number")
    return int(round(cells))


def sod_particles(n_left, gamma=5.0 / 3.0, num_ngb=32.0, perturbation=0.0, seed=1,
                  kernel_consistent_u=False, cross_section=BOX[1]):
    """Positions, velocities, masses, u and h of the Sod tube (layout in the module docstring),
    and its box.

    Masses are equal: m = rho_dense V_dense / N_dense, so the light region's density is
    N_light m / V_light = rho_dense / 8 = 0.125. u = P / ((gamma - 1) rho) per region, rho the
    nominal density or, with kernel_consistent_u, the lattice's kernel density (docstring).
    """
    cells = cross_section_cells(n_left, cross_section)
    rng = np.random.default_rng(seed)
    width = cross_section
    box = (BOX[0], width, width)
    dense = bcc_lattice((2 * n_left, cells, cells), (0.0, 0.0, 0.0), (INTERFACE_X, width, width),
                        perturbation, rng)
    half = cells // 2
    light = bcc_lattice((n_left, half, half), (INTERFACE_X, 0.0, 0.0), box, perturbation, rng)
    pos = wrap_into_box(np.concatenate([dense, light]), box)
    n_dense = dense.shape[0]
    mass = DENSE["rho"] * INTERFACE_X * width * width / n_dense
    is_dense = np.arange(pos.shape[0]) < n_dense
    rho = np.where(is_dense, DENSE["rho"], LIGHT["rho"])
    rho_u = rho * bcc_kernel_density_ratio(num_ngb) if kernel_consistent_u else rho
    u = np.where(is_dense, DENSE["p"], LIGHT["p"]) / ((gamma - 1.0) * rho_u)
    h = support_radius(rho / mass, num_ngb)
    return {"pos": pos, "vel": np.zeros_like(pos), "mass": np.full(pos.shape[0], mass), "u": u,
            "h": h, "n_dense": n_dense, "box": box}


def parse_args(argv):
    """Command line: output path, size or --n-left, gamma, neighbour number, perturbation,
    cross-section."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--size", choices=SIZES, default="small", help="preset n_left (ci 8, small 16, paper 24)")
    p.add_argument("--n-left", type=int, help="BCC cells across the 0.5 width in the dense gas (even)")
    p.add_argument("--gamma", type=float, default=5.0 / 3.0, help="adiabatic index (default 5/3)")
    p.add_argument("--num-ngb", type=float, default=32.0, help="neighbour number for the h guess")
    p.add_argument("--perturbation", type=float, default=0.0,
                   help="random displacement amplitude, as a fraction of each region's BCC cell side")
    p.add_argument("--seed", type=int, default=1, help="random seed for --perturbation")
    p.add_argument("--cross-section", type=float, default=BOX[1],
                   help="side of the tube's square cross-section (default 0.5), same lattice "
                        "spacings: a cheaper planar proxy (module docstring)")
    p.add_argument("--kernel-consistent-u", action="store_true",
                   help="u from the lattice's cubic-spline kernel density at --num-ngb, so that "
                        "psph's initial P is the intended one (module docstring)")
    return p.parse_args(argv)


def main(argv=None):
    """Generate the Sod IC file and print the particle counts."""
    args = parse_args(argv)
    n_left = SIZES[args.size] if args.n_left is None else args.n_left
    ic = sod_particles(n_left, args.gamma, args.num_ngb, args.perturbation, args.seed,
                       args.kernel_consistent_u, args.cross_section)
    n = write_ic(args.output, ic["pos"], ic["vel"], ic["mass"], ic["u"], ic["box"], ic["h"])
    print(f"N = {n} ({ic['n_dense']} dense, {n - ic['n_dense']} light), n_left = {n_left}, "
          f"m = {ic['mass'][0]:.6e}; run with UnitLength_in_cm = UnitMass_in_g = "
          f"UnitVelocity_in_cm_per_s = 1")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
