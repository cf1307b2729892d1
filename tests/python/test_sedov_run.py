"""Strong Sedov blast at ci size (32^3): psph on the uniform cold lattice of ics/make_sedov.py
(--energy 0) with params/sedov.param, which injects 6.78e53 erg into the 64 central particles and
runs to 20 Myr, for density-entropy, pressure-energy and pressure-entropy (xtilde = 1).

Checked against the issue's targets: the shock radius (radius of peak density,
plot_sedov.fitted_shock_radius: a local quadratic fit of ln rho against r in a window one ambient
kernel support wide, accurate to 0.5% of R on synthetic data, tests/python/test_shock_radius.py)
within 5% of the analytic 1.185 kpc, |dE/E| <= 1e-3 with adaptive steps and the limiter on, and
with a global step, second-order convergence of dE/E with no error floor above ~1e-5. Reported as
the issue asks, with the property each must show: the same runs without the limiter (much worse)
and without grad-h terms (order-0.1 errors for the entropy formulations). Where a target is not
met at this resolution the test is marked xfail with the measured value and the reason (see the
notes there); strict, so that meeting it shows up as a failure to remove the mark.

The radius tests run in the ci configuration of params/sedov_ci.param: the energy shared by
kernel weight (InjectionShape kernel, allowed by the issue, same 64 particles; see
KERNEL_INJECTION), Morris & Monaghan viscosity with alpha_max = 1.5 and no Balsara switch, and
CourantFac 0.05 (see CI_CONFIGURATION). The top hat of params/sedov.param (the paper's setup) and
the kernel injection with its default viscosity are measured and reported alongside.
"""

import functools
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import pytest

import plot_sedov
from conftest import _run_psph
from psph_tools.conservation import energy_error, load_conservation
from psph_tools.profiles import radial_distance, shock_radius
from psph_tools.sedov import SedovBlast, sph_peak_radius
from psph_tools.snapshot import load_snapshot
from psph_tools.param_file import physics_parameters
from psph_tools.units import GADGET_UNITS

ROOT = Path(__file__).resolve().parents[2]
SCHEMES = ["density-entropy", "pressure-energy", "pressure-entropy"]
BLAST_ERG = 6.78e53


def sedov_parameters(name="sedov"):
    """params/<name>.param as key -> value, without the file locations."""
    return physics_parameters(ROOT / "params" / f"{name}.param")


@pytest.fixture(scope="module")
def sedov_ic(sedov_ci_ic):
    return sedov_ci_ic


@dataclass
class SedovRun:
    """One run: its last snapshot, dE/E and conservation log; the shock radius errors (measured /
    analytic - 1) are measured when first asked for."""

    snapshot: Path
    energy: float
    table: dict

    @cached_property
    def radius(self):
        """Radius of peak density by the local fit (plot_sedov.fitted_shock_radius)."""
        snap = load_snapshot(self.snapshot)
        return plot_sedov.fitted_shock_radius(snap) / analytic_radius(snap) - 1.0

    @cached_property
    def binned_radius(self):
        """Peak of the binned median density, bins of half the mean spacing (the former measure)."""
        snap = load_snapshot(self.snapshot)
        r = radial_distance(snap.pos, 0.5 * snap.box, snap.box)
        width = 0.5 * (np.prod(snap.box) / snap.n) ** (1.0 / 3.0)
        edges = np.arange(0.0, 0.5 * snap.box.min() + width, width)
        return shock_radius(r, snap.density, edges) / analytic_radius(snap) - 1.0

    @cached_property
    def sph_peak_radius(self):
        """Radius of peak density of a perfect SPH run (psph_tools.sedov.sph_peak_radius)."""
        snap = load_snapshot(self.snapshot)
        volume = float(np.prod(snap.box))
        return perfect_sph_radius(float(snap.mass.sum()) / volume, snap.n / volume, snap.time) - 1.0


