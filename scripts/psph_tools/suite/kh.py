"""Kelvin-Helmholtz tests (Hopkins 2012, section 4.3): the Wengen setup ("kh", Fig. 2), its
viscosity comparison ("kh-fig3", Fig. 3) and kernel comparison ("kh-fig4", Fig. 4), and the
Fig. 5 ("kh-fig5") and Fig. 6 ("kh-fig6") variants of ics/make_kh.py.

Measures, per run and snapshot: the amplitude of the seeded v_y mode (psph_tools.kh) against
t / tau_KH, its growth rate fitted over 0.5-1.5 tau_KH compared with linear theory (1 / tau_KH)
and with linear theory's curve for the run's seed fitted over the same window
(psph_tools.kh.seeded_mode_amplitude: the Wengen v_y seed starts the growing and the decaying
mode with equal amplitudes, so even linear theory grows at 0.77 of 1 / tau_KH there), and over
1.5-3 tau_KH (the non-linear growth), each with the standard error of the fit; the same
amplitude of each phase alone (with unequal densities the eigenmode's v_y differs between the
sides: the light side's carries the flow of the light gas over the moving corrugation,
k (U - c_r) xi); the colour-mixing fraction and the overturned fraction of the colour interface
(psph_tools.mixing; colour = the initial phase). The rolls count as wrapped once at least
WRAPPED_FRACTION of the interface columns cross it three times or more: a roll that has turned
past the vertical overhangs a quarter to half of its wavelength, so two rolls per interface
give 0.25-0.5 of the columns; 0.1 is well above the zero of an unrolled interface and of the
noise of single mixed cells, which the hysteresis of mixing.crossings removes. Figures: the
mode amplitude, mixing and overturned fraction against time, and specific-entropy slices
through the middle of the box (like the paper's figures).

The paper's configuration is the default of kh, kh-fig3 and kh-fig4 (KhChoice(): Hopkins 2012,
section 3.3: quintic spline with 128 neighbours in every test unless said otherwise; section
4.3: the Wengen IC with its v_y seed of 4 km/s at lambda = 128 kpc; section 3.1: Morris &
Monaghan (1997) viscosity with the Balsara switch). kh-fig3 replaces the viscosity by the
constant one (alpha = ArtBulkViscConst everywhere, the Balsara switch kept), kh-fig4 the kernel
by the four of the paper's Fig. 4 (KERNELS). The options of scripts/suite (--kernel, --seed,
--layout) replace a part of the choice: the eigenmode seed, Wendland C2 with 100 neighbours and
BCC / BCC lattices are what the earlier small runs of docs/kh.md used. kh-fig5 keeps the quintic
spline / 128 except at ci (its support would exceed half the 16 kpc depth: cubic spline / 32)
and kh-fig6 the configuration of its measured small run (Wendland C2 / 100, BCC / BCC,
eigenmode seed; cubic spline / 32 at the other sizes).

Sizes (kh_setup; resolution relative to the paper's 10^6 particles in docs/kh.md): at ci the
paper family runs one wavelength in a 128 x 128 x 80 kpc box with CI_PARTICLES (smoke test of
the whole chain within the CI budget; the 80 kpc depth is what lets the 442-neighbour kernel's
support fit under half the depth at so few particles); at small kh and kh-fig3 run the full
Wengen box with SMALL_PARTICLES, kh-fig4 one wavelength (128 x 128 x 24 kpc) at the same
particle spacing (FIG4_SMALL_BOX: the 442-neighbour support, 11.0 kpc there, needs more than
16 kpc of depth); at paper every target has the paper's box and 10^6 particles. The paper
family ends at PAPER_FAMILY_END (ci: 0.7 tau_KH, three snapshots in the fit window; small:
2 tau_KH, the paper's first Fig. 2 time, within an hour on 2 cores), at paper at the time of the
paper's figure. Runs beyond ci write a restart set every 15 minutes of wall time
(problem.restart_params; `scripts/suite ... --resume`).
"""

from dataclasses import dataclass, replace

