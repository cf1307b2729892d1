"""Reshaping a periodic block of particles (a unit-cube glass or lattice) into IC regions.

A block is a set of points that tiles periodically with its box [0, block_box)^3 (a glass from
make_glass.py, or a lattice from lattice.py). tile_region replicates and scales it to fill a box
at a number density, stretch_to_density lowers the density of a region by stretching one axis
(density contrasts with equal masses, as the stretched lattices of KH and blob setups), and
cut_sphere / cut_slab keep or remove a region. Replication by whole blocks and uniform scaling
keep every periodic neighbour distance of the block (scaled), across the block seams too.
"""

import numpy as np

from ics.lattice import stretch, tile


def _region(lo, hi):
    """lo and hi as float arrays of length 3 and the extent hi - lo (> 0 on every axis)."""
    lo = np.broadcast_to(np.asarray(lo, dtype=float), (3,)).copy()
    hi = np.broadcast_to(np.asarray(hi, dtype=float), (3,)).copy()
    if np.any(hi <= lo):
        raise ValueError(f"empty region lo={lo.tolist()} hi={hi.tolist()}")
    return lo, hi, hi - lo


def _block_sides(block_box):
    """The block's box side lengths as a float array of length 3."""
    return np.broadcast_to(np.asarray(block_box, dtype=float), (3,))


def _isotropic_scale(n_block, number_density, block_box):
    """The uniform scale k that brings a block of n_block points in block_box to number_density."""
    return np.cbrt(n_block / float(number_density) / np.prod(_block_sides(block_box)))


def repeats_for_density(n_block, lo, hi, number_density, block_box=1.0):
    """Whole blocks per axis, rint(extent / (k block_box)) and at least 1, k the isotropic scale
    that gives the blocks number_density before rounding."""
    _, _, extent = _region(lo, hi)
    side = _isotropic_scale(n_block, number_density, block_box) * _block_sides(block_box)
    return np.maximum(1, np.rint(extent / side)).astype(np.int64)


def tile_region(block, lo, hi, number_density, block_box=1.0, max_distortion=0.15):
    """Copies of block (periodic in [0, block_box)) filling [lo, hi) at about number_density.

    repeats_for_density blocks per axis, each scaled to extent / repeats: the realised density is
    n_block * prod(repeats) / volume (exactly number_density when the isotropic block fits a
    whole number of times on every axis) and the result tiles [lo, hi) periodically. Raises
    ValueError if an axis must be scaled by more than max_distortion away from the isotropic
    scale (a region thinner than about one block: use a block of fewer points).
    Returns (N, 3) points in [lo, hi).
    """
    block = np.asarray(block, dtype=float)
    lo, hi, extent = _region(lo, hi)
    sides = _block_sides(block_box)
    repeats = repeats_for_density(block.shape[0], lo, hi, number_density, sides)
    factors = extent / (repeats * sides)
    distortion = factors / _isotropic_scale(block.shape[0], number_density, sides) - 1.0
    if np.max(np.abs(distortion)) > max_distortion:
        raise ValueError(f"tiling [{lo.tolist()}, {hi.tolist()}) with {repeats.tolist()} blocks "
                         f"distorts them by {distortion.round(3).tolist()}: use a smaller block")
    scaled = stretch(tile(block, sides, repeats), 0.0, factors)
    return np.minimum(lo + scaled, np.nextafter(hi, lo))  # roundoff must not reach hi


def stretch_to_density(points, lo, hi, axis, number_density):
    """Stretch the points of [lo, hi) along axis about lo so that their number density becomes
    number_density: factor f = n_now / number_density, new region [lo, lo + f (hi - lo)) along
    axis (f > 1 lowers the density; a periodic block stays periodic). Returns (points, new_hi)."""
    points = np.asarray(points, dtype=float)
    lo, hi, extent = _region(lo, hi)
    factor = points.shape[0] / np.prod(extent) / float(number_density)
    factors = np.ones(3)
    factors[axis] = factor
    new_hi = hi.copy()
    new_hi[axis] = lo[axis] + factor * extent[axis]
    return stretch(points, lo, factors), new_hi


def _periodic_offsets(points, centre, box):
    """points - centre, mapped to the nearest periodic image when box is given."""
    d = np.asarray(points, dtype=float) - np.asarray(centre, dtype=float)
    if box is None:
        return d
    sides = np.broadcast_to(np.asarray(box, dtype=float), (3,))
    return d - sides * np.rint(d / sides)


def cut_sphere(points, centre, radius, box=None, inside=True):
    """The points with |p - centre| < radius (inside=True) or the others; with box, distances
    are to the nearest periodic image, so a sphere may cross the box faces."""
    d = _periodic_offsets(points, centre, box)
    mask = np.einsum("ij,ij->i", d, d) < radius * radius
    return np.asarray(points)[mask if inside else ~mask]


def cut_slab(points, axis, lo, hi, inside=True):
    """The points with lo <= p[axis] < hi (inside=True) or the others."""
    x = np.asarray(points, dtype=float)[:, axis]
    mask = (x >= lo) & (x < hi)
    return np.asarray(points)[mask if inside else ~mask]
