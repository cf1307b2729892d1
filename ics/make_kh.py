"""Kelvin-Helmholtz initial conditions of Hopkins (2012), section 4.3: the Wengen setup
(Agertz et al. 2007) and the variants of the paper's Fig. 5 and Fig. 6.

Wengen setup: a periodic box of 256 x 256 x 16 kpc (here [0, L) on each axis; the paper centres
it on the origin). The dense phase (rho_1, T_1, v_x = v_1 = -40 km/s) fills the central half
64 <= y < 192 kpc, the light phase (rho_2 = rho_1 / 2, T_2 = 2 T_1, v_x = v_2 = +40 km/s) the
rest, at one pressure, with T chosen so that c_s,2 = 8 |v_2|. (The transcription's "|y| < 4"
is the central half of the box, |y| < 64 kpc, of the Wengen files.) The instability is seeded
by v_y = dv_y sin(2 pi x / lambda) exp(-2 pi d / lambda), d the distance to the nearest
interface, dv_y = 4 km/s, lambda = 128 kpc: the seed decays away from the interfaces as the
linear eigenmode does, and has the same sign at both interfaces (by the y-mirror symmetry of
the layers the two then grow in phase).

Particles sit on lattices of equal mass: the dense phase on a BCC lattice and the light phase on
a cubic lattice of the same cell (exactly half the number density; the two match plane by plane
at the interface, which a BCC light phase of cell 2^(1/3) does not: that raised the v_y noise
at the interfaces from ~3 to ~6-10 km/s at ci with the cubic spline, docs/kh.md). layout =
"bcc" puts the light phase on a BCC lattice too: with the Wendland C2 kernel at 100 neighbours
the seeded mode grows faster on it (0.83 of linear against 0.76 for BCC / cubic, docs/kh.md).
With the cubic spline these lattices are unstable at the paper's 32 neighbours: 0.5 km/s of
random velocities on a periodic block at the ci spacing grow to ~5 km/s (the size of the seed)
within 0.4 tau_KH, for BCC at 32 and 40 and cubic at 32-48 neighbours, not for BCC at 48 or 64
(docs/kh.md). The paper's run has
~10^6 particles. rho_2 = 1e-4 (1e6 Msun kpc^-3) sets only the mass scale: without gravity or
cooling the flow is unchanged by rho -> a rho at fixed sound speed. gamma = 5/3.

The Wengen seed (v_y only) is not a mode of the flow: half of it is compressive and leaves as
sound waves. seed = "eigenmode" seeds instead the growing mode of the incompressible vortex
sheet (eigenmode_seed: displaced interface and potential flow on both sides), which grows at
sigma from t = 0. layout = "glass" replaces the lattices by two psph glasses of 32 neighbours
(ics/make_glass.py, cached; one block of 16 kpc per phase, tiled by ics/tiling.py).

Fig. 5 variant ("fig5"): particle number, density, sound speed, pressure, shear velocity and
perturbation amplitude multiplied by 0.5, 2, 2, 8, 0.5, 0.5. Fig. 6 variant ("fig6"): density
contrast 20 instead of 2 (the light phase as in the Wengen setup, rho_1 = 20 rho_2, T_1 =
T_2 / 20) and dense particles 4 times as massive as light ones (number density ratio 5): the
lattice cells are rounded to whole cells per region and the masses set so each phase has its
density exactly; the actual mass ratio is printed (4 to within the rounding).

The thermal state is written as the entropic function A = P / rho^gamma of each phase (the
Entropy dataset), so that psph's entropy formulations start from the sharp two-phase A rather
than from A computed with a kernel-smoothed density at the interface; --thermal u writes u
instead (needed by pressure-energy, which evolves u).

Internal units: kpc, 1e10 Msun, km/s. Particle IDs: the dense phase first (1..N_dense).
"""

import argparse
from dataclasses import dataclass, replace

import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from ics.gadget_hdf5 import write_ic  # noqa: E402
from ics.lattice import fill_region, phase_mass, support_radius, wrap_into_box  # noqa: E402
from ics.make_glass import fill_with_glass  # noqa: E402
from psph_tools.kh import kh_timescale  # noqa: E402

BOX = (256.0, 256.0, 16.0)
SIZE_FRACTION = {"ci": 0.05, "small": 0.25, "paper": 1.0}  # of each variant's paper count
LAYOUTS = ("lattice", "bcc", "glass")


