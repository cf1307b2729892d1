"""Sod shock tube (Hopkins 2012, section 4.1): ics/make_sod.py, params/sod.param, the figure of
scripts/plot_sod.py and the measures of psph_tools.sod: L1 errors of rho, v_x, P over
0.5 < x < 1.5, the plateau p* and u*, and the pressure blip max |P - p*| at the contact."""

import numpy as np

import plot_sod  # scripts/
from ics import make_sod
from ics.gadget_hdf5 import write_ic
from psph_tools.param_file import physics_parameters
from psph_tools.snapshot import choose_gamma, load_snapshot
from psph_tools.sod import sod_metrics, star_regions
from psph_tools.suite import paths
from psph_tools.suite.problem import Problem, RunSpec

PARAM_FILE = paths.ROOT / "params" / "sod.param"


def sod_ic_writer(n_left, num_ngb):
    """A function writing the make_sod.py tube with n_left dense cells to a path."""
    def write(path):
        # u from the lattice's kernel density, as params/sod.param asks (docs/sod.md)
        ic = make_sod.sod_particles(n_left, num_ngb=num_ngb, kernel_consistent_u=True)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["u"], make_sod.BOX, ic["h"])
    return write


def plateau_margin(snap, gamma):
    """The clearance of plateau and contact regions from the wave edges: one kernel support
    (median h), but at most a quarter of the narrower plateau, so that coarse tubes (size ci,
    h ~ 0.12) still have particles to measure p* and u* on."""
    (left, right), _ = star_regions(snap.time, gamma, 0.0)
    narrowest = min(left[1] - left[0], right[1] - right[0])
    return min(float(np.median(snap.h)), 0.25 * narrowest)


def run_metrics(result, out_dir):
    """Measures of the last snapshot of one run and its figure (sod_<label>.png)."""
    snap = load_snapshot(result.snapshots()[-1])
    gamma = choose_gamma(None, snap)
    margin = plateau_margin(snap, gamma)
    m = sod_metrics(snap, gamma, margin)
    figure = f"sod_{result.spec.label}.png"
    plot_sod.plot_sod(snap, gamma, out_dir / figure)
    metrics = {"time": snap.time, "particles_in_window": m.particles, "margin": margin,
               "l1_rho": m.l1_rho, "l1_vx": m.l1_vx, "l1_p": m.l1_p,
               "p_star": m.p_star, "p_star_exact": m.p_star_exact,
               "u_star": m.u_star, "u_star_exact": m.u_star_exact,
               "contact_blip_rel": m.contact_blip, "contact_blip_abs": m.contact_blip * m.p_star_exact}
    return metrics, figure


class Sod(Problem):
    name = "sod"
    title = "Sod shock tube (Hopkins 2012, section 4.1)"
    default_formulations = ("pressure-entropy", "density-entropy", "pressure-energy")

    def runs(self, size, formulations):
        params = physics_parameters(PARAM_FILE)
        writer = sod_ic_writer(make_sod.SIZES[size], float(params.get("DesNumNgb", 32)))
        return [RunSpec(f, writer, {**params, "SphFormulation": f}) for f in formulations]

    def analyse(self, results, out_dir):
        runs, figures = {}, []
        for r in results:
            if r.ok:
                runs[r.spec.label], figure = run_metrics(r, out_dir)
                figures.append(figure)
        return {"runs": runs, "window": list(plot_sod.WINDOW)}, figures

