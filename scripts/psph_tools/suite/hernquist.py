"""N-body Hernquist (1990) halo in equilibrium (ics/make_hernquist.py; docs/gravity.md): M = a =
G = 1, truncated at 100 a, collisionless particles (PartType1) only, an open box, one MPI rank.

Checks the issue's criterion: the density profile outside 3 softening lengths stays that of the
equilibrium within Poisson noise over 10 dynamical times at the half-mass radius. At each output
(every dynamical time) the counts in 12 shells from 3 eps to 10 a against the analytic truncated
profile: chi^2 below its 99.9% point and every shell within 4 sqrt(expected)
(psph_tools/hernquist.py argues both). Also the relative drift of the total energy at the output
times. Figures: the density profile at the start and the end with the analytic one, and chi^2 and
the energy drift against time.
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ics import make_hernquist  # noqa: E402
from psph_tools import evrard, hernquist  # noqa: E402
from psph_tools.suite.problem import Problem, RunSpec  # noqa: E402
from psph_tools.suite.runner import run_summary  # noqa: E402

MASS, SCALE, R_MAX, G = 1.0, 1.0, 100.0, 1.0
DYNAMICAL_TIMES = 10
# Particles and Plummer-equivalent softening: eps small against a (the cusp is tested from
# 3 eps out), halved per decade of N.
SIZES = {"ci": (10_000, 0.02), "small": (100_000, 0.01), "paper": (1_000_000, 0.005)}
Z_LIMIT = 4.0
FIGURES = ("hernquist_profile.png", "hernquist_stability.png")


def hernquist_ic_writer(particles, seed=1990):
    """A function writing the make_hernquist.py halo of `particles` particles (M = a = G = 1,
    centred in a box of side 2 r_max) to a path."""
    def write(path):
        halo = make_hernquist.hernquist_halo(particles, MASS, SCALE, R_MAX, G, seed)
        side = 2.0 * R_MAX * SCALE
        pos = np.clip(halo["pos"] + 0.5 * side, 0.0, np.nextafter(side, 0.0))
        make_hernquist.write_collisionless_ic(path, pos, halo["vel"], halo["mass"], side)
    return write


def hernquist_params(softening, dynamical_times=DYNAMICAL_TIMES, **extra):
    """psph parameters: G = 1, open box, SofteningHalo, snapshots every dynamical time."""
    t_dyn = hernquist.dynamical_time(MASS, SCALE, G)
    return {"TimeBegin": 0.0, "TimeMax": dynamical_times * t_dyn, "TimeBetSnapshot": t_dyn,
            "PeriodicBoundariesOn": 0, "SelfGravity": 1, "GravityConstantInternal": G,
            "SofteningHalo": softening, "IndividualTimesteps": 1, **extra}


def stability(snapshots, softening):
    """Per snapshot: time in dynamical times, chi^2, largest |z|; and the shells' data."""
    t_dyn = hernquist.dynamical_time(MASS, SCALE, G)
    edges = hernquist.profile_edges(softening, SCALE)
    rows, shells = [], []
    for path in snapshots:
        time, pos, _, mass, _ = hernquist.load_collisionless(path)
        s = hernquist.shell_statistics(pos, mass, edges, SCALE, R_MAX)
        rows.append({"time": time, "dynamical_times": time / t_dyn, "chi2": s["chi2"],
                     "max_abs_z": float(np.max(np.abs(s["z"])))})
        shells.append(s)
    return rows, shells, edges


def energies(snapshots, output):
    """Total energies at the output times (conservation.txt) and their largest relative drift."""
    times = [hernquist.load_collisionless(p)[0] for p in snapshots]
    e = evrard.synchronised_energies(output, times)["E_tot"]
    return times, e, evrard.energy_drift(e)


def plot_profile(shells, edges, times, particle_mass, path, title):
    """Density of the first and last snapshot's shells, with Poisson errors, and the analytic
    profile rho = M a / (2 pi r (r + a)^3) (eq. 2)."""
    r = np.sqrt(edges[1:] * edges[:-1])
    volume = 4.0 / 3.0 * np.pi * np.diff(edges**3)
    fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
    fine = np.geomspace(edges[0], edges[-1], 200)
    ax.plot(fine, MASS * SCALE / (2.0 * np.pi * fine * (fine + SCALE) ** 3), "k--", lw=1.0,
            label="Hernquist (1990), eq. 2")
    for k in (0, -1):
        n = shells[k]["counts"]
        ax.errorbar(r, particle_mass * n / volume, yerr=particle_mass * np.sqrt(n) / volume,
                    fmt="o", ms=3, capsize=2, label=f"t = {times[k]:.3g}")
    ax.set(xscale="log", yscale="log", xlabel="r / a", ylabel="density", title=title)
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_stability(rows, energy, limit, path, title):
    """chi^2 per output time against its 99.9% point, and the relative energy drift."""
    t = [row["dynamical_times"] for row in rows]
    fig, (a, b) = plt.subplots(2, 1, figsize=(6.4, 6.0), sharex=True, constrained_layout=True)
    a.plot(t, [row["chi2"] for row in rows], "o-", ms=3, label="chi^2 of the shells")
    a.axhline(limit, color="k", ls="--", lw=1.0, label="99.9% point")
    a.set(ylabel="chi^2", title=title)
    a.legend(fontsize=8)
    b.plot(t, (np.asarray(energy) - energy[0]) / abs(energy[0]), "o-", ms=3)
    b.set(xlabel="t / t_dyn(r_1/2)", ylabel="(E - E_0) / |E_0|")
    fig.savefig(path, dpi=120)
    plt.close(fig)


class Hernquist(Problem):
    name = "hernquist"
    title = "Hernquist (1990) halo: N-body equilibrium over 10 dynamical times"
    default_formulations = ("n-body",)  # no gas: the formulation plays no part

    def runs(self, size, formulations):
        particles, softening = SIZES[size]
        return [RunSpec("halo", hernquist_ic_writer(particles), hernquist_params(softening),
                        context={"softening": softening})]

    def analyse(self, results, out_dir):
        runs = {}
        for r in results:
            if not r.ok:
                continue
            snaps = r.snapshots()
            rows, shells, edges = stability(snaps, r.spec.context["softening"])
            limit = hernquist.chi2_limit(len(edges) - 1)
            times, energy, drift = energies(snaps, r.output)
            steps, updates, psph_wall = run_summary(r.directory / "psph.log")
            runs[r.spec.label] = {
                "particles": len(hernquist.load_collisionless(snaps[0])[3]),
                "softening": r.spec.context["softening"], "shell_edges": edges.tolist(),
                "outputs": rows, "chi2_limit": limit, "z_limit": Z_LIMIT,
                "stable": all(row["chi2"] < limit and row["max_abs_z"] < Z_LIMIT for row in rows),
                "energy_drift": drift, "steps": steps, "particle_updates": updates,
                "psph_wall_seconds": psph_wall, "wall_seconds": r.wall_seconds}
            particle_mass = float(hernquist.load_collisionless(snaps[0])[3][0])
            plot_profile(shells, edges, times, particle_mass, out_dir / FIGURES[0],
                         f"{self.name}: profile")
            plot_stability(rows, energy, limit, out_dir / FIGURES[1], f"{self.name}: stability")
        if not runs:
            return {"runs": {}}, []
        return {"runs": runs}, list(FIGURES)
