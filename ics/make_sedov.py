"""Sedov-Taylor point blast initial conditions of Hopkins (2012), section 4.2.

A periodic box of side 6 kpc holds n^3 equal-mass particles on a cell-centred simple cubic
lattice (--layout lattice) or a glass (--layout glass: the 32^3 unit-cube glass of
ics/make_glass.py, made by psph on first use and cached, scaled to the box and tiled (n/32)^3
times; a glass of n^3 particles when n is not a multiple of 32) at uniform density
n_H = 0.5 cm^-3 (rho0 = n_H m_p) and temperature T = 10 K, with
u = k T / ((gamma - 1) mu m_p) and mu = 1 (the paper does not give mu; mu = 1 makes T and u
interchangeable through one constant). gamma = 5/3. The blast energy E = 6.78e53 erg
(6.78e46 J) is added as extra u to the 64 particles nearest the box centre, in equal shares
(top hat). The paper compares the solution at t = 20 Myr, where the shock is at r ~ 1.19 kpc.

Units are psph's defaults: kpc, 1e10 Msun, km/s (so u is in (km/s)^2, time in kpc/(km/s)).

On a cell-centred lattice the distances from the centre (a cell corner) are degenerate: the 56
nearest particles are unique, but the next shell ties 8 cube corners with 24 other particles.
Ties (equal r to 1e-9 of the spacing) are broken by the smaller max-norm distance, so the top
hat is the central 4 x 4 x 4 cube and keeps the lattice's cubic symmetry (no net momentum).

For runs with psph use --energy 0 (the uniform cold medium) and let psph inject the blast
(params/sedov.param: InjectionEnergy, InjectionParticles; the same 4 x 4 x 4 cube). psph's
injection raises the thermal energy that each formulation conserves by exactly E; a hot spot in
the IC is instead converted to the evolved variable particle by particle, which for
pressure-entropy lowers the entropy of the hot particles' neighbours (their kernel pressure
includes the hot particles) and does not add exactly E.
"""

import argparse

import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.cube_layout import add_layout_arguments, glass_options, layout_positions  # noqa: E402
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import lattice_spacing, support_radius  # noqa: E402
from psph_tools.units import GADGET_UNITS as UNITS  # noqa: E402
from psph_tools.units import PROTON_MASS_G, YEAR_S, specific_energy_from_temperature  # noqa: E402

SIZES = {"ci": 32, "small": 64, "paper": 128}
PAPER = {"box_kpc": 6.0, "n_h_cm3": 0.5, "temperature_k": 10.0, "energy_erg": 6.78e53,
         "n_hot": 64, "gamma": 5.0 / 3.0}


def nearest_to_centre(pos, centre, count, spacing):
    """Indices of the count points nearest centre; exact ties go to the smaller max-norm offset.

    Distances are compared after rounding r^2 / spacing^2 to 1e-9, so that lattice points at
    the same exact distance tie despite roundoff in their coordinates.
    """
    offset = (pos - np.asarray(centre)) / spacing
    r2 = np.round(np.einsum("ij,ij->i", offset, offset), 9)
    chebyshev = np.round(np.max(np.abs(offset), axis=1), 9)
    return np.lexsort((chebyshev, r2))[:count]


def sedov_particles(n, box_kpc=6.0, n_h_cm3=0.5, temperature_k=10.0, energy_erg=6.78e53,
                    n_hot=64, gamma=5.0 / 3.0, num_ngb=32.0, layout="lattice", glass_options=None):
    """Positions, velocities, masses, u and h of the blast (setup in the module docstring).

    Returns a dict with the particle arrays plus the scalars mass, u_background and u_hot, all
    in internal units; sum(m u) = N m u_background + E exactly up to roundoff.
    """
    box = np.full(3, box_kpc)
    pos = layout_positions(layout, n, box_kpc, glass_options)
    rho0 = n_h_cm3 * PROTON_MASS_G / UNITS.density_cgs
    mass = rho0 * box_kpc**3 / pos.shape[0]
    u_background = specific_energy_from_temperature(temperature_k, gamma) / UNITS.specific_energy_cgs
    u_hot = energy_erg / UNITS.energy_erg / (n_hot * mass)
    u = np.full(pos.shape[0], u_background)
    hot = nearest_to_centre(pos, 0.5 * box, n_hot, lattice_spacing(n, (0.0, 0.0, 0.0), box)[0])
    u[hot] += u_hot
    h = np.full(pos.shape[0], support_radius(pos.shape[0] / box_kpc**3, num_ngb))
    return {"pos": pos, "vel": np.zeros_like(pos), "mass": np.full(pos.shape[0], mass), "u": u,
            "h": h, "box": box_kpc, "hot": hot, "rho0": rho0, "u_background": u_background,
            "u_hot": u_hot}


def parse_args(argv):
    """Command line: output path, size or --n, and the physical parameters of the setup."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--size", choices=SIZES, default="small", help="preset n (ci 32, small 64, paper 128)")
    p.add_argument("--n", type=int, help="lattice cells per side (overrides --size)")
    p.add_argument("--box", type=float, default=PAPER["box_kpc"], help="box side [kpc]")
    p.add_argument("--n-h", type=float, default=PAPER["n_h_cm3"], help="hydrogen density [cm^-3]")
    p.add_argument("--temperature", type=float, default=PAPER["temperature_k"], help="T [K]")
    p.add_argument("--energy", type=float, default=PAPER["energy_erg"], help="blast energy [erg]")
    p.add_argument("--n-hot", type=int, default=PAPER["n_hot"], help="particles sharing the energy")
    p.add_argument("--gamma", type=float, default=PAPER["gamma"], help="adiabatic index")
    p.add_argument("--num-ngb", type=float, default=32.0, help="neighbour number for the h guess")
    add_layout_arguments(p)
    return p.parse_args(argv)


def main(argv=None):
    """Generate the Sedov IC file and print N and the energies."""
    args = parse_args(argv)
    n = SIZES[args.size] if args.n is None else args.n
    ic = sedov_particles(n, args.box, args.n_h, args.temperature, args.energy, args.n_hot,
                         args.gamma, args.num_ngb, args.layout, glass_options(args))
    count = write_ic(args.output, ic["pos"], ic["vel"], ic["mass"], ic["u"], ic["box"], ic["h"])
    t20 = 20.0e6 * YEAR_S / UNITS.time_s
    print(f"N = {count} ({n}^3), {args.layout}, m = {ic['mass'][0]:.6e}, rho0 = {ic['rho0']:.6e}, "
          f"u_background = {ic['u_background']:.6e}, u_hot = {ic['u_hot']:.6e} (internal units); "
          f"20 Myr = {t20:.6f} time units")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
