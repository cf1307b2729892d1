"""Sedov-Taylor blast (Hopkins 2012, section 4.2 and Fig. 1): ics/make_sedov.py, params/sedov.param
and the figure of scripts/plot_sedov.py, for the seven schemes of the paper's Fig. 1: the three
conservative formulations with SmoothingLengthWeight number, the two pressure formulations with
SmoothingLengthWeight same, pressure-entropy without grad-h terms, and Morris (1996). Measures:
shock radius (peak of the binned median density) against the analytic R(t), and the energy
error dE/E of conservation.txt."""

from psph_tools.conservation import energy_error
from psph_tools.snapshot import choose_gamma, load_snapshot
from psph_tools.suite import paths
from psph_tools.suite.problem import Problem, RunSpec, physics_parameters

import make_sedov  # noqa: E402  (ics/)
import plot_sedov  # noqa: E402  (scripts/)
from gadget_hdf5 import write_ic  # noqa: E402

PARAM_FILE = paths.ROOT / "params" / "sedov.param"
ENERGY_ERG = 6.78e53

SCHEMES = {
    "density-entropy": {"SphFormulation": "density-entropy", "SmoothingLengthWeight": "number"},
    "pressure-energy": {"SphFormulation": "pressure-energy", "SmoothingLengthWeight": "number"},
    "pressure-entropy": {"SphFormulation": "pressure-entropy", "SmoothingLengthWeight": "number"},
    "pressure-energy-same": {"SphFormulation": "pressure-energy", "SmoothingLengthWeight": "same"},
    "pressure-entropy-same": {"SphFormulation": "pressure-entropy", "SmoothingLengthWeight": "same"},
    "pressure-entropy-no-gradh": {"SphFormulation": "pressure-entropy",
                                  "SmoothingLengthWeight": "number", "GradHTerms": "0"},
    "morris96": {"SphFormulation": "morris96", "SmoothingLengthWeight": "number"},
}


def sedov_ic_writer(n, num_ngb, energy_erg):
    """A function writing the make_sedov.py blast on an n^3 lattice (hot spot of energy_erg; 0
    when psph injects the energy itself) to a path."""
    def write(path):
        ic = make_sedov.sedov_particles(n, energy_erg=energy_erg, num_ngb=num_ngb)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["u"], ic["box"], ic["h"])
    return write


def run_metrics(result, out_dir):
    """Shock radius and energy error of one run, and its figure (sedov_<label>.png)."""
    snap = load_snapshot(result.snapshots()[-1])
    blast = plot_sedov.blast_for(snap, ENERGY_ERG, choose_gamma(None, snap))
    de = energy_error(result.output / "conservation.txt")
    figure = f"sedov_{result.spec.label}.png"
    measured = plot_sedov.plot_sedov(snap, blast, out_dir / figure, plot_sedov.default_bin_width(snap),
                                     energy_error=de)
    exact = blast.shock_radius(snap.time) * plot_sedov.kpc_per_length_unit(snap)
    return {"time": snap.time, "shock_radius_kpc": measured, "shock_radius_exact_kpc": exact,
            "shock_radius_rel_error": (measured - exact) / exact, "energy_error": de}, figure


class Sedov(Problem):
    name = "sedov"
    title = "Sedov-Taylor blast (Hopkins 2012, section 4.2, Fig. 1)"
    default_formulations = ("density-entropy", "pressure-energy", "pressure-entropy", "morris96")

    def runs(self, size, formulations):
        params = physics_parameters(PARAM_FILE)
        # params/sedov.param either injects E at TimeBegin (InjectionEnergy: cold IC) or not.
        hot_spot = 0.0 if "InjectionEnergy" in params else ENERGY_ERG
        writer = sedov_ic_writer(make_sedov.SIZES[size], float(params.get("DesNumNgb", 32)), hot_spot)
        return [RunSpec(label, writer, {**params, **scheme}) for label, scheme in SCHEMES.items()
                if scheme["SphFormulation"] in formulations]

    def analyse(self, results, out_dir):
        runs, figures = {}, []
        for r in results:
            if r.ok:
                runs[r.spec.label], figure = run_metrics(r, out_dir)
                figures.append(figure)
        return {"runs": runs, "energy_erg": ENERGY_ERG}, figures
