"""Blob test initial conditions (Agertz et al. 2007; Hopkins 2012, section 4.4): a uniform cloud
in pressure equilibrium with a hotter, thinner medium that streams past it at Mach 2.7.

Periodic box 2000 x 2000 x 6000 kpc ([0, L) here; the paper centres it on the origin), cloud of
radius R = 197 kpc (Agertz et al. 2007) centred at (1000, 1000, 1000) kpc, i.e. at z = -2000 kpc
in the paper's coordinates. Density contrast chi = rho_c / rho_a = 10 and T_a / T_c = 10 (one
pressure). The ambient gas has T_a = 1e7 K (mu = 1: c_a = 371 km/s) and moves along +z at
v = 2.7 c_a; the cloud is at rest. rho_a = 1e-6 (1e4 Msun kpc^-3) sets only the mass scale.
gamma = 5/3.

Equal-mass particles: the ambient gas on a cubic lattice tiling the box with the cloud's sphere
cut out, the cloud on a cubic lattice centred on the cloud, of a spacing within 5% of a / chi^(1/3)
chosen so that count x mass / volume is as near chi rho_a as whole particles allow (printed).
The paper's run has 9.6e6 particles.

Sizes: ci 4e4 (552 cloud particles, the cloud's radius 2.5 kernel supports: it shows the
ordering of the schemes, not Fig. 8's rates), small 1.6e5 (1.55e5 realised, 2008 in the cloud),
paper 9.6e6. small was 1.2e6. Measured on this project's 2-core machine (docs/blob.md), a
pressure-entropy run to 5 tau_KH costs about 290 CPU-s at ci, and the particle updates grow as
N^(4/3). So 1.2e6 would cost about 7 CPU-h per run. At 1.6e5 a measured run to 1 tau_KH cost
4.8 CPU-min, which extrapolates to about 31 CPU-min to 5 tau_KH, the budget of a small run.
That size puts 2008 particles in the cloud (radius 4.0 kernel supports, 2.5 at ci).

The thermal state is written as the entropic function
A = P / rho^gamma of each phase (Entropy dataset; --thermal u writes u, for pressure-energy).
Internal units: kpc, 1e10 Msun, km/s. IDs: the cloud first (1..N_cloud).
"""

import argparse
from dataclasses import dataclass, replace

import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import cubic_lattice, fill_region, inside_sphere, support_radius  # noqa: E402
from psph_tools.blob import blob_kh_time  # noqa: E402
from psph_tools.units import GADGET_UNITS, specific_energy_from_temperature  # noqa: E402

SIZES = {"ci": 40_000, "small": 160_000, "paper": 9_600_000}  # docstring: why small is 1.6e5


@dataclass(frozen=True)
class BlobSetup:
    """The blob configuration (module docstring)."""

    particles: int = 9_600_000
    box: tuple = (2000.0, 2000.0, 6000.0)
    centre: tuple = (1000.0, 1000.0, 1000.0)
    radius: float = 197.0
    contrast: float = 10.0
    mach: float = 2.7
    ambient_temperature: float = 1.0e7
    rho_ambient: float = 1.0e-6
    gamma: float = 5.0 / 3.0

    @property
    def u_ambient(self):
        """u of the ambient gas (mu = 1), internal units."""
        u_cgs = specific_energy_from_temperature(self.ambient_temperature, self.gamma)
        return u_cgs / GADGET_UNITS.specific_energy_cgs

    @property
    def sound_speed_ambient(self):
        """c_a = sqrt(gamma (gamma - 1) u_a)."""
        return np.sqrt(self.gamma * (self.gamma - 1.0) * self.u_ambient)

    @property
    def wind_speed(self):
        return self.mach * self.sound_speed_ambient

    @property
    def rho_cloud(self):
        return self.contrast * self.rho_ambient

    @property
    def tau_kh(self):
        """The KH time of the cloud (psph_tools.blob.blob_kh_time)."""
        return blob_kh_time(self.radius, self.contrast, self.wind_speed)


