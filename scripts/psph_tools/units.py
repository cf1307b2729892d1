"""Physical constants (cgs) and internal unit systems for post-processing psph output.

Constants are those of include/psph/core/constants.hpp (CODATA 2018, IAU 2012/2015).
"""

from dataclasses import dataclass

PROTON_MASS_G = 1.67262192369e-24  # CODATA 2018
BOLTZMANN_ERG_PER_K = 1.380649e-16  # exact since the 2019 SI
KILOPARSEC_CM = 3.085677581491367e21  # 1e3 * 648000/pi au (IAU 2012 B2, 2015 B2)
SOLAR_MASS_G = 1.98841586e33  # IAU 2015 B3 nominal GM_sun / CODATA 2018 G (as yt and astropy)
KM_CM = 1.0e5
YEAR_S = 3.15576e7  # Julian year
MEGAYEAR_S = 1.0e6 * YEAR_S


@dataclass(frozen=True)
class UnitSystem:
    """GADGET-style internal units: length, mass and velocity in cgs; the rest follows."""

    length_cm: float
    mass_g: float
    velocity_cm_per_s: float

    @property
    def time_s(self):
        """Time unit length / velocity."""
        return self.length_cm / self.velocity_cm_per_s

    @property
    def density_cgs(self):
        """Density unit in g cm^-3."""
        return self.mass_g / self.length_cm**3

    @property
    def energy_erg(self):
        """Energy unit mass velocity^2 in erg."""
        return self.mass_g * self.velocity_cm_per_s**2

    @property
    def specific_energy_cgs(self):
        """Specific energy unit velocity^2 in erg/g."""
        return self.velocity_cm_per_s**2

    @property
    def pressure_cgs(self):
        """Pressure unit energy / length^3 in erg cm^-3."""
        return self.energy_erg / self.length_cm**3


GADGET_UNITS = UnitSystem(KILOPARSEC_CM, 1.0e10 * SOLAR_MASS_G, KM_CM)  # kpc, 1e10 Msun, km/s


def temperature_from_specific_energy(u_cgs, gamma, mu=1.0):
    """Ideal-gas temperature T = (gamma - 1) mu m_p u / k for u in erg/g."""
    return (gamma - 1.0) * mu * PROTON_MASS_G * u_cgs / BOLTZMANN_ERG_PER_K


def specific_energy_from_temperature(temperature_k, gamma, mu=1.0):
    """Ideal-gas specific internal energy u = k T / ((gamma - 1) mu m_p) in erg/g."""
    return BOLTZMANN_ERG_PER_K * temperature_k / ((gamma - 1.0) * mu * PROTON_MASS_G)
