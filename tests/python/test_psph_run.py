"""End-to-end: psph reads an IC, computes the first forces and writes snapshot 000."""
import h5py
import numpy as np
from ics.gadget_hdf5 import write_ic
from ics.lattice import bcc_lattice
from psph_tools.conservation import load_conservation


def perturbed_bcc_ic(path, n_cells=6, seed=3):
    """A periodic unit box of BCC particles with 5% position noise and unequal masses/energies."""
    rng = np.random.default_rng(seed)
    pos = bcc_lattice(n_cells, np.zeros(3), np.ones(3), perturbation=0.05, rng=rng)
    n = len(pos)
    mass = rng.uniform(1.0, 2.0, n) / n
    u = rng.uniform(1.0, 1.5, n)
    write_ic(path, pos, np.zeros((n, 3)), mass, u, 1.0)
    return n


def test_time_max_equal_time_begin_writes_ic_accelerations(tmp_path, run_psph):
    n = perturbed_bcc_ic(tmp_path / "ic.hdf5")
    out = run_psph(tmp_path, tmp_path / "ic.hdf5", TimeMax=0, OutputAccelerations=1,
                   UnitLength_in_cm=1, UnitMass_in_g=1, UnitVelocity_in_cm_per_s=1)
    snaps = sorted(out.glob("snapshot_*.hdf5"))
    assert [s.name for s in snaps] == ["snapshot_000.hdf5"]
    assert not list(out.glob("*.tmp"))
    with h5py.File(snaps[0]) as f:
        gas = f["PartType0"]
        assert gas["Coordinates"].shape == (n, 3)
        m = gas["Masses"][...]
        ma = m[:, None] * gas["Acceleration"][...]
        # Pairwise-antisymmetric forces: the sum cancels to roundoff (~1e-16 per term, N terms).
        assert np.abs(ma.sum(axis=0)).max() <= 1e-12 * np.abs(ma).sum()
        assert np.all(gas["NumberOfNeighbours"][...] > 0)
        assert f["Units"].attrs["UnitLength_in_cm"] == 1.0
    table = load_conservation(out / "conservation.txt")
    assert len(table["time"]) == 1
    # E_th from the snapshot's InternalEnergy is the logged thermal energy (docs/equations.md).
    with h5py.File(snaps[0]) as f:
        e_th = np.sum(f["PartType0/Masses"][...] * f["PartType0/InternalEnergy"][...])
    assert abs(e_th - table["E_th"][0]) <= 1e-12 * e_th
