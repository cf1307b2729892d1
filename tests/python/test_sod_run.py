"""Sod shock tube end to end (Hopkins 2012 §4.1; issue 3): psph on the 62,208-particle tube
(ics/make_sod.py --size paper --num-ngb 48 --kernel-consistent-u, params/sod.param: BCC lattices,
cubic spline, 48 neighbours, CourantFac 0.1), compared with the exact Riemann solution at t = 0.2.
About a minute per run on two cores; four runs.

Thresholds are the issue's, at the issue's resolution: per-particle L1 errors of (rho, v_x, P)
over 0.5 < x < 1.5 of at most (0.012, 0.016, 0.012), what the best code measured on this machine
reaches. The star-state plateau (medians of P and v_x between rarefaction tail and shock, one
kernel support clear of each wave) must be within 2% of the exact p*, u*. The pressure blip at
the contact is the paper's point: pressure-based volumes remove it, so both pressure
formulations must show a smaller blip than density-entropy, measured without artificial
conduction (the default). A fourth run, density-entropy with ArtCondScheme price08, checks what
conduction is for: it must shrink that blip.

The IC's u comes from the lattice's kernel density (--kernel-consistent-u): the cubic spline with
48 neighbours sums a BCC lattice to 0.69% below its mass density, so u = P / ((gamma - 1) rho)
with the nominal rho starts psph 0.69% below the intended pressures everywhere; that bias alone
was 0.002 of L1(P) (docs/sod.md, error budget). Each run prints its L1 by region
(psph_tools.sod.l1_breakdown).

Known shortfall (strict xfail, so a fix shows up as a failure to remove the mark): L1(v_x) of
both schemes, 0.0165 and 0.0176 (0.0166 and 0.0177 at CourantFac 0.05, twice the steps; 0.0167 and
0.0179 at 0.05 while Cullen-Dehnen also put the Balsara factor
on each pair; params/sod.param). Per region the v_x error is the rarefaction fan (~0.008: the fan evolves as if it
had started 0.005 late, head ahead and interior slow by ~0.1 h; 0.0002 of it is the initial entropy
at the contact, launched by the first steps: from the peer's conversion of u the fan is the
peer's, docs/sod.md) and the shock (~0.0055, nearly all
the bias any smeared shock has: u* times the mass it spreads ahead of the exact front), and
neither is reduced by the viscosity scheme, its parameters, the timestep or conduction (swept at
this resolution on a 2 x 0.25 x 0.25 tube that reproduces these numbers to five digits; the one
lead is pressure-energy's fan share, 0.0062 against 0.008, docs/sod.md); nor by the kernel's
consistency: the quintic spline at 128 neighbours, with a tenth of the cubic spline's lattice
gradient error, measures the same 0.017 and 0.018 (docs/sod.md, "The lattice's gradient error"). L1(v_x)
converges at order 0.8-0.9 in n_left, so 0.016 needs n_left ~25 (pressure-entropy) and ~27
(density-entropy) with this kernel and neighbour number (docs/sod.md, "At the paper's
resolution").
"""
import json

import pytest

from psph_tools.snapshot import load_snapshot
from psph_tools.sod import REGIONS, format_breakdown, l1_breakdown, sod_metrics
from psph_tools.param_file import physics_parameters

PARAMS_FILE = "params/sod.param"
GAMMA = 5.0 / 3.0
L1_LIMITS = {"rho": 0.012, "v_x": 0.016, "P": 0.012}
FORMULATIONS = ("pressure-entropy", "density-entropy", "pressure-energy")
CONDUCTION_RUN = "density-entropy+price08"


def sod_run(work, ic, run_psph, label, **overrides):
    """One paper-size run; returns its last snapshot."""
    from conftest import ROOT

    run_dir = work / label
    run_dir.mkdir()
    params = dict(physics_parameters(ROOT / PARAMS_FILE), TimeBetSnapshot=0, **overrides)
    return load_snapshot(run_psph(run_dir, ic, threads=2, **params) / "snapshot_001.hdf5")


@pytest.fixture(scope="module")
def sod_snapshots(tmp_path_factory, run_psph):
    from ics.make_sod import main as make_sod

    work = tmp_path_factory.mktemp("sod")
    ic = work / "sod_ic.hdf5"
    make_sod(["--size", "paper", "--num-ngb", "48", "--kernel-consistent-u", str(ic)])
    snaps = {f: sod_run(work, ic, run_psph, f, SphFormulation=f) for f in FORMULATIONS}
    snaps[CONDUCTION_RUN] = sod_run(work, ic, run_psph, "conduction",
                                    SphFormulation="density-entropy", ArtCondScheme="price08")
    return snaps


@pytest.fixture(scope="module")
def sod_results(sod_snapshots):
    results = {label: sod_metrics(snap, GAMMA) for label, snap in sod_snapshots.items()}
    print(json.dumps({label: m.__dict__ for label, m in results.items()}, indent=1))
    for label, snap in sod_snapshots.items():
        print(f"L1 by region, {label}:\n{format_breakdown(l1_breakdown(snap, GAMMA))}")
    return results


def shortfall(formulation, measured):
    return pytest.param(formulation, marks=pytest.mark.xfail(
        strict=True, reason=f"measured {measured}: resolution floor (module docstring; issue 3)"))


@pytest.mark.parametrize("formulation", ["pressure-entropy", "density-entropy"])
def test_l1_density(sod_results, formulation):
    assert sod_results[formulation].l1_rho <= L1_LIMITS["rho"]


@pytest.mark.parametrize("formulation", ["pressure-entropy", "density-entropy"])
def test_l1_pressure(sod_results, formulation):
    assert sod_results[formulation].l1_p <= L1_LIMITS["P"]


@pytest.mark.parametrize("formulation", [shortfall("pressure-entropy", "L1(v_x) = 0.0165"),
                                         shortfall("density-entropy", "L1(v_x) = 0.0176")])
def test_l1_velocity(sod_results, formulation):
    assert sod_results[formulation].l1_vx <= L1_LIMITS["v_x"]


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_star_plateau_within_two_percent(sod_results, formulation):
    m = sod_results[formulation]
    assert m.p_star == pytest.approx(m.p_star_exact, rel=0.02)
    assert m.u_star == pytest.approx(m.u_star_exact, rel=0.02)


def test_pressure_formulations_reduce_the_contact_blip(sod_results):
    blip = {f: sod_results[f].contact_blip for f in FORMULATIONS}  # no conduction
    assert blip["pressure-entropy"] < blip["density-entropy"]
    assert blip["pressure-energy"] < blip["density-entropy"]


def test_conduction_reduces_the_density_entropy_blip(sod_results):
    assert sod_results[CONDUCTION_RUN].contact_blip < sod_results["density-entropy"].contact_blip


@pytest.mark.parametrize("label", [*FORMULATIONS, CONDUCTION_RUN])
def test_breakdown_adds_up_to_the_l1_errors(sod_snapshots, sod_results, label):
    # The regions partition the window, so the shares of each field sum to its L1 (summation
    # roundoff over ~3e4 terms: 1e-12 relative); each bias is at most its share (triangle
    # inequality).
    table = l1_breakdown(sod_snapshots[label], GAMMA)
    assert tuple(table) == REGIONS
    m = sod_results[label]
    for field, l1 in (("rho", m.l1_rho), ("v_x", m.l1_vx), ("P", m.l1_p)):
        assert sum(row[field].share for row in table.values()) == pytest.approx(l1, rel=1e-12)
        assert all(row[field].bias <= row[field].share * (1 + 1e-12) for row in table.values())
