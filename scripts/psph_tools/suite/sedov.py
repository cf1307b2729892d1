"""Sedov-Taylor blast (Hopkins 2012, section 4.2 and Fig. 1): ics/make_sedov.py, params/sedov.param
and the figure of scripts/plot_sedov.py, for the seven schemes of the paper's Fig. 1, in its
places: the three conservative formulations with SmoothingLengthWeight number, Morris (1996), the
two pressure formulations with SmoothingLengthWeight same, and pressure-energy without grad-h
terms. Added: pressure-entropy without grad-h terms (bottom right; in psph pressure-energy keeps
its energy without them, since its du/dt uses the same f_ij as its EOM, so the order-0.1 error the
paper shows appears with the entropy formulations), and pressure-entropy with a global step
(IndividualTimesteps 0, not drawn) for the speed-up of adaptive steps.
Measures per run: shock radius (radius of peak density, plot_sedov.fitted_shock_radius; the
binned median peak too) against the analytic R(t) and against the peak a perfect SPH density of
the exact solution shows (psph_tools.sedov.sph_peak_radius, cubic spline, 32 neighbours),
|dE/E| of conservation.txt, wall time, steps and particle updates (psph's run summary). One
figure in the paper's layout (sedov_fig1.png)."""


import numpy as np

import plot_sedov  # scripts/
from ics import make_sedov
from ics.gadget_hdf5 import write_ic
from psph_tools.conservation import energy_error
from psph_tools.param_file import physics_parameters
from psph_tools.sedov import sph_peak_radius
from psph_tools.snapshot import choose_gamma, load_snapshot
from psph_tools.suite import paths
from psph_tools.suite.problem import Problem, RunSpec
from psph_tools.suite.runner import run_summary

PARAM_FILE = paths.ROOT / "params" / "sedov.param"
ENERGY_ERG = 6.78e53
FIGURE = "sedov_fig1.png"

# Morris (1996) does not conserve energy: E_tot grows exponentially (x6 by 2 Myr, x500 by 7.5 Myr
# at 64^3) and the steps shrink with it, so its run stops at 2 Myr and is compared there.
MORRIS96_END = {"TimeMax": "0.00204541", "TimeBetSnapshot": "0.00204541"}  # 2 Myr

NUMBER, SAME = {"SmoothingLengthWeight": "number"}, {"SmoothingLengthWeight": "same"}
SCHEMES = {
    "density-entropy": {"SphFormulation": "density-entropy", **NUMBER},
    "pressure-energy": {"SphFormulation": "pressure-energy", **NUMBER},
    "pressure-entropy": {"SphFormulation": "pressure-entropy", **NUMBER},
    "morris96": {"SphFormulation": "morris96", **NUMBER, **MORRIS96_END},
    "pressure-energy-same": {"SphFormulation": "pressure-energy", **SAME},
    "pressure-entropy-same": {"SphFormulation": "pressure-entropy", **SAME},
    "pressure-energy-no-gradh": {"SphFormulation": "pressure-energy", **NUMBER, "GradHTerms": "0"},
    "pressure-entropy-no-gradh": {"SphFormulation": "pressure-entropy", **NUMBER, "GradHTerms": "0"},
    "pressure-entropy-global-step": {"SphFormulation": "pressure-entropy", **NUMBER,
                                     "IndividualTimesteps": "0"},
}
# (row, column) of each drawn run in the 3 x 3 layout of the paper's Fig. 1.
FIG1_CELLS = {"density-entropy": (0, 0), "pressure-energy": (0, 1), "pressure-entropy": (0, 2),
              "morris96": (1, 0), "pressure-energy-same": (1, 1), "pressure-entropy-same": (1, 2),
              "pressure-energy-no-gradh": (2, 1), "pressure-entropy-no-gradh": (2, 2)}
SPEEDUP_PAIR = ("pressure-entropy", "pressure-entropy-global-step")  # (adaptive, global step)



