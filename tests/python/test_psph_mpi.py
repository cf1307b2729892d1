"""The domain layer: a run on several MPI ranks gives the particles of the serial run.

Every particle's arithmetic is the same whatever the rank count (docs/architecture.md), so the
agreement must be bitwise, not merely to roundoff.
"""
import h5py
import numpy as np
import pytest
from test_psph_run import perturbed_bcc_ic

FIELDS = ["Coordinates", "Velocities", "InternalEnergy", "Entropy", "SmoothingLength", "Density"]


def sorted_fields(path):
    with h5py.File(path) as f:
        gas = f["PartType0"]
        order = np.argsort(gas["ParticleIDs"][...])
        return {name: gas[name][...][order] for name in FIELDS}


@pytest.mark.parametrize("ranks", [2, 3])
def test_ranks_reproduce_serial_run(tmp_path, run_psph, ranks):
    ic = tmp_path / "ic.hdf5"
    perturbed_bcc_ic(ic)
    params = dict(TimeMax=0.02, UnitLength_in_cm=1, UnitMass_in_g=1, UnitVelocity_in_cm_per_s=1)
    (tmp_path / "serial").mkdir()
    (tmp_path / "parallel").mkdir()
    serial = run_psph(tmp_path / "serial", ic, **params)
    parallel = run_psph(tmp_path / "parallel", ic, ranks=ranks, **params)
    a = sorted_fields(serial / "snapshot_001.hdf5")
    b = sorted_fields(parallel / "snapshot_001.hdf5")
    for name in FIELDS:
        np.testing.assert_array_equal(a[name], b[name], err_msg=name)
    log_a = np.loadtxt(serial / "conservation.txt")
    log_b = np.loadtxt(parallel / "conservation.txt")
    assert log_a.shape[0] > 2
    np.testing.assert_array_equal(log_a, log_b)