def ambient_spacing(setup):
    """Cubic-lattice spacing a of the ambient gas that gives setup.particles in total:
    N = (V_box - V_c) / a^3 + chi V_c / a^3."""
    v_cloud = 4.0 / 3.0 * np.pi * setup.radius**3
    return np.cbrt((np.prod(setup.box) + (setup.contrast - 1.0) * v_cloud) / setup.particles)


def cloud_lattice(setup, spacing):
    """Cubic-lattice points of the given spacing centred on the cloud, inside its sphere."""
    cells = int(np.ceil(2.0 * setup.radius / spacing))
    half = 0.5 * cells * spacing
    lo, hi = np.subtract(setup.centre, half), np.add(setup.centre, half)
    points = cubic_lattice(cells, lo, hi)
    return points[inside_sphere(points, setup.centre, setup.radius)]


def matched_cloud(setup, nominal_spacing, count):
    """The cloud lattice whose spacing, within 5% of nominal, puts the count nearest to count
    points inside the sphere (so that count x mass / volume is the cloud density)."""
    best = None
    for spacing in nominal_spacing * np.linspace(0.95, 1.05, 101):
        points = cloud_lattice(setup, spacing)
        if best is None or abs(points.shape[0] - count) < abs(best.shape[0] - count):
            best = points
    return best


def blob_particles(setup, num_ngb=32.0):
    """Positions, velocities, masses, u and h of the blob setup, the cloud first."""
    a = ambient_spacing(setup)
    ambient = fill_region((0.0, 0.0, 0.0), setup.box, a**-3.0, "cubic")
    mass = setup.rho_ambient * np.prod(setup.box) / ambient.shape[0]  # before the cut: exact
    ambient = ambient[~inside_sphere(ambient, setup.centre, setup.radius)]
    v_cloud = 4.0 / 3.0 * np.pi * setup.radius**3
    cloud = matched_cloud(setup, a / np.cbrt(setup.contrast), setup.rho_cloud * v_cloud / mass)
    pos = np.concatenate([cloud, ambient])
    in_cloud = np.arange(pos.shape[0]) < cloud.shape[0]
    vel = np.zeros_like(pos)
    vel[~in_cloud, 2] = setup.wind_speed
    u = np.where(in_cloud, setup.u_ambient / setup.contrast, setup.u_ambient)
    rho = np.where(in_cloud, setup.rho_cloud, setup.rho_ambient)
    h = support_radius(rho / mass, num_ngb)
    entropy = (setup.gamma - 1.0) * u * rho ** (1.0 - setup.gamma)  # A = P / rho^gamma per phase
    return {"pos": pos, "vel": vel, "mass": np.full(pos.shape[0], mass), "u": u, "entropy": entropy,
            "h": h, "n_cloud": int(cloud.shape[0]), "cloud_density": cloud.shape[0] * mass / v_cloud}


def parse_args(argv):
    """Command line: output path, size or --particles, neighbour number."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--size", choices=SIZES, default="small",
                   help="particle count: ci 4e4, small 1.6e5, paper 9.6e6 (the paper's)")
    p.add_argument("--particles", type=int, help="approximate particle count (overrides --size)")
    p.add_argument("--num-ngb", type=float, default=32.0, help="neighbour number of the run (h guess)")
    p.add_argument("--thermal", choices=("entropy", "u"), default="entropy",
                   help="write A (Entropy, default) or u (InternalEnergy; for pressure-energy)")
    return p.parse_args(argv)


def main(argv=None):
    """Write the blob IC file and print N, the cloud's realised density and tau_KH."""
    args = parse_args(argv)
    setup = replace(BlobSetup(), particles=args.particles or SIZES[args.size])
    ic = blob_particles(setup, args.num_ngb)
    entropy = args.thermal == "entropy"
    n = write_ic(args.output, ic["pos"], ic["vel"], ic["mass"], ic["entropy" if entropy else "u"],
                 setup.box, ic["h"], entropy)
    print(f"N = {n} ({ic['n_cloud']} cloud, IDs 1..{ic['n_cloud']}), cloud density "
          f"{ic['cloud_density'] / setup.rho_cloud:.4f} x chi rho_a, wind {setup.wind_speed:.1f} km/s, "
          f"tau_KH = {setup.tau_kh:.6f} time units")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
