"""ics/tiling.py: tiling a periodic block into a box, stretching to a density, cutting regions."""

import numpy as np
import pytest
from scipy.spatial import cKDTree

from ics.lattice import cubic_lattice
from ics.tiling import cut_slab, cut_sphere, repeats_for_density, stretch_to_density, tile_region


def _random_block(n=200, seed=3):
    """An irregular periodic block in the unit cube (every neighbour distance different)."""
    return np.random.default_rng(seed).random((n, 3))


def test_tile_region_keeps_periodic_neighbour_distances_across_seams():
    # 200 points per unit block at density 25 -> block side 2 exactly, 3 x 2 x 1 blocks in a
    # 6 x 4 x 2 box starting at lo. Every point's nearest periodic neighbour in the tiled box must
    # be its block original's (periodic unit cube) scaled by 2: whole-block shifts and a uniform
    # scale are exact up to coordinate roundoff (values ~ 10, so 1e-12 relative).
    block = _random_block()
    lo, hi = np.array([1.0, -2.0, 0.5]), np.array([7.0, 2.0, 2.5])
    pts = tile_region(block, lo, hi, 25.0)
    assert pts.shape == (6 * 200, 3)
    assert np.all(pts >= lo) and np.all(pts < hi)
    d_block, _ = cKDTree(block, boxsize=1.0).query(block, k=2)
    d_tiled, j = cKDTree(pts - lo, boxsize=hi - lo).query(pts - lo, k=2)
    np.testing.assert_allclose(d_tiled[:, 1], 2.0 * np.tile(d_block[:, 1], 6), rtol=1e-12)
    crosses = np.floor((pts - lo) / 2.0) != np.floor((pts[j[:, 1]] - lo) / 2.0)
    assert np.any(crosses), "no nearest-neighbour pair spans a seam: the test would be vacuous"


def test_tile_region_gives_the_number_density():
    # Whole blocks: exactly the requested density (counts are integers). Otherwise the realised
    # density n_block prod(r) / V differs from the request only by the rounding of r to whole
    # blocks, at most a factor (1 + 1/(2r))^3 (r = 4 per axis here -> bound 1.42; actual
    # 200/240 = 0.83, each axis scaled 6% away from the isotropic block).
    block = _random_block()
    pts = tile_region(block, 0.0, 4.0, 200.0 / 0.125)
    assert pts.shape[0] / 64.0 == 200.0 / 0.125
    density = 1.2 * 200.0
    r = repeats_for_density(200, 0.0, 4.0, density)
    pts = tile_region(block, 0.0, 4.0, density)
    realised = pts.shape[0] / 64.0
    assert realised == 200 * np.prod(r) / 64.0
    assert 1.0 / (1 + 0.5 / r.min()) ** 3 <= realised / density <= (1 + 0.5 / r.min()) ** 3


def test_tile_region_refuses_a_region_thinner_than_a_block():
    # 200 points at density 25 make blocks of side 2: a slab 0.5 thick would squeeze one block
    # to a quarter along z (distortion -0.75), far beyond the default limit 0.15.
    with pytest.raises(ValueError, match="smaller block"):
        tile_region(_random_block(), 0.0, (6.0, 4.0, 0.5), 25.0)


def test_tile_region_with_a_non_cubic_block():
    # A 2 x 2 x 4 cubic lattice of the block box 1 x 1 x 2 (spacing 1/2) at its own density 8:
    # scale 1, 2 x 2 x 1 blocks fill a 2-cube with 64 points, every point with its 6 nearest
    # periodic neighbours at 1/2 across all seams (roundoff -> 1e-12).
    block = cubic_lattice((2, 2, 4), hi=(1.0, 1.0, 2.0))
    pts = tile_region(block, 0.0, 2.0, 8.0, block_box=(1.0, 1.0, 2.0))
    assert pts.shape == (64, 3)
    d, _ = cKDTree(pts, boxsize=2.0).query(pts, k=7)
    np.testing.assert_allclose(d[:, 1:], 0.5, rtol=1e-12)


def test_stretch_to_density_gives_the_requested_density():
    # An 8^3 cubic lattice of the unit cube stretched along z to density 128: factor 4, region
    # z in [0, 4). Each unit slab then holds exactly 128 points (density 128 locally, not just on
    # average) and the spacing along z is 4/8 while x, y keep 1/8 (roundoff -> 1e-12).
    pts, new_hi = stretch_to_density(cubic_lattice(8), 0.0, 1.0, 2, 128.0)
    np.testing.assert_allclose(new_hi, [1.0, 1.0, 4.0], rtol=1e-15)
    assert np.all(pts >= 0.0) and np.all(pts < new_hi)
    counts = np.histogram(pts[:, 2], bins=4, range=(0.0, 4.0))[0]
    np.testing.assert_array_equal(counts, 128)
    d, _ = cKDTree(pts, boxsize=new_hi).query(pts, k=3)
    np.testing.assert_allclose(d[:, 1:], 0.125, rtol=1e-12)
    z_gaps = np.diff(np.unique(np.round(pts[:, 2], 12)))
    np.testing.assert_allclose(z_gaps, 0.5, rtol=1e-12)


def test_stretch_to_density_of_an_irregular_block():
    # A random block in [1, 2)^3 at density 200 stretched along x to 50: count / new volume is
    # 50 up to roundoff of the factor (1e-12), the points fill the new region.
    block = 1.0 + _random_block()
    pts, new_hi = stretch_to_density(block, 1.0, 2.0, 0, 50.0)
    assert pts.shape[0] / np.prod(new_hi - 1.0) == pytest.approx(50.0, rel=1e-12)
    assert np.all(pts >= 1.0) and np.all(pts < new_hi)
    np.testing.assert_array_equal(pts[:, 1:], block[:, 1:])


def test_cut_sphere_matches_brute_force_over_periodic_images():
    # A sphere crossing a corner of the periodic unit box: the kept set must be the points with
    # min over the 27 images of |p + shift - c| < R (exact comparison, same float operations up
    # to the image choice; ties at R have probability zero for random points).
    pts = _random_block(2000, seed=7)
    centre, radius = np.array([0.05, 0.95, 0.5]), 0.3
    shifts = np.array(np.meshgrid(*[[-1, 0, 1]] * 3, indexing="ij")).reshape(3, -1).T
    dist = np.min(np.linalg.norm(pts[:, None, :] + shifts[None] - centre, axis=2), axis=1)
    kept = cut_sphere(pts, centre, radius, box=1.0)
    np.testing.assert_array_equal(kept, pts[dist < radius])
    np.testing.assert_array_equal(cut_sphere(pts, centre, radius, box=1.0, inside=False), pts[dist >= radius])
    open_kept = cut_sphere(pts, centre, radius)  # no box: plain distance, fewer points
    assert open_kept.shape[0] < kept.shape[0]


def test_cut_slab_partitions_the_points():
    pts = _random_block(500)
    inside, outside = cut_slab(pts, 1, 0.25, 0.75), cut_slab(pts, 1, 0.25, 0.75, inside=False)
    assert inside.shape[0] + outside.shape[0] == 500
    assert np.all((inside[:, 1] >= 0.25) & (inside[:, 1] < 0.75))
    assert not np.any((outside[:, 1] >= 0.25) & (outside[:, 1] < 0.75))
