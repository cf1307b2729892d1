"""Kelvin-Helmholtz tests (Hopkins 2012, section 4.3): the Wengen setup ("kh", Fig. 2) and the
Fig. 5 ("kh-fig5") and Fig. 6 ("kh-fig6") variants of ics/make_kh.py.

Measures, per run and snapshot: the amplitude of the seeded v_y mode (psph_tools.kh) against
t / tau_KH, its growth rate fitted over 0.5-1.5 tau_KH compared with linear theory (1 / tau_KH)
and over 1.5-3 tau_KH (the non-linear growth up to the time the rolls must have wrapped by), each
with the standard error of the fit; the same amplitude of each phase alone (with unequal
densities the eigenmode's v_y differs between the sides: the light side's carries the flow of
the light gas over the moving corrugation, k (U - c_r) xi, 4.6 dv_y against 1.0 on the dense
side for the Fig. 6 contrast of 20, so the all-particle amplitude is mostly the light side's);
the colour-mixing fraction and the overturned fraction of the colour interface
(psph_tools.mixing; colour = the initial phase). The rolls count as wrapped once at least
WRAPPED_FRACTION of the interface columns cross it three times or more: a roll that has turned
past the vertical overhangs a quarter to half of its wavelength, so two rolls per interface
give 0.25-0.5 of the columns; 0.1 is well above the zero of an unrolled interface and of the
noise of single mixed cells, which the hysteresis of mixing.crossings removes. Figures: the
mode amplitude, mixing and overturned fraction against time, and specific-entropy slices
through the middle of the box (like the paper's Fig. 2).

Kernels and ICs (config_for): at size small the Wengen setup ("kh") and the Fig. 6 variant
("kh-fig6") run with the Wendland C2
kernel at 100 neighbours, BCC lattices in both phases (make_kh layout "bcc") and the eigenmode
seed (make_kh seed "eigenmode", the same 4 km/s amplitude); it writes a restart set every
RESTART_SECONDS of wall time, so that `scripts/suite ... --resume` continues it after an
interruption. Why (docs/kh.md): an SPH particle lattice is an elastic solid whose shear
stiffness, with the cubic spline, makes it unstable at 32 neighbours (noise reaches the seed by
~0.8 tau_KH) and rigid at 48 (the mode is held back), while Wendland C2 at 100 is soft and
stable; BCC / BCC grows faster than BCC / cubic with it (0.83 and 0.76 of linear over
0.5-1.5 tau_KH in a quarter box); the v_y-only Wengen seed is half sound, which crosses the fit
window (0.59 of linear there with the same kernel and lattices). Fig. 6 takes the Wengen choice
without a comparison of its own (its light phase is the Wengen one; support 6.7 kpc < 8 kpc at
small). Everything else keeps the cubic spline with 32 neighbours (ci: inside the CI time
budget; the paper's Fig. 4 finds no kernel difference for this test), the BCC / cubic lattices
and the Wengen seed; the Fig. 5 variant uses the quintic spline with 128 neighbours (the
paper's good case) except at size ci, where its support would exceed half the 16 kpc depth.
"""

from dataclasses import replace

import h5py
import numpy as np

from ics import make_kh
from ics.gadget_hdf5 import write_ic
from psph_tools.kh import fit_growth_rate, mode_amplitude
from psph_tools.mixing import mixed_fraction, overturned_fraction
from psph_tools.snapshot import load_snapshot
from psph_tools.sph_map import box_grid, slice_map
from psph_tools.suite import figures
from psph_tools.suite.problem import Problem, RunSpec

END_TIME = {"ci": 1.5, "small": 3.0}  # tau_KH; paper: the last time of the paper's figure
PAPER_END = {"wengen": 8.0, "fig5": 3.0, "fig6": 10.0}
SNAPSHOT_INTERVAL = {"ci": 0.1, "small": 0.1, "paper": 0.25}  # tau_KH
FIT_WINDOW = (0.5, 1.5)  # tau_KH
LATE_WINDOW = (1.5, 3.0)  # tau_KH
WRAP_BY = 3.0  # tau_KH: the time by which the rolls must have wrapped
WRAPPED_FRACTION = 0.1  # overturned fraction of the interface columns that counts as wrapped
MAP_TIMES = {"ci": (0.5, 1.0, 1.5), "small": (1.0, 2.0, 3.0)}
MAP_PIXELS = {"ci": 256, "small": 512, "paper": 512}
RESTART_SECONDS = 900  # wall seconds between restart sets of the runs beyond ci


def config_for(variant, size):
    """(KernelType, DesNumNgb, make_kh IC options) of a variant at a size (module docstring)."""
    if variant in ("wengen", "fig6") and size == "small":
        return "wendland-c2", 100, {"layout": "bcc", "seed": "eigenmode"}
    if variant == "fig5" and size != "ci":
        return "quintic-spline", 128, {}
    return "cubic-spline", 32, {}


