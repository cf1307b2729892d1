"""psph_tools.kernels and psph_tools.sph_map: kernel normalisation, projected kernels, and SPH
slices and projections compared with brute-force sums over all particles."""

import numpy as np
import pytest
from scipy.integrate import quad

from psph_tools.kernels import KERNELS, kernel_function, kernel_table, projected_kernel_exact, projected_table
from psph_tools.sph_map import MapGrid, box_grid, projection_map, slice_map

# The map tables interpolate linearly in q^2 (error < 1e-5 of f(0)) and work in float32.
MAP_RTOL = 2e-5


@pytest.mark.parametrize("name", KERNELS)
def test_kernels_are_normalised(name):
    # integral of w(q) 4 pi q^2 dq over [0, 1] = 1 (adaptive quadrature to 1e-12).
    w = kernel_function(name)
    total, _ = quad(lambda q: float(w(q)) * 4.0 * np.pi * q * q, 0.0, 1.0, points=[1 / 3, 0.5, 2 / 3])
    assert total == pytest.approx(1.0, abs=1e-10)
    assert float(w(1.0)) == 0.0 and float(w(1.2)) == 0.0


@pytest.mark.parametrize("name", KERNELS)
def test_projected_kernel_matches_quadrature_and_is_normalised(name):
    w = kernel_function(name)
    for q in (0.0, 0.1, 0.37, 0.5, 0.8, 0.99):
        ref, _ = quad(lambda s: float(w(np.hypot(q, s))), 0.0, np.sqrt(1 - q * q), epsabs=1e-13, limit=200)
        # Split Gauss-Legendre vs adaptive quadrature: both converged to ~1e-9 of F(0).
        assert projected_kernel_exact(name, q)[0] == pytest.approx(2.0 * ref, abs=1e-8)
    total, _ = quad(lambda q: projected_kernel_exact(name, q)[0] * 2.0 * np.pi * q, 0.0, 1.0, limit=200)
    assert total == pytest.approx(1.0, abs=1e-7)


@pytest.mark.parametrize("name", ["cubic-spline", "quintic-spline", "wendland-c2"])
def test_q2_tables_interpolate_to_the_documented_accuracy(name):
    q = np.random.default_rng(0).uniform(0.0, 1.0, 20000)
    w = kernel_function(name)
    assert np.max(np.abs(kernel_table(name)(q * q) - w(q))) < 1e-5 * w(0.0)
    f = projected_kernel_exact(name, q[:500])
    f0 = projected_kernel_exact(name, 0.0)[0]
    assert np.max(np.abs(projected_table(name)(q[:500] ** 2) - f)) < 1e-5 * f0
    assert np.all(kernel_table(name)(np.array([1.0, 1.5, 40.0])) == 0.0)


def lattice_gas(n=12, seed=1):
    """A perturbed periodic lattice in the unit box: positions, h (~2.4 spacings, +-10%), m, rho."""
    rng = np.random.default_rng(seed)
    a = 1.0 / n
    axis = (np.arange(n) + 0.5) * a
    pos = np.stack(np.meshgrid(axis, axis, axis, indexing="ij"), -1).reshape(-1, 3)
    pos = np.mod(pos + rng.uniform(-0.2 * a, 0.2 * a, pos.shape), 1.0)
    h = 2.4 * a * rng.uniform(0.9, 1.1, pos.shape[0])
    mass = rng.uniform(0.8, 1.2, pos.shape[0]) / pos.shape[0]
    rho = rng.uniform(0.9, 1.1, pos.shape[0])
    return pos, h, mass, rho


def brute_slice(pos, h, weight, values, points, kernel="cubic-spline"):
    """sum_j weight_j values_j W(|r - r_j|, h_j) at points, periodic unit box (minimum image)."""
    d = points[:, None, :] - pos[None, :, :]
    d -= np.round(d)
    r = np.linalg.norm(d, axis=2)
    return np.sum(weight * values * kernel_function(kernel)(r / h) / h**3, axis=1)


def brute_projection(pos, h, weight, values, points2, kernel="cubic-spline"):
    """sum_j weight_j values_j F(R / h_j) / h_j^2 at (x, y) points, periodic in x and y."""
    d = points2[:, None, :] - pos[None, :, :2]
    d -= np.round(d)
    big_r = np.linalg.norm(d, axis=2)
    f = projected_kernel_exact(kernel, np.minimum(big_r / h, 1.0).ravel()).reshape(big_r.shape)
    return np.sum(weight * values * f / h**2, axis=1)


