"""Lattice helpers (ics/lattice.py): counts, densities, neighbour geometry, perturbations."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from ics.lattice import bcc_lattice, cubic_lattice, lattice_spacing, perturb, support_radius, wrap_into_box

LO, HI = (0.5, -1.0, 2.0), (1.5, 0.5, 2.5)  # box 1 x 1.5 x 0.5, not at the origin
CELLS = (4, 6, 2)


def neighbour_shell(points, lo, hi, k):
    """Distances to the k nearest other points, with periodic images of the box [lo, hi)."""
    size = np.asarray(hi) - np.asarray(lo)
    tree = cKDTree(points - np.asarray(lo), boxsize=size)
    return tree.query(points - np.asarray(lo), k=k + 1)[0][:, 1:]


def test_cubic_count_density_and_bounds():
    # N = prod(cells) and N / V = prod(cells) / V exactly (count is an integer identity).
    pts = cubic_lattice(CELLS, LO, HI)
    assert pts.shape == (48, 3)
    assert np.all(pts >= LO) and np.all(pts < HI)
    assert len(np.unique(pts, axis=0)) == 48
    assert pts.shape[0] / np.prod(np.subtract(HI, LO)) == pytest.approx(1.0 / 0.25**3, rel=1e-12)


def test_cubic_nearest_neighbours_periodic():
    # Cubic cells of equal sides a: each point has 6 neighbours at a, also across the box faces
    # (the lattice tiles periodically). Roundoff in coordinates -> 1e-12.
    pts = cubic_lattice(5, LO, np.add(LO, 2.5))
    d = neighbour_shell(pts, LO, np.add(LO, 2.5), 7)
    np.testing.assert_allclose(d[:, :6], 0.5, rtol=1e-12)
    assert np.all(d[:, 6] > 0.5 * np.sqrt(2.0) * (1.0 - 1e-12))


def test_bcc_count_and_mean_density():
    # Two interleaved cubic lattices: 2 prod(cells) points, mean density 2 / a^3 for cubic cells.
    cells, lo, hi = (3, 4, 5), (0.0, 0.0, 0.0), (0.6, 0.8, 1.0)
    pts = bcc_lattice(cells, lo, hi)
    assert pts.shape == (2 * 60, 3)
    assert np.all(pts >= lo) and np.all(pts < hi)
    assert len(np.unique(pts, axis=0)) == 120
    volume = np.prod(hi)
    assert pts.shape[0] / volume == pytest.approx(2.0 / 0.2**3, rel=1e-12)


def test_bcc_has_eight_nearest_neighbours():
    # BCC geometry: 8 nearest neighbours at sqrt(3)/2 a, the next 6 at a (also across the periodic
    # faces, so the lattice tiles). Roundoff -> 1e-12.
    a = 0.25
    pts = bcc_lattice(4, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
    d = neighbour_shell(pts, (0.0, 0.0, 0.0), (1.0, 1.0, 1.0), 14)
    np.testing.assert_allclose(d[:, :8], np.sqrt(3.0) / 2.0 * a, rtol=1e-12)
    np.testing.assert_allclose(d[:, 8:14], a, rtol=1e-12)


def test_spacing():
    np.testing.assert_allclose(lattice_spacing(CELLS, LO, HI), [0.25, 0.25, 0.25], rtol=1e-15)
    with pytest.raises(ValueError):
        lattice_spacing(0, LO, HI)


def test_perturbation_is_bounded_and_reproducible():
    # Uniform deviates in [-p a, p a] per coordinate; same seed -> same points.
    base = bcc_lattice(CELLS, LO, HI)
    pts = bcc_lattice(CELLS, LO, HI, perturbation=0.1, rng=np.random.default_rng(3))
    again = bcc_lattice(CELLS, LO, HI, perturbation=0.1, rng=np.random.default_rng(3))
    shift = np.abs(pts - base)
    assert np.all(shift <= 0.1 * 0.25) and shift.max() > 0.05 * 0.25
    np.testing.assert_array_equal(pts, again)
    # The mean of 9000 uniform deviates in [-1, 1] is 0 with std 1/sqrt(3 * 9000): 5 sigma bound.
    moved = perturb(np.zeros((3000, 3)), 1.0, np.random.default_rng(0))
    assert abs(moved.mean()) < 5.0 / np.sqrt(3.0) / np.sqrt(9000)


def test_support_radius_encloses_num_ngb():
    # (4 pi / 3) h^3 n = N_ngb (Hopkins 2012 eq. 3); cube root roundoff -> 1e-14.
    n = np.array([1.0, 8.0, 1e6])
    h = support_radius(n, 32.0)
    np.testing.assert_allclose(4.0 * np.pi / 3.0 * h**3 * n, 32.0, rtol=1e-14)


def test_wrap_into_box():
    box = np.array([2.0, 0.5, 0.5])
    pts = np.array([[-1e-17, 0.5, 0.25], [2.0, -0.1, 0.6], [3.5, 1.0, -0.5]])
    wrapped = wrap_into_box(pts, box)
    assert np.all(wrapped >= 0.0) and np.all(wrapped < box)
    np.testing.assert_allclose(wrapped[1:], [[0.0, 0.4, 0.1], [1.5, 0.0, 0.0]], atol=1e-15)
