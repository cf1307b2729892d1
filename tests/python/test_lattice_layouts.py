"""Unequal-mass layouts and stretch/tile helpers of ics/lattice.py."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from ics.lattice import (cells_for_count, cells_for_density, cubic_lattice, fill_region,
                     inside_sphere, phase_mass, stretch, tile)


def test_cells_for_density_rounds_to_whole_cubic_cells():
    # A 4 x 2 x 1 region at density 8 per unit volume: cubic cells of side 1/2 exactly.
    np.testing.assert_array_equal(cells_for_density((0, 0, 0), (4, 2, 1), 8.0, "cubic"), [8, 4, 2])
    # BCC holds two points per cell: the same density needs cells of side 2^(1/3) / 2.
    cells = cells_for_density((0, 0, 0), (4, 2, 1), 8.0, "bcc")
    assert 2 * np.prod(cells) == pytest.approx(64, rel=0.3)
    assert np.all(cells_for_density((0, 0, 0), (1, 1, 1), 1e-6) == 1)  # at least one cell


def test_cells_for_count_matches_a_ratio_closely():
    # Target a number ratio 5 between two equal regions, as make_kh's Fig. 6 variant: the search
    # over +-3 cells per axis must land within 1% of the target count (rounding of whole cells).
    light = cells_for_density((0, 0, 0), (256, 128, 16), 0.02, "cubic")
    target = 5 * np.prod(light)
    cells = cells_for_count((0, 0, 0), (256, 128, 16), target, "bcc")
    assert abs(2 * np.prod(cells) - target) <= 0.01 * target
    sides = np.array([256, 128, 16]) / cells
    assert sides.max() / sides.min() - 1.0 <= 0.15


def test_fill_region_tiles_and_gives_the_density():
    # Cubic cells of side 1/4 in [1, 2) x [0, 1) x [0, 0.75): 4 x 4 x 3 points, all inside, and
    # every point's 6 nearest neighbours at 1/4 across the periodic faces (roundoff -> 1e-12).
    lo, hi = (1.0, 0.0, 0.0), (2.0, 1.0, 0.75)
    pts = fill_region(lo, hi, 64.0, "cubic")
    assert pts.shape == (48, 3) and np.all(pts >= lo) and np.all(pts < hi)
    tree = cKDTree(pts - np.asarray(lo), boxsize=np.subtract(hi, lo))
    d, _ = tree.query(pts - np.asarray(lo), k=7)
    np.testing.assert_allclose(d[:, 1:], 0.25, rtol=1e-12)


def test_phase_mass_gives_the_mean_density():
    # N m / V = rho exactly (one multiplication and division: roundoff 1e-15).
    m = phase_mass(3.0, (0, 0, 0), (2, 1, 0.5), 40)
    assert 40 * m / 1.0 == pytest.approx(3.0, rel=1e-15)


def test_stretch_divides_the_density_by_the_factor():
    pts = cubic_lattice(4, (0, 0, 0), (1, 1, 1))
    wide = stretch(pts, (0, 0, 0), (2.0, 1.0, 1.0))
    assert np.all(wide[:, 0] < 2.0) and np.all(wide[:, 0] > 0.0)
    # Spacing along x doubles, the others stay: 4 points in a 2 x 1 x 1 box row per row.
    assert np.unique(np.round(wide[:, 0], 12)).tolist() == [0.25, 0.75, 1.25, 1.75]
    np.testing.assert_array_equal(wide[:, 1:], pts[:, 1:])


def test_tile_equals_the_lattice_of_the_large_box():
    # Tiling a periodic block 2 x 3 x 1 times gives exactly the lattice of the large box
    # (same points up to roundoff of the shifts, 1e-12).
    block = cubic_lattice((2, 2, 2), (0, 0, 0), (1.0, 0.5, 0.5))
    tiled = tile(block, (1.0, 0.5, 0.5), (2, 3, 1))
    big = cubic_lattice((4, 6, 2), (0, 0, 0), (2.0, 1.5, 0.5))
    key = lambda p: p[np.lexsort(np.round(p, 9).T)]  # noqa: E731
    np.testing.assert_allclose(key(tiled), key(big), atol=1e-12)
    with pytest.raises(ValueError):
        tile(block, (1.0, 0.5, 0.5), (0, 1, 1))


def test_inside_sphere():
    pts = np.array([[0.0, 0.0, 0.0], [0.999, 0.0, 0.0], [1.0, 0.0, 0.0], [0.6, 0.6, 0.6]])
    assert inside_sphere(pts, (0, 0, 0), 1.0).tolist() == [True, True, False, False]
