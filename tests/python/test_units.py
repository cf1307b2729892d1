"""psph_tools.units: the unit system and the temperature conversion."""

import pytest

from psph_tools import units


def test_gadget_time_unit_is_0_9778_gyr():
    # kpc / (km/s) = 3.0857e16 s = 0.97779 Gyr (4 digits quoted -> 5e-5 Gyr).
    assert units.GADGET_UNITS.time_s / (1e3 * units.MEGAYEAR_S) == pytest.approx(0.9778, abs=5e-5)


def test_temperature_round_trip():
    # T(u(T)) = T with the same gamma and mu: roundoff.
    u = units.specific_energy_from_temperature(1.0e4, 1.4, 0.6)
    assert units.temperature_from_specific_energy(u, 1.4, 0.6) == pytest.approx(1.0e4, rel=1e-15)