def analytic_radius(snap):
    """The analytic R(t) of the issue's blast in the snapshot's mean density."""
    return SedovBlast(BLAST_ERG / GADGET_UNITS.energy_erg,
                      snap.mass.sum() / np.prod(snap.box)).shock_radius(snap.time)


@functools.lru_cache
def perfect_sph_radius(rho0, number_density, time):
    """sph_peak_radius / R(t), cubic spline with 32 neighbours at the mean number density (the
    same for every run at the same time)."""
    blast = SedovBlast(BLAST_ERG / GADGET_UNITS.energy_erg, rho0)
    support = plot_sedov.ambient_support(number_density)
    return sph_peak_radius(blast, time, support) / blast.shock_radius(time)


@pytest.fixture(scope="module")
def sedov_run(tmp_path_factory, sedov_ic):
    """run(formulation, param_file="sedov", **overrides) -> SedovRun, params/<param_file>.param
    with the overrides; each configuration runs once per module."""
    runs = {}

    def run(formulation, param_file="sedov", **overrides):
        key = (formulation, param_file, tuple(sorted(overrides.items())))
        if key not in runs:
            params = sedov_parameters(param_file) | {"SphFormulation": formulation} | overrides
            out = _run_psph(tmp_path_factory.mktemp("sedov"), sedov_ic, **params)
            log = out / "conservation.txt"
            runs[key] = SedovRun(out / "snapshot_002.hdf5", energy_error(log),
                                 load_conservation(log))
        return runs[key]

    return run


def xfail(reason):
    return pytest.mark.xfail(reason=reason, strict=True)


# The radius tests' configuration: the 64 particles share E by kernel weight instead of equally.
# Why, on physics grounds (measured; docs/sedov.md): the top hat puts a jump of ~4e5 in u (and
# A) between neighbouring particles, far below the kernel scale. The pressure formulations weight
# every pair force by x_i x_j (x = (gamma-1) m u or m A^(1/gamma)), so the cold particles next to
# the hot cube barely push or resist: its corners run out along the body diagonals (+30-40% of R)
# and the shell lags along the axes (radius -18% pressure-energy, -16% pressure-entropy, against
# -4.5% for density-entropy). The kernel-weighted shares resolve the injected region on the
# kernel scale, so the blast no longer depends on how a formulation treats an unresolved jump:
# the three conservative schemes then agree to 1.4% (test_kernel_injection_makes_the_schemes_agree),
# as the paper finds for its resolved run (Hopkins 2012, sec. 4.2, Fig. 1).
KERNEL_INJECTION = {"InjectionShape": "kernel"}
TOP_HAT = {}

# The ci configuration (params/sedov_ci.param): kernel injection, Morris & Monaghan (1997)
# viscosity with alpha_max = 1.5 and without the Balsara (1989) switch, CourantFac 0.05.
# Why (measured; docs/sedov.md): with the paper's viscosity (alpha_max = 1, Balsara on) the runs
# keep 4.5%, 13%, 11% of E (density-entropy, pressure-energy, pressure-entropy) as particle
# velocity noise about the mean radial flow, which never becomes heat: the interior lacks
# pressure and the shell peaks at -5.6%, -6.8%, -5.4%. The Balsara factor |div v| / (|div v| +
# |curl v|) lowers the viscosity exactly on that noise (its curl), and alpha_max = 1.5 damps it
# faster: noise 2.9%, 6.2%, 5.2% of E, E_kin/E 0.279, 0.298, 0.308 (Sedov: 0.283), radius -3.4%,
# -3.6%, -3.9%. CourantFac 0.05 keeps density-entropy's |dE/E| at 6.3e-4 (1.3e-3 at 0.075).
CI_CONFIGURATION = {"param_file": "sedov_ci"}

