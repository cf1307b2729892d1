"""Isothermal driven turbulence (EquationOfState isothermal; docs/turbulence.md, "Isothermal gas"):
runs of a 12^3 lattice stirred from rest, a few dozen global steps each.

The energy bookkeeping of conservation.txt closes: E_tot - E_in + E_out (kinetic + E_th =
sum m c_s^2 ln rho_bar, minus the driving's work, plus the viscous heating removed) stays at its
start. E_in and E_out are exact per kick (the driving's share of each kick's kinetic-energy
change; the removed heating rate times the kick's length), so what is left is the KDK
integrator's truncation error, O(dt^2) (docs/turbulence.md, "Energy bookkeeping"): halving the
step must divide it by ~4 (measured 4.04), and so it cannot be below a fixed tolerance at every
step; measured 1.7e-5 and 4.1e-6 of E_in at dt = 0.005 and 0.0025. Extrapolated to dt -> 0
(Richardson, r0 = r_fine + (r_fine - r_coarse) / 3 of the signed residual at the end) it must
vanish to CLOSURE_TOL = 1e-6 of E_in: a bookkeeping error that does not shrink with dt (a kick
not counted, a wrong factor in E_th or E_out) would stay in r0, while the O(dt^4) remainder the extrapolation leaves is about
(ratio - 4) / 4 ~ 1% of the coarse error, ~2e-7 (measured r0 = -5e-8).

A continued run reproduces E_out (saved in restart sets) bit for bit, and the snapshot holds the
isothermal meaning of Entropy, Pressure and InternalEnergy (docs/snapshot-format.md).

One thread, one rank, so psph is deterministic.
"""
import h5py
import numpy as np
import pytest

from conftest import continue_psph_run
from psph_tools.conservation import load_conservation
from psph_tools.turbulence import energy_closure

C_S = 0.3  # Mach ~1 by the end: shocks, so the viscosity removes a fair share
PARAMS = {"TimeMax": "0.6", "TimeBetSnapshot": "0.3", "SphFormulation": "pressure-entropy",
          "EquationOfState": "isothermal", "IsothermalSoundSpeed": str(C_S),
          "TurbDriveAcceleration": "1.0", "TurbDriveCorrelationTime": "0.2",
          "TurbDriveUpdateTime": "0.02"}
# Global steps: both below the Courant step 2 C h / v_sig ~ 0.15 * 0.16 / (2 c_s) ~ 0.015.
STEPS = ("0.005", "0.0025")
CLOSURE_TOL = 1e-6  # of E_in, on the residual extrapolated to dt -> 0


@pytest.fixture(scope="module")
def runs(tmp_path_factory, turbulence_ic, run_psph):
    """The IC's u is unused by isothermal gas."""
    return {dt: run_psph(tmp_path_factory.mktemp(f"iso_{dt}"), turbulence_ic, MaxSizeTimestep=dt,
                         **PARAMS) for dt in STEPS}


def residual(log):
    """(E_tot - E_in + E_out)(t) - E_tot(0) of every row, relative to E_in at the end."""
    return (log["E_tot"] - log["E_in"] + log["E_out"] - log["E_tot"][0]) / log["E_in"][-1]


def test_energy_bookkeeping_closes_to_second_order(runs):
    logs = {dt: load_conservation(out / "conservation.txt") for dt, out in runs.items()}
    coarse, fine = logs[STEPS[0]], logs[STEPS[1]]
    closure = {dt: energy_closure(log) for dt, log in logs.items()}
    r_coarse, r_fine = residual(coarse)[-1], residual(fine)[-1]
    r0 = r_fine + (r_fine - r_coarse) / 3.0
    print(f"E_in {fine['E_in'][-1]:.6e}, E_out {fine['E_out'][-1]:.6e}, E_kin "
          f"{fine['E_kin'][-1]:.6e}; max closure {closure}; residual at the end {r_coarse:.3e} "
          f"{r_fine:.3e}, extrapolated {r0:.3e}")
    # dt is a difference of times: equal to roundoff when the steps are global and equal
    for log in (coarse, fine):
        assert np.allclose(log["dt"][1:], log["dt"][1], rtol=1e-12, atol=0.0), log["dt"]
    # The viscosity removes a fair share of what the driving puts in, so E_out is tested too.
    assert fine["E_out"][-1] > 0.03 * fine["E_in"][-1]
    assert np.all(np.diff(fine["E_out"]) >= 0.0)
    assert 3.0 <= closure[STEPS[0]] / closure[STEPS[1]] <= 5.5, closure
    assert 3.0 <= r_coarse / r_fine <= 5.5, (r_coarse, r_fine)
    assert abs(r0) <= CLOSURE_TOL


def test_snapshot_holds_the_isothermal_state(runs):
    with h5py.File(runs[STEPS[1]] / "snapshot_002.hdf5") as f:
        gas = f["PartType0"]
        assert np.all(gas["Entropy"][...] == C_S**2)
        assert np.all(gas["InternalEnergy"][...] == C_S**2)
        # pressure-entropy with A = c_s^2: rho_bar is the kernel density (docs/equations.md)
        np.testing.assert_allclose(gas["Pressure"][...], C_S**2 * gas["Density"][...], rtol=1e-13)
        assert f["HydroScheme"].attrs["Adiabatic index"] == 1.0


def test_continued_run_keeps_e_out(tmp_path, turbulence_ic, run_psph, runs):
    first = run_psph(tmp_path, turbulence_ic, MaxSizeTimestep=STEPS[0],
                     **(PARAMS | {"TimeMax": "0.3"}))
    continue_psph_run(tmp_path, "0.3", "0.6")
    reference = (runs[STEPS[0]] / "conservation.txt").read_bytes()
    assert (first / "conservation.txt").read_bytes() == reference
