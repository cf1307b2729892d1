"""Evrard (1988) adiabatic collapse of a cold gas sphere with self-gravity (ics/make_evrard.py;
docs/evrard.md): M = R = G = 1, rho ~ 1 / r, u = 0.05, gamma = 5/3, an open box, adaptive steps
with the limiter. One MPI rank with the cores as OpenMP threads (RunSpec.max_ranks), the setup
of every Evrard figure in docs/evrard.md; gravity across ranks works as well (test_evrard_run's
two-rank collapse). Runs beyond ci write a restart set every 15 minutes (problem.restart_params).

Measures per run: the energies at every output time (every 0.1; every particle synchronised, so
the potential is that of the current positions) from conservation.txt, checked against the
snapshots' own sum m phi / 2, and the largest relative drift of the total energy to t = 3 (the
issue's criterion: <= 1%). Figures: the energy curves of each run, and the radial profiles of
density, radial velocity and entropy at t = 0.8 with both formulations overlaid (their medians
per radial bin are in metrics.json too).
"""

import numpy as np

from ics import make_evrard
from ics.gadget_hdf5 import write_ic
from psph_tools import evrard
from psph_tools.snapshot import load_snapshot
from psph_tools.suite import figures
from psph_tools.suite.problem import Problem, RunSpec, restart_params
from psph_tools.suite.runner import run_summary

TIME_MAX, SNAPSHOT_INTERVAL, PROFILE_TIME = 3.0, 0.1, 0.8
# Particles and Plummer-equivalent softening: about the kernel support at the densest point of
# the bounce (h ~ 0.02 at 1e4 particles, rho ~ 100).
SIZES = {"ci": (10_000, 0.01), "small": (100_000, 0.005), "paper": (1_000_000, 0.0025)}
ENERGY_TOLERANCE = 0.01  # the criterion on |dE / E| to t = 3
FIGURES = ("evrard_energy.png", "evrard_profiles.png")


def evrard_ic_writer(particles):
    """A function writing the make_evrard.py sphere of about `particles` particles to a path."""
    def write(path):
        ic = make_evrard.evrard_sphere(particles)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["u"], ic["box"])
    return write


def evrard_params(softening, formulation, size="ci", time_max=TIME_MAX):
    """psph parameters of one run: G = 1, open box, default steps and tree accuracy."""
    return {**restart_params(size), "TimeBegin": 0.0, "TimeMax": time_max,
            "TimeBetSnapshot": SNAPSHOT_INTERVAL, "PeriodicBoundariesOn": 0, "SelfGravity": 1,
            "GravityConstantInternal": 1.0, "SofteningGas": softening, "SphFormulation": formulation,
            "KernelType": "cubic-spline", "DesNumNgb": 32, "GammaAdiabatic": 5.0 / 3.0,
            "IndividualTimesteps": 1, "TimestepLimiter": 1}


def run_metrics(result):
    """Energies at the output times, their drift, the snapshots' potential energies, the cost."""
    snaps = [load_snapshot(p) for p in result.snapshots()]
    times = [s.time for s in snaps]
    history = evrard.synchronised_energies(result.output, times)
    from_snapshots = np.array([evrard.snapshot_energies(s)[2] for s in snaps])
    steps, updates, psph_wall = run_summary(result.directory / "psph.log")
    drift = evrard.energy_drift(history["E_tot"])
    return {"particles": int(snaps[0].n), "times": times,
            **{name: history[name].tolist() for name in evrard.ENERGIES},
            "energy_drift": drift, "energy_within_tolerance": drift <= ENERGY_TOLERANCE,
            "potential_log_vs_snapshot": float(np.max(np.abs(from_snapshots - history["E_pot"]))),
            "steps": steps, "particle_updates": updates, "psph_wall_seconds": psph_wall,
            "wall_seconds": result.wall_seconds}, history, snaps


class Evrard(Problem):
    name = "evrard"
    title = "Evrard (1988) collapse: gas self-gravity, energy conservation and profiles"
    default_formulations = ("pressure-entropy", "density-entropy")

    def runs(self, size, formulations):
        particles, softening = SIZES[size]
        return [RunSpec(f, evrard_ic_writer(particles), evrard_params(softening, f, size),
                        max_ranks=1) for f in formulations]

    def analyse(self, results, out_dir):
        runs, histories, profiles = {}, {}, {}
        edges = np.geomspace(0.005, 2.0, 41)
        for r in results:
            if not r.ok:
                continue
            runs[r.spec.label], histories[r.spec.label], snaps = run_metrics(r)
            k = figures.nearest_snapshots([s.time for s in snaps], [PROFILE_TIME])[0]
            prof = evrard.radial_profiles(snaps[k], edges, 5.0 / 3.0)
            profiles[f"{r.spec.label}, t = {snaps[k].time:.2f}"] = prof
            runs[r.spec.label]["profiles"] = {
                "time": snaps[k].time, "r": prof["density"].centres.tolist(),
                **{name: p.median.tolist() for name, p in prof.items()}}
        if not runs:
            return {"runs": {}}, []
        evrard.plot_energies(histories, out_dir / FIGURES[0], f"{self.name}: energies")
        evrard.plot_profiles(profiles, out_dir / FIGURES[1], f"{self.name}: profiles")
        return {"runs": runs, "energy_tolerance": ENERGY_TOLERANCE}, list(FIGURES)
