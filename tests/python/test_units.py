"""The IC generators (ics/units.py) and psph_tools.units must use the same numbers."""

import pytest

import units as ic_units
from psph_tools import units


def test_constants_agree():
    assert ic_units.PROTON_MASS_G == units.PROTON_MASS_G
    assert ic_units.BOLTZMANN_ERG_PER_K == units.BOLTZMANN_ERG_PER_K
    assert ic_units.LENGTH_CM == units.GADGET_UNITS.length_cm
    assert ic_units.MASS_G == units.GADGET_UNITS.mass_g
    assert ic_units.VELOCITY_CM_PER_S == units.GADGET_UNITS.velocity_cm_per_s
    assert ic_units.ENERGY_ERG == pytest.approx(units.GADGET_UNITS.energy_erg, rel=1e-15)
    assert ic_units.DENSITY_CGS == pytest.approx(units.GADGET_UNITS.density_cgs, rel=1e-15)


def test_gadget_time_unit_is_0_9778_gyr():
    # kpc / (km/s) = 3.0857e16 s = 0.97779 Gyr (4 digits quoted -> 5e-5 Gyr).
    assert units.GADGET_UNITS.time_s / (1e3 * units.MEGAYEAR_S) == pytest.approx(0.9778, abs=5e-5)


def test_temperature_round_trip():
    # T(u(T)) = T with the same gamma and mu: roundoff.
    u = units.specific_energy_from_temperature(1.0e4, 1.4, 0.6)
    assert units.temperature_from_specific_energy(u, 1.4, 0.6) == pytest.approx(1.0e4, rel=1e-15)
    assert ic_units.specific_energy_from_temperature(1.0e4, 1.4, 0.6) == pytest.approx(u, rel=1e-15)