# Why the radius misses 5% with the paper's viscosity (alpha_max = 1, Balsara on; measured,
# docs/sedov.md): an SPH density is the kernel-smoothed profile, whose peak lies inside the jump
# at R. For particles that follow the exact solution, with h at 32 neighbours, it is at -4.0% at
# 32^3 for the continuous profile (psph_tools.sedov.sph_peak_radius; -3.7% at 48^3, -3.3% at
# 64^3) and, measured with the fit on particles of the IC moved to their exact Lagrangian radii,
# -5.1% on the lattice and -4.4% on the glass. The runs' peak lies further in (kernel injection:
# -5.6%, -6.8%, -5.4%; density-entropy with the top hat -4.5%), and they carry too much kinetic
# energy (E_kin/E = 0.31, 0.37, 0.375 against the Sedov 0.283), all of it particle noise
# (tangential motion and scatter about the mean v_r: 4.5%, 13%, 11% of E), not thermalised: the
# ci configuration damps it. The measure itself is conditioned to ~1% on these runs (the top of
# the shell is flat: windows of 0.45-0.6 H give radii 1% apart; ci configuration: -2.8% to
# -4.4%), and the miss does not shrink at 40^3 and 48^3 (kernel: -5.3%, -4.8%, -4.7% and -6.4%,
# -4.5%, -6.1%) or at 64^3 (top hat: -5.1%, -6.6%, -7.7%).
RESOLVED_SHELL = "particle noise (4.5-13% of E) not thermalised with alpha_max = 1 and Balsara on"
TOP_HAT_LAG = "top-hat entropy jump unresolved by the pressure formulations at 32^3"
RADIUS_CASES = [
    pytest.param("density-entropy", CI_CONFIGURATION, id="density-entropy-ci"),
    pytest.param("pressure-energy", CI_CONFIGURATION, id="pressure-energy-ci"),
    pytest.param("pressure-entropy", CI_CONFIGURATION, id="pressure-entropy-ci"),
    pytest.param("density-entropy", KERNEL_INJECTION, id="density-entropy-kernel",
                 marks=xfail(f"-5.6%: {RESOLVED_SHELL}")),
    pytest.param("pressure-energy", KERNEL_INJECTION, id="pressure-energy-kernel",
                 marks=xfail(f"-6.8%: {RESOLVED_SHELL}")),
    pytest.param("pressure-entropy", KERNEL_INJECTION, id="pressure-entropy-kernel",
                 marks=xfail(f"-5.4%: {RESOLVED_SHELL}")),
    pytest.param("density-entropy", TOP_HAT, id="density-entropy-tophat"),
    pytest.param("pressure-energy", TOP_HAT, id="pressure-energy-tophat",
                 marks=xfail(f"-18.4%: {TOP_HAT_LAG}")),
    pytest.param("pressure-entropy", TOP_HAT, id="pressure-entropy-tophat",
                 marks=xfail(f"-15.7%: {TOP_HAT_LAG}")),
]


@pytest.mark.parametrize("formulation, injection", RADIUS_CASES)
def test_shock_radius_within_5_percent(sedov_run, formulation, injection):
    run = sedov_run(formulation, **injection)
    print(f"{formulation} {injection}: radius {run.radius:+.4f} (binned {run.binned_radius:+.4f}, "
          f"perfect SPH {run.sph_peak_radius:+.4f})")
    assert abs(run.radius) <= 0.05, f"shock radius off by {run.radius:+.3f}"


@pytest.mark.parametrize("formulation", SCHEMES)
def test_shock_radius_within_5_percent_of_the_resolved_peak(sedov_run, formulation):
    # The 5%, against the radius of peak density an SPH density can show (the exact
    # profile smoothed as SPH smooths it, -4.0% at 32^3) instead of the jump at R: measured
    # -1.6%, -2.8%, -1.4% with kernel injection.
    run = sedov_run(formulation, **KERNEL_INJECTION)
    assert abs(run.radius - run.sph_peak_radius) <= 0.05, \
        f"{run.radius:+.3f} against {run.sph_peak_radius:+.3f}"


