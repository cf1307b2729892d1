"""The kernel sums of stretched BCC lattices (psph_tools.lattice_kernel_sums), checked against the
kernel's analytic slope, the lattice's symmetry, the continuum limit and psph's density."""
import h5py
import numpy as np
import pytest
from ics.gadget_hdf5 import write_ic
from ics.lattice import bcc_lattice
from psph_tools.kernels import kernel_function
from psph_tools.lattice_kernel_sums import kernel_slope, stretched_bcc_kernel_sums

STRETCHES = (0.5, 1.0, 2.0)


def test_slope_is_the_analytic_derivative_of_the_cubic_spline():
    # Central differences with eps = 1e-6 err by eps^2 |w'''| / 6 <= 1e-12 / 6 * 36 * 8 / pi
    # ~ 2e-11 (w''' is piecewise constant) plus rounding 1e-16 |w| / eps ~ 3e-10: 1e-8 is safe.
    q = np.linspace(0.01, 0.99, 99)
    exact = 8.0 / np.pi * np.where(q < 0.5, -12.0 * q + 18.0 * q**2, -6.0 * (1.0 - q) ** 2)
    np.testing.assert_allclose(kernel_slope(kernel_function("cubic-spline"), q), exact,
                               rtol=0.0, atol=1e-8)


@pytest.mark.parametrize("num_ngb", [32, 48, 64])
def test_unstretched_bcc_gradient_sum_is_isotropic(num_ngb):
    # A cubic lattice has the symmetry of the cube: the second moment is a multiple of the identity.
    k = stretched_bcc_kernel_sums(num_ngb)
    assert k.gradient_xx == pytest.approx(k.gradient_yy, rel=1e-12)


def test_sums_tend_to_the_continuum_with_the_neighbour_number():
    # Poisson summation: a lattice sum differs from the integral by the kernel's Fourier transform
    # at the reciprocal lattice vectors, which falls as (k h)^-4 for the cubic spline (its third
    # derivative jumps), i.e. as N_ngb^(-4/3): 48 -> 800 neighbours divides the error by ~42.
    # The transform oscillates, so a given lattice can sit near a node; a factor 10 is asked.
    def worst_error(num_ngb):
        sums = [stretched_bcc_kernel_sums(num_ngb, s) for s in STRETCHES]
        return max(max(abs(k.density_ratio - 1), abs(k.gradient_xx - 1), abs(k.gradient_yy - 1))
                   for k in sums)
    assert worst_error(800) < worst_error(48) / 10


@pytest.mark.parametrize("stretch", STRETCHES)
def test_psph_density_on_a_stretched_lattice_is_the_brute_force_sum(tmp_path, run_psph, stretch):
    # psph solves h to MaxNumNgbDeviation 1e-6 of the neighbour number, and rho = m N(h) /
    # (4 pi h^3 / 3) moves by less than that relative to the exact h's (d ln N / d ln h ~ 3):
    # 1e-5 allows ten times the solver tolerance.
    cells = np.array([round(8 / stretch), 8, 8])
    box = cells * np.array([stretch, 1.0, 1.0])
    pos = bcc_lattice(cells, np.zeros(3), box)
    n = len(pos)
    mass = 1.0 / n
    write_ic(tmp_path / "ic.hdf5", pos, np.zeros((n, 3)), np.full(n, mass), np.ones(n), box)
    out = run_psph(tmp_path, tmp_path / "ic.hdf5", TimeMax=0, KernelType="cubic-spline",
                   DesNumNgb=48, UnitLength_in_cm=1, UnitMass_in_g=1, UnitVelocity_in_cm_per_s=1)
    with h5py.File(out / "snapshot_000.hdf5") as f:
        density = f["PartType0/Density"][...]
    expected = stretched_bcc_kernel_sums(48, stretch).density_ratio * mass * n / np.prod(box)
    np.testing.assert_allclose(density, expected, rtol=1e-5)
