"""GADGET binary ICs end to end: ics/gadget_binary.py writes format 1 and 2 files (either byte
order, float or double, 4- or 8-byte IDs), and psph, reading them by content, writes the same
snapshot 000 as from the HDF5 file of the same particles."""

import h5py
import numpy as np
import pytest

from ics.gadget_binary import write_gadget_binary
from ics.gadget_hdf5 import write_ic
from ics.lattice import bcc_lattice

UNITS = {"UnitLength_in_cm": 1, "UnitMass_in_g": 1, "UnitVelocity_in_cm_per_s": 1}


def particles(seed=5):
    """A perturbed BCC lattice in the unit box, all values exact in float32 (so that float and
    double files hold the same numbers)."""
    rng = np.random.default_rng(seed)
    pos = bcc_lattice(5, (0, 0, 0), (1, 1, 1), perturbation=0.05, rng=rng).astype(np.float32)
    pos = np.mod(pos, np.float32(1.0)).astype(float)
    n = pos.shape[0]
    vel = rng.normal(0.0, 0.1, (n, 3)).astype(np.float32).astype(float)
    mass = (rng.uniform(1.0, 2.0, n) / n).astype(np.float32).astype(float)
    u = rng.uniform(1.0, 1.5, n).astype(np.float32).astype(float)
    return pos, vel, mass, u


def snapshot_fields(out):
    """The particle datasets of snapshot 000, sorted by ID."""
    with h5py.File(out / "snapshot_000.hdf5") as f:
        gas = f["PartType0"]
        order = np.argsort(gas["ParticleIDs"][...])
        return {k: gas[k][...][order] for k in ("ParticleIDs", "Coordinates", "Masses",
                                                "InternalEnergy", "Density", "SmoothingLength")}


@pytest.fixture(scope="module")
def reference(tmp_path_factory, run_psph):
    work = tmp_path_factory.mktemp("hdf5")
    pos, vel, mass, u = particles()
    write_ic(work / "ic.hdf5", pos, vel, mass, u, 1.0)
    return snapshot_fields(run_psph(work, work / "ic.hdf5", TimeMax=0, **UNITS))


@pytest.mark.parametrize("fmt,real,id_type,byteorder", [(1, "f8", "u4", "<"), (2, "f4", "u8", ">"),
                                                        (1, "f4", "u8", ">"), (2, "f8", "u4", "<")])
def test_binary_ic_gives_the_hdf5_snapshot(tmp_path, run_psph, reference, fmt, real, id_type, byteorder):
    pos, vel, mass, u = particles()
    ic = tmp_path / "ic.dat"
    write_gadget_binary(ic, pos, vel, mass, u, 1.0, fmt=fmt, real=real, id_type=id_type, byteorder=byteorder)
    got = snapshot_fields(run_psph(tmp_path, ic, TimeMax=0, **UNITS))
    # The same numbers in, the same arithmetic: identical snapshots, bit for bit.
    for name, values in reference.items():
        np.testing.assert_array_equal(got[name], values, err_msg=name)


def test_equal_masses_go_to_the_mass_table(tmp_path):
    pos, vel, _, u = particles()
    write_gadget_binary(tmp_path / "ic.dat", pos, vel, 0.25, u, 1.0, fmt=2)
    data = (tmp_path / "ic.dat").read_bytes()
    assert b"MASS" not in data and b"HEAD" in data and b"POS " in data
    assert np.frombuffer(data[16 + 4 + 24:16 + 4 + 32], "<f8")[0] == 0.25  # MassTable[0]
