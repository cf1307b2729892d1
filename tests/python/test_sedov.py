"""Sedov-Taylor solution (psph_tools.sedov): xi0, energy and mass integrals, shock jumps."""

import numpy as np
import pytest
from scipy.integrate import quad

from psph_tools.sedov import LAMBDA_MIN, SedovBlast
from psph_tools.units import GADGET_UNITS, MEGAYEAR_S, PROTON_MASS_G

# Arbitrary, non-unit values so that a units slip in profiles() cannot cancel.
E, RHO0, T = 2.7, 0.35, 0.4


def test_xi0_gamma_5_3():
    # Sedov (1959) / Kamm & Timmes (2007): xi0 = 1.15167 for gamma = 5/3 (6 digits -> 1e-4 is loose;
    # the ODE is integrated to rtol 1e-12).
    assert SedovBlast(1.0, 1.0, 5.0 / 3.0).xi0 == pytest.approx(1.15167, abs=1e-4)


def test_xi0_gamma_1_4():
    # Taylor (1950) / Sedov (1959) for air: xi0 = 1.033 (3 decimals printed -> 5e-4).
    assert SedovBlast(1.0, 1.0, 1.4).xi0 == pytest.approx(1.033, abs=5e-4)


def shell_integral(blast, integrand):
    """int_0^R 4 pi r^2 integrand(rho, v, P) dr of the physical profiles at time T."""
    radius = blast.shock_radius(T)

    def f(r):
        rho, v, p = blast.profiles(np.array([r]), T)
        return 4.0 * np.pi * r * r * integrand(rho[0], v[0], p[0])
    return quad(f, 0.0, radius, epsabs=0.0, epsrel=1e-11, limit=200)[0]


@pytest.mark.parametrize("gamma", [5.0 / 3.0, 1.4, 1.2])
def test_profile_energy_integral_equals_E(gamma):
    # Kinetic + thermal energy of the evaluated profiles, integrated independently with quad in
    # physical units. The ODE (rtol 1e-12) and quad (1e-11) allow ~1e-10 (measured 1e-13); the
    # required 1e-3 is asserted as 1e-9.
    blast = SedovBlast(E, RHO0, gamma)
    total = shell_integral(blast, lambda rho, v, p: 0.5 * rho * v * v + p / (gamma - 1.0))
    assert total == pytest.approx(E, rel=1e-9)


@pytest.mark.parametrize("gamma", [5.0 / 3.0, 1.4])
def test_profile_mass_integral_equals_swept_mass(gamma):
    # Mass conservation is not used to build the solution: int 4 pi r^2 rho dr over [0, R] must
    # equal (4 pi / 3) R^3 rho0, the mass swept up. Same accuracy budget as above.
    blast = SedovBlast(E, RHO0, gamma)
    mass = shell_integral(blast, lambda rho, v, p: rho)
    assert mass == pytest.approx(4.0 * np.pi / 3.0 * blast.shock_radius(T) ** 3 * RHO0, rel=1e-9)


@pytest.mark.parametrize("gamma", [5.0 / 3.0, 1.4, 1.2])
def test_strong_shock_jump(gamma):
    # Strong-shock Rankine-Hugoniot: rho2/rho1 = (gamma+1)/(gamma-1), v2 = 2 D/(gamma+1),
    # P2 = 2 rho1 D^2/(gamma+1) for shock speed D. Just inside R the profile differs from the
    # shock values by ~1e-10 * |d/dr| -> 1e-8 relative.
    blast = SedovBlast(E, RHO0, gamma)
    radius, speed = blast.shock_radius(T), blast.shock_speed(T)
    rho, v, p = blast.profiles(np.array([radius * (1.0 - 1e-10), radius * (1.0 + 1e-10)]), T)
    assert rho[0] / rho[1] == pytest.approx((gamma + 1.0) / (gamma - 1.0), rel=1e-8)
    assert v[0] == pytest.approx(2.0 * speed / (gamma + 1.0), rel=1e-8)
    assert p[0] == pytest.approx(2.0 * RHO0 * speed**2 / (gamma + 1.0), rel=1e-8)
    assert (rho[1], v[1], p[1]) == (RHO0, 0.0, 0.0)


@pytest.mark.parametrize("gamma", [5.0 / 3.0, 1.4])
def test_centre_asymptotics(gamma):
    # Near the centre v -> (dR/dt) lambda / gamma (power-law limit of the ODEs): at lambda = 2 LAMBDA_MIN
    # the neglected terms are O(lambda^(3/(gamma-1)))-small and the ODE error is ~1e-8 -> 1e-6.
    blast = SedovBlast(E, RHO0, gamma)
    lam = 2.0 * LAMBDA_MIN
    f, g, h = blast.dimensionless(np.array([lam, 0.5 * LAMBDA_MIN]))
    assert f[0] / lam == pytest.approx(1.0 / gamma, rel=1e-6)
    assert f[1] / (0.5 * LAMBDA_MIN) == pytest.approx(1.0 / gamma, rel=1e-6)
    assert h[1] == pytest.approx(h[0], rel=1e-6)  # pressure flat at the centre


def test_paper_shock_radius_at_20_myr():
    # Hopkins (2012) sec. 4.2: n = 0.5 cm^-3, E = 6.78e53 erg, t = 20 Myr -> r ~ 1.19 kpc
    # (quoted to 3 digits -> 0.01 kpc).
    rho0 = 0.5 * PROTON_MASS_G / GADGET_UNITS.density_cgs
    blast = SedovBlast(6.78e53 / GADGET_UNITS.energy_erg, rho0, 5.0 / 3.0)
    assert blast.shock_radius(20.0 * MEGAYEAR_S / GADGET_UNITS.time_s) == pytest.approx(1.19, abs=0.01)
