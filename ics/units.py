"""Physical constants (cgs) and psph's default internal units, for the IC generators.

The values are those of include/psph/core/constants.hpp (CODATA 2018, IAU 2012/2015), so that an
IC written here is read back by psph without a unit mismatch. psph_tools.units holds the same
numbers for post-processing; tests/python/test_units.py checks that the two agree.
"""

PROTON_MASS_G = 1.67262192369e-24  # CODATA 2018
BOLTZMANN_ERG_PER_K = 1.380649e-16  # exact since the 2019 SI
KILOPARSEC_CM = 3.085677581491367e21  # 1e3 * 648000/pi au (IAU 2012 B2, 2015 B2)
SOLAR_MASS_G = 1.98841586e33  # IAU 2015 B3 nominal GM_sun / CODATA 2018 G (as yt and astropy)
KM_CM = 1.0e5
YEAR_S = 3.15576e7  # Julian year

# GADGET's default internal units: kpc, 1e10 Msun, km/s (time unit kpc/(km/s) ~ 0.9778 Gyr).
LENGTH_CM = KILOPARSEC_CM
MASS_G = 1.0e10 * SOLAR_MASS_G
VELOCITY_CM_PER_S = KM_CM
TIME_S = LENGTH_CM / VELOCITY_CM_PER_S
DENSITY_CGS = MASS_G / LENGTH_CM**3
ENERGY_ERG = MASS_G * VELOCITY_CM_PER_S**2
SPECIFIC_ENERGY_CGS = VELOCITY_CM_PER_S**2


def specific_energy_from_temperature(temperature_k, gamma, mu=1.0):
    """Specific internal energy u = k T / ((gamma - 1) mu m_p) of an ideal gas, in erg/g."""
    return BOLTZMANN_ERG_PER_K * temperature_k / ((gamma - 1.0) * mu * PROTON_MASS_G)