import h5py
import numpy as np

from ics import make_kh
from ics.gadget_hdf5 import write_ic
from psph_tools.kernels import KERNELS as MAP_KERNELS
from psph_tools.kh import fit_growth_rate, mode_amplitude, seeded_mode_amplitude
from psph_tools.mixing import mixed_fraction, overturned_fraction
from psph_tools.snapshot import load_snapshot
from psph_tools.sph_map import box_grid, slice_map
from psph_tools.suite import figures
from psph_tools.suite.problem import Problem, RunSpec, restart_params

END_TIME = {"ci": 1.5, "small": 3.0}  # tau_KH; paper: the time of the paper's figure
PAPER_FAMILY_END = {"ci": 0.7, "small": 2.0}  # tau_KH, kh / kh-fig3 / kh-fig4 (module docstring)
PAPER_END = {"wengen": 8.0, "fig3": 12.0, "fig4": 3.0, "fig5": 3.0, "fig6": 10.0}
SNAPSHOT_INTERVAL = {"ci": 0.1, "small": 0.1, "paper": 0.25}  # tau_KH
FIT_WINDOW = (0.5, 1.5)  # tau_KH
LATE_WINDOW = (1.5, 3.0)  # tau_KH
WRAP_BY = 3.0  # tau_KH: the time by which the rolls must have wrapped
WRAPPED_FRACTION = 0.1  # overturned fraction of the interface columns that counts as wrapped
MAP_TIMES = {"ci": (0.5, 1.0, 1.5), "small": (1.0, 2.0, 3.0)}
MAP_PIXELS = {"ci": 256, "small": 512, "paper": 512}
PAPER_FAMILY = ("wengen", "fig3", "fig4")  # the targets of the Wengen IC in the paper's configuration
CI_BOX, CI_PARTICLES = (128.0, 128.0, 80.0), 5000
SMALL_PARTICLES = 125_000  # kh and kh-fig3 at small, in the full 256 x 256 x 16 kpc box
FIG4_SMALL_BOX = (128.0, 128.0, 24.0)
KERNELS = {  # the suite's kernel choices: name -> (KernelType, DesNumNgb)
    "quintic-128": ("quintic-spline", 128),  # Hopkins 2012, section 3.3: the paper's default
    "cubic-32": ("cubic-spline", 32),
    "wendland-c2-100": ("wendland-c2", 100),
    "core-triangle-quartic-442": ("core-triangle-quartic", 442),  # the paper's Fig. 4
    "core-triangle-cubic-128": ("core-triangle-cubic", 128),  # the paper's Fig. 4
}
SEEDS, LAYOUTS, VISCOSITIES = ("wengen", "eigenmode"), make_kh.LAYOUTS, ("morris-monaghan", "constant")
SCANS = {"fig3": ("viscosity", VISCOSITIES),
         "fig4": ("kernel", ("core-triangle-quartic-442", "core-triangle-cubic-128", "quintic-128",
                             "cubic-32"))}


@dataclass(frozen=True)
class KhChoice:
    """Kernel (a KERNELS name), seed and lattice layout (make_kh) and viscosity of a KH run; the
    defaults are the paper's configuration (module docstring)."""

    kernel: str = "quintic-128"
    seed: str = "wengen"
    layout: str = "lattice"
    viscosity: str = "morris-monaghan"


def base_choice(variant, size):
    """The KhChoice of a variant at a size before the command line's options (module docstring)."""
    if variant == "fig6":
        small = size == "small"
        return KhChoice("wendland-c2-100" if small else "cubic-32", "eigenmode" if small else "wengen",
                        "bcc" if small else "lattice")
    if variant == "fig5" and size == "ci":
        return KhChoice("cubic-32")
    return KhChoice()


