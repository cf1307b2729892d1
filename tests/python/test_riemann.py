"""Exact Riemann solver (psph_tools.riemann) against Toro (2009) and the conservation laws."""

import numpy as np
import pytest
from scipy.integrate import quad

from psph_tools.riemann import (SOD_DENSE, SOD_LIGHT, State, solve_riemann, sod_tube_exact,
                                sod_tube_valid_until)

TORO_1 = (State(1.0, 0.0, 1.0), State(0.125, 0.0, 0.1), 1.4)
TORO_3 = (State(1.0, 0.0, 1000.0), State(1.0, 0.0, 0.01), 1.4)  # strong right shock
TORO_4 = (State(5.99924, 19.5975, 460.894), State(5.99242, -6.19633, 46.0950), 1.4)  # two shocks
SOD_53 = (SOD_DENSE, SOD_LIGHT, 5.0 / 3.0)
PROBLEMS = [TORO_1, TORO_3, TORO_4, SOD_53, (SOD_LIGHT, SOD_DENSE, 5.0 / 3.0)]


def test_toro_test1_star_region():
    # Toro (2009) Table 4.3, test 1: values printed to 5 decimals -> half a unit of the last digit.
    sol = solve_riemann(*TORO_1)
    assert sol.p_star == pytest.approx(0.30313, abs=5e-6)
    assert sol.u_star == pytest.approx(0.92745, abs=5e-6)
    rho_l, rho_r = sol.star_densities()
    assert rho_l == pytest.approx(0.42632, abs=5e-6)
    assert rho_r == pytest.approx(0.26557, abs=5e-6)


def test_toro_test3_star_region():
    # Toro (2009) Table 4.3, test 3 (p* = 460.894, u* = 19.5975): 6 significant digits printed.
    sol = solve_riemann(*TORO_3)
    assert sol.p_star == pytest.approx(460.894, rel=2e-6)
    assert sol.u_star == pytest.approx(19.5975, rel=5e-6)


def shock_frame_fluxes(rho, u, p, speed, gamma):
    """Mass, momentum and energy fluxes through a surface moving at speed."""
    w = u - speed
    return np.array([rho * w, rho * w * w + p, w * (0.5 * rho * w * w + gamma / (gamma - 1.0) * p)])


def shocks(sol):
    """Speeds of the shocks of a solution (left wave and/or right wave with head == tail)."""
    speeds = sol.wave_speeds()
    return [s for s, pair in ((speeds[0], speeds[:2]), (speeds[-1], speeds[-2:])) if pair[0] == pair[1]]


@pytest.mark.parametrize("problem", PROBLEMS)
def test_rankine_hugoniot_across_sampled_shock(problem):
    # States either side of a shock are constant, so sampling at S (1 -+ 1e-9) gives the exact
    # pre/post states; p* is converged to 1e-14, so the jump conditions hold to ~1e-13. Bound 1e-8.
    sol = solve_riemann(*problem)
    assert shocks(sol), "each of these problems has at least one shock"
    for speed in shocks(sol):
        s = speed + np.array([-1e-9, 1e-9]) * max(abs(speed), 1.0)
        rho, u, p = sol.sample(s)
        a = shock_frame_fluxes(rho[0], u[0], p[0], speed, sol.gamma)
        b = shock_frame_fluxes(rho[1], u[1], p[1], speed, sol.gamma)
        scale = np.array([rho.max() * abs(u - speed).max(), p.max() + rho.max() * ((u - speed) ** 2).max(),
                          abs(a[2]) + abs(b[2])])
        np.testing.assert_array_less(np.abs(a - b) / scale, 1e-8)
        assert abs(rho[1] - rho[0]) > 1e-3 * rho.max(), "sampled across a real jump"