def pixel_samples(grid, count=40, seed=2):
    """Random pixel indices and their centres."""
    rng = np.random.default_rng(seed)
    iu, iv = rng.integers(0, grid.pixels[0], count), rng.integers(0, grid.pixels[1], count)
    return iu, iv, np.stack([grid.centres(0)[iu], grid.centres(1)[iv]], axis=1)


@pytest.mark.parametrize("kernel", ["cubic-spline", "wendland-c2"])
def test_slice_equals_the_brute_force_sum(kernel):
    pos, h, m, rho = lattice_gas()
    values = 1.0 + pos[:, 0] ** 2
    grid = box_grid(1.0, 96)
    image = slice_map(pos, h, m / rho, values, grid, 0.3, box=1.0, kernel=kernel)
    iu, iv, uv = pixel_samples(grid)
    points = np.column_stack([uv, np.full(len(uv), 0.3)])
    np.testing.assert_allclose(image[iu, iv], brute_slice(pos, h, m / rho, values, points, kernel),
                               rtol=MAP_RTOL)


def test_projection_equals_the_brute_force_sum():
    pos, h, m, rho = lattice_gas()
    grid = box_grid(1.0, 96)
    image = projection_map(pos, h, m / rho, rho, grid, box=1.0)
    iu, iv, uv = pixel_samples(grid)
    np.testing.assert_allclose(image[iu, iv], brute_projection(pos, h, m / rho, rho, uv), rtol=MAP_RTOL)
    # The mean column density over the unit box is the total mass; pixel sampling of the smooth
    # field (h ~ 20 pixels) leaves < 1e-3.
    assert image.mean() == pytest.approx(m.sum(), rel=1e-3)


def test_normalised_slice_of_a_constant_is_one():
    # Shepard normalisation: the same sum in numerator and denominator, so 1 to float32 roundoff.
    pos, h, m, rho = lattice_gas()
    image = slice_map(pos, h, m / rho, np.full(len(m), 3.0), box_grid(1.0, 64), 0.5, box=1.0, normalize=True)
    np.testing.assert_allclose(image, 3.0, rtol=1e-6)


def test_a_particle_at_the_corner_wraps_into_every_corner():
    # One particle at (0.01, 0.01, z) with h = 0.2 in the periodic unit box: its column is the
    # projected kernel about each of the 4 corners, and the map integrates to its mass (midpoint
    # rule on a kernel 40 pixels wide: < 1e-3).
    pos, h, w = np.array([[0.01, 0.01, 0.5]]), np.array([0.2]), np.array([1.0])
    grid = box_grid(1.0, 200)
    image = projection_map(pos, h, w, np.ones(1), grid, box=1.0)
    assert image.sum() / 200**2 == pytest.approx(1.0, rel=1e-3)
    corners = image[[0, 0, -1, -1], [0, -1, 0, -1]]
    assert np.all(corners > 0.5 * corners.max())
    assert image[100, 100] == 0.0
    # Without the box there are no images: only the part of the kernel inside the map remains,
    # about a quarter of the mass.
    open_image = projection_map(pos, h, w, np.ones(1), grid)
    assert 0.25 < open_image.sum() / 200**2 < 0.4


def test_sub_region_map_with_unequal_pixels_and_other_axes():
    # An x-z map of part of the box, pixels 0.01 x 0.02: brute force at the pixel centres.
    pos, h, m, rho = lattice_gas()
    grid = MapGrid((0.2, 0.1), (0.8, 0.9), (60, 40), axes=(0, 2))
    image = slice_map(pos, h, m / rho, rho, grid, 0.55, box=1.0)
    iu, iv, uv = pixel_samples(grid)
    points = np.column_stack([uv[:, 0], np.full(len(uv), 0.55), uv[:, 1]])
    np.testing.assert_allclose(image[iu, iv], brute_slice(pos, h, m / rho, rho, points), rtol=MAP_RTOL)


def test_smoothing_lengths_below_a_pixel_still_reach_a_pixel():
    # A particle with h a tenth of a pixel contributes to its nearest pixel centre (h raised to
    # one pixel), instead of vanishing from the map.
    grid = box_grid(1.0, 10)
    image = projection_map(np.array([[0.52, 0.47, 0.5]]), np.array([0.01]), np.ones(1), np.ones(1), grid)
    assert image[5, 4] > 0.0 and np.count_nonzero(image) >= 1