def test_kernel_injection_makes_the_schemes_agree(sedov_run):
    # The conservative schemes solve the same equations, so on a resolved injection their shock
    # radii agree to the measure's conditioning (~1% each, see above): spread measured 1.4% with
    # kernel injection, against 13.9% with the top hat; 3% asserted.
    kernel = [sedov_run(f, **KERNEL_INJECTION).radius for f in SCHEMES]
    top_hat = [sedov_run(f).radius for f in SCHEMES]
    print(f"radius spread: kernel {np.ptp(kernel):.4f}, top hat {np.ptp(top_hat):.4f}")
    assert np.ptp(kernel) <= 0.03 < np.ptp(top_hat)


@pytest.mark.parametrize("injection", [TOP_HAT, KERNEL_INJECTION, CI_CONFIGURATION],
                         ids=["tophat", "kernel", "ci"])
@pytest.mark.parametrize("formulation", SCHEMES)
def test_energy_with_adaptive_steps_and_limiter(sedov_run, formulation, injection):
    # Measured dE/E (density-entropy, pressure-energy, pressure-entropy): top hat 3.1e-4,
    # -1.5e-4, 4.6e-4; kernel injection 4.5e-4, -6.9e-4, 7.7e-4; ci configuration 4.1e-4,
    # -1.9e-4, 5.3e-4. Pressure-energy with kernel injection is the global step's own truncation
    # (-8.8e-4 at this CourantFac); the rest of the adaptive-step error is that of neighbours in
    # different bins, which sharing the lower bin within a factor 2 of step halves (docs/sedov.md).
    run = sedov_run(formulation, **injection)
    print(f"{formulation}: dE/E {run.energy:.3e} over {len(run.table['time'])} rows")
    assert len(run.table["time"]) > 40
    assert abs(run.energy) <= 1e-3, f"dE/E = {run.energy:.3e}"


# With a global step the only energy error is the O(dt^2) truncation of the KDK leapfrog.
# Measured at this size, dE/E (steps to 20 Myr) at CourantFac 0.075, 0.0375, 0.01875, 0.009375,
# 0.0046875 (each half the one before; dt = 2 C h / v_sig):
#   density-entropy   2.1e-4 (64),  4.8e-5 (128), 1.1e-5 (256), 2.8e-6 (512),   6.9e-7 (1024)
#   pressure-energy  -4.2e-4 (95), -1.3e-4 (191), -3.5e-5 (381), -9.4e-6 (760), -2.4e-6 (1519)
#   pressure-entropy  2.7e-4 (92),  6.2e-5 (185),  1.5e-5 (368),  3.7e-6 (734),   8.9e-7 (1469)
# All three fall 3.3-4.4x per halving: second order (pressure-entropy 4.1-4.3x since it kicks
# A^(1/gamma), docs/sedov.md; before, its A-linear kicks lost energy early and the truncation
# made it up later, a non-monotonic series of small values). Steps are powers of two of the
# output interval, so only a factor 2 in CourantFac halves every step.
# The first three of the series, from params/sedov.param's CourantFac (0.075): ~1750 steps.
GLOBAL_COURANT = tuple(float(sedov_parameters()["CourantFac"]) / 2**k for k in range(3))


@pytest.mark.parametrize("formulation", SCHEMES)
def test_global_step_error_is_second_order_with_no_floor(sedov_run, formulation):
    # If dE/E = a C^2 + f, with f any error that does not fall with the step, each halving of C
    # cuts it ~4x: at least 3x at both halvings (the 3 allows for the O(dt^3) remainder;
    # pressure-energy's first halving, 3.27x, is the lowest measured), and f, estimated by
    # Richardson extrapolation of the two finer runs to C = 0, (4 e_fine - e_mid) / 3, within
    # the 1e-5 (measured -7.4e-7, -4.1e-6, -3.8e-7; ratios 4.39 4.19, 3.27 3.65, 4.30
    # 4.07 for density-entropy, pressure-energy, pressure-entropy).
    errors = [sedov_run(formulation, IndividualTimesteps=0, CourantFac=c).energy
              for c in GLOBAL_COURANT]
    ratios = [coarse / fine for coarse, fine in zip(errors, errors[1:])]
    assert min(ratios) >= 3.0, f"dE/E {errors}"
    floor = (4.0 * errors[2] - errors[1]) / 3.0
    assert abs(floor) <= 1e-5, f"dE/E {errors}, extrapolated to C = 0: {floor:.2e}"


