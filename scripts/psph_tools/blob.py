"""Blob test measures (Agertz et al. 2007, section 3.2; Hopkins 2012, section 4.4 and Fig. 8).

The surviving cloud is the gas with rho > 0.64 rho_c and T < 0.9 T_a, where rho_c is the initial
cloud density and T_a the ambient temperature; its mass is quoted as a fraction of the initial
cloud mass. Time is in units of the cloud's KH time, taken as tau_KH = 1.6 tau_cr with the
cloud-crushing time tau_cr = 2 R_c chi^(1/2) / v_wind (chi: density contrast; Agertz et al.
2007, eq. 6 and section 3.2).
"""

import numpy as np

DENSITY_THRESHOLD = 0.64  # of the initial cloud density (Agertz et al. 2007)
TEMPERATURE_THRESHOLD = 0.9  # of the ambient temperature
KH_PER_CRUSHING_TIME = 1.6  # tau_KH / tau_cr for the blob (Agertz et al. 2007, section 3.2)


def cloud_crushing_time(radius, contrast, wind_speed):
    """tau_cr = 2 R chi^(1/2) / v_wind (Agertz et al. 2007, eq. 6)."""
    return 2.0 * radius * np.sqrt(contrast) / wind_speed


def blob_kh_time(radius, contrast, wind_speed):
    """tau_KH = 1.6 tau_cr, the time unit of the paper's Fig. 8."""
    return KH_PER_CRUSHING_TIME * cloud_crushing_time(radius, contrast, wind_speed)


def surviving_mask(density, temperature, cloud_density, ambient_temperature):
    """Particles that still count as cloud: rho > 0.64 rho_c and T < 0.9 T_a."""
    return ((np.asarray(density) > DENSITY_THRESHOLD * cloud_density)
            & (np.asarray(temperature) < TEMPERATURE_THRESHOLD * ambient_temperature))


def surviving_fraction(mass, density, temperature, cloud_density, ambient_temperature,
                       initial_cloud_mass):
    """Mass with rho > 0.64 rho_c and T < 0.9 T_a over the initial cloud mass (Fig. 8)."""
    keep = surviving_mask(density, temperature, cloud_density, ambient_temperature)
    return float(np.sum(np.asarray(mass)[keep]) / initial_cloud_mass)
