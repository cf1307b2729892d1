"""N-body Hernquist (1990, ApJ 356, 359) halo in equilibrium, collisionless particles (PartType1).

rho(r) = M a / (2 pi r (r + a)^3) (eq. 2), M(<r) = M r^2 / (r + a)^2 (eq. 3),
Phi(r) = -G M / (r + a) (eq. 5). Radii by the inverse of M(<r), truncated at r_max (the mass
fraction r_max^2 / (r_max + a)^2 of the infinite halo, shared equally), isotropic directions.
Velocities from the isotropic distribution function f(E) (eq. 17) by rejection sampling of
p(v) ~ v^2 f(Psi - v^2 / 2) on [0, v_esc]; the DF is that of the untruncated halo, so the
truncated one is in equilibrium up to the missing outer mass (2% at r_max = 100 a).

The halo is centred at (r_max, r_max, r_max) in a box of side 2 r_max (psph's coordinates lie in
[0, BoxSize)); an open box: BoxSize only states the extent. Internal units (kpc, 1e10 Msun,
km/s by default), G from them. IDs 1..N.
"""

import argparse
import os

import h5py
import numpy as np

if not __package__:  # run as a command: ics/command_path.py
    import command_path  # noqa: F401
from psph_tools.units import GADGET_UNITS  # noqa: E402

G_CGS = 6.67430e-8  # CODATA 2018 (as psph's constants.hpp)
N_TYPES = 6


def gravitational_constant(units=GADGET_UNITS):
    """G in internal units: G_cgs M_unit / (L_unit V_unit^2)."""
    return G_CGS * units.mass_g / (units.length_cm * units.velocity_cm_per_s**2)


def enclosed_mass_fraction(x):
    """M(<r) / M at x = r / a (eq. 3)."""
    return x**2 / (1.0 + x) ** 2


def distribution_function(q):
    """Isotropic f(E) of eq. 17 in units G = M = a = 1, q = sqrt(-E) in [0, 1)."""
    q2 = q * q
    return ((3.0 * np.arcsin(q) + q * np.sqrt(1.0 - q2) * (1.0 - 2.0 * q2) * (8.0 * q2 * q2 - 8.0 * q2 - 3.0))
            / (8.0 * np.sqrt(2.0) * np.pi**3 * (1.0 - q2) ** 2.5))


def sample_radii(rng, n, x_max):
    """n radii (units of a) from M(<r) on [0, x_max]: x = sqrt(X) / (1 - sqrt(X))."""
    s = np.sqrt(rng.uniform(0.0, enclosed_mass_fraction(x_max), n))
    return s / (1.0 - s)


def _speed_density(s, psi):
    """p(s) ~ s^2 f(psi (1 - s^2)) for s = v / v_esc (unnormalised, eq. 17)."""
    return s * s * distribution_function(np.sqrt(psi * (1.0 - s * s)))


def _speed_bounds(psi):
    """1.2 x the maximum of p(s) per particle on a grid geometric from the peak's width
    w = sqrt((1 - psi) / psi) (the DF's near-singular core at small r) up to s = 1."""
    w = np.minimum(np.sqrt((1.0 - psi) / psi), 1.0)
    grid = np.minimum(np.exp(np.linspace(0.0, 1.0, 400)[None, :] * -np.log(1e-3 * w)[:, None]) * 1e-3 * w[:, None], 1.0)
    return 1.2 * np.max(_speed_density(grid, psi[:, None]), axis=1)


def sample_speeds(rng, x):
    """|v| / sqrt(G M / a) at radii x by rejection from p(v) ~ v^2 f(Psi - v^2 / 2)."""
    psi = 1.0 / (1.0 + x)  # -Phi (eq. 5)
    bound = _speed_bounds(psi)
    s = np.empty_like(x)
    pending = np.arange(x.size)
    while pending.size:
        trial = rng.uniform(0.0, 1.0, pending.size)
        p = _speed_density(trial, psi[pending])
        if np.any(p > bound[pending]):
            raise RuntimeError("make_hernquist: rejection bound below the speed density")
        accept = rng.uniform(0.0, 1.0, pending.size) * bound[pending] < p
        s[pending[accept]] = trial[accept]
        pending = pending[~accept]
    return s * np.sqrt(2.0 * psi)