def kh_setup(variant, size):
    """The make_kh.KhSetup of a variant at a size (module docstring)."""
    setup = make_kh.setup_for("wengen" if variant in PAPER_FAMILY else variant, size)
    if variant not in PAPER_FAMILY or size == "paper":
        return setup
    if size == "ci":
        return replace(setup, box=CI_BOX, particles=CI_PARTICLES)
    if variant == "fig4":  # the full box's particle spacing in the smaller box
        volume = FIG4_SMALL_BOX[0] * FIG4_SMALL_BOX[1] * FIG4_SMALL_BOX[2]
        count = SMALL_PARTICLES * volume / (make_kh.BOX[0] * make_kh.BOX[1] * make_kh.BOX[2])
        return replace(setup, box=FIG4_SMALL_BOX, particles=int(round(count)))
    return replace(setup, particles=SMALL_PARTICLES)


def kh_params(setup, size, variant, formulation, choice):
    """psph parameters of one KH run."""
    kernel, ngb = KERNELS[choice.kernel]
    ends = PAPER_FAMILY_END if variant in PAPER_FAMILY else END_TIME
    end = ends.get(size, PAPER_END[variant])
    return {**restart_params(size), "TimeBegin": 0.0, "TimeMax": end * setup.tau_kh,
            "TimeBetSnapshot": SNAPSHOT_INTERVAL[size] * setup.tau_kh, "PeriodicBoundariesOn": 1,
            "SphFormulation": formulation, "SmoothingLengthWeight": "number", "KernelType": kernel,
            "DesNumNgb": ngb, "GammaAdiabatic": setup.gamma, "CourantFac": 0.075,
            "ArtViscScheme": choice.viscosity, "BalsaraSwitch": 1}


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
    kernel = kernel if kernel in MAP_KERNELS else "quintic-spline"  # core-triangle: a spline map
    values = slice_map(snap.pos, snap.h, snap.mass / snap.density, np.log10(snap.entropy), grid,
                       0.5 * snap.box[2], snap.box, kernel, normalize=True)
    return snap.time, values


NAMES = {"wengen": "kh", "fig3": "kh-fig3", "fig4": "kh-fig4", "fig5": "kh-fig5", "fig6": "kh-fig6"}
TITLES = {"wengen": "Kelvin-Helmholtz, Wengen setup (Hopkins 2012, Fig. 2)",
          "fig3": "Kelvin-Helmholtz, Morris & Monaghan vs constant viscosity (Hopkins 2012, Fig. 3)",
          "fig4": "Kelvin-Helmholtz, four kernels (Hopkins 2012, Fig. 4)",
          "fig5": "Kelvin-Helmholtz, Fig. 5 variant (weaker seed, noisier)",
          "fig6": "Kelvin-Helmholtz, Fig. 6 variant (contrast 20, unequal masses)"}


class KelvinHelmholtz(Problem):
    """One of the KH targets (module docstring); kernel, seed, layout: the command line's
    replacements of the target's KhChoice (None: keep it)."""

    def __init__(self, variant, kernel=None, seed=None, layout=None):
        self.variant, self.name, self.title = variant, NAMES[variant], TITLES[variant]
        self.overrides = {k: v for k, v in (("kernel", kernel), ("seed", seed), ("layout", layout))
                          if v is not None}
        scanned = SCANS.get(variant, (None,))[0]
        if scanned in self.overrides:
            raise ValueError(f"{self.name} compares the {scanned}s itself: leave out --{scanned}")
        self.default_formulations = (("pressure-entropy",) if variant in SCANS
                                     else ("pressure-entropy", "density-entropy"))

    def choices(self, size):
        """(label suffix, KhChoice) of the runs of one formulation: one, or one per scanned value."""
        base = replace(base_choice(self.variant, size), **self.overrides)
        if self.variant not in SCANS:
            return [("", base)]
        field, values = SCANS[self.variant]
        return [(v, replace(base, **{field: v})) for v in values]

    def runs(self, size, formulations):
        setup = kh_setup(self.variant, size)
        specs = []
        for f in formulations:
            for suffix, choice in self.choices(size):
                label = suffix if len(formulations) == 1 and suffix else "_".join(filter(None, (f, suffix)))
                run_setup = replace(setup, seed=choice.seed, layout=choice.layout)
                ngb = KERNELS[choice.kernel][1]
                context = {"setup": run_setup, "num_ngb": ngb, "size": size, "choice": choice}
                specs.append(RunSpec(label, kh_ic_writer(run_setup, ngb, f),
                                     kh_params(run_setup, size, self.variant, f, choice), context))
        return specs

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
                   "particles": setup.particles, "box": list(setup.box), "seed": setup.seed,
                   "seed_linear_rate_over_linear": seed_linear_rate(setup),
                   "wrapped_fraction_threshold": WRAPPED_FRACTION}
        return {"runs": runs, **summary}, figures_written

    def plot(self, results, runs, setup, out_dir):
        """The mode-amplitude, mixing, overturned-fraction and entropy-map figures of the runs'
        metrics (run_measures); returns their file names."""

        def curves(key):
            return {k: (m["t_over_tau"], m[key]) for k, m in runs.items()}

        t = np.linspace(0.0, max(m["t_over_tau"][-1] for m in runs.values()), 50)
        first = next(iter(runs.values()))
        anchor = np.interp(FIT_WINDOW[0], first["t_over_tau"], first["mode_amplitude"])
        shape = seeded_mode_amplitude(t, setup.seed, setup.rho_dense, setup.rho_light)
        start = seeded_mode_amplitude(FIT_WINDOW[0], setup.seed, setup.rho_dense, setup.rho_light)
        reference = (t, anchor * shape / start, f"linear theory, {setup.seed} seed")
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


