"""Mixing of a passive colour: the fraction of particles whose neighbours include the other phase.

Each particle carries the colour (phase index) it started with; a particle counts as mixed when
any of its num_ngb nearest neighbours (itself excluded) has another colour. Unmixed phases give
only the particles within the neighbour radius of an interface; full mixing gives ~1.
"""

import numpy as np
from scipy.spatial import cKDTree


def neighbour_colours(pos, colour, box=None, num_ngb=32):
    """(N, num_ngb) colours of each particle's nearest neighbours (periodic when box is given)."""
    pos = np.asarray(pos, dtype=float)
    colour = np.asarray(colour)
    if box is not None:
        sides = np.broadcast_to(np.asarray(box, dtype=float), (3,))
        pos = np.mod(pos, sides)
        pos = np.where(pos >= sides, 0.0, pos)
        tree = cKDTree(pos, boxsize=sides)
    else:
        tree = cKDTree(pos)
    _, index = tree.query(pos, k=num_ngb + 1)
    return colour[index[:, 1:]]


def mixed_mask(pos, colour, box=None, num_ngb=32):
    """True for the particles with a neighbour of another colour."""
    return np.any(neighbour_colours(pos, colour, box, num_ngb) != np.asarray(colour)[:, None], axis=1)


def mixed_fraction(pos, colour, box=None, num_ngb=32):
    """Fraction of particles with a neighbour of another colour."""
    return float(np.mean(mixed_mask(pos, colour, box, num_ngb)))
