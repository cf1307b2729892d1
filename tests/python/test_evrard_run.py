"""Self-gravity in the run loop on the Evrard (1988) sphere (ics/make_evrard.py; docs/evrard.md):
the early infall against the analytic acceleration, the potential written to snapshots against
direct summation and the conservation log, the energy at the output times, the collapse on two MPI
ranks against the same criteria and the one-rank run (a periodic box without PMGridSize and a
missing SofteningGas are refused: tests/cli cases; collisionless particles on several ranks:
test_hernquist_run.py).

The runs use 2000 particles (seconds); the issue's criterion (|dE/E| <= 1% to t = 3 at 1e4
particles) is scripts/suite evrard's (docs/evrard.md has its numbers).
"""
import h5py
import numpy as np
import pytest

from ics import make_evrard
from psph_tools import evrard, gravity
from psph_tools.profiles import radial_distance, radial_velocity
from psph_tools.snapshot import load_snapshot
from psph_tools.suite.evrard import evrard_ic_writer, evrard_params

PARTICLES, SOFTENING = 2000, 0.02
GAMMA, U0 = 5.0 / 3.0, make_evrard.THERMAL_ENERGY


@pytest.fixture(scope="module")
def ic(tmp_path_factory):
    path = tmp_path_factory.mktemp("evrard_ic") / "evrard.hdf5"
    evrard_ic_writer(PARTICLES)(path)
    return path


@pytest.fixture(scope="module")
def infall(tmp_path_factory, ic, run_psph):
    """To t = 0.1 (one output interval), accelerations written."""
    return run_psph(tmp_path_factory.mktemp("evrard_infall"), ic, threads=2,
                    **evrard_params(SOFTENING, "pressure-entropy", time_max=0.1),
                    OutputAccelerations=1)


@pytest.fixture(scope="module")
def collapse(tmp_path_factory, ic, run_psph):
    """To t = 0.6, the infall before the bounce (snapshots every 0.1)."""
    return run_psph(tmp_path_factory.mktemp("evrard_collapse"), ic, threads=2,
                    **evrard_params(SOFTENING, "pressure-entropy", time_max=0.6))


def test_early_infall_follows_gravity_minus_the_pressure_gradient(infall):
    # By the shell theorem a particle at r feels -G M(<r) / r^2 (M(<r) ~ r^2: about 1 at every
    # radius, but the lattice's shells step it by ~1/N^(1/3), so the particles' own enclosed mass
    # at t = 0 is used); with u uniform, the pressure gradient -(1/rho) dP/dr = (gamma - 1) u / r
    # pushes outward: a_r = -G M(<r) / r^2 + (gamma - 1) u / r. At t = 0.1 the displacements
    # (~0.005) change r by ~1% and g by ~2 t^2 / (3 r) ~ 1% at most: v_r = a_r t. Between r = 0.4
    # and 0.8 the pressure term is 4-8% of a_r: a 25% SPH error in it (a gradient on a stretched
    # lattice of 2000 particles, away from the surface's density deficit) moves the median by
    # <= 2%, the tree (p99 <= ErrTolForceAcc = 0.5%) by less: the median of v_r / (a_r t) within
    # 3% of 1.
    start = load_snapshot(infall / "snapshot_000.hdf5")
    snap = load_snapshot(infall / "snapshot_001.hdf5")
    assert np.array_equal(start.ids, snap.ids)
    r0 = radial_distance(start.pos, evrard.centre_of_mass(start))
    order = np.argsort(r0)
    enclosed = np.empty_like(r0)
    enclosed[order] = np.cumsum(start.mass[order]) - start.mass[order]
    vr = radial_velocity(snap.pos, snap.vel, evrard.centre_of_mass(snap))
    inside = (r0 > 0.4) & (r0 < 0.8)
    a_r = -enclosed[inside] / r0[inside] ** 2 + (GAMMA - 1.0) * U0 / r0[inside]
    ratio = vr[inside] / (a_r * snap.time)
    assert inside.sum() > 300
    assert abs(np.median(ratio) - 1.0) < 0.03, np.percentile(ratio, [5, 50, 95])


def test_potential_is_written_with_units_and_matches_the_log(infall, collapse):
    # Every row at an output time has the synchronised state: the log's E_kin, E_th and E_pot
    # are the snapshot's sums of m v^2 / 2, m u (u the energy the EOM conserves) and m phi / 2,
    # the same numbers summed in another order (roundoff, 1e-12).
    snaps = [load_snapshot(p) for p in sorted(collapse.glob("snapshot_*.hdf5"))]
    history = evrard.synchronised_energies(collapse, [s.time for s in snaps])
    for k, snap in enumerate(snaps):
        kinetic, thermal, potential = evrard.snapshot_energies(snap)
        assert potential == pytest.approx(history["E_pot"][k], rel=1e-12)
        assert thermal == pytest.approx(history["E_th"][k], rel=1e-12)
        assert kinetic == pytest.approx(history["E_kin"][k], rel=1e-12, abs=1e-15)
    with h5py.File(infall / "snapshot_000.hdf5", "r") as f:
        attrs = f["PartType0/Potential"].attrs
        velocity = f["Units"].attrs["UnitVelocity_in_cm_per_s"]
        assert attrs["CGSConversionFactor"] == pytest.approx(velocity**2, rel=1e-15)