def kh_params(setup, size, variant, formulation):
    """psph parameters of one KH run."""
    kernel, ngb, _ = config_for(variant, size)
    end = END_TIME.get(size, PAPER_END[variant])
    restarts = {} if size == "ci" else {"CpuTimeBetRestartFile": RESTART_SECONDS}
    return {**restarts, "TimeBegin": 0.0, "TimeMax": end * setup.tau_kh,
            "TimeBetSnapshot": SNAPSHOT_INTERVAL[size] * setup.tau_kh, "PeriodicBoundariesOn": 1,
            "SphFormulation": formulation, "SmoothingLengthWeight": "number", "KernelType": kernel,
            "DesNumNgb": ngb, "GammaAdiabatic": setup.gamma, "CourantFac": 0.075}


def kh_ic_writer(setup, num_ngb, formulation):
    """A function writing the KH ICs of setup to a path: A per phase for the formulations that
    evolve A, u for pressure-energy (make_kh.py)."""
    entropy = formulation != "pressure-energy"

    def write(path):
        ic = make_kh.kh_particles(setup, num_ngb)
        write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["entropy" if entropy else "u"],
                 setup.box, ic["h"], entropy)
    return write


def dense_ids(ic_path):
    """IDs of the dense phase: the particles of the IC with the lower of its two values of A (or
    u; in pressure equilibrium the dense phase is the colder one). Taken from the IC and not from
    the positions because the eigenmode seed moves particles across the interface planes."""
    with h5py.File(ic_path, "r") as f:
        gas = f["PartType0"]
        values = gas["Entropy" if "Entropy" in gas else "InternalEnergy"][...]
        ids = gas["ParticleIDs"][...]
    return ids[values < np.sqrt(values.min() * values.max())]


def colour_cell(setup):
    """Side of the cells of the colour grid: twice the mean particle spacing, so that a cell
    holds ~8 z-columns of particles (a stable colour fraction) and rolls of the seeded
    wavelength (lambda / 2 across) span several cells."""
    return 2.0 * (setup.box[0] * setup.box[1] * setup.box[2] / setup.particles) ** (1.0 / 3.0)


def snapshot_measures(path, setup, dense, num_ngb):
    """(t / tau_KH, mode amplitude / dv_y of all particles, of the dense phase and of the light
    phase, mixed fraction, overturned fraction) of one snapshot; dense: the IDs of the dense
    phase (the colour)."""
    snap = load_snapshot(path)
    volume = snap.mass / snap.density
    colour = np.isin(snap.ids, dense)

    def amplitude(chosen):
        return mode_amplitude(snap.pos[chosen], snap.vel[chosen], volume[chosen], setup.wavelength,
                              setup.interfaces, setup.box[1]) / setup.perturbation

    mixed = mixed_fraction(snap.pos, colour, snap.box, int(num_ngb))
    overturned = overturned_fraction(snap.pos, colour, snap.box, colour_cell(setup), setup.interfaces)
    return (snap.time / setup.tau_kh, amplitude(slice(None)), amplitude(colour), amplitude(~colour),
            mixed, overturned)


def entropy_slice(path, pixels):
    """log10 of the specific entropy A on the slice z = L_z / 2 (Shepard-normalised)."""
    snap = load_snapshot(path)
    grid = box_grid(snap.box, pixels)
    kernel = snap.parameters.get("KernelType", "cubic-spline")
    values = slice_map(snap.pos, snap.h, snap.mass / snap.density, np.log10(snap.entropy), grid,
                       0.5 * snap.box[2], snap.box, kernel, normalize=True)
    return snap.time, values


