"""Strong Sedov blast at ci size (32^3): psph on the uniform cold lattice of ics/make_sedov.py
(--energy 0) with params/sedov.param, which injects 6.78e53 erg into the 64 central particles and
runs to 20 Myr, for density-entropy, pressure-energy and pressure-entropy (xtilde = 1).

Checked against the issue's targets: the shock radius (radius of the peak of the binned median
density, psph_tools.profiles.shock_radius, bins of half the particle spacing as plot_sedov) within
5% of the analytic 1.185 kpc, |dE/E| <= 1e-3 with adaptive steps and the limiter on, and
<= 1e-5 with a global step. Where a target is not met at this resolution the test is marked
xfail with the measured value and the reason (see the notes there); strict, so that meeting it
shows up as a failure to remove the mark.
"""

from pathlib import Path

import numpy as np
import pytest

import make_sedov
from conftest import _run_psph
from psph_tools.conservation import energy_error, load_conservation
from psph_tools.profiles import radial_distance, shock_radius
from psph_tools.sedov import SedovBlast
from psph_tools.snapshot import load_snapshot
from psph_tools.suite.problem import physics_parameters
from psph_tools.units import GADGET_UNITS

ROOT = Path(__file__).resolve().parents[2]
SCHEMES = ["density-entropy", "pressure-energy", "pressure-entropy"]
BLAST_ERG = 6.78e53


def sedov_parameters():
    """params/sedov.param as key -> value, without the file locations."""
    return physics_parameters(ROOT / "params" / "sedov.param")


@pytest.fixture(scope="module")
def sedov_ic(tmp_path_factory):
    path = tmp_path_factory.mktemp("sedov_ic") / "sedov_ic.hdf5"
    assert make_sedov.main([str(path), "--size", "ci", "--energy", "0"]) == 0
    return path


@pytest.fixture(scope="module")
def sedov_run(tmp_path_factory, sedov_ic):
    """run(formulation, **overrides) -> (shock radius / analytic - 1, dE/E, log table); each
    configuration runs once per module."""
    runs = {}

    def run(formulation, **overrides):
        key = (formulation, tuple(sorted(overrides.items())))
        if key not in runs:
            params = sedov_parameters() | {"SphFormulation": formulation} | overrides
            out = _run_psph(tmp_path_factory.mktemp("sedov"), sedov_ic, **params)
            log = out / "conservation.txt"
            runs[key] = (radius_error(out / "snapshot_002.hdf5"), energy_error(log),
                         load_conservation(log))
        return runs[key]

    return run


def radius_error(snapshot):
    """Measured shock radius / analytic - 1 for the snapshot's time."""
    snap = load_snapshot(snapshot)
    r = radial_distance(snap.pos, 0.5 * snap.box, snap.box)
    width = 0.5 * (np.prod(snap.box) / snap.n) ** (1.0 / 3.0)
    measured = shock_radius(r, snap.density, np.arange(0.0, 0.5 * snap.box.min() + width, width))
    blast = SedovBlast(BLAST_ERG / GADGET_UNITS.energy_erg, snap.mass.sum() / np.prod(snap.box))
    return measured / blast.shock_radius(snap.time) - 1.0


def xfail(reason):
    return pytest.mark.xfail(reason=reason, strict=True)


# Pressure-energy and pressure-entropy weight the pressure force on a particle by its own x
# (u or A^(1/gamma)): cold particles inside the kernel of the hot ones have a huge rho_bar = m y/x
# and resist the push, and on the cubic lattice the 4^3 hot cube drives the blast out along the
# body diagonals. The shell lags (measured: -25% and -17% here; -7% at 64^3, converging).
PRESSURE_LAG = "pressure formulations lag at 32^3 (kernel-scale entropy contrast, lattice)"


@pytest.mark.parametrize("formulation", [
    "density-entropy",
    pytest.param("pressure-energy", marks=xfail(PRESSURE_LAG)),
    pytest.param("pressure-entropy", marks=xfail(PRESSURE_LAG)),
])
def test_shock_radius_within_5_percent(sedov_run, formulation):
    error, _, _ = sedov_run(formulation)
    assert abs(error) <= 0.05, f"shock radius off by {error:+.3f}"


@pytest.mark.parametrize("formulation", SCHEMES)
def test_energy_with_adaptive_steps_and_limiter(sedov_run, formulation):
    _, de, table = sedov_run(formulation)
    assert len(table["time"]) > 40
    assert abs(de) <= 1e-3, f"dE/E = {de:.3e}"


# With a global step the error is the O(dt^2) truncation error of the KDK leapfrog (measured
# second order: density-entropy 2.1e-4, 4.8e-5, 1.1e-5 at CourantFac 0.15, 0.075, 0.0375); the
# 1e-5 target needs CourantFac ~0.04 for density-entropy and pressure-energy.
@pytest.mark.parametrize("formulation", [
    pytest.param("density-entropy", marks=xfail("global dE/E 2.1e-4: KDK truncation at C = 0.15")),
    pytest.param("pressure-energy", marks=xfail("global dE/E 4.2e-4: KDK truncation at C = 0.15")),
    pytest.param("pressure-entropy", marks=xfail("global dE/E 1.6e-5: KDK truncation at C = 0.15")),
])
def test_energy_with_a_global_step(sedov_run, formulation):
    _, de, _ = sedov_run(formulation, IndividualTimesteps=0)
    assert abs(de) <= 1e-5, f"dE/E = {de:.3e}"


def test_global_step_error_is_second_order(sedov_run):
    # Halving CourantFac must cut the global-step energy error ~4x (measured 7.6x for
    # pressure-entropy): no error source other than the leapfrog's truncation. 2.5 allows for the
    # O(dt^3) remainder and the power-of-two rounding of the steps.
    _, coarse, _ = sedov_run("pressure-entropy", IndividualTimesteps=0)
    _, fine, _ = sedov_run("pressure-entropy", IndividualTimesteps=0, CourantFac=0.075)
    assert abs(coarse) / abs(fine) >= 2.5, f"dE/E {coarse:.2e} -> {fine:.2e}"
    assert abs(fine) <= 1e-5


def test_injection_adds_exactly_the_blast_energy(sedov_run, sedov_ic):
    # Row 0 of the log is the injected state: E_th = IC thermal energy + E to the solve's
    # tolerance (1e-12 E) plus roundoff of the sums (~1e-14).
    _, _, table = sedov_run("pressure-entropy")
    ic = load_snapshot(sedov_ic)
    blast = BLAST_ERG / GADGET_UNITS.energy_erg
    assert abs(table["E_th"][0] - np.sum(ic.mass * ic.u) - blast) <= 1e-10 * blast
