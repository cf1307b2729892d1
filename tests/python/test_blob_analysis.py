"""psph_tools.blob: the Agertz et al. (2007) surviving-cloud fraction and time scales."""

import numpy as np
import pytest

from psph_tools.blob import blob_kh_time, cloud_crushing_time, surviving_fraction, surviving_mask


def test_thresholds_are_strict_and_relative():
    # rho > 0.64 rho_c and T < 0.9 T_a, with rho_c = 10, T_a = 100.
    rho = np.array([6.5, 6.4, 100.0, 7.0, 7.0])
    temp = np.array([80.0, 80.0, 89.9, 90.0, 10.0])
    assert surviving_mask(rho, temp, 10.0, 100.0).tolist() == [True, False, True, False, True]


def test_surviving_fraction_is_a_mass_fraction():
    rng = np.random.default_rng(0)
    mass = rng.uniform(1.0, 2.0, 1000)
    rho = np.where(np.arange(1000) < 300, 20.0, 1.0)
    temp = np.where(np.arange(1000) < 300, 1.0, 50.0)
    initial = mass[:400].sum()
    # The first 300 particles are cold and dense: exactly their mass over the initial cloud's.
    assert surviving_fraction(mass, rho, temp, 10.0, 50.0, initial) == pytest.approx(
        mass[:300].sum() / initial, rel=1e-14)


def test_time_scales():
    assert cloud_crushing_time(197.0, 10.0, 1000.0) == pytest.approx(2 * 197.0 * np.sqrt(10) / 1000.0)
    assert blob_kh_time(197.0, 10.0, 1000.0) == pytest.approx(1.6 * cloud_crushing_time(197.0, 10.0, 1000.0))
