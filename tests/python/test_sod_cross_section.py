"""make_sod.py --cross-section: the narrow Sod tube is the wide one cut to a smaller square
cross-section, same lattices, masses and u, so that the planar flow is the same per particle
(the sweep proxy of docs/sod.md)."""
import h5py
import numpy as np
import pytest

from ics import make_sod

N_LEFT = 8


def planes(pos):
    """Sorted distinct x of the particles (BCC planes, rounded well above roundoff)."""
    return np.unique(np.round(pos[:, 0], 12))


def test_narrow_tube_is_the_wide_tube_cut_to_its_cross_section():
    # Both lattices start at y = z = 0 with the same spacings, so the narrow tube's particles are
    # exactly the wide tube's with y, z < 0.25: same x planes, same masses, same u, one quarter
    # of the particles on each plane (integer counts; coordinates equal to roundoff 1e-15).
    wide = make_sod.sod_particles(N_LEFT, num_ngb=48, kernel_consistent_u=True)
    narrow = make_sod.sod_particles(N_LEFT, num_ngb=48, kernel_consistent_u=True,
                                    cross_section=0.25)
    assert narrow["box"] == (2.0, 0.25, 0.25)
    cut = np.all(wide["pos"][:, 1:] < 0.25, axis=1)
    assert 4 * np.count_nonzero(cut) == wide["pos"].shape[0] == 4 * narrow["pos"].shape[0]
    assert 4 * narrow["n_dense"] == wide["n_dense"]
    np.testing.assert_allclose(planes(narrow["pos"]), planes(wide["pos"]), rtol=0, atol=1e-15)
    assert narrow["mass"][0] == wide["mass"][0]
    order = np.lexsort(narrow["pos"].T)
    wide_order = np.lexsort(wide["pos"][cut].T)
    np.testing.assert_allclose(narrow["pos"][order], wide["pos"][cut][wide_order], atol=1e-15)
    np.testing.assert_array_equal(narrow["u"][order], wide["u"][cut][wide_order])


def test_cross_section_needs_whole_even_cell_counts():
    # 0.3 holds 4.8 dense cells at n_left 8; 0.0625 holds 1 (the light lattice would have half
    # a cell); 0.125 holds 2 (1 light cell): the smallest accepted.
    for bad in (0.3, 0.0625):
        with pytest.raises(ValueError, match="cross-section"):
            make_sod.sod_particles(N_LEFT, cross_section=bad)
    assert make_sod.sod_particles(N_LEFT, cross_section=0.125)["pos"].shape[0] == (
        (4 * N_LEFT**3 + N_LEFT**3 // 2) // 16)


def test_command_line_writes_the_narrow_box(tmp_path):
    path = tmp_path / "narrow.hdf5"
    assert make_sod.main([str(path), "--n-left", str(N_LEFT), "--cross-section", "0.25"]) == 0
    with h5py.File(path, "r") as f:
        np.testing.assert_array_equal(f["Header"].attrs["BoxSize"], [2.0, 0.25, 0.25])
        assert np.all(f["PartType0"]["Coordinates"][:, 1:] < 0.25)
