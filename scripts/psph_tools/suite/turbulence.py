"""Driven sub-sonic turbulence (Hopkins 2012, section 4.5, Fig. 9): ics/make_turbulence.py,
params/turbulence.param, identical driving (seed) for density-entropy and pressure-entropy.
Measures per run: the rms Mach number at every snapshot and its mean over the steady window
(t >= TimeMax / 2), the driving power eps (slope of E_in), the closure of the energy
bookkeeping (E_tot - E_in + E_out against E_in), the time-averaged spectra, the
flatness of E(k) k^(5/3) over the inertial range (above the driving, below 4 mean h), the
widest k range between the driving and the kernel-scale noise (2 mean h) where E(k) k^(5/3)
is flat within a factor 1.5, and the two formulations' largest relative difference over the
inertial range. Figures: turbulence_fig9.png (E(k) k^(5/3), the Kolmogorov level
C_K eps^(2/3), mean h dotted), turbulence_mach.png (Mach history)."""

import numpy as np

from ics import make_turbulence
from ics.gadget_hdf5 import write_ic
from psph_tools import turbulence
from psph_tools.param_file import physics_parameters
from psph_tools.snapshot import load_snapshot
from psph_tools.suite import paths
from psph_tools.suite.problem import Problem, RunSpec
from psph_tools.suite.runner import run_summary

PARAM_FILE = paths.ROOT / "params" / "turbulence.param"
FIGURE, MACH_FIGURE = "turbulence_fig9.png", "turbulence_mach.png"
# Size: particles per side, TimeMax, spectrum grid (>= 2 L / h: docs/turbulence.md).
SIZES = {"ci": (16, 1.5, 16), "small": (64, 10.0, 64), "paper": (128, 25.0, 128)}


def turbulence_ic_writer(n, sound_speed, num_ngb):
    """A function writing the make_turbulence.py lattice of n^3 particles to a path (its u is
    unused: the gas is isothermal)."""
    def write(path):
        ic = make_turbulence.turbulence_particles(n, sound_speed=sound_speed, num_ngb=num_ngb)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["u"], 1.0, ic["h"])
    return write


def run_metrics(result):
    """Mach history, steady-window means and spectra of one run; returns (metrics, spectra)."""
    params = result.spec.params
    sound_speed = float(params["IsothermalSoundSpeed"])
    t_steady = 0.5 * result.spec.time_max
    snaps = [load_snapshot(p) for p in result.snapshots()]
    times = [s.time for s in snaps]
    mach = [turbulence.mach_number(s, sound_speed) for s in snaps]
    steady = [m for t, m in zip(times, mach) if t >= t_steady]
    window = [turbulence.load_spectra(f) for f in turbulence.spectra_files(result.output)]
    window = [s for s in window if s.time >= t_steady]
    mean = turbulence.mean_spectra(window)
    total_mass = float(np.sum(snaps[-1].mass))
    log = turbulence.run_conservation(result.output)
    eps, eps_err = turbulence.injection_rate(log, t_steady, total_mass)
    inertial = turbulence.inertial_range(mean, float(params["TurbDriveKMax"]))
    level = turbulence.kolmogorov_level(eps) if eps > 0 else None
    steps, updates, psph_wall = run_summary(result.directory / "psph.log")
    metrics = {"times": times, "mach": mach, "mach_steady": float(np.mean(steady)),
               "t_steady": t_steady, "spectra_in_window": len(window),
               "injection_rate": eps, "injection_rate_stderr": eps_err,
               "energy_in": float(log["E_in"][-1]), "energy_out": float(log["E_out"][-1]),
               "energy_closure": turbulence.energy_closure(log, times),
               "kolmogorov_level": level,
               "mean_h": mean.mean_h, "k": mean.k.tolist(), "E_volume": mean.volume.tolist(),
               "E_mass": mean.mass.tolist(),
               "inertial_k": [float(k) for k in mean.k[inertial]],
               "compensated_flatness": turbulence.flatness(mean.k, mean.volume, inertial),
               "flat_range": flat_range_metric(mean, float(params["TurbDriveKMax"]), level),
               "wall_seconds": result.wall_seconds, "psph_wall_seconds": psph_wall,
               "steps": steps, "particle_updates": updates}
    return metrics, mean


def flat_range_metric(spectra, k_drive_max, kolmogorov_level):
    """The widest k range between the driving band and the kernel-scale noise (whose rise the
    paper sees at ~2 h: k < 2 pi / (2 mean h)) over which E(k) k^(5/3) stays within a factor
    1.5 (the issue's "Kolmogorov range visible"): its ends, their ratio, and the mean of
    E(k) k^(5/3) there over the Kolmogorov level (1 for an inertial range; well below 1 where
    dissipation and noise cross). None if no two shells qualify."""
    found = turbulence.flat_range(spectra.k, spectra.volume,
                                  *turbulence.inertial_bounds(spectra, k_drive_max, h_factor=2.0))
    if found is None:
        return None
    shells = (spectra.k >= found[0]) & (spectra.k <= found[1])
    level = float(np.mean(turbulence.compensated(spectra.k[shells], spectra.volume[shells])))
    return {"k_first": found[0], "k_last": found[1], "k_ratio": found[1] / found[0],
            "level_over_kolmogorov": level / kolmogorov_level if kolmogorov_level else None}


def formulation_difference(spectra, params):
    """Largest relative difference of the two formulations' E(k) over the inertial range."""
    if not {"pressure-entropy", "density-entropy"} <= set(spectra):
        return None
    a, b = spectra["pressure-entropy"], spectra["density-entropy"]
    inertial = turbulence.inertial_range(b, float(params["TurbDriveKMax"]))
    return turbulence.relative_difference(a.volume, b.volume, inertial)


class Turbulence(Problem):
    name = "turbulence"
    title = "Driven sub-sonic turbulence (Hopkins 2012, section 4.5, Fig. 9)"
    default_formulations = ("pressure-entropy", "density-entropy")

    def runs(self, size, formulations):
        params = physics_parameters(PARAM_FILE)
        n, time_max, grid = SIZES[size]
        params |= {"TimeMax": str(time_max), "PowerSpectrumGrid": str(grid),
                   "TimeBetSnapshot": str(min(float(params["TimeBetSnapshot"]), time_max / 8))}
        writer = turbulence_ic_writer(n, float(params["IsothermalSoundSpeed"]),
                                      float(params.get("DesNumNgb", 32)))
        return [RunSpec(f, writer, {**params, "SphFormulation": f}) for f in formulations]

    def analyse(self, results, out_dir):
        runs, spectra, histories, eps = {}, {}, {}, None
        params = None
        for r in results:
            if not r.ok:
                continue
            runs[r.spec.label], spectra[r.spec.label] = run_metrics(r)
            histories[r.spec.label] = (runs[r.spec.label]["times"], runs[r.spec.label]["mach"])
            eps = eps if eps is not None else runs[r.spec.label]["injection_rate"]
            params = r.spec.params
        figures = []
        if spectra:
            turbulence.plot_compensated(spectra, eps, out_dir / FIGURE)
            turbulence.plot_mach_history(histories, out_dir / MACH_FIGURE)
            figures = [FIGURE, MACH_FIGURE]
        difference = formulation_difference(spectra, params) if params else None
        return {"runs": runs, "formulation_difference_inertial": difference}, figures