@dataclass(frozen=True)
class KhSetup:
    """One KH configuration (module docstring); velocities in km/s, densities internal."""

    particles: int = 1_000_000
    rho_light: float = 1.0e-4
    contrast: float = 2.0          # rho_1 / rho_2
    sound_speed_light: float = 320.0
    shear: float = 40.0            # v_2 = -v_1
    perturbation: float = 4.0      # dv_y
    wavelength: float = 128.0
    mass_ratio: float = 1.0        # dense particle mass / light particle mass
    gamma: float = 5.0 / 3.0
    box: tuple = BOX
    seed: str = "wengen"           # "wengen" (v_y only) or "eigenmode" (see eigenmode_seed)
    layout: str = "lattice"        # "lattice" or "bcc" (phase_lattices), "glass" (phase_glasses)

    @property
    def rho_dense(self):
        return self.contrast * self.rho_light

    @property
    def pressure(self):
        """P = rho_2 c_2^2 / gamma, the same in both phases."""
        return self.rho_light * self.sound_speed_light**2 / self.gamma

    @property
    def interfaces(self):
        """y of the two interfaces, a quarter and three quarters up the box."""
        return (0.25 * self.box[1], 0.75 * self.box[1])

    @property
    def tau_kh(self):
        """e-folding time 1 / sigma of the seeded mode (psph_tools.kh)."""
        return kh_timescale(self.rho_dense, self.rho_light, 2.0 * self.shear, self.wavelength)


VARIANTS = {
    "wengen": KhSetup(),
    "fig5": KhSetup(particles=500_000, rho_light=2.0e-4, sound_speed_light=640.0, shear=20.0,
                    perturbation=2.0),
    "fig6": KhSetup(contrast=20.0, mass_ratio=4.0),
}


def setup_for(variant, size):
    """The variant's KhSetup with the particle count of the size preset."""
    base = VARIANTS[variant]
    return replace(base, particles=int(round(base.particles * SIZE_FRACTION[size])))


def phase_lattices(setup):
    """Dense (BCC) and light lattice points: cubic for layout "lattice", BCC for "bcc". With
    m_d = mass_ratio m_l the number densities are n_d = contrast / mass_ratio * n_l; the total
    count fixes n_l, and the dense cells are those nearest to that ratio
    (lattice.cells_for_count)."""
    lx, ly, lz = setup.box
    half = lx * 0.5 * ly * lz  # each phase fills half the box
    ratio = setup.contrast / setup.mass_ratio
    n_light = setup.particles / (half * (1.0 + ratio))
    y1, y2 = setup.interfaces
    light_kind = "bcc" if setup.layout == "bcc" else "cubic"
    light = fill_region((0.0, y2, 0.0), (lx, y2 + ly - (y2 - y1), lz), n_light, light_kind)
    dense = fill_region((0.0, y1, 0.0), (lx, y2, lz), None, "bcc", count=ratio * light.shape[0])
    return dense, wrap_into_box(light, setup.box), half


def phase_glasses(setup):
    """Dense and light points from two cached psph glasses (ics/make_glass.py, 32 neighbours),
    one block through the box depth per phase, tiled over each phase (ics/tiling.py)."""
    lx, ly, lz = setup.box
    half = lx * 0.5 * ly * lz
    ratio = setup.contrast / setup.mass_ratio
    n_light = setup.particles / (half * (1.0 + ratio))
    y1, y2 = setup.interfaces
    phases = []
    for n, lo, hi in ((ratio * n_light, (0.0, y1, 0.0), (lx, y2, lz)),
                      (n_light, (0.0, y2, 0.0), (lx, y2 + ly - (y2 - y1), lz))):
        phases.append(fill_with_glass(lo, hi, n, round(n * lz**3)))
    return phases[0], wrap_into_box(phases[1], setup.box), half


def seed_velocity(setup, pos):
    """v_x of each phase and the seeded v_y (module docstring)."""
    k = 2.0 * np.pi / setup.wavelength
    y1, y2 = setup.interfaces
    distance = np.minimum(np.abs(pos[:, 1] - y1), np.abs(pos[:, 1] - y2))
    vel = np.zeros_like(pos)
    vel[:, 1] = setup.perturbation * np.sin(k * pos[:, 0]) * np.exp(-k * distance)
    return vel


def eigenmode_side(setup, pos, is_dense):
    """Per particle: distance d to the nearest interface, whether that is the lower one, and
    U_j - c_r, the phase's velocity in the frame of the incompressible vortex-sheet mode, c_r = (rho_1 U_1 + rho_2 U_2) / (rho_1 + rho_2)
    (Chandrasekhar 1961, eq. 101.18)."""
    y1, y2 = setup.interfaces
    lower = np.abs(pos[:, 1] - y1) <= np.abs(pos[:, 1] - y2)
    distance = np.where(lower, np.abs(pos[:, 1] - y1), np.abs(pos[:, 1] - y2))
    u_dense, u_light = -setup.shear, setup.shear
    c_r = (setup.rho_dense * u_dense + setup.rho_light * u_light) / (setup.rho_dense + setup.rho_light)
    return distance, lower, np.where(is_dense, u_dense, u_light) - c_r


