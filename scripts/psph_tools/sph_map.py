"""SPH interpolation of particle fields onto 2D maps: a slice through the volume and a projection
(line-of-sight integral), vectorised with numpy.

A map is a grid of pixels over [lo_u, hi_u) x [lo_v, hi_v) of two axes (u, v) of the box, the
third axis being the line of sight. The SPH estimate of a field A at a point r is
    A(r) = sum_j (m_j / rho_j) A_j W(|r - r_j|, h_j)          (Monaghan 1992, eq. 2.4 / 3.1)
evaluated at pixel centres; a projection integrates it along the line of sight, so particle j
contributes (m_j / rho_j) A_j F(R / h_j) / h_j^2 at projected distance R (F: kernels.py).
normalize=True divides by the same sum for A = 1 (Shepard), which removes the kernel-sum error of
an ill-sampled region (edges, voids) for intensive fields like temperature.

The work is a scatter: each particle adds to the pixels inside its support. Particles are
grouped by how many pixels their support spans, so that each group is one set of array
operations and one np.bincount. Smoothing lengths below one pixel are raised to one pixel so
that every particle reaches at least its nearest pixel centre (a map-only choice).
In a periodic box, particles within h of a face are also placed at their periodic image.
"""

from dataclasses import dataclass

import numpy as np

from psph_tools.kernels import kernel_table, projected_table

AXES = {"x": 0, "y": 1, "z": 2}
CHUNK = 4_000_000  # pixel-particle pairs per array operation (memory ~ 10 arrays of this size)


@dataclass(frozen=True)
class MapGrid:
    """Pixels over [lo[0], hi[0]) x [lo[1], hi[1]) of box axes (u, v); line of sight: the third."""

    lo: tuple
    hi: tuple
    pixels: tuple  # (n_u, n_v)
    axes: tuple = (0, 1)

    @property
    def line_of_sight(self):
        """The axis not in the map plane."""
        return 3 - sum(self.axes)

    @property
    def pixel_size(self):
        """(du, dv)."""
        return tuple((h - l) / n for l, h, n in zip(self.lo, self.hi, self.pixels))

    def centres(self, k):
        """Pixel-centre coordinates along map axis k (0: u, 1: v)."""
        return self.lo[k] + (np.arange(self.pixels[k]) + 0.5) * self.pixel_size[k]


def box_grid(box, pixels, axes=(0, 1)):
    """A map covering the whole box [0, L) on the two axes, pixels = n or (n_u, n_v)."""
    n = np.broadcast_to(np.asarray(pixels, dtype=int), (2,))
    sides = np.broadcast_to(np.asarray(box, dtype=float), (3,))
    return MapGrid((0.0, 0.0), (float(sides[axes[0]]), float(sides[axes[1]])),
                   (int(n[0]), int(n[1])), tuple(axes))


def _periodic_images(uv, reach, box_uv, index):
    """Append images shifted by +-L of the particles within reach of a face, per map axis."""
    for k in range(2):
        if box_uv is None or box_uv[k] is None:
            continue
        L = box_uv[k]
        low, high = uv[:, k] < reach, uv[:, k] >= L - reach
        shifted = [uv[low] + np.eye(2)[k] * L, uv[high] - np.eye(2)[k] * L]
        index = np.concatenate([index, index[low], index[high]])
        uv = np.concatenate([uv, *shifted])
        reach = np.concatenate([reach, reach[low], reach[high]])
    return uv, reach, index


def _first_pixel_and_span(uv, reach, grid):
    """Index of the first pixel centre inside each particle's support and the span in pixels."""
    size = np.asarray(grid.pixel_size)
    lo = np.asarray(grid.lo)
    first = np.ceil((uv - reach[:, None] - lo) / size - 0.5).astype(np.int64)
    last = np.floor((uv + reach[:, None] - lo) / size - 0.5).astype(np.int64)
    return first, np.max(last - first + 1, axis=1)


def _squared_distances(grid, uv, first, span):
    """(n, span, span) squared distances from particles to the pixel centres of their footprints,
    and the pixel index arrays (n, span) along u and v."""
    offsets = np.arange(span)
    iu = first[:, 0, None] + offsets[None, :]
    iv = first[:, 1, None] + offsets[None, :]
    du, dv = grid.pixel_size
    ru2 = (grid.lo[0] + (iu + 0.5) * du - uv[:, 0, None]) ** 2
    rv2 = (grid.lo[1] + (iv + 0.5) * dv - uv[:, 1, None]) ** 2
    return ru2.astype(np.float32)[:, :, None] + rv2.astype(np.float32)[:, None, :], iu, iv


