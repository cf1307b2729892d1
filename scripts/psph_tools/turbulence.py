"""Driven-turbulence analysis (docs/turbulence.md): psph's power-spectrum files
(OutputDir/spectra/, docs/snapshot-format.md), the Mach number of snapshots, the energy injection
rate of conservation.txt and how well its energy bookkeeping closes, and the figure of Hopkins (2012) Fig. 9: E(k) k^(5/3) against the
Kolmogorov inertial-range model E(k) = C_K eps^(2/3) k^(-5/3) with the mean h marked.

E(k) is per unit wavenumber: a shell s = round(|k| L / 2 pi) of the file holds E_s, and
E(k_s) = E_s L / (2 pi), so that sum_s E_s = integral E dk.
"""
from dataclasses import dataclass
from pathlib import Path

import h5py
import numpy as np
from scipy import stats

from psph_tools.conservation import load_conservation

# Kolmogorov constant of the 3D energy spectrum, C_K = 1.5 +- 0.1 (Sreenivasan 1995, Phys.
# Fluids 7, 2778, from the one-dimensional constant 0.53 times 55/18).
KOLMOGOROV_CONSTANT = 1.5


@dataclass
class Spectra:
    """One spectra file: shell wavenumbers k (mean |k| of the modes), E(k) per unit k of the
    volume- and mass-weighted velocity, the density power, and the file's attributes."""

    time: float
    box: float
    grid: int
    mean_h: float
    k: np.ndarray
    volume: np.ndarray
    mass: np.ndarray
    density: np.ndarray


def load_spectra(path):
    """Read a psph spectra file; E per unit k (E_s L / 2 pi)."""
    with h5py.File(path, "r") as f:
        a = f.attrs
        box = float(a["BoxSize"])
        per_k = box / (2.0 * np.pi)
        return Spectra(time=float(a["Time"]), box=box, grid=int(a["GridSize"]),
                       mean_h=float(a["MeanSmoothingLength"]), k=f["k"][...],
                       volume=f["VelocityVolumeWeighted"][...] * per_k,
                       mass=f["VelocityMassWeighted"][...] * per_k, density=f["Density"][...])


def spectra_files(output_dir):
    """The spectra files of a run's OutputDir in time order."""
    return sorted(Path(output_dir, "spectra").glob("*_[0-9][0-9][0-9].hdf5"))


def mean_spectra(spectra):
    """The average over a list of Spectra (same grid): a Spectra at the mean time."""
    first = spectra[0]
    mean = {name: np.mean([getattr(s, name) for s in spectra], axis=0)
            for name in ("k", "volume", "mass", "density")}
    return Spectra(time=float(np.mean([s.time for s in spectra])), box=first.box, grid=first.grid,
                   mean_h=float(np.mean([s.mean_h for s in spectra])), **mean)


def compensated(k, e):
    """E(k) k^(5/3): flat in a Kolmogorov inertial range."""
    return e * k ** (5.0 / 3.0)


def kolmogorov_level(epsilon, constant=KOLMOGOROV_CONSTANT):
    """C_K eps^(2/3): the compensated Kolmogorov spectrum for dissipation rate eps per unit mass."""
    return constant * epsilon ** (2.0 / 3.0)


def injection_rate(log, t_start, total_mass=1.0):
    """Driving power per unit mass over t >= t_start: the slope of E_in(t) (least squares) and
    its standard error, from a conservation table (psph_tools.conservation.load_conservation)."""
    window = log["time"] >= t_start
    fit = stats.linregress(log["time"][window], log["E_in"][window])
    return fit.slope / total_mass, fit.stderr / total_mass


def mach_number(snap, sound_speed):
    """rms Mach number of a snapshot of isothermal gas: sqrt(sum m v^2 / sum m) / c_s."""
    v2 = np.sum(snap.mass[:, None] * snap.vel**2) / np.sum(snap.mass)
    return float(np.sqrt(v2) / sound_speed)


