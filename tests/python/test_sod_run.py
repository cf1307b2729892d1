"""Sod shock tube end to end (Hopkins 2012 §4.1; issue 3): psph on the 62,208-particle tube
(ics/make_sod.py --size paper, params/sod.param: BCC lattices, cubic spline, 48 neighbours,
CourantFac 0.1), compared with the exact Riemann solution at t = 0.2. About a minute per
formulation on two cores.

Thresholds are the issue's, at the issue's resolution: per-particle L1 errors of (rho, v_x, P)
over 0.5 < x < 1.5 of at most (0.012, 0.016, 0.012), what the best code measured on this machine
reaches. The star-state plateau (medians of P and v_x between rarefaction tail and shock, one
kernel support clear of each wave) must be within 2% of the exact p*, u*. The pressure blip at
the contact is the paper's point: pressure-based volumes remove it, so both pressure
formulations must show a smaller blip than density-entropy.

Known shortfall (strict xfail, so a fix shows up as a failure to remove the mark): the velocity
behind the shock rings (Morris & Monaghan alpha lags the shock), which puts L1(v_x) at
0.018-0.019 instead of 0.016; L1(P) is 0.0121 (pressure-entropy) and 0.0132 (density-entropy).
"""
import json

import pytest

from psph_tools.snapshot import load_snapshot
from psph_tools.sod import sod_metrics
from psph_tools.suite.problem import physics_parameters

PARAMS_FILE = "params/sod.param"
GAMMA = 5.0 / 3.0
L1_LIMITS = {"rho": 0.012, "v_x": 0.016, "P": 0.012}
FORMULATIONS = ("pressure-entropy", "density-entropy", "pressure-energy")


@pytest.fixture(scope="module")
def sod_results(tmp_path_factory, run_psph):
    from conftest import ROOT
    from make_sod import main as make_sod

    work = tmp_path_factory.mktemp("sod")
    ic = work / "sod_ic.hdf5"
    make_sod(["--size", "paper", str(ic)])
    results = {}
    for formulation in FORMULATIONS:
        run_dir = work / formulation
        run_dir.mkdir()
        params = dict(physics_parameters(ROOT / PARAMS_FILE), SphFormulation=formulation, TimeBetSnapshot=0)
        out = run_psph(run_dir, ic, threads=2, **params)
        results[formulation] = sod_metrics(load_snapshot(out / "snapshot_001.hdf5"), GAMMA)
    print(json.dumps({f: m.__dict__ for f, m in results.items()}, indent=1))
    return results


RINGING = pytest.mark.xfail(strict=True, reason="post-shock velocity ringing (issue 3 open)")


@pytest.mark.parametrize("formulation", ["pressure-entropy", "density-entropy"])
def test_l1_density(sod_results, formulation):
    assert sod_results[formulation].l1_rho <= L1_LIMITS["rho"]


@pytest.mark.parametrize("formulation", [
    pytest.param("pressure-entropy", marks=pytest.mark.xfail(strict=True, reason="L1(P) = 0.0121")),
    pytest.param("density-entropy", marks=pytest.mark.xfail(strict=True, reason="L1(P) = 0.0132")),
])
def test_l1_pressure(sod_results, formulation):
    assert sod_results[formulation].l1_p <= L1_LIMITS["P"]


@RINGING
@pytest.mark.parametrize("formulation", ["pressure-entropy", "density-entropy"])
def test_l1_velocity(sod_results, formulation):
    assert sod_results[formulation].l1_vx <= L1_LIMITS["v_x"]


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_star_plateau_within_two_percent(sod_results, formulation):
    m = sod_results[formulation]
    assert m.p_star == pytest.approx(m.p_star_exact, rel=0.02)
    assert m.u_star == pytest.approx(m.u_star_exact, rel=0.02)


def test_pressure_formulations_reduce_the_contact_blip(sod_results):
    blip = {f: m.contact_blip for f, m in sod_results.items()}
    assert blip["pressure-entropy"] < blip["density-entropy"]
    assert blip["pressure-energy"] < blip["density-entropy"]