def _deposit(image, grid, first, span, iu, iv, values):
    """Add values (n, span, span) to their pixels; footprints inside the map take the fast path."""
    n_u, n_v = grid.pixels
    inside = ((first[:, 0] >= 0) & (first[:, 0] + span <= n_u) & (first[:, 1] >= 0)
              & (first[:, 1] + span <= n_v))
    template = np.arange(span)[:, None] * n_v + np.arange(span)[None, :]
    every = bool(inside.all())
    base = first[:, 0] * n_v + first[:, 1] if every else first[inside, 0] * n_v + first[inside, 1]
    image += np.bincount((base[:, None, None] + template).ravel(),
                         (values if every else values[inside]).ravel(), minlength=image.size)
    if not every:
        edge = ~inside
        ok = (((iu[edge] >= 0) & (iu[edge] < n_u))[:, :, None]
              & ((iv[edge] >= 0) & (iv[edge] < n_v))[:, None, :])
        flat = iu[edge][:, :, None] * n_v + iv[edge][:, None, :]
        image += np.bincount(flat[ok], values[edge][ok], minlength=image.size)


def _scatter(grid, uv, reach, contribution):
    """Sum over particles of contribution(indices, r^2 to pixel centres) on the grid."""
    image = np.zeros(grid.pixels[0] * grid.pixels[1])
    first, span = _first_pixel_and_span(uv, reach, grid)
    for s in np.unique(span[span > 0]):
        s = int(s)
        members = np.flatnonzero(span == s)
        step = max(1, CHUNK // (s * s))
        for start in range(0, members.size, step):
            m = members[start:start + step]
            r2, iu, iv = _squared_distances(grid, uv[m], first[m], s)
            _deposit(image, grid, first[m], s, iu, iv, contribution(m, r2))
    return image.reshape(grid.pixels)


def _prepare(pos, h, grid, box):
    """In-plane coordinates, smoothing lengths (>= one pixel), periodic images and their sources."""
    pos = np.asarray(pos, dtype=float)
    h = np.maximum(np.asarray(h, dtype=float), max(grid.pixel_size))
    uv = pos[:, list(grid.axes)]
    box_uv = None
    if box is not None:
        sides = np.broadcast_to(np.asarray(box, dtype=float), (3,))
        box_uv = (sides[grid.axes[0]], sides[grid.axes[1]])
    return (*_periodic_images(uv, h, box_uv, np.arange(pos.shape[0])), h)


def slice_map(pos, h, weight, values, grid, depth, box=None, kernel="cubic-spline", normalize=False):
    """SPH slice of values at line-of-sight coordinate depth; weight = m / rho per particle.

    Returns an (n_u, n_v) array; with normalize=True the Shepard-normalised estimate (NaN where
    no particle reaches a pixel)."""
    w = kernel_table(kernel)
    los = grid.line_of_sight
    dz = np.asarray(pos, dtype=float)[:, los] - depth
    if box is not None:
        L = np.broadcast_to(np.asarray(box, dtype=float), (3,))[los]
        dz -= L * np.round(dz / L)
    uv, reach, index, h_all = _prepare(pos, h, grid, box)
    h_all = h_all[index]
    dz2 = (dz[index] ** 2).astype(np.float32)
    inside = dz2 < h_all**2
    uv, reach, index, h_all, dz2 = uv[inside], reach[inside], index[inside], h_all[inside], dz2[inside]
    reach = np.sqrt(h_all**2 - dz2)
    amp = np.asarray(weight, dtype=float)[index] / h_all**3
    inv_h2 = (1.0 / h_all**2).astype(np.float32)
    return _finish(grid, uv, reach, amp, np.asarray(values, dtype=float)[index], normalize,
                   lambda m, r2: w((r2 + dz2[m, None, None]) * inv_h2[m, None, None]))


def projection_map(pos, h, weight, values, grid, box=None, kernel="cubic-spline", normalize=False):
    """SPH projection: the line-of-sight integral of values through the whole box (for values =
    rho, weight = m / rho it is the column density). normalize=True returns the
    column-weighted mean of values instead."""
    f = projected_table(kernel)
    uv, reach, index, h_all = _prepare(pos, h, grid, box)
    h_all = h_all[index]
    amp = np.asarray(weight, dtype=float)[index] / h_all**2
    inv_h2 = (1.0 / h_all**2).astype(np.float32)
    return _finish(grid, uv, h_all, amp, np.asarray(values, dtype=float)[index], normalize,
                   lambda m, r2: f(r2 * inv_h2[m, None, None]))


def _finish(grid, uv, reach, amp, values, normalize, shape):
    """The scatter of amp * values * shape, divided by that of amp * shape if normalize."""
    field = _scatter(grid, uv, reach, lambda m, r2: (amp * values)[m, None, None] * shape(m, r2))
    if not normalize:
        return field
    norm = _scatter(grid, uv, reach, lambda m, r2: amp[m, None, None] * shape(m, r2))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(norm > 0.0, field / norm, np.nan)
