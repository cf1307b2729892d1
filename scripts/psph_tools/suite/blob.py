"""Blob test (Hopkins 2012, section 4.4, Figs. 7 and 8; Agertz et al. 2007): ics/make_blob.py.

Measure: the fraction of the initial cloud mass with rho > 0.64 rho_c and T < 0.9 T_a
(psph_tools.blob) against t / tau_KH; T / T_a = u / u_a at fixed mean molecular weight.
Figures: that fraction for every run, and density slices through the cloud's centre (the x-z
plane y = 1000 kpc) like the paper's Fig. 7.
"""

import numpy as np

from ics import make_blob
from ics.gadget_hdf5 import write_ic
from ics.lattice import inside_sphere
from psph_tools.blob import surviving_fraction
from psph_tools.conservation import energy_error, load_conservation
from psph_tools.snapshot import load_snapshot
from psph_tools.sph_map import MapGrid, slice_map
from psph_tools.suite import figures
from psph_tools.suite.problem import Problem, RunSpec
from psph_tools.suite.runner import run_summary

END_TIME = {"ci": 5.0, "small": 5.0, "paper": 5.0}  # tau_KH (Fig. 8 runs to 5)
SNAPSHOT_INTERVAL = 0.25  # tau_KH
MAP_TIMES = {"ci": (1.0, 2.5, 5.0), "small": (1.0, 2.5, 5.0), "paper": (1.0, 2.5, 5.0)}
MAP_PIXELS = {"ci": (128, 384), "small": (256, 768), "paper": (256, 768)}
REPORT_TIMES = (1.0, 2.0, 3.0, 4.0, 5.0)  # tau_KH: the fraction at these times goes to metrics.json


def blob_setup(size):
    """The make_blob.py setup with the size's particle count."""
    return make_blob.BlobSetup(particles=make_blob.SIZES[size])


def blob_ic_writer(setup, formulation):
    """A function writing the blob ICs of setup to a path: A per phase for the formulations that
    evolve A, u for pressure-energy (make_blob.py)."""
    entropy = formulation != "pressure-energy"

    def write(path):
        ic = make_blob.blob_particles(setup)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["entropy" if entropy else "u"],
                 setup.box, ic["h"], entropy)
    return write


def blob_params(setup, size, formulation):
    """psph parameters of one blob run (cubic spline, 32 neighbours)."""
    return {"TimeBegin": 0.0, "TimeMax": END_TIME[size] * setup.tau_kh,
            "TimeBetSnapshot": SNAPSHOT_INTERVAL * setup.tau_kh, "PeriodicBoundariesOn": 1,
            "SphFormulation": formulation, "SmoothingLengthWeight": "number",
            "KernelType": "cubic-spline", "DesNumNgb": 32, "GammaAdiabatic": setup.gamma,
            "CourantFac": 0.075}


def surviving_series(result, setup):
    """(t / tau_KH, surviving fraction) of every snapshot of a run; the cloud's initial mass is
    that of the particles inside its sphere in the first snapshot (t = 0)."""
    snaps = [load_snapshot(s) for s in result.snapshots()]
    initial = float(np.sum(snaps[0].mass[inside_sphere(snaps[0].pos, setup.centre, setup.radius)]))
    rows = [(s.time / setup.tau_kh,
             surviving_fraction(s.mass, s.density, s.u / setup.u_ambient, setup.rho_cloud, 1.0, initial))
            for s in snaps]
    return np.array(rows).T


def fraction_at(t, f, times):
    """The surviving fraction at the snapshot nearest each of times (t / tau_KH), keyed by the
    time; times beyond the run's end are left out."""
    return {f"{w:g}": float(f[np.argmin(np.abs(t - w))]) for w in times
            if w <= t[-1] + 0.5 * SNAPSHOT_INTERVAL}


def run_metrics(result, t, f):
    """metrics.json entry of one run: the fraction curve, its values at REPORT_TIMES, the
    conservation of energy and of the wind's momentum p_z, and the cost."""
    table = load_conservation(result.output / "conservation.txt")
    steps, updates, psph_wall = run_summary(result.directory / "psph.log")
    return {"t_over_tau": t.tolist(), "surviving_fraction": f.tolist(),
            "fraction_at_tau": fraction_at(t, f, REPORT_TIMES),
            "final_surviving_fraction": float(f[-1]), "final_t_over_tau": float(t[-1]),
            "energy_error": energy_error(result.output / "conservation.txt"),
            "momentum_z_error": float(table["pz"][-1] / table["pz"][0] - 1.0),
            "steps": steps, "particle_updates": updates, "psph_wall_seconds": psph_wall,
            "wall_seconds": result.wall_seconds}


def density_slice(path, setup, pixels):
    """(time, log10 rho on the x-z plane through the cloud centre)."""
    snap = load_snapshot(path)
    grid = MapGrid((0.0, 0.0), (setup.box[0], setup.box[2]), pixels, axes=(0, 2))
    rho = slice_map(snap.pos, snap.h, snap.mass / snap.density, snap.density, grid,
                    setup.centre[1], snap.box)
    return snap.time, np.log10(np.maximum(rho, 1e-3 * setup.rho_ambient))


class Blob(Problem):
    name = "blob"
    title = "Blob test (Hopkins 2012, section 4.4; Agertz et al. 2007)"

    def runs(self, size, formulations):
        setup = blob_setup(size)
        return [RunSpec(f, blob_ic_writer(setup, f), blob_params(setup, size, f),
                        {"setup": setup, "size": size}) for f in formulations]

    def analyse(self, results, out_dir):
        done = [r for r in results if r.ok]
        if not done:
            return {"runs": {}}, []
        setup, size = done[0].spec.context["setup"], done[0].spec.context["size"]
        series = {r.spec.label: surviving_series(r, setup) for r in done}
        runs = {r.spec.label: run_metrics(r, *series[r.spec.label]) for r in done}
        names = ["blob_surviving.png", "blob_density.png"]
        figures.time_series({k: (t, f) for k, (t, f) in series.items()}, "t / tau_KH",
                            "cloud mass with rho > 0.64 rho_c, T < 0.9 T_a", out_dir / names[0],
                            f"{self.name}: surviving cloud")
        self.plot_maps(done, setup, size, out_dir / names[1])
        return {"runs": runs, "tau_kh": setup.tau_kh, "wind_speed": setup.wind_speed,
                "particles": setup.particles}, names

    def plot_maps(self, done, setup, size, path):
        """Density slices of every run at the MAP_TIMES of the size."""
        rows = {}
        for r in done:
            snaps = r.snapshots()
            times = [load_snapshot(s).time / setup.tau_kh for s in snaps]
            rows[r.spec.label] = [(f"t = {times[k]:.2f} tau_KH",
                                   density_slice(snaps[k], setup, MAP_PIXELS[size])[1])
                                  for k in figures.nearest_snapshots(times, MAP_TIMES[size])]
        limits = (np.log10(0.3 * setup.rho_ambient), np.log10(1.5 * setup.rho_cloud))  # wind to cloud
        figures.map_grid(rows, path, f"{self.name}: density, slice y = {setup.centre[1]:g} kpc",
                         "log10 rho", (0.0, setup.box[0], 0.0, setup.box[2]), cmap="magma",
                         limits=limits)