class KelvinHelmholtz(Problem):
    """One of the KH variants of make_kh.py."""

    default_formulations = ("pressure-entropy", "density-entropy")

    def __init__(self, variant):
        self.variant = variant
        self.name = {"wengen": "kh", "fig5": "kh-fig5", "fig6": "kh-fig6"}[variant]
        self.title = {"wengen": "Kelvin-Helmholtz, Wengen setup (Hopkins 2012, Fig. 2)",
                      "fig5": "Kelvin-Helmholtz, Fig. 5 variant (weaker seed, noisier)",
                      "fig6": "Kelvin-Helmholtz, Fig. 6 variant (contrast 20, unequal masses)"}[variant]

    def runs(self, size, formulations):
        _, ngb, options = config_for(self.variant, size)
        setup = replace(make_kh.setup_for(self.variant, size), **options)
        context = {"setup": setup, "num_ngb": ngb, "size": size}
        return [RunSpec(f, kh_ic_writer(setup, ngb, f), kh_params(setup, size, self.variant, f),
                        context) for f in formulations]

    def analyse(self, results, out_dir):
        runs = {r.spec.label: run_measures(r) for r in results if r.ok}
        if not runs:
            return {"runs": {}}, []
        setup = results[0].spec.context["setup"]
        figures_written = self.plot(results, runs, setup, out_dir)
        summary = {"tau_kh": setup.tau_kh, "linear_growth_rate": 1.0 / setup.tau_kh,
                   "fit_window_tau": list(FIT_WINDOW), "late_window_tau": list(LATE_WINDOW),
                   "wavelength": setup.wavelength,
                   "perturbation": setup.perturbation, "contrast": setup.contrast,
                   "particles": setup.particles, "wrapped_fraction_threshold": WRAPPED_FRACTION}
        return {"runs": runs, **summary}, figures_written

    def plot(self, results, runs, setup, out_dir):
        """The mode-amplitude, mixing, overturned-fraction and entropy-map figures of the runs'
        metrics (run_measures); returns their file names."""

        def curves(key):
            return {k: (m["t_over_tau"], m[key]) for k, m in runs.items()}

        t = np.linspace(0.0, max(m["t_over_tau"][-1] for m in runs.values()), 50)
        first = next(iter(runs.values()))
        anchor = np.interp(FIT_WINDOW[0], first["t_over_tau"], first["mode_amplitude"])
        reference = (t, anchor * np.exp(t - FIT_WINDOW[0]), "linear theory, exp(t / tau_KH)")
        names = [f"{self.name}_mode.png", f"{self.name}_mixing.png", f"{self.name}_entropy.png",
                 f"{self.name}_overturned.png", f"{self.name}_mode_phases.png"]
        figures.time_series(curves("mode_amplitude"), "t / tau_KH", "mode amplitude / dv_y",
                            out_dir / names[0], f"{self.name}: seeded v_y mode", logy=True,
                            reference=reference)
        figures.time_series(curves("mixed_fraction"), "t / tau_KH", "mixed fraction",
                            out_dir / names[1], f"{self.name}: colour mixing")
        figures.time_series(curves("overturned_fraction"), "t / tau_KH",
                            "overturned fraction of the interface", out_dir / names[3],
                            f"{self.name}: rolls (wrapped at >= {WRAPPED_FRACTION})")
        phases = {f"{k}, {phase}": (m["t_over_tau"], m[f"mode_amplitude_{phase}"])
                  for k, m in runs.items() for phase in ("dense", "light")}
        figures.time_series(phases, "t / tau_KH", "mode amplitude / dv_y", out_dir / names[4],
                            f"{self.name}: seeded v_y mode in each phase", logy=True, reference=reference)
        self.plot_maps(results, setup, out_dir / names[2])
        return names

    def plot_maps(self, results, setup, path):
        """Entropy slices of every run at the MAP_TIMES (tau_KH) of the size."""
        size = results[0].spec.context["size"]
        wanted = MAP_TIMES.get(size, (2.0, PAPER_END[self.variant]))
        rows = {}
        for r in results:
            if not r.ok:
                continue
            snaps = r.snapshots()
            times = [load_snapshot(s).time / setup.tau_kh for s in snaps]
            picks = figures.nearest_snapshots(times, wanted)
            rows[r.spec.label] = [(f"t = {times[k]:.2f} tau_KH", entropy_slice(snaps[k], MAP_PIXELS[size])[1])
                                  for k in picks]
        figures.map_grid(rows, path, f"{self.name}: specific entropy A, slice z = L_z / 2", "log10 A",
                         (0.0, setup.box[0], 0.0, setup.box[1]), cmap="inferno")


def wrap_time(t, overturned):
    """First t / tau_KH at which the overturned fraction reaches WRAPPED_FRACTION (None if never)."""
    hits = np.nonzero(np.asarray(overturned) >= WRAPPED_FRACTION)[0]
    return float(t[hits[0]]) if hits.size else None


def run_measures(result):
    """Metrics of one run: its series against t / tau_KH and the numbers fitted to them."""
    ctx = result.spec.context
    snaps = result.snapshots()
    dense = dense_ids(result.directory / "ic.hdf5")
    rows = np.array([snapshot_measures(s, ctx["setup"], dense, ctx["num_ngb"]) for s in snaps])
    t, amplitude, amplitude_dense, amplitude_light, mixed, overturned = rows.T
    rate, error = fit_growth_rate(t, amplitude, FIT_WINDOW)  # per tau_KH: linear theory gives 1
    late, late_error = fit_growth_rate(t, amplitude, LATE_WINDOW)
    wrapped = wrap_time(t, overturned)
    metrics = {"t_over_tau": t.tolist(), "mode_amplitude": amplitude.tolist(),
               "mode_amplitude_dense": amplitude_dense.tolist(),
               "mode_amplitude_light": amplitude_light.tolist(),
               "mixed_fraction": mixed.tolist(), "overturned_fraction": overturned.tolist(),
               "growth_rate_over_linear": rate, "growth_rate_error": error,
               "late_growth_rate_over_linear": late, "late_growth_rate_error": late_error,
               "phase_growth_rate_over_linear": {
                   phase: list(fit_growth_rate(t, m, FIT_WINDOW))
                   for phase, m in (("dense", amplitude_dense), ("light", amplitude_light))},
               "wrap_time_tau": wrapped,
               "wrapped_by_3_tau": None if t[-1] < WRAP_BY and wrapped is None
               else wrapped is not None and wrapped <= WRAP_BY,
               "end_time_tau": float(t[-1]),
               "final_mixed_fraction": float(mixed[-1]), "wall_seconds": result.wall_seconds}
    return metrics
