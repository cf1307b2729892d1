"""ics/make_blob.py: the Agertz et al. (2007) blob in a Mach 2.7 wind."""

import h5py
import numpy as np
import pytest

from ics import make_blob
from ics.lattice import inside_sphere


@pytest.fixture(scope="module")
def blob():
    setup = make_blob.BlobSetup(particles=make_blob.SIZES["ci"])
    return setup, make_blob.blob_particles(setup)


def test_cloud_geometry_and_density(blob):
    setup, ic = blob
    cloud = np.arange(ic["pos"].shape[0]) < ic["n_cloud"]
    inside = inside_sphere(ic["pos"], setup.centre, setup.radius)
    np.testing.assert_array_equal(cloud, inside)  # the cloud is exactly the sphere's particles
    volume = 4.0 / 3.0 * np.pi * setup.radius**3
    # Whole lattice points in the sphere: the realised density is within 3% of chi rho_a at ci
    # (a few hundred particles; shells of cubic symmetry hold 6-48 points each).
    assert np.sum(ic["mass"][cloud]) / volume == pytest.approx(setup.rho_cloud, rel=0.03)
    # The ambient lattice has rho_a before the sphere is cut out; after it, the ambient mass is
    # rho_a (V_box - V_cloud) up to the whole points of the cut (V_cloud is 0.13% of V_box).
    ambient = np.sum(ic["mass"][~cloud])
    assert ambient == pytest.approx(setup.rho_ambient * (np.prod(setup.box) - volume), rel=2e-4)
    assert np.all(ic["mass"] == ic["mass"][0])


def test_pressure_equilibrium_and_mach_number(blob):
    setup, ic = blob
    cloud = np.arange(ic["pos"].shape[0]) < ic["n_cloud"]
    rho = np.where(cloud, setup.rho_cloud, setup.rho_ambient)
    np.testing.assert_allclose(rho * ic["u"], setup.rho_ambient * setup.u_ambient, rtol=1e-12)
    pressure = (setup.gamma - 1.0) * setup.rho_ambient * setup.u_ambient
    np.testing.assert_allclose(ic["entropy"] * rho**setup.gamma, pressure, rtol=1e-12)
    c_a = np.sqrt(setup.gamma * (setup.gamma - 1.0) * ic["u"][~cloud])
    np.testing.assert_allclose(ic["vel"][~cloud, 2] / c_a, 2.7, rtol=1e-12)
    assert np.all(ic["vel"][cloud] == 0.0) and np.all(ic["vel"][:, :2] == 0.0)
    # T_a = 1e7 K with mu = 1, gamma = 5/3: c_a = sqrt(gamma k T / m_p) = 371 km/s (3 digits).
    assert setup.sound_speed_ambient == pytest.approx(371.1, rel=1e-3)


def test_blob_kh_time():
    setup = make_blob.BlobSetup()
    # tau_KH = 1.6 * 2 R chi^(1/2) / v (psph_tools.blob), exact arithmetic.
    assert setup.tau_kh == pytest.approx(1.6 * 2 * 197.0 * np.sqrt(10.0) / setup.wind_speed, rel=1e-12)


def test_command_line_writes_entropy_or_u(tmp_path, capsys):
    out = tmp_path / "blob.hdf5"
    assert make_blob.main(["--particles", "20000", str(out)]) == 0
    assert "tau_KH" in capsys.readouterr().out
    with h5py.File(out) as f:
        assert "Entropy" in f["PartType0"] and "InternalEnergy" not in f["PartType0"]
    assert make_blob.main(["--particles", "20000", "--thermal", "u", str(out)]) == 0
    with h5py.File(out) as f:
        assert "InternalEnergy" in f["PartType0"]