def test_written_potential_is_the_direct_sum(infall):
    # The first force (every particle, geometric criterion ErrTolTheta 0.5 with quadrupoles)
    # against direct summation of the same softened pairs. The potential is the force's integral
    # along a path from infinity, so its relative error is at most the force's p99 at theta 0.5
    # (1e-3, docs/gravity.md) where it is largest, and smaller on average: every particle within
    # 1e-3, the median within 2e-4, and the potential energy (a mass-weighted mean of
    # the potentials, errors of either sign) within 2e-4.
    snap = load_snapshot(infall / "snapshot_000.hdf5")
    exact = gravity.direct_potentials(snap.pos, snap.mass, SOFTENING)
    error = np.abs(snap.potential / exact - 1.0)
    assert np.max(error) < 1e-3 and np.median(error) < 2e-4, np.percentile(error, [50, 99, 100])
    w = evrard.snapshot_energies(snap)[2]
    assert w == pytest.approx(0.5 * np.sum(snap.mass * exact), rel=2e-4)


def test_energy_at_output_times_before_the_bounce(collapse):
    # Before the bounce (t < 0.8) the flow is smooth. The kick-drift-kick leapfrog's energy error
    # is second order in dt, dt <= sqrt(2 eta eps / |a|) = 0.03 at |a| ~ 1 (eta = 0.025, eps =
    # 0.02), t_dyn = 1: about (dt / t_dyn)^2 = 1e-3 of the energy exchanged, |W(0.6) - W(0)| ~
    # 0.2, so 2e-4 of |E| = 0.6 ... 4e-4; the tree's force error (p50 ~ 1e-3 at ErrTolForceAcc
    # 0.005) does at most its fraction of that work wrongly, 2e-4 ... 1e-3 of |E| if it did so
    # coherently. Both together: |dE / E| <= 2e-3 at every output time to t = 0.6.
    times = [load_snapshot(p).time for p in sorted(collapse.glob("snapshot_*.hdf5"))]
    history = evrard.synchronised_energies(collapse, times)
    assert history["E_kin"][-1] > 0.1  # the collapse is under way
    assert evrard.energy_drift(history["E_tot"]) <= 2e-3, history["E_tot"]


@pytest.fixture(scope="module")
def collapse_two_ranks(tmp_path_factory, ic, run_psph):
    """The collapse on two MPI ranks (the gravity tree walk across ranks), one thread each."""
    return run_psph(tmp_path_factory.mktemp("evrard_collapse_2"), ic, ranks=2,
                    **evrard_params(SOFTENING, "pressure-entropy", time_max=0.6))


def test_two_ranks_conserve_energy_and_write_the_direct_potential(collapse, collapse_two_ranks):
    # Each rank's particles feel its own tree and what the other sent of its tree, every node of
    # both accepted by the particle's own criterion, so the force (and potential) error is the sum
    # of two walks' errors of independent sign: sqrt(2) times the one-rank bounds
    # (test_parallel_gravity_import). The written potential: every particle within sqrt(2) 1e-3
    # of the direct sum (test_written_potential_is_the_direct_sum's argument), the log's E_pot the
    # sum over both ranks of m phi / 2. The energy: the leapfrog's 2e-4 ... 4e-4 of |E| and the
    # tree's 2e-4 ... 1e-3 (test_energy_at_output_times_before_the_bounce) with the tree's part
    # sqrt(2) times larger: |dE / E| <= 2e-3 still; and the collapse is the one-rank one, E_kin
    # within 1% at every output time (the two runs' forces differ by sqrt(2) + 1 times the tree's
    # p50 ~ 1e-3, acting coherently for at most 0.6 t_dyn).
    snaps = [load_snapshot(p) for p in sorted(collapse_two_ranks.glob("snapshot_*.hdf5"))]
    times = [s.time for s in snaps]
    assert times == [load_snapshot(p).time for p in sorted(collapse.glob("snapshot_*.hdf5"))]
    history = evrard.synchronised_energies(collapse_two_ranks, times)
    for k, snap in enumerate(snaps):
        assert evrard.snapshot_energies(snap)[2] == pytest.approx(history["E_pot"][k], rel=1e-12)
    exact = gravity.direct_potentials(snaps[0].pos, snaps[0].mass, SOFTENING)
    error = np.abs(snaps[0].potential / exact - 1.0)
    assert np.max(error) < np.sqrt(2.0) * 1e-3, np.percentile(error, [50, 99, 100])
    assert evrard.energy_drift(history["E_tot"]) <= 2e-3, history["E_tot"]
    one = evrard.synchronised_energies(collapse, times)
    assert history["E_kin"][1:] == pytest.approx(one["E_kin"][1:], rel=1e-2)
    print(f"two ranks: potential max error {np.max(error):.2e}, energy drift "
          f"{evrard.energy_drift(history['E_tot']):.2e} (one rank "
          f"{evrard.energy_drift(one['E_tot']):.2e}), E_kin vs one rank "
          f"{np.max(np.abs(history['E_kin'][1:] / one['E_kin'][1:] - 1.0)):.1e}")
