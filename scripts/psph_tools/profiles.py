"""Binned particle profiles (median and percentile band), L1 error norms and the shock radius.

The binned statistics follow Hopkins (2012), Fig. 1: median and 1%-99% interval of particle
values in radial bins.
"""

from dataclasses import dataclass

import numpy as np


def periodic_offsets(pos, centre, box=None):
    """pos - centre with the minimum-image convention when box (side lengths) is given."""
    d = np.asarray(pos, dtype=float) - np.asarray(centre, dtype=float)
    if box is None:
        return d
    sides = np.broadcast_to(np.asarray(box, dtype=float), (3,))
    return d - sides * np.round(d / sides)


def radial_distance(pos, centre, box=None):
    """|pos - centre| (minimum image if box is given)."""
    return np.linalg.norm(periodic_offsets(pos, centre, box), axis=1)


def radial_velocity(pos, vel, centre, box=None):
    """v . r_hat about centre; 0 for a particle exactly at the centre."""
    d = periodic_offsets(pos, centre, box)
    r = np.linalg.norm(d, axis=1)
    return np.einsum("ij,ij->i", vel, d) / np.where(r > 0.0, r, np.inf)


@dataclass(frozen=True)
class BinnedProfile:
    """Per-bin statistics; bins without particles hold NaN and count 0."""

    edges: np.ndarray
    median: np.ndarray
    low: np.ndarray
    high: np.ndarray
    count: np.ndarray

    @property
    def centres(self):
        """Bin midpoints."""
        return 0.5 * (self.edges[1:] + self.edges[:-1])


def _bin_stats(values, low, high):
    """(median, low percentile, high percentile) of one bin, NaN if empty."""
    if values.size == 0:
        return np.nan, np.nan, np.nan
    return tuple(np.percentile(values, [50.0, low, high]))


def binned_percentiles(x, values, edges, low=1.0, high=99.0):
    """Median and [low, high] percentiles of values in the bins edges[k] <= x < edges[k+1]."""
    x, values, edges = np.asarray(x, float), np.asarray(values, float), np.asarray(edges, float)
    index = np.searchsorted(edges, x, side="right") - 1
    keep = (index >= 0) & (index < edges.size - 1)
    order = np.argsort(index[keep], kind="stable")
    count = np.bincount(index[keep], minlength=edges.size - 1)
    groups = np.split(values[keep][order], np.cumsum(count)[:-1])
    stats = np.array([_bin_stats(g, low, high) for g in groups]).reshape(-1, 3)
    return BinnedProfile(edges, stats[:, 0], stats[:, 1], stats[:, 2], count)


def l1_error(x, values, exact):
    """Per-particle L1 norm (1/N) sum_i |values_i - exact(x_i)| for a callable exact."""
    return float(np.mean(np.abs(np.asarray(values, float) - exact(np.asarray(x, float)))))


def peak_position(profile):
    """Centre of the bin with the largest median (NaN bins ignored)."""
    return float(profile.centres[np.nanargmax(profile.median)])


def shock_radius(r, rho, edges):
    """Shock radius measure: radius of the peak of the binned median density."""
    return peak_position(binned_percentiles(r, rho, edges))
