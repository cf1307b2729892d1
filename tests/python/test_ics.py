"""IC writer and generators (ics/gadget_hdf5.py, make_sod.py, make_sedov.py)."""

import h5py
import numpy as np
import pytest
from scipy.spatial import cKDTree

from ics import make_sedov
from ics import make_sod
from psph_tools.units import GADGET_UNITS
from ics.gadget_hdf5 import write_ic
from psph_tools.units import specific_energy_from_temperature, temperature_from_specific_energy


def small_ic(n=10, seed=0):
    """Random particles in a 2 x 1 x 1 box."""
    rng = np.random.default_rng(seed)
    pos = rng.uniform(0.0, 1.0, (n, 3)) * [2.0, 1.0, 1.0]
    return pos, rng.normal(size=(n, 3)), rng.uniform(1.0, 2.0, n), rng.uniform(0.1, 1.0, n)


def test_writer_layout(tmp_path):
    path = tmp_path / "ic.hdf5"
    pos, vel, mass, u = small_ic()
    assert write_ic(path, pos, vel, mass, u, (2.0, 1.0, 1.0), h=0.3) == 10
    assert not (tmp_path / "ic.hdf5.tmp").exists()
    with h5py.File(path, "r") as f:
        head, gas = f["Header"].attrs, f["PartType0"]
        assert head["NumPart_ThisFile"].dtype == np.int32
        assert head["NumPart_ThisFile"].tolist() == [10, 0, 0, 0, 0, 0]
        assert head["NumPart_Total"].dtype == np.uint32 and head["NumPart_Total"][0] == 10
        assert head["NumPart_Total_HighWord"].dtype == np.uint32 and not head["NumPart_Total_HighWord"].any()
        assert head["MassTable"].dtype == np.float64 and not head["MassTable"].any()
        assert head["Flag_Entropy_ICs"].dtype == np.uint32 and not head["Flag_Entropy_ICs"].any()
        assert head["NumFilesPerSnapshot"] == 1 and head["Flag_DoublePrecision"] == 1
        assert head["Time"] == 0.0 and head["Redshift"] == 0.0
        np.testing.assert_array_equal(head["BoxSize"], [2.0, 1.0, 1.0])
        assert gas["ParticleIDs"].dtype == np.uint64
        np.testing.assert_array_equal(gas["ParticleIDs"][...], np.arange(1, 11))
        written = (("Coordinates", pos), ("Velocities", vel), ("Masses", mass), ("InternalEnergy", u))
        for name, values in written:
            assert gas[name].dtype == np.float64
            np.testing.assert_array_equal(gas[name][...], values)
        np.testing.assert_array_equal(gas["SmoothingLength"][...], 0.3)


def test_writer_cube_box_is_scalar_and_h_optional(tmp_path):
    pos, vel, mass, u = small_ic()
    write_ic(tmp_path / "cube.hdf5", pos / 2.0, vel, mass, u, 1.0)
    with h5py.File(tmp_path / "cube.hdf5", "r") as f:
        assert f["Header"].attrs["BoxSize"].shape == ()
        assert "SmoothingLength" not in f["PartType0"]


@pytest.mark.parametrize("change", ["outside", "negative_u", "zero_mass", "nan", "bad_shape"])
def test_writer_rejects_bad_input_and_leaves_no_file(tmp_path, change):
    pos, vel, mass, u = small_ic()
    if change == "outside":
        pos[3, 0] = 2.0
    elif change == "negative_u":
        u[2] = -1.0
    elif change == "zero_mass":
        mass[0] = 0.0
    elif change == "nan":
        vel[1, 1] = np.nan
    else:
        pos = pos[:, :2]
    with pytest.raises(ValueError):
        write_ic(tmp_path / "bad.hdf5", pos, vel, mass, u, (2.0, 1.0, 1.0))
    assert not any(tmp_path.iterdir())


def read_gas(path):
    """All PartType0 datasets and the header attributes of a file."""
    with h5py.File(path, "r") as f:
        return {k: v[...] for k, v in f["PartType0"].items()}, dict(f["Header"].attrs)


@pytest.fixture(scope="module")
def sod_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("sod") / "sod.hdf5"
    assert make_sod.main([str(path), "--n-left", "8"]) == 0
    return path


def test_sod_counts_masses_and_ids(sod_file, capsys):
    gas, head = read_gas(sod_file)
    n_left = 8
    assert gas["ParticleIDs"].size == 4 * n_left**3 + n_left**3 // 2
    assert len(np.unique(gas["ParticleIDs"])) == gas["ParticleIDs"].size
    np.testing.assert_array_equal(gas["Masses"], gas["Masses"][0])
    np.testing.assert_array_equal(head["BoxSize"], [2.0, 0.5, 0.5])
    assert np.all(gas["Coordinates"] >= 0.0) and np.all(gas["Coordinates"] < [2.0, 0.5, 0.5])


