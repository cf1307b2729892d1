"""Blob test (Hopkins 2012, section 4.4; Agertz et al. 2007) at ci resolution: what psph runs of
ics/make_blob.py can honestly show with 2e4 particles (a cloud of 280, its radius about 2
kernel supports), checked in seconds of CPU. docs/blob.md has the measurements behind the
thresholds.

1. Pressure equilibrium (no wind): the cloud of make_blob.py in a static ambient medium, run for
   0.25 tau_KH (of the Mach 2.7 setup). Pressure-entropy keeps the cloud in equilibrium: its rms
   radius changes by 1.8% and its rms speed stays at 2-3% of the wind speed (the relaxation of
   the two lattices meeting at the surface). Density-entropy squeezes it: the spurious surface
   tension of the density formulation (Hopkins 2012, sections 1 and 4.4) shrinks the rms radius
   by 11% in the same time.
2. The wind (pressure-entropy): the surviving fraction (rho > 0.64 rho_c, T < 0.9 T_a) only falls
   once the wind hits the cloud, the run conserves energy and the wind's momentum.
"""

from dataclasses import replace

import numpy as np
import pytest

from ics import make_blob
from conftest import _run_psph
from ics.gadget_hdf5 import write_ic
from psph_tools.blob import surviving_fraction
from psph_tools.conservation import load_conservation
from psph_tools.snapshot import load_snapshot
from psph_tools.suite.blob import blob_params

PARTICLES = 20_000
STATIC_TIME = 0.25  # tau_KH
WIND_TIME = 1.5  # tau_KH
SNAPSHOT_INTERVAL = 0.25  # tau_KH (wind); the static run writes five snapshots
WIND = make_blob.BlobSetup(particles=PARTICLES)
TAU = WIND.tau_kh


def write_blob(path, setup):
    """make_blob.py ICs of setup (entropy written), returning the number of cloud particles."""
    ic = make_blob.blob_particles(setup)
    write_ic(path, ic["pos"], ic["vel"], ic["mass"], ic["entropy"], setup.box, ic["h"], True)
    return ic["n_cloud"]


def run_blob(tmp_path_factory, setup, formulation, end, interval):
    """Snapshots (in time order), the number of cloud particles and the conservation table."""
    work = tmp_path_factory.mktemp(f"blob-{formulation}")
    n_cloud = write_blob(work / "ic.hdf5", setup)
    params = {**blob_params(WIND, "ci", formulation), "TimeMax": end * TAU,
              "TimeBetSnapshot": interval * TAU}  # the suite's runs, shorter
    out = _run_psph(work, work / "ic.hdf5", **params)
    snaps = [load_snapshot(p) for p in sorted(out.glob("snapshot_*.hdf5"))]
    return snaps, n_cloud, load_conservation(out / "conservation.txt")


@pytest.fixture(scope="module", params=["pressure-entropy", "density-entropy"])
def static(request, tmp_path_factory):
    """The cloud without wind, run for STATIC_TIME."""
    setup = replace(WIND, mach=0.0)
    return request.param, run_blob(tmp_path_factory, setup, request.param, STATIC_TIME,
                                   STATIC_TIME / 5)


@pytest.fixture(scope="module")
def wind(tmp_path_factory):
    """The Mach 2.7 blob, pressure-entropy, run for WIND_TIME."""
    return run_blob(tmp_path_factory, WIND, "pressure-entropy", WIND_TIME, SNAPSHOT_INTERVAL)


def cloud_rms_radius(snap, n_cloud):
    """rms distance of the cloud's particles (IDs 1..n_cloud) from the cloud's centre."""
    d = snap.pos[snap.ids <= n_cloud] - np.asarray(WIND.centre)
    return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))


def cloud_rms_speed(snap, n_cloud):
    v = snap.vel[snap.ids <= n_cloud]
    return float(np.sqrt(np.mean(np.sum(v * v, axis=1))))


def test_static_cloud_stays_in_pressure_equilibrium(static):
    formulation, (snaps, n_cloud, _) = static
    r0 = cloud_rms_radius(snaps[0], n_cloud)
    change = np.array([cloud_rms_radius(s, n_cloud) / r0 - 1.0 for s in snaps])
    if formulation == "density-entropy":
        # Surface tension: measured -11% by 0.25 tau_KH. Asserting -5% separates it from the
        # equilibrium of pressure-entropy (below) by more than twice the latter's bound.
        assert change[-1] < -0.05
        return
    # Measured at most 1.8% (the outer lattice shell settling by a fraction of its spacing);
    # 4% is well below the 11% of density-entropy, so the check tells the schemes apart.
    assert np.max(np.abs(change)) < 0.04
    # Velocity noise: measured rms at most 2.9% of v_wind (0.25 of the cloud's sound speed,
    # from the mismatch of the cloud and ambient lattices); 5% of v_wind keeps it an order of
    # magnitude below the flow that strips the cloud.
    speeds = [cloud_rms_speed(s, n_cloud) / WIND.wind_speed for s in snaps]
    assert max(speeds) < 0.05


def test_wind_strips_the_cloud_monotonically(wind):
    snaps, n_cloud, _ = wind
    initial = n_cloud * snaps[0].mass[0]
    fraction = np.array([surviving_fraction(s.mass, s.density, s.u / WIND.u_ambient,
                                            WIND.rho_cloud, 1.0, initial) for s in snaps])
    # Once hit by the wind the cloud only loses mass: between snapshots (0.25 tau_KH) the
    # fraction may rise by at most 4 particles (1.4% of the 280) crossing the thresholds back.
    assert np.all(np.diff(fraction) < 4.0 / n_cloud)
    # t = 0: only the outer shell, whose kernel density mixes in the ambient gas, is below
    # 0.64 rho_c (measured 0.89 here, 0.91 at 4e4); by 1.5 tau_KH the cloud is mostly mixed
    # (measured 0.03 here, 0.10 at 4e4: at this resolution it is stripped fast; docs/blob.md).
    assert fraction[0] > 0.8 and fraction[-1] < 0.5 * fraction[0]


def test_wind_run_conserves_mass_energy_and_momentum(wind):
    snaps, _, table = wind
    np.testing.assert_allclose([s.mass.sum() for s in snaps], snaps[0].mass.sum(), rtol=1e-14)
    # Measured max |dE/E| = 1.5e-5 at 2e4 (1.5 tau_KH) and 1.6e-5 at 4e4 (5 tau_KH), the
    # time-integration error of the adaptive steps; 1e-4 leaves a factor 6.
    assert np.max(np.abs(table["E_tot"] / table["E_tot"][0] - 1.0)) < 1e-4
    # The pair forces are antisymmetric, but with individual timesteps the two partners are
    # kicked at different times, so p_z is kept only to the time-integration error: measured
    # |dp_z/p_z| <= 5.9e-6 at 2e4 (1.5 tau_KH) and <= 2.0e-6 at 4e4 (5 tau_KH). 2e-5 allows a
    # factor 3 and still catches a one-sided force (an order-one error in the cloud's ~1% of p_z).
    drift = table["pz"] / table["pz"][0] - 1.0
    assert np.max(np.abs(drift)) < 2e-5
