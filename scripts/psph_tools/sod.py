"""Accuracy measures of a Sod shock-tube snapshot (ics/make_sod.py layout, Hopkins 2012 §4.1).

Dense gas (rho = 1, P = 1) on [0, 1), light gas (rho = 0.125, P = 0.1) on [1, 2). The window
0.5 < x < 1.5 holds the whole Riemann fan of the x = 1 interface (psph_tools.riemann).
"""
from dataclasses import dataclass

import numpy as np

from psph_tools.profiles import l1_error
from psph_tools.riemann import SOD_DENSE, SOD_LIGHT, solve_riemann, sod_tube_exact

WINDOW = (0.5, 1.5)
INTERFACE = 1.0


@dataclass(frozen=True)
class SodMetrics:
    """L1 errors (per particle, over WINDOW) and the star-region measures, as plain floats."""

    l1_rho: float
    l1_vx: float
    l1_p: float
    p_star: float        # median pressure of the plateau particles
    u_star: float        # median v_x of the plateau particles
    p_star_exact: float
    u_star_exact: float
    contact_blip: float  # max |median P - p*| / p* in bins across the contact
    particles: int       # particles inside WINDOW


def sod_fields(snap, gamma):
    """x and (rho, v_x, P) of every particle; P = (gamma - 1) rho u if the file has none."""
    if snap.density is None:
        raise ValueError("the snapshot has no Density dataset (is it an IC file?)")
    pressure = snap.pressure if snap.pressure is not None else (gamma - 1.0) * snap.density * snap.u
    return snap.pos[:, 0], (snap.density, snap.vel[:, 0], pressure)


def l1_errors(x, fields, t, gamma, window=WINDOW):
    """Per-particle L1 errors (1/N) sum |q_i - q_exact(x_i)| of (rho, v_x, P) inside window."""
    inside = (x > window[0]) & (x < window[1])
    return tuple(l1_error(x[inside], q[inside], lambda xs, k=k: sod_tube_exact(xs, t, gamma)[k])
                 for k, q in enumerate(fields)), int(np.count_nonzero(inside))


def star_regions(t, gamma, margin):
    """x-intervals of the star plateau (rarefaction tail to shock) left and right of the contact,
    each shrunk by margin at both ends, and the contact position."""
    riemann = solve_riemann(SOD_DENSE, SOD_LIGHT, gamma)
    _, tail, contact, _, shock = riemann.wave_speeds()
    x_tail, x_contact, x_shock = (INTERFACE + s * t for s in (tail, contact, shock))
    return ((x_tail + margin, x_contact - margin), (x_contact + margin, x_shock - margin)), x_contact


def sod_metrics(snap, gamma, margin=None):
    """All measures of one snapshot. margin (default: the median smoothing length, i.e. one
    kernel support) keeps plateau and blip regions clear of the smoothed wave edges."""
    x, fields = sod_fields(snap, gamma)
    (l1_rho, l1_vx, l1_p), count = l1_errors(x, fields, snap.time, gamma)
    if margin is None:
        margin = float(np.median(snap.h))
    riemann = solve_riemann(SOD_DENSE, SOD_LIGHT, gamma)
    regions, x_contact = star_regions(snap.time, gamma, margin)
    plateau = np.zeros_like(x, dtype=bool)
    for lo, hi in regions:
        plateau |= (x > lo) & (x < hi)
    if not plateau.any():
        raise ValueError(f"no particle in the star plateau at t = {snap.time} (margin {margin})")
    blip = contact_blip(x, fields[2], x_contact, margin, riemann.p_star)
    return SodMetrics(l1_rho, l1_vx, l1_p, float(np.median(fields[2][plateau])),
                      float(np.median(fields[1][plateau])), riemann.p_star, riemann.u_star,
                      blip, count)


def contact_blip(x, pressure, x_contact, margin, p_star, bins=16):
    """max over bins within +-margin of the contact of |median P - p*| / p*: the pressure blip
    (binned medians, so that one noisy particle does not stand for the scheme's error)."""
    edges = np.linspace(x_contact - margin, x_contact + margin, bins + 1)
    which = np.digitize(x, edges) - 1
    deviations = [abs(np.median(pressure[which == b]) - p_star)
                  for b in range(bins) if np.any(which == b)]
    return float(max(deviations)) / p_star
