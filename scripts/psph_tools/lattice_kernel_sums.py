"""Kernel sums of psph's kernels on an infinite BCC lattice, uniformly stretched along x.

A planar wave stretches or compresses a BCC lattice along its direction of motion: in the Sod tube
the rarefied dense gas is a BCC lattice stretched along x by rho_0 / rho (up to 2.08 at the fan's
tail) and the shocked light gas one compressed to 0.54 of its spacing. This module measures, on
such a lattice, the two consistency errors of the SPH estimates at a given neighbour number:

  density ratio  rho_kernel / rho = sum_j m W_ij / (m n), with h from the neighbour-number
                 constraint (4 pi / 3) h^3 sum_j W_ij = N_ngb (Hopkins 2012, eq. 3, x~ = 1);
  gradient sum   G_aa = sum_j (m / rho_kernel) (x_j - x_i)_a d/dx_i,a W_ij, which is 1 in the
                 continuum: it is the factor by which the discrete pressure force of a gradient
                 along a differs from -grad P / rho (the SPH first-moment, or E1, error).

Both are lattice properties (no particle dynamics); psph's kernel sums reproduce them. Command
line, from scripts/: `python -m psph_tools.lattice_kernel_sums --num-ngb 48 --stretch 0.54 1 2.08`
(--kernel: another psph KernelType, default cubic-spline) prints a table (docs/sod.md, "The
lattice's gradient error").
"""

import argparse
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from psph_tools.kernels import KERNELS, kernel_function


@dataclass(frozen=True)
class LatticeKernelSums:
    """The kernel sums of one stretched BCC lattice (module docstring)."""
    stretch: float
    support_over_spacing_x: float  # h / (cell side along x)
    density_ratio: float
    gradient_xx: float
    gradient_yy: float


def kernel_slope(w, q, eps=1e-6):
    """dw/dq by central differences. psph's kernels are C2 in q (the cubic spline's third
    derivative jumps at q = 0.5), so the error is eps^2 |w'''| / 6 ~ 1e-11, far below the lattice
    errors measured here; |q - eps| keeps the argument in the kernel's domain (w is even)."""
    return (w(q + eps) - w(np.abs(q - eps))) / (2.0 * eps)


def _neighbour_offsets(stretch, support_bound):
    """Offsets from one site to every other site of a BCC lattice with cell sides (stretch, 1, 1),
    out to at least support_bound along each axis."""
    reach = np.ceil(support_bound / np.array([stretch, 1.0, 1.0])).astype(int) + 1
    axes = [np.arange(-k, k + 1) for k in reach]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3).astype(float)
    sites = np.concatenate([grid, grid + 0.5]) * np.array([stretch, 1.0, 1.0])
    return sites[np.any(sites != 0.0, axis=1)]


def _support_radius(w, r, num_ngb, lo, hi):
    """h in [lo, hi] with (4 pi / 3) sum_j w(r_j / h) = N_ngb (the self term included); the
    left side rises with h, from below N_ngb at lo to above it at hi."""
    def excess(h):
        return 4.0 * np.pi / 3.0 * (np.sum(w(r / h)) + w(0.0)) - num_ngb
    return brentq(excess, lo, hi, xtol=1e-15, rtol=4.0 * np.finfo(float).eps)


def stretched_bcc_kernel_sums(num_ngb, stretch=1.0, kernel="cubic-spline"):
    """LatticeKernelSums of a psph kernel (KernelType name) at num_ngb neighbours on a BCC lattice
    whose cells are stretched by `stretch` along x (scale-free: the cell side along y and z is 1)."""
    w = kernel_function(kernel)
    number_density = 2.0 / stretch
    h_continuum = np.cbrt(3.0 * num_ngb / (4.0 * np.pi * number_density))
    offsets = _neighbour_offsets(stretch, 2.0 * h_continuum)
    r = np.linalg.norm(offsets, axis=1)
    h = _support_radius(w, r, num_ngb, 0.5 * h_continuum, 2.0 * h_continuum)
    kernel_sum = (np.sum(w(r / h)) + w(0.0)) / h**3
    # d/dx_i W(|x_i - x_j|, h) = -w'(r / h) / h^4 (x_j - x_i) / r, offsets being x_j - x_i
    grad_i = -(kernel_slope(w, r / h) / h**4 / r)[:, None] * offsets
    moments = np.sum(offsets * grad_i, axis=0) / kernel_sum  # sum_j (x_j - x_i)_a d_a W / sum W
    return LatticeKernelSums(stretch, h / stretch, kernel_sum / number_density,
                             moments[0], moments[1])


def bcc_kernel_density_ratio(num_ngb):
    """rho_kernel / rho of the cubic spline on an unstretched BCC lattice (one number for both
    phases of the Sod tube)."""
    return stretched_bcc_kernel_sums(num_ngb).density_ratio


def main(argv=None):
    """Print the kernel sums for each requested stretch."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--num-ngb", type=float, default=48.0, help="neighbour number (default 48)")
    p.add_argument("--kernel", choices=KERNELS, default="cubic-spline", help="psph KernelType")
    p.add_argument("--stretch", type=float, nargs="+", default=[1.0],
                   help="cell side along x over the side along y and z (< 1: compressed)")
    args = p.parse_args(argv)
    print("stretch  h/a_x   rho_kernel/rho  G_xx     G_yy")
    for s in args.stretch:
        k = stretched_bcc_kernel_sums(args.num_ngb, s, args.kernel)
        print(f"{s:7.3f}  {k.support_over_spacing_x:5.3f}  {k.density_ratio:.5f}         "
              f"{k.gradient_xx:.5f}  {k.gradient_yy:.5f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