def sedov_ic_writer(n, num_ngb, energy_erg):
    """A function writing the make_sedov.py blast on an n^3 lattice (hot spot of energy_erg; 0
    when psph injects the energy itself) to a path."""
    def write(path):
        ic = make_sedov.sedov_particles(n, energy_erg=energy_erg, num_ngb=num_ngb)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["u"], ic["box"], ic["h"])
    return write


def run_metrics(result):
    """Shock radius, |dE/E| and cost of one run; returns (metrics, last snapshot, blast)."""
    snap = load_snapshot(result.snapshots()[-1])
    blast = plot_sedov.blast_for(snap, ENERGY_ERG, choose_gamma(None, snap))
    de = energy_error(result.output / "conservation.txt")
    kpc = plot_sedov.kpc_per_length_unit(snap)
    measured = plot_sedov.fitted_shock_radius(snap) * kpc
    binned = plot_sedov.shock_radius_kpc(snap, plot_sedov.default_bin_width(snap))
    exact = blast.shock_radius(snap.time) * kpc
    support = plot_sedov.ambient_support(snap.n / float(np.prod(snap.box)))
    resolved = sph_peak_radius(blast, snap.time, support) * kpc
    steps, updates, psph_wall = run_summary(result.directory / "psph.log")
    metrics = {"time": snap.time, "shock_radius_kpc": measured, "shock_radius_exact_kpc": exact,
               "shock_radius_rel_error": (measured - exact) / exact,
               "shock_radius_binned_kpc": binned, "shock_radius_sph_peak_kpc": resolved,
               "energy_error": de,
               "abs_energy_error": abs(de), "wall_seconds": result.wall_seconds,
               "psph_wall_seconds": psph_wall, "steps": steps, "particle_updates": updates}
    return metrics, snap, blast


def speedup(runs):
    """Wall time and particle updates of the global step over those of adaptive steps."""
    adaptive, global_step = (runs.get(label) for label in SPEEDUP_PAIR)
    if adaptive is None or global_step is None:
        return None

    def ratio(key):
        return global_step[key] / adaptive[key] if global_step[key] and adaptive[key] else None

    return {"adaptive": SPEEDUP_PAIR[0], "global_step": SPEEDUP_PAIR[1],
            "wall_time": ratio("psph_wall_seconds"), "particle_updates": ratio("particle_updates"),
            "steps_global_over_adaptive": ratio("steps")}


class Sedov(Problem):
    name = "sedov"
    title = "Sedov-Taylor blast (Hopkins 2012, section 4.2, Fig. 1)"
    default_formulations = ("density-entropy", "pressure-energy", "pressure-entropy", "morris96")

    def runs(self, size, formulations):
        params = physics_parameters(PARAM_FILE)
        # params/sedov.param either injects E at TimeBegin (InjectionEnergy: cold IC) or not.
        hot_spot = 0.0 if "InjectionEnergy" in params else ENERGY_ERG
        num_ngb = float(params.get("DesNumNgb", 32))
        writer = sedov_ic_writer(make_sedov.SIZES[size], num_ngb, hot_spot)
        return [RunSpec(label, writer, {**params, **scheme}) for label, scheme in SCHEMES.items()
                if scheme["SphFormulation"] in formulations]

    def analyse(self, results, out_dir):
        runs, blocks, bin_width = {}, {}, None
        for r in results:
            if not r.ok:
                continue
            runs[r.spec.label], snap, blast = run_metrics(r)
            bin_width = plot_sedov.default_bin_width(snap)
            if r.spec.label in FIG1_CELLS:
                blocks[FIG1_CELLS[r.spec.label]] = (r.spec.label, snap, blast,
                                                    runs[r.spec.label]["energy_error"])
        figures = []
        if blocks:
            plot_sedov.plot_sedov_grid(blocks, out_dir / FIGURE, bin_width)
            figures.append(FIGURE)
        return {"runs": runs, "energy_erg": ENERGY_ERG, "speedup": speedup(runs)}, figures