def seed_linear_rate(setup, times=None):
    """Growth rate times tau_KH that a fit over FIT_WINDOW gives for linear theory's curve of the
    seed (psph_tools.kh.seeded_mode_amplitude), sampled at times (default: every 0.1 tau_KH)."""
    t = np.arange(0.0, FIT_WINDOW[1] + 1e-9, 0.1) if times is None else np.asarray(times)
    return fit_growth_rate(t, seeded_mode_amplitude(t, setup.seed, setup.rho_dense, setup.rho_light),
                           FIT_WINDOW)[0]


def wrap_time(t, overturned):
    """First t / tau_KH at which the overturned fraction reaches WRAPPED_FRACTION (None if never)."""
    hits = np.nonzero(np.asarray(overturned) >= WRAPPED_FRACTION)[0]
    return float(t[hits[0]]) if hits.size else None


def measure_series(snapshots, setup, dense, num_ngb):
    """snapshot_measures of each snapshot, in time order, as its columns: t / tau_KH, the mode
    amplitude of all particles, of the dense and of the light phase, the mixed and the
    overturned fraction."""
    return np.array(sorted(snapshot_measures(s, setup, dense, num_ngb) for s in snapshots)).T


def growth_metrics(t, amplitude, setup):
    """The mode's growth rate fitted over FIT_WINDOW (per tau_KH: linear theory gives 1), its
    error, and its ratio to linear theory's for the seed of setup."""
    rate, error = fit_growth_rate(t, amplitude, FIT_WINDOW)
    return {"growth_rate_over_linear": rate, "growth_rate_error": error,
            "growth_rate_over_seed_linear": rate / seed_linear_rate(setup, t)}


def run_measures(result):
    """Metrics of one run: its series against t / tau_KH and the numbers fitted to them."""
    ctx = result.spec.context
    dense = dense_ids(result.directory / "ic.hdf5")
    t, amplitude, amplitude_dense, amplitude_light, mixed, overturned = measure_series(
        result.snapshots(), ctx["setup"], dense, ctx["num_ngb"])
    late, late_error = fit_growth_rate(t, amplitude, LATE_WINDOW)
    wrapped = wrap_time(t, overturned)
    metrics = {"t_over_tau": t.tolist(), "mode_amplitude": amplitude.tolist(),
               "mode_amplitude_dense": amplitude_dense.tolist(),
               "mode_amplitude_light": amplitude_light.tolist(),
               "mixed_fraction": mixed.tolist(), "overturned_fraction": overturned.tolist(),
               **growth_metrics(t, amplitude, ctx["setup"]),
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