def eigenmode_seed(setup, pos, is_dense):
    """Positions and velocities of the growing incompressible vortex-sheet mode (Chandrasekhar
    1961, section 101) at both interfaces: interface displacement xi = xi_0 cos(kx) with
    xi_0 = dv_y / sigma, potential flow v = grad phi on each side, |phi| ~ e^{-k d}; returns
    (displaced positions, velocity perturbation). On each side (kinematic condition, eq. 101.6)
    v_y = xi_0 [sigma cos(kx) - k (U - c_r) sin(kx)] e^{-k d} at the lower interface; the upper
    one is minus its mirror image y -> 2 y_c - y, so that v_y has the same sign at both (as the
    seed of seed_velocity) and the two grow in phase."""
    k = 2.0 * np.pi / setup.wavelength
    sigma = 1.0 / setup.tau_kh
    xi0 = setup.perturbation / sigma
    distance, lower, du = eigenmode_side(setup, pos, is_dense)
    # x components change sign with y - y_interface and between the interfaces, y ones do not.
    side = np.where(is_dense, 1.0, -1.0) * np.where(lower, 1.0, -1.0)
    decay = np.exp(-k * distance)
    kx = k * pos[:, 0]
    moved = pos.copy()
    # Lagrangian displacement of the mode: divergence-free, xi_y = xi0 cos(kx) e^{-kd}.
    moved[:, 1] += xi0 * np.cos(kx) * decay
    moved[:, 0] += side * xi0 * np.sin(kx) * decay
    vel = np.zeros_like(pos)
    vel[:, 1] = xi0 * (sigma * np.cos(kx) - k * du * np.sin(kx)) * decay
    vel[:, 0] = side * xi0 * (sigma * np.sin(kx) + k * du * np.cos(kx)) * decay
    return moved, vel


def kh_particles(setup, num_ngb=32.0):
    """Positions, velocities, masses, u, h of a KhSetup, the dense phase first.

    Raises ValueError if a phase's kernel support reaches half the box depth (L_z / 2), which
    the minimum-image neighbour search cannot represent: use more particles or fewer neighbours.
    """
    dense, light, half = (phase_glasses if setup.layout == "glass" else phase_lattices)(setup)
    pos = np.concatenate([dense, light])
    is_dense = np.arange(pos.shape[0]) < dense.shape[0]
    rho = np.where(is_dense, setup.rho_dense, setup.rho_light)
    masses = (phase_mass(setup.rho_dense, (0, 0, 0), (half, 1, 1), dense.shape[0]),
              phase_mass(setup.rho_light, (0, 0, 0), (half, 1, 1), light.shape[0]))
    mass = np.where(is_dense, *masses)
    h = support_radius(rho / mass, num_ngb)
    if h.max() >= 0.5 * setup.box[2]:
        raise ValueError(f"kernel support {h.max():.3g} kpc >= half the box depth "
                         f"{0.5 * setup.box[2]:g} kpc: use more particles or a smaller DesNumNgb")
    if setup.seed == "eigenmode":
        pos, vel = eigenmode_seed(setup, pos, is_dense)
        pos = wrap_into_box(pos, setup.box)
    else:
        vel = seed_velocity(setup, pos)
    vel[:, 0] += np.where(is_dense, -setup.shear, setup.shear)
    u = setup.pressure / ((setup.gamma - 1.0) * rho)
    entropy = setup.pressure / rho**setup.gamma  # P = A rho^gamma per phase: sharp at the interface
    return {"pos": pos, "vel": vel, "mass": mass, "u": u, "entropy": entropy, "h": h,
            "n_dense": int(dense.shape[0]), "mass_ratio": masses[0] / masses[1]}


def parse_args(argv):
    """Command line: output path, variant, size or --particles, neighbour number."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--variant", choices=VARIANTS, default="wengen", help="setup (default wengen)")
    p.add_argument("--size", choices=SIZE_FRACTION, default="small",
                   help="fraction of the paper's particle count: ci 0.05, small 0.25, paper 1")
    p.add_argument("--particles", type=int, help="approximate particle count (overrides --size)")
    p.add_argument("--num-ngb", type=float, default=32.0, help="neighbour number of the run (h guess)")
    p.add_argument("--seed", choices=("wengen", "eigenmode"), default="wengen",
                   help="v_y only (Wengen, default) or the growing vortex-sheet mode")
    p.add_argument("--layout", choices=LAYOUTS, default="lattice",
                   help="BCC dense / cubic light lattices (lattice, default), BCC / BCC (bcc), or "
                        "tiled psph glasses (glass: ics/make_glass.py; runs psph once)")
    p.add_argument("--thermal", choices=("entropy", "u"), default="entropy",
                   help="write A (Entropy, default) or u (InternalEnergy; for pressure-energy)")
    return p.parse_args(argv)


def main(argv=None):
    """Write the KH IC file and print N, the masses and tau_KH."""
    args = parse_args(argv)
    setup = replace(setup_for(args.variant, args.size), seed=args.seed, layout=args.layout)
    if args.particles is not None:
        setup = replace(setup, particles=args.particles)
    ic = kh_particles(setup, args.num_ngb)
    entropy = args.thermal == "entropy"
    n = write_ic(args.output, ic["pos"], ic["vel"], ic["mass"], ic["entropy" if entropy else "u"],
                 setup.box, ic["h"], entropy)
    print(f"N = {n} ({ic['n_dense']} dense, IDs 1..{ic['n_dense']}), mass ratio dense/light "
          f"{ic['mass_ratio']:.4f}, P = {setup.pressure:.6e}, tau_KH = {setup.tau_kh:.6f} time units")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