def isotropic(rng, lengths):
    """Vectors of the given lengths in isotropic random directions, shape (N, 3)."""
    d = rng.normal(size=(lengths.size, 3))
    return d * (lengths / np.linalg.norm(d, axis=1))[:, None]


def hernquist_halo(n, mass=1.0, scale=1.0, r_max=100.0, g=1.0, seed=1990):
    """Positions (origin-centred), velocities and masses of an n-particle halo; r_max in units of
    the scale length. Returns a dict with pos, vel, mass (the truncated mass shared equally)."""
    rng = np.random.default_rng(seed)
    x = sample_radii(rng, n, r_max)
    v = sample_speeds(rng, x) * np.sqrt(g * mass / scale)
    m = mass * enclosed_mass_fraction(r_max) / n
    return {"pos": isotropic(rng, x * scale), "vel": isotropic(rng, v), "mass": np.full(n, m)}


def write_collisionless_ic(path, pos, vel, mass, box):
    """GADGET-HDF5 file with the particles in /PartType1 (header as gadget_hdf5.write_ic writes
    for gas), via "<path>.tmp" and an atomic rename."""
    n = pos.shape[0]
    counts = np.zeros(N_TYPES, dtype=np.int64)
    counts[1] = n
    tmp = f"{path}.tmp"
    try:
        with h5py.File(tmp, "w") as f:
            h = f.create_group("Header").attrs
            h["NumPart_ThisFile"] = counts.astype(np.int32)
            h["NumPart_Total"] = (counts & 0xFFFFFFFF).astype(np.uint32)
            h["NumPart_Total_HighWord"] = (counts >> 32).astype(np.uint32)
            h["MassTable"] = np.zeros(N_TYPES)
            for name, value in (("Time", 0.0), ("Redshift", 0.0), ("BoxSize", box)):
                h[name] = np.float64(value)
            h["NumFilesPerSnapshot"] = np.int32(1)
            h["Flag_Entropy_ICs"] = np.zeros(N_TYPES, dtype=np.uint32)
            h["Flag_DoublePrecision"] = np.int32(1)
            part = f.create_group("PartType1")
            part.create_dataset("ParticleIDs", data=np.arange(1, n + 1, dtype=np.uint64))
            for name, values in (("Coordinates", pos), ("Velocities", vel), ("Masses", mass)):
                part.create_dataset(name, data=np.asarray(values, dtype=np.float64))
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return n


def main(argv=None):
    """Write the halo and print N, M, a, G and the half-mass radius."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("output", help="IC file to write (HDF5)")
    p.add_argument("--particles", type=int, default=100_000)
    p.add_argument("--mass", type=float, default=100.0, help="M of the untruncated halo (internal units)")
    p.add_argument("--scale", type=float, default=30.0, help="scale length a (internal units)")
    p.add_argument("--r-max", type=float, default=100.0, help="truncation radius in units of a")
    p.add_argument("--seed", type=int, default=1990)
    args = p.parse_args(argv)
    g = gravitational_constant()
    halo = hernquist_halo(args.particles, args.mass, args.scale, args.r_max, g, args.seed)
    side = 2.0 * args.r_max * args.scale
    pos = np.clip(halo["pos"] + 0.5 * side, 0.0, np.nextafter(side, 0.0))
    n = write_collisionless_ic(args.output, pos, halo["vel"], halo["mass"], side)
    print(f"N = {n}, M = {args.mass}, a = {args.scale}, G = {g:.6g}, r_half = "
          f"{(1.0 + np.sqrt(2.0)) * args.scale:.6g} (untruncated)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