def energy_closure(log, times=None):
    """Largest |(E_tot - E_in + E_out)(t) - E_tot(0)| over the rows of a conservation table,
    relative to the energy the driving put in by the end, E_in(t_end) (docs/turbulence.md).
    With `times` (the snapshot times), only the rows at those times: with individual timesteps
    only they are synchronisation points, where every particle's kicks are in E_in and E_out
    (docs/conservation.md)."""
    residual = log["E_tot"] - log["E_in"] + log["E_out"] - log["E_tot"][0]
    if times is not None:
        at = np.isclose(log["time"][:, None], np.asarray(times)[None, :], rtol=1e-12,
                        atol=1e-12).any(axis=1)
        residual = residual[at]
    return float(np.max(np.abs(residual)) / log["E_in"][-1])


def inertial_bounds(spectra, k_drive_max, h_factor=4.0):
    """(lo, hi) of the inertial range: above the driving (k >= 2 pi (k_drive_max + 1) / L) and
    below the dissipation the paper sees at ~4 h (k <= 2 pi / (h_factor h))."""
    return (2.0 * np.pi * (k_drive_max + 1.0) / spectra.box,
            2.0 * np.pi / (h_factor * spectra.mean_h))


def inertial_range(spectra, k_drive_max, h_factor=4.0):
    """Mask of the shells within inertial_bounds. Empty if the resolution leaves none."""
    lo, hi = inertial_bounds(spectra, k_drive_max, h_factor)
    return (spectra.k >= lo) & (spectra.k <= hi) & (spectra.k > 0)


def flatness(k, e, mask):
    """max / min of E(k) k^(5/3) over the masked shells (1 for a Kolmogorov spectrum); nan if
    fewer than two shells."""
    c = compensated(k[mask], e[mask])
    return float(np.max(c) / np.min(c)) if c.size >= 2 else float("nan")


def flat_range(k, e, k_min, k_max, tolerance=1.5):
    """The widest run of consecutive shells with k_min <= k <= k_max over which E(k) k^(5/3)
    stays within a factor `tolerance` (max / min): (k_first, k_last), widest by
    k_last / k_first; None if no two shells qualify. What "a Kolmogorov range visible" means
    without presetting its ends."""
    idx = np.flatnonzero((k >= k_min) & (k <= k_max) & (k > 0))
    c = compensated(k[idx], e[idx])
    best = None
    for a in range(idx.size):
        low = high = c[a]
        for b in range(a + 1, idx.size):
            low, high = min(low, c[b]), max(high, c[b])
            if high > tolerance * low:
                break
            if best is None or k[idx[b]] / k[idx[a]] > best[1] / best[0]:
                best = (float(k[idx[a]]), float(k[idx[b]]))
    return best


def relative_difference(a, b, mask):
    """Largest |a - b| / b over the masked shells (nan if none)."""
    return float(np.max(np.abs(a[mask] - b[mask]) / b[mask])) if np.any(mask) else float("nan")


def plot_compensated(runs, epsilon, path, title="Driven sub-sonic turbulence"):
    """Hopkins (2012) Fig. 9: E(k) k^(5/3) of each run (label -> time-averaged Spectra, volume
    weighted), the Kolmogorov level C_K eps^(2/3) and the mean h of each run (vertical dotted
    line at k = 2 pi / h)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 4.5))
    for label, s in runs.items():
        shells = s.k > 0
        line, = ax.loglog(s.k[shells], compensated(s.k[shells], s.volume[shells]), label=label)
        ax.axvline(2.0 * np.pi / s.mean_h, color=line.get_color(), linestyle=":", linewidth=1)
    if epsilon is not None and epsilon > 0:
        ax.axhline(kolmogorov_level(epsilon), color="k", linestyle="--",
                   label=f"Kolmogorov, $C_K \\epsilon^{{2/3}}$ ($\\epsilon$ = {epsilon:.3g})")
    ax.set_xlabel("k")
    ax.set_ylabel("E(k) k$^{5/3}$")
    ax.set_title(title + " (dotted: k = 2$\\pi$ / mean h)", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_mach_history(histories, path):
    """rms Mach number against time for each run (label -> (times, Mach numbers))."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 3.5))
    for label, (t, mach) in histories.items():
        ax.plot(t, mach, marker="o", markersize=3, label=label)
    ax.set_xlabel("t")
    ax.set_ylabel("rms Mach number")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def run_conservation(output_dir):
    """The run's conservation table."""
    return load_conservation(Path(output_dir) / "conservation.txt")
