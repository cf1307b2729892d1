"""Regular particle lattices filling an axis-aligned box, for glass-free initial conditions.

A lattice is described by its cell counts along x, y, z and the box [lo, hi). Points are placed
at lo + (i + offset) * spacing, so a lattice tiles periodically with its own box: stacking two
boxes side by side gives the same spacing across the seam.
"""

import numpy as np


def _cells(n_cells):
    """Cell counts as an int array of length 3 (an int means the same count on every axis)."""
    cells = np.broadcast_to(np.asarray(n_cells, dtype=np.int64), (3,)).copy()
    if np.any(cells < 1):
        raise ValueError(f"lattice cell counts must be >= 1, got {cells.tolist()}")
    return cells


def lattice_spacing(n_cells, lo, hi):
    """Cell side lengths (hi - lo) / n_cells along each axis."""
    extent = np.asarray(hi, dtype=float) - np.asarray(lo, dtype=float)
    if np.any(extent <= 0.0):
        raise ValueError(f"empty lattice box lo={lo} hi={hi}")
    return extent / _cells(n_cells)


def _cubic_points(n_cells, lo, hi, offset):
    """Points lo + (i + offset) * spacing for every cell index i (x slowest, z fastest)."""
    cells = _cells(n_cells)
    spacing = lattice_spacing(cells, lo, hi)
    axes = [np.asarray(lo, float)[a] + (np.arange(cells[a]) + offset) * spacing[a] for a in range(3)]
    grid = np.meshgrid(*axes, indexing="ij")
    return np.stack([g.ravel() for g in grid], axis=1)


def perturb(points, amplitude, rng):
    """Displace every coordinate by an independent uniform deviate in [-amplitude, amplitude]."""
    return points + rng.uniform(-amplitude, amplitude, size=points.shape)


def _maybe_perturb(points, spacing, perturbation, rng):
    """Apply perturb() with amplitude = perturbation * smallest spacing, if perturbation > 0."""
    if perturbation <= 0.0:
        return points
    rng = np.random.default_rng() if rng is None else rng
    return perturb(points, perturbation * np.min(spacing), rng)


def cubic_lattice(n_cells, lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0), perturbation=0.0, rng=None):
    """Simple cubic lattice, one point at the centre of each of the prod(n_cells) cells.

    perturbation is the displacement amplitude as a fraction of the smallest cell side.
    Returns an (N, 3) float64 array.
    """
    points = _cubic_points(n_cells, lo, hi, 0.5)
    return _maybe_perturb(points, lattice_spacing(n_cells, lo, hi), perturbation, rng)


def bcc_lattice(n_cells, lo=(0.0, 0.0, 0.0), hi=(1.0, 1.0, 1.0), perturbation=0.0, rng=None):
    """Body-centred cubic lattice: two interleaved cubic lattices, 2 prod(n_cells) points.

    The two sub-lattices sit at offsets 1/4 and 3/4 of a cell along every axis, so planes of
    points are half a cell apart and a quarter cell from each face of the box.
    """
    points = np.concatenate([_cubic_points(n_cells, lo, hi, 0.25), _cubic_points(n_cells, lo, hi, 0.75)])
    return _maybe_perturb(points, lattice_spacing(n_cells, lo, hi), perturbation, rng)


def support_radius(number_density, num_ngb):
    """Kernel support radius h with (4 pi / 3) h^3 n = N_ngb (Hopkins 2012, eq. 3 with x~ = 1)."""
    return np.cbrt(3.0 * num_ngb / (4.0 * np.pi * np.asarray(number_density, dtype=float)))


def wrap_into_box(points, box):
    """Map points periodically into [0, L) per axis (np.mod can return L for tiny negatives)."""
    sides = np.broadcast_to(np.asarray(box, dtype=float), (3,))
    wrapped = np.mod(points, sides)
    return np.where(wrapped >= sides, 0.0, wrapped)
