"""Kelvin-Helmholtz analysis: linear growth rate, the amplitude of the seeded v_y mode, and its
measured growth rate.

Linear theory (Chandrasekhar 1961, section 101): a vortex sheet between densities rho_1 and
rho_2 with velocity jump dv grows at wavenumber k = 2 pi / lambda as exp(sigma t) with
    sigma = k |dv| sqrt(rho_1 rho_2) / (rho_1 + rho_2);
tau_KH = 1 / sigma is the e-folding time used as the time unit of the KH tests (Agertz et al.
2007; Hopkins 2012, section 4.3). The incompressible rate holds for the subsonic shear of these
tests (|dv| / c_s <= 1/4 in the light phase).

Mode amplitude: the least-squares amplitude of v_y = M sin(k x + phi) e^{-k d} (the shape of
the linear eigenmode's v_y, and of the seed of ics/make_kh.py), with d_i = |y_i - y_interface|
to the interface nearest to particle i (minimum image in y). With the weights of McNally, Lyra
& Passy (2012, eq. 10-13), e_i = exp(-k d_i) and V_i = m_i / rho_i,
    s = sum v_y,i sin(k x_i) e_i V_i,   c = sum v_y,i cos(k x_i) e_i V_i,
    M = 2 sqrt(s^2 + c^2) / sum e_i^2 V_i
(McNally et al. divide by sum e_i V_i instead, which returns ~0.52 dv_y for the seed; with
sum e_i^2 V_i the seed returns dv_y, up to the lattice sampling of sin^2 and e^2).
"""

import numpy as np
from scipy.stats import linregress


def kh_growth_rate(rho_1, rho_2, dv, wavelength):
    """Linear growth rate sigma = k |dv| sqrt(rho_1 rho_2) / (rho_1 + rho_2) (Chandrasekhar 1961,
    eq. 101.20 without gravity or surface tension)."""
    k = 2.0 * np.pi / wavelength
    return k * abs(dv) * np.sqrt(rho_1 * rho_2) / (rho_1 + rho_2)


def kh_timescale(rho_1, rho_2, dv, wavelength):
    """tau_KH = 1 / sigma, the e-folding time of the linear mode."""
    return 1.0 / kh_growth_rate(rho_1, rho_2, dv, wavelength)


def interface_distance(y, interfaces, box_y=None):
    """|y - y_interface| to the nearest of the interfaces (minimum image when box_y is given)."""
    d = np.asarray(y, dtype=float)[:, None] - np.asarray(interfaces, dtype=float)[None, :]
    if box_y is not None:
        d -= box_y * np.round(d / box_y)
    return np.min(np.abs(d), axis=1)


def mode_amplitude(pos, vel, volume, wavelength, interfaces, box_y=None):
    """Least-squares amplitude M of the v_y mode sin(k x + phi) exp(-k d) of the given
    wavelength (module docstring); volume = m / rho per particle."""
    k = 2.0 * np.pi / wavelength
    e = np.exp(-k * interface_distance(pos[:, 1], interfaces, box_y))
    weight = e * volume
    vy = vel[:, 1]
    s = np.sum(vy * np.sin(k * pos[:, 0]) * weight)
    c = np.sum(vy * np.cos(k * pos[:, 0]) * weight)
    return 2.0 * np.hypot(s, c) / np.sum(e * weight)


def fit_growth_rate(times, amplitudes, window):
    """(slope, standard error) of the least-squares line through ln M against t for
    window[0] <= t <= window[1]: the measured exponential growth rate (both NaN with fewer than
    three points or non-positive amplitudes). The error is scipy.stats.linregress's, the textbook
    one for independent residuals, s / sqrt(sum (t - mean t)^2) with s^2 = RSS / (n - 2); the
    residuals of a KH run (sound waves in the mode) are correlated over a few snapshots, so read
    it as a scale of the scatter, not as a confidence interval."""
    t, m = np.asarray(times, dtype=float), np.asarray(amplitudes, dtype=float)
    keep = (t >= window[0]) & (t <= window[1]) & (m > 0.0)
    if np.count_nonzero(keep) < 3:
        return float("nan"), float("nan")
    fit = linregress(t[keep], np.log(m[keep]))
    return float(fit.slope), float(fit.stderr)


def seeded_mode_amplitude(t_over_tau, seed, rho_1, rho_2):
    """M(t) / M(0) of linear theory for the seeds of ics/make_kh.py (incompressible vortex sheet,
    Chandrasekhar 1961, section 101): interface eta = Re[(a e^{sigma t} + b e^{-sigma t})
    e^{ik(x - c_r t)}]. The eigenmode seed is the growing mode alone: e^{t / tau}. The Wengen
    seed is v_y with eta(0) = 0, so a = -b and eta ~ sinh(sigma t); the v_y of side j at the
    interface, d eta / dt + U_j d eta / dx, goes as cosh(sigma t) + i beta_j sinh(sigma t) with
    beta_j = k (U_j - c_r) / sigma = -+ sqrt(rho_other / rho_j), and mode_amplitude weights the
    two sides equally (the same volume at each distance), so
        M(t) / M(0) = |cosh(t / tau) + i B sinh(t / tau)|,  B = (sqrt(rho_1 / rho_2) - sqrt(rho_2 / rho_1)) / 2
    (the seed's compressive part leaves as sound: a constant factor on M, not in this curve)."""
    t = np.asarray(t_over_tau, dtype=float)
    if seed == "eigenmode":
        return np.exp(t)
    if seed != "wengen":
        raise ValueError(f"no linear-theory curve for seed {seed!r}: choose wengen or eigenmode")
    b = 0.5 * (np.sqrt(rho_1 / rho_2) - np.sqrt(rho_2 / rho_1))
    return np.hypot(np.cosh(t), b * np.sinh(t))