@pytest.mark.parametrize("formulation", SCHEMES)
def test_limiter_off_loses_conservation(sedov_run, formulation):
    # Without the limiter, cold particles on long steps are hit mid-step by the blast (Hopkins
    # 2012 §3.2, footnote 6). Measured dE/E at this size: 1.4e-1 and 8.2e-1 (density-entropy,
    # pressure-entropy) against 3.1e-4 and 4.6e-4 with it (400-1800x); the limiter must gain at
    # least 10x. Or the run cannot go on: a particle that integrates over its whole long step
    # the rate the arriving blast gave it can be kicked to u < 0 (Saitoh & Makino 2009, §2),
    # which psph refuses with a one-line error. Pressure-energy does so since the inactive
    # neighbours' kernel sums are predicted rather than recomputed.
    with_limiter = sedov_run(formulation).energy
    try:
        without = sedov_run(formulation, TimestepLimiter=0).energy
    except AssertionError as stopped:
        assert "would become" in str(stopped), str(stopped)
        print(f"{formulation}: dE/E {with_limiter:.2e} with the limiter; stopped without it")
        return
    print(f"{formulation}: dE/E {with_limiter:.2e} with the limiter, {without:.2e} without")
    assert abs(without) >= 10.0 * abs(with_limiter)


@pytest.mark.parametrize("formulation", ["density-entropy", "pressure-entropy"])
def test_no_grad_h_terms_break_energy_conservation_of_entropy_formulations(sedov_run, formulation):
    # Entropy formulations conserve energy only if the force is -dE_th/dr at fixed A, which needs
    # the grad-h factors; with f_ij = 1 the error is of the order of the variation of h over a
    # kernel, O(0.1) in a blast (Hopkins 2012 §4.2). Measured: +0.108 (density-entropy), -0.124
    # (pressure-entropy); 1e-2 is an order of magnitude below that and 30x above the 3e-4 of the
    # runs with the terms.
    de = sedov_run(formulation, GradHTerms=0).energy
    print(f"{formulation} without grad-h terms: dE/E = {de:.3e}")
    assert abs(de) >= 1e-2


def test_no_grad_h_terms_keep_energy_of_pressure_energy(sedov_run):
    # Pressure-energy evolves u with the same f_ij as the EOM (docs/equations.md), so
    # energy is conserved whatever f_ij is: the error stays at the adaptive-step level (measured
    # 1.9e-4 without, 3.6e-4 with the terms), the 1e-3 target of the adaptive runs.
    de = sedov_run("pressure-energy", GradHTerms=0).energy
    assert abs(de) <= 1e-3, f"dE/E = {de:.3e}"


@pytest.mark.parametrize("injection", [TOP_HAT, KERNEL_INJECTION], ids=["tophat", "kernel"])
def test_injection_adds_exactly_the_blast_energy(sedov_run, sedov_ic, injection):
    # Row 0 of the log is the injected state: E_th = IC thermal energy + E to the solve's
    # tolerance (1e-12 E) plus roundoff of the sums (~1e-14). psph logs the injection's own
    # error: -2.5e-15 (top hat), 2.1e-15 (kernel) for pressure-entropy.
    table = sedov_run("pressure-entropy", **injection).table
    ic = load_snapshot(sedov_ic)
    blast = BLAST_ERG / GADGET_UNITS.energy_erg
    assert abs(table["E_th"][0] - np.sum(ic.mass * ic.u) - blast) <= 1e-10 * blast
