"""ics/make_hernquist.py: the sampled halo against the analytic Hernquist (1990) profile and
isotropic velocity dispersion, within Poisson errors."""

import h5py
import numpy as np
import pytest
from ics import make_hernquist
from scipy import integrate

N = 20_000


@pytest.fixture(scope="module")
def halo():
    return make_hernquist.hernquist_halo(N, r_max=100.0, seed=7)


def dispersion(x):
    """Isotropic sigma^2 (Hernquist 1990, eq. 10), G = M = a = 1."""
    return (12.0 * x * (1.0 + x) ** 3 * np.log((1.0 + x) / x)
            - x / (1.0 + x) * (25.0 + 52.0 * x + 42.0 * x**2 + 12.0 * x**3)) / 12.0


def test_dispersion_formula_solves_the_jeans_equation():
    # sigma^2 rho = int_r^inf rho G M / r^2 dr (isotropic Jeans equation); quad to 1e-10.
    rho = lambda y: 1.0 / (2.0 * np.pi * y * (1.0 + y) ** 3)
    for x in (0.05, 1.0, 10.0):
        jeans = integrate.quad(lambda y: rho(y) / (1.0 + y) ** 2, x, np.inf, epsrel=1e-12)[0] / rho(x)
        assert dispersion(x) == pytest.approx(jeans, rel=1e-6)  # eq. 10 cancels ~4 digits at 10 a


def test_density_profile_within_poisson_errors(halo):
    r = np.linalg.norm(halo["pos"], axis=1)
    edges = np.geomspace(0.02, 100.0, 16)
    counts, _ = np.histogram(r, edges)
    frac = make_hernquist.enclosed_mass_fraction
    expected = N * np.diff(frac(edges)) / frac(100.0)
    # Multinomial counts: each within 4 sigma = 4 sqrt(expected) (a 6e-5 chance per bin), and the
    # chi^2 of 15 bins below its 99.9% point, 37.7.
    assert np.all(np.abs(counts - expected) < 4.0 * np.sqrt(expected))
    assert np.sum((counts - expected) ** 2 / expected) < 37.7
    assert np.sum(halo["mass"]) == pytest.approx(frac(100.0), rel=1e-12)  # the truncated mass


def test_velocity_dispersion_within_sampling_errors(halo):
    r = np.linalg.norm(halo["pos"], axis=1)
    v = halo["vel"]
    v2 = np.sum(v**2, axis=1) / 3.0
    vr2 = (np.sum(v * halo["pos"], axis=1) / r) ** 2
    for lo, hi in ((0.05, 0.2), (0.2, 0.5), (0.5, 1.0), (1.0, 2.0), (2.0, 5.0), (5.0, 20.0)):
        m = (r > lo) & (r < hi)
        # Mean of v^2 / 3 per shell against the mean of sigma^2(r_i) over its particles; the
        # standard error from the sample's own scatter, 4 sigma. Isotropy: <v_r^2> = sigma^2 too.
        target = np.mean(dispersion(r[m]))
        assert abs(np.mean(v2[m]) - target) < 4.0 * np.std(v2[m]) / np.sqrt(m.sum()), (lo, hi)
        assert abs(np.mean(vr2[m]) - target) < 4.0 * np.std(vr2[m]) / np.sqrt(m.sum()), (lo, hi)
    # Bound: every speed below the local escape speed sqrt(2 / (1 + r)).
    assert np.all(np.sum(v**2, axis=1) < 2.0 / (1.0 + r))


def test_file_has_the_halo_as_part_type1(tmp_path):
    path = tmp_path / "halo.hdf5"
    assert make_hernquist.main([str(path), "--particles", "500", "--seed", "3"]) == 0
    with h5py.File(path, "r") as f:
        assert list(f["Header"].attrs["NumPart_ThisFile"]) == [0, 500, 0, 0, 0, 0]
        part = f["PartType1"]
        np.testing.assert_array_equal(part["ParticleIDs"][:], np.arange(1, 501))
        side = f["Header"].attrs["BoxSize"]
        assert np.all((part["Coordinates"][:] >= 0.0) & (part["Coordinates"][:] < side))
        assert part["Velocities"].shape == (500, 3)
    assert make_hernquist.gravitational_constant() == pytest.approx(4.3009e4, rel=1e-4)
