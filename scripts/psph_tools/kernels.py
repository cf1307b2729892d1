"""The SPH kernels of psph (include/psph/kernels/) in numpy, and their line-of-sight projections.

Each kernel is w(q) with W(r, h) = w(r / h) / h^3 and compact support h (GADGET convention:
W = 0 for r >= h), normalised so that W integrates to 1 over the ball of radius h. The
projected kernel F(q) = integral of w(sqrt(q^2 + s^2)) ds over the line of sight gives the
column of one particle, F(R / h) / h^2, with integral of F(q) 2 pi q dq = 1.
"""

from functools import lru_cache

import numpy as np


def _cubic_spline(q):
    """Cubic spline (Monaghan & Lattanzio 1985) with support 1, as GADGET-2 (Springel 2005, eq. 4)."""
    q = np.asarray(q, dtype=float)
    inner = 1.0 - 6.0 * q**2 + 6.0 * q**3
    outer = 2.0 * np.clip(1.0 - q, 0.0, None) ** 3
    return 8.0 / np.pi * np.where(q < 0.5, inner, outer)


def _quintic_spline(q):
    """Quintic spline with support 1 (Dehnen & Aly 2012, Table 1)."""
    q = np.asarray(q, dtype=float)

    def term(knot):
        return np.clip(knot - q, 0.0, None) ** 5

    return 2187.0 / (40.0 * np.pi) * (term(1.0) - 6.0 * term(2.0 / 3.0) + 15.0 * term(1.0 / 3.0))


def _wendland(norm, shape):
    """A Wendland kernel norm * shape(q) on q < 1 (Dehnen & Aly 2012, Table 1)."""
    def w(q):
        q = np.asarray(q, dtype=float)
        t = np.clip(1.0 - q, 0.0, None)
        return norm * shape(q, t)
    return w


KERNELS = {
    "cubic-spline": _cubic_spline,
    "quintic-spline": _quintic_spline,
    "wendland-c2": _wendland(21.0 / (2.0 * np.pi), lambda q, t: t**4 * (1.0 + 4.0 * q)),
    "wendland-c4": _wendland(495.0 / (32.0 * np.pi),
                             lambda q, t: t**6 * (1.0 + 6.0 * q + 35.0 / 3.0 * q**2)),
    "wendland-c6": _wendland(1365.0 / (64.0 * np.pi),
                             lambda q, t: t**8 * (1.0 + 8.0 * q + 25.0 * q**2 + 32.0 * q**3)),
}


def kernel_function(name):
    """w(q) of the kernel called name (a psph KernelType value)."""
    try:
        return KERNELS[name]
    except KeyError:
        raise ValueError(f"no map kernel {name!r}; choose one of {', '.join(KERNELS)}") from None


KNOTS = {"cubic-spline": (0.5,), "quintic-spline": (1.0 / 3.0, 2.0 / 3.0)}  # kinks of w(q) in (0, 1)
GAUSS_POINTS = 24  # Gauss-Legendre nodes per smooth piece: exact to roundoff for these degrees


def projected_kernel_exact(name, q):
    """F(q) = 2 * integral_0^sqrt(1 - q^2) w(sqrt(q^2 + s^2)) ds by Gauss-Legendre quadrature,
    split where sqrt(q^2 + s^2) crosses a kink of w, so each piece is smooth."""
    w = kernel_function(name)
    q = np.atleast_1d(np.asarray(q, dtype=float))
    radii = np.array([*KNOTS.get(name, ()), 1.0])
    cuts = np.sqrt(np.clip(radii[None, :] ** 2 - q[:, None] ** 2, 0.0, None))  # (n, pieces)
    lo = np.concatenate([np.zeros((q.size, 1)), cuts[:, :-1]], axis=1)
    x, wt = np.polynomial.legendre.leggauss(GAUSS_POINTS)
    mid, half = 0.5 * (cuts + lo), 0.5 * (cuts - lo)
    s = mid[:, :, None] + half[:, :, None] * x[None, None, :]
    values = w(np.sqrt(q[:, None, None] ** 2 + s**2)) * wt[None, None, :] * half[:, :, None]
    return 2.0 * values.sum(axis=(1, 2))


class Q2Table:
    """f tabulated at uniform q^2 on [0, 1] and 0 beyond, with fast linear interpolation."""

    SAMPLES = 8192  # intervals; linear-interpolation error < 1e-5 of f(0) for these kernels
    Q2_MAX = 16.0   # lookups up to here are cheap (zero padding), larger q^2 are clipped

    def __init__(self, f):
        q2 = np.linspace(0.0, 1.0, self.SAMPLES + 1)
        padded = int(self.Q2_MAX * self.SAMPLES) + 2
        self.values = np.zeros(padded)
        self.values[: q2.size] = f(np.sqrt(q2))
        self.values[q2.size - 1] = 0.0  # f(1) = 0 for every kernel
        self.slopes = np.append(np.diff(self.values), 0.0).astype(np.float32)
        self.values = self.values.astype(np.float32)

    def __call__(self, q2):
        x = np.asarray(q2, dtype=np.float32) * np.float32(self.SAMPLES)  # a new array: in place below
        np.minimum(x, np.float32(self.Q2_MAX * self.SAMPLES), out=x)
        i = x.astype(np.int32)
        np.subtract(x, i.astype(np.float32), out=x)
        x *= np.take(self.slopes, i)
        x += np.take(self.values, i)
        return x


@lru_cache(maxsize=None)
def kernel_table(name):
    """w as a Q2Table: w(sqrt(q2)) for the kernel called name."""
    return Q2Table(kernel_function(name))


@lru_cache(maxsize=None)
def projected_table(name):
    """The projected kernel F as a Q2Table."""
    return Q2Table(lambda q: projected_kernel_exact(name, q))