def test_sod_density_ratio_and_pressures(sod_file):
    # Mean density of each region = N m / V from particle counts (exact integer arithmetic times
    # m): 1 and 0.125, ratio 8. P = (gamma - 1) rho u gives 1 and 0.1 (roundoff 1e-14).
    gas, _ = read_gas(sod_file)
    x, m, u = gas["Coordinates"][:, 0], gas["Masses"][0], gas["InternalEnergy"]
    dense, light = x < 1.0, x >= 1.0
    rho_dense = np.count_nonzero(dense) * m / (1.0 * 0.5 * 0.5)
    rho_light = np.count_nonzero(light) * m / (1.0 * 0.5 * 0.5)
    assert rho_dense == pytest.approx(1.0, rel=1e-14)
    assert rho_dense / rho_light == pytest.approx(8.0, rel=1e-14)
    np.testing.assert_allclose(2.0 / 3.0 * rho_dense * u[dense], 1.0, rtol=1e-14)
    np.testing.assert_allclose(2.0 / 3.0 * rho_light * u[light], 0.1, rtol=1e-14)
    assert not gas["Velocities"].any()


def test_sod_lattice_spacings_differ_by_two(sod_file):
    # BCC: 8 nearest neighbours at sqrt(3)/2 a with a = 0.5 / n_left (dense), 2a (light), for
    # particles away from the interfaces (periodic KD tree over the whole tube). Roundoff 1e-12.
    gas, _ = read_gas(sod_file)
    pos = gas["Coordinates"]
    tree = cKDTree(pos, boxsize=[2.0, 0.5, 0.5])
    a = 0.5 / 8
    for region, spacing in ((np.abs(pos[:, 0] - 0.5) < 0.3, a), (np.abs(pos[:, 0] - 1.5) < 0.3, 2.0 * a)):
        d = tree.query(pos[region], k=9)[0][:, 1:]
        np.testing.assert_allclose(d, np.sqrt(3.0) / 2.0 * spacing, rtol=1e-12)


def test_sod_sizes_and_odd_n_rejected():
    assert 5.5e4 <= 4 * make_sod.SIZES["paper"] ** 3 <= 6.5e4  # "~6e4 dense particles"
    with pytest.raises(ValueError):
        make_sod.sod_particles(7)


def test_sod_prints_n(tmp_path, capsys):
    make_sod.main([str(tmp_path / "s.hdf5"), "--size", "ci"])
    assert "N = 2304 (2048 dense, 256 light)" in capsys.readouterr().out


@pytest.fixture(scope="module")
def sedov_ic():
    return make_sedov.sedov_particles(16)


def test_sedov_total_energy(sedov_ic):
    # sum m u = E + N m u_background: only summation roundoff (N = 4096 terms) -> 1e-10.
    ic = sedov_ic
    e_internal = np.sum(ic["mass"] * ic["u"])
    expected = 6.78e53 / GADGET_UNITS.energy_erg + ic["u"].size * ic["mass"][0] * ic["u_background"]
    assert e_internal == pytest.approx(expected, rel=1e-10)


def test_sedov_density_and_temperature(sedov_ic):
    # rho0 = n_H m_p in 1e10 Msun / kpc^3; T recovered from u with mu = 1 by psph_tools (an
    # independent implementation of the same formula) -> roundoff.
    ic = sedov_ic
    rho_mean = np.sum(ic["mass"]) / 6.0**3
    assert rho_mean * GADGET_UNITS.density_cgs == pytest.approx(0.5 * 1.67262192369e-24, rel=1e-13)
    cold = np.setdiff1d(np.arange(ic["u"].size), ic["hot"])
    t = temperature_from_specific_energy(ic["u"][cold] * GADGET_UNITS.specific_energy_cgs, 5.0 / 3.0)
    np.testing.assert_allclose(t, 10.0, rtol=1e-13)
    np.testing.assert_array_equal(ic["mass"], ic["mass"][0])


def test_sedov_hot_particles_are_the_central_cube(sedov_ic):
    # 64 hot particles = the 4 x 4 x 4 cube around the centre: centred on it (1e-12), all
    # within Chebyshev distance 1.5 a and no cold particle nearer than the farthest hot one.
    ic = sedov_ic
    a = 6.0 / 16
    offset = ic["pos"] - 3.0
    hot = ic["hot"]
    assert hot.size == 64 and len(np.unique(hot)) == 64
    np.testing.assert_allclose(offset[hot].mean(axis=0), 0.0, atol=1e-12)
    assert np.max(np.abs(offset[hot])) == pytest.approx(1.5 * a, rel=1e-12)
    r = np.linalg.norm(offset, axis=1)
    cold = np.setdiff1d(np.arange(r.size), hot)
    assert r[cold].min() >= r[hot].max() * (1.0 - 1e-12)
    np.testing.assert_allclose(ic["u"][hot] - ic["u_background"], ic["u_hot"], rtol=1e-12)


def test_sedov_file(tmp_path, capsys):
    path = tmp_path / "sedov.hdf5"
    assert make_sedov.main([str(path), "--n", "8"]) == 0
    assert "N = 512 (8^3)" in capsys.readouterr().out
    gas, head = read_gas(path)
    assert head["BoxSize"].shape == () and head["BoxSize"] == 6.0
    assert len(np.unique(gas["ParticleIDs"])) == 512
    e = np.sum(gas["Masses"] * gas["InternalEnergy"])
    assert e == pytest.approx(6.78e53 / GADGET_UNITS.energy_erg + 512 * gas["Masses"][0] *
                              specific_energy_from_temperature(10.0, 5.0 / 3.0) /
                              GADGET_UNITS.specific_energy_cgs, rel=1e-10)