@pytest.mark.parametrize("problem", PROBLEMS)
def test_contact_has_continuous_pressure_and_velocity(problem):
    # Toro ch. 4: p and u are continuous across the contact; only rho jumps. Roundoff bound.
    sol = solve_riemann(*problem)
    rho, u, p = sol.sample(sol.u_star + np.array([-1e-9, 1e-9]) * max(abs(sol.u_star), 1.0))
    assert p[0] == pytest.approx(p[1], rel=1e-13)
    assert u[0] == pytest.approx(u[1], rel=1e-13)


def test_rarefaction_is_isentropic_with_constant_riemann_invariant():
    # Inside a left fan p / rho^gamma and u + 2c/(gamma-1) equal their left-state values
    # (Toro ch. 4, rarefaction waves); evaluated with pow/sqrt roundoff only -> 1e-12.
    left, right, gamma = TORO_1
    sol = solve_riemann(left, right, gamma)
    head, tail = sol.wave_speeds()[:2]
    rho, u, p = sol.sample(np.linspace(head, tail, 101))
    np.testing.assert_allclose(p / rho**gamma, left.p / left.rho**gamma, rtol=1e-12)
    invariant = u + 2.0 / (gamma - 1.0) * np.sqrt(gamma * p / rho)
    np.testing.assert_allclose(invariant, 2.0 / (gamma - 1.0) * left.sound_speed(gamma), rtol=1e-12)


def conserved(sol, x, t):
    """Mass, momentum and total energy densities of the sampled solution."""
    rho, u, p = sol.sample(x / t)
    return np.array([rho, rho * u, 0.5 * rho * u * u + p / (sol.gamma - 1.0)])


def conserved_state(state, gamma):
    """Mass, momentum and total energy densities of a constant state."""
    return np.array([state.rho, state.rho * state.u, 0.5 * state.rho * state.u**2 + state.p / (gamma - 1.0)])


def flux(state, gamma):
    """Euler flux of a constant state."""
    e = 0.5 * state.rho * state.u**2 + state.p / (gamma - 1.0)
    return np.array([state.rho * state.u, state.rho * state.u**2 + state.p, state.u * (e + state.p)])


def window_integral(sol, t, a, b, k):
    """int_a^b U_k(x, t) dx with quad breakpoints at every wave edge."""
    edges = [s * t for s in sol.wave_speeds() if a < s * t < b]
    return quad(lambda x: conserved(sol, np.array([x]), t)[k][0], a, b, points=edges or None,
                epsabs=0.0, epsrel=1e-12, limit=200)[0]


@pytest.mark.parametrize("problem", PROBLEMS)
def test_conservation_in_closed_window(problem):
    # int_a^b U(t) dx = int_a^b U(0) dx + t (F(U_L) - F(U_R)) while every wave is inside [a, b]:
    # the integrals change only by the boundary fluxes. quad with breakpoints at the jumps is
    # accurate to ~1e-12 relative; bound 1e-9 relative to the largest term.
    left, right, gamma = problem
    sol = solve_riemann(left, right, gamma)
    t = 0.1 / max(abs(s) for s in sol.wave_speeds())  # fastest wave travels 0.1
    a, b = -0.2, 0.3
    initial = -a * conserved_state(left, gamma) + b * conserved_state(right, gamma)
    expected = initial + t * (flux(left, gamma) - flux(right, gamma))
    for k in range(3):
        got = window_integral(sol, t, a, b, k)
        assert got == pytest.approx(expected[k], rel=1e-9, abs=1e-9 * np.abs(expected).max())


