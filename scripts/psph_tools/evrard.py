"""Analysis of the Evrard (1988) collapse (ics/make_evrard.py, docs/evrard.md): the energies at
the output times, where every particle is synchronised and its potential is that of the current
positions (docs/conservation.md), their largest relative drift, and radial profiles of density,
radial velocity and entropy about the centre of mass.
"""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from psph_tools.conservation import load_conservation  # noqa: E402
from psph_tools.profiles import binned_percentiles, radial_distance, radial_velocity  # noqa: E402

ENERGIES = ("E_kin", "E_th", "E_pot", "E_tot")


def synchronised_energies(output_dir, times):
    """{name: array} of ENERGIES and "time" from conservation.txt at each of times (the output
    times): the last row at that time, the one after the segment's closing kicks."""
    table = load_conservation(Path(output_dir) / "conservation.txt")
    rows = []
    for t in times:
        at = np.flatnonzero(np.abs(table["time"] - t) <= 1e-12 * max(1.0, abs(t)))
        if at.size == 0:
            raise ValueError(f"conservation.txt has no row at the output time {t}")
        rows.append(at[-1])
    rows = np.asarray(rows)
    return {"time": table["time"][rows], **{name: table[name][rows] for name in ENERGIES}}


def snapshot_energies(snap):
    """(E_kin, E_th, E_pot) of a snapshot: sum m v^2 / 2, sum m u, sum m phi / 2."""
    kinetic = 0.5 * float(np.sum(snap.mass * np.einsum("ij,ij->i", snap.vel, snap.vel)))
    thermal = float(np.sum(snap.mass * snap.u))
    if snap.potential is None:
        raise ValueError("the snapshot has no Potential (a run without SelfGravity 1)")
    return kinetic, thermal, 0.5 * float(np.sum(snap.mass * snap.potential))


def energy_drift(total):
    """max |E(t) - E(0)| / |E(0)| over a total-energy history."""
    total = np.asarray(total, dtype=float)
    return float(np.max(np.abs(total - total[0])) / abs(total[0]))


def centre_of_mass(snap):
    """Mass-weighted mean position."""
    return np.average(snap.pos, axis=0, weights=snap.mass)


def radial_profiles(snap, edges, gamma):
    """BinnedProfiles (median, 1%-99%) of density, radial velocity and entropy A = P / rho^gamma
    in the radial bins edges about the centre of mass."""
    centre = centre_of_mass(snap)
    r = radial_distance(snap.pos, centre)
    vr = radial_velocity(snap.pos, snap.vel, centre)
    entropy = snap.pressure / snap.density**gamma
    return {"density": binned_percentiles(r, snap.density, edges),
            "radial velocity": binned_percentiles(r, vr, edges),
            "entropy": binned_percentiles(r, entropy, edges)}


def plot_energies(histories, path, title):
    """One panel per run: E_kin, E_th, E_pot and E_tot against time."""
    fig, axes = plt.subplots(1, len(histories), figsize=(5.2 * len(histories), 4.0),
                             constrained_layout=True, squeeze=False)
    for ax, (label, h) in zip(axes[0], histories.items()):
        for name in ENERGIES:
            ax.plot(h["time"], h[name], "o-" if name == "E_tot" else "-", ms=2.5, label=name)
        ax.set(xlabel="t", ylabel="energy (G M^2 / R)",
               title=f"{label}: max |dE/E| {energy_drift(h['E_tot']):.2e}")
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_profiles(profiles, path, title):
    """label -> radial_profiles(): density, radial velocity and entropy (log r), runs overlaid."""
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 4.0), constrained_layout=True)
    for label, prof in profiles.items():
        for ax, (name, p) in zip(axes, prof.items()):
            ax.plot(p.centres, p.median, "-", lw=1.2, label=label)
            ax.fill_between(p.centres, p.low, p.high, alpha=0.2)
    for ax, name in zip(axes, ("density", "radial velocity", "entropy")):
        log = name != "radial velocity"
        ax.set(xlabel="r", ylabel=name, xscale="log", yscale="log" if log else "linear")
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.savefig(path, dpi=120)
    plt.close(fig)