def test_mirror_symmetry():
    # Swapping the states and reversing x and u gives the same flow (Euler is reflection
    # invariant); both evaluations use the same formulas -> roundoff.
    left, right, gamma = TORO_1
    s = np.linspace(-3.0, 3.0, 601)
    rho, u, p = solve_riemann(left, right, gamma).sample(s)
    rho_m, u_m, p_m = solve_riemann(right.mirrored(), left.mirrored(), gamma).sample(-s)
    np.testing.assert_allclose(rho_m, rho, rtol=1e-12)
    np.testing.assert_allclose(-u_m, u, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(p_m, p, rtol=1e-12)


def test_vacuum_generation_is_rejected():
    # Toro eq. 4.40: (2/(gamma-1)) (c_L + c_R) <= u_R - u_L generates vacuum.
    with pytest.raises(ValueError, match="vacuum"):
        solve_riemann(State(1.0, -10.0, 0.4), State(1.0, 10.0, 0.4), 1.4)


def test_sod_tube_matches_single_riemann_problem_in_window():
    # Inside 0.5 <= x < 1.5 the tube is the dense|light problem at x = 1: identical formulas.
    t = 0.2
    x = np.linspace(0.5, 1.5, 1001, endpoint=False)
    tube = sod_tube_exact(x, t)
    single = solve_riemann(*SOD_53).sample((x - 1.0) / t)
    for a, b in zip(tube, single):
        np.testing.assert_array_equal(a, b)


def test_sod_tube_reflection_symmetry():
    # Dense [0,1), light [1,2) is symmetric under x -> 1 - x (mod 2), v -> -v: this checks the
    # mirrored second interface against the first. Different sampling paths -> roundoff 1e-12.
    t = 0.25
    x = np.linspace(0.0, 2.0, 2000, endpoint=False) + 1.0 / 4000
    rho, v, p = sod_tube_exact(x, t)
    rho_r, v_r, p_r = sod_tube_exact(np.mod(1.0 - x, 2.0), t)
    np.testing.assert_allclose(rho_r, rho, rtol=1e-12)
    np.testing.assert_allclose(-v_r, v, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(p_r, p, rtol=1e-12)


def piecewise_gauss(fun, points, order=48):
    """int fun over [points[0], points[-1]]: Gauss-Legendre on each piece between breakpoints.

    Exact for constant pieces; rarefaction fans are smooth (powers of x), so order 48 reaches
    roundoff. fun maps an array of x to an array (k, len(x)).
    """
    nodes, weights = np.polynomial.legendre.leggauss(order)
    a, b = np.asarray(points[:-1])[:, None], np.asarray(points[1:])[:, None]
    x = 0.5 * (a + b) + 0.5 * (b - a) * nodes
    values = fun(x.ravel()).reshape(-1, *x.shape)
    return np.sum(values * (0.5 * (b - a) * weights), axis=(1, 2))


def test_sod_tube_conserves_total_mass_and_energy():
    # Periodic tube: total mass 1 * 1 + 0.125 * 1 and total energy (1 + 0.1)/(gamma - 1) are
    # constant, momentum stays 0 by symmetry. Piecewise Gauss between the wave edges -> roundoff;
    # bound 1e-12.
    gamma, t = 5.0 / 3.0, 0.2
    speeds = solve_riemann(*SOD_53).wave_speeds()
    edges = {1.0 + s * t for s in speeds} | {(-s * t) % 2.0 for s in speeds}  # x = 1 and mirrored x = 0 fans
    points = sorted(edges | {0.0, 0.5, 1.5, 2.0})

    def densities(x):
        rho, v, p = sod_tube_exact(x, t, gamma)
        return np.array([rho, rho * v, 0.5 * rho * v * v + p / (gamma - 1.0)])

    mass, momentum, energy = piecewise_gauss(densities, points)
    assert mass == pytest.approx(1.125, rel=1e-12)
    assert momentum == pytest.approx(0.0, abs=1e-12)
    assert energy == pytest.approx(1.1 / (gamma - 1.0), rel=1e-12)


def test_sod_tube_refuses_times_after_interaction():
    # gamma = 5/3: the shock (S ~ 1.844) reaches x = 1.5 at t ~ 0.271, before the rarefaction
    # head (c = 1.291) reaches 0.5; it meets the mirrored shock there.
    t_max = sod_tube_valid_until()
    shock = solve_riemann(*SOD_53).wave_speeds()[-1]
    assert t_max == pytest.approx(0.5 / shock, rel=1e-15)
    assert 0.26 < t_max < 0.28
    with pytest.raises(ValueError):
        sod_tube_exact(np.array([1.0]), 1.01 * t_max)
