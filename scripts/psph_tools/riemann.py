"""Exact Riemann solver for the 1D Euler equations of an ideal gas (Toro 2009, chapter 4).

Notation follows Toro: states W = (rho, u, p), pressure functions f_K(p) (eq. 4.6-4.7), star
region p*, u* (eq. 4.9), sampling (section 4.5). The right side is sampled as the mirror image
of the left side (x -> -x, u -> -u), which leaves the Euler equations unchanged.

sod_tube_exact() evaluates the solution of the periodic two-interface Sod tube of ics/make_sod.py
(dense gas on [0, 1), light gas on [1, 2), interfaces at x = 1 and x = 0 = 2).
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class State:
    """A constant primitive state: density, velocity, pressure."""

    rho: float
    u: float
    p: float

    def sound_speed(self, gamma):
        """Ideal-gas sound speed c = sqrt(gamma p / rho) (Toro ch. 3)."""
        return np.sqrt(gamma * self.p / self.rho)

    def mirrored(self):
        """The same state seen with x -> -x."""
        return State(self.rho, -self.u, self.p)


def pressure_function(p, side, gamma):
    """f_K(p) and its derivative f_K'(p) (Toro eq. 4.6-4.7, 4.37)."""
    c = side.sound_speed(gamma)
    if p > side.p:  # shock
        a, b = 2.0 / ((gamma + 1.0) * side.rho), (gamma - 1.0) / (gamma + 1.0) * side.p
        root = np.sqrt(a / (p + b))
        return (p - side.p) * root, root * (1.0 - 0.5 * (p - side.p) / (p + b))
    ratio = p / side.p  # rarefaction
    f = 2.0 * c / (gamma - 1.0) * (ratio ** ((gamma - 1.0) / (2.0 * gamma)) - 1.0)
    return f, ratio ** (-(gamma + 1.0) / (2.0 * gamma)) / (side.rho * c)


def two_rarefaction_guess(left, right, gamma):
    """Initial p* of the two-rarefaction approximation (Toro eq. 4.46)."""
    z = (gamma - 1.0) / (2.0 * gamma)
    cl, cr = left.sound_speed(gamma), right.sound_speed(gamma)
    num = cl + cr - 0.5 * (gamma - 1.0) * (right.u - left.u)
    return (num / (cl / left.p**z + cr / right.p**z)) ** (1.0 / z)


def star_state(left, right, gamma, rtol=1e-14, max_iter=100):
    """p* and u* by Newton iteration on f_L(p) + f_R(p) + u_R - u_L = 0 (Toro eq. 4.5, 4.44, 4.9)."""
    cl, cr = left.sound_speed(gamma), right.sound_speed(gamma)
    if 2.0 / (gamma - 1.0) * (cl + cr) <= right.u - left.u:
        raise ValueError("the initial states generate vacuum (Toro eq. 4.40)")
    p = max(two_rarefaction_guess(left, right, gamma), 1e-300)
    for _ in range(max_iter):
        (fl, dfl), (fr, dfr) = pressure_function(p, left, gamma), pressure_function(p, right, gamma)
        p_new = max(p - (fl + fr + right.u - left.u) / (dfl + dfr), 1e-3 * p)
        converged = abs(p_new - p) <= rtol * 0.5 * (p_new + p)
        p = p_new
        if converged:
            (fl, _), (fr, _) = pressure_function(p, left, gamma), pressure_function(p, right, gamma)
            return p, 0.5 * (left.u + right.u) + 0.5 * (fr - fl)
    raise RuntimeError("Newton iteration for p* did not converge")


def _left_shock(side, p_star, gamma):
    """Shock speed S_L and post-shock density rho*_L (Toro eq. 4.50, 4.52)."""
    ratio, g6 = p_star / side.p, (gamma - 1.0) / (gamma + 1.0)
    speed = side.u - side.sound_speed(gamma) * np.sqrt(
        (gamma + 1.0) / (2.0 * gamma) * ratio + (gamma - 1.0) / (2.0 * gamma))
    return speed, side.rho * (ratio + g6) / (g6 * ratio + 1.0)


def _left_fan(s, side, gamma):
    """State inside a left rarefaction fan at x/t = s (Toro eq. 4.56)."""
    c = side.sound_speed(gamma)
    base = 2.0 / (gamma + 1.0) + (gamma - 1.0) / ((gamma + 1.0) * c) * (side.u - s)
    u = 2.0 / (gamma + 1.0) * (c + 0.5 * (gamma - 1.0) * side.u + s)
    return side.rho * base ** (2.0 / (gamma - 1.0)), u, side.p * base ** (2.0 * gamma / (gamma - 1.0))


def left_wave(side, p_star, u_star, gamma):
    """Left wave: (head speed, tail speed, rho*_L); head == tail for a shock (Toro 4.4.1)."""
    if p_star > side.p:
        speed, rho_star = _left_shock(side, p_star, gamma)
        return speed, speed, rho_star
    rho_star = side.rho * (p_star / side.p) ** (1.0 / gamma)  # Toro eq. 4.53
    c_star = side.sound_speed(gamma) * (p_star / side.p) ** ((gamma - 1.0) / (2.0 * gamma))
    return side.u - side.sound_speed(gamma), u_star - c_star, rho_star


def sample_left(s, side, p_star, u_star, gamma):
    """rho, u, p at x/t = s <= u* on the left of the contact (Toro section 4.5)."""
    head, tail, rho_star = left_wave(side, p_star, u_star, gamma)
    fan = _left_fan(np.clip(s, head, tail), side, gamma)
    before, after = s <= head, s >= tail
    return tuple(np.where(before, w, np.where(after, star, f))
                 for w, star, f in zip((side.rho, side.u, side.p), (rho_star, u_star, p_star), fan))


@dataclass(frozen=True)
class RiemannSolution:
    """The self-similar solution of one Riemann problem with the discontinuity at x = 0, t = 0."""

    left: State
    right: State
    gamma: float
    p_star: float
    u_star: float

    def sample(self, s):
        """Density, velocity and pressure at similarity coordinates s = x / t (arrays)."""
        s = np.asarray(s, dtype=float)
        lhs = sample_left(s, self.left, self.p_star, self.u_star, self.gamma)
        rhs = sample_left(-s, self.right.mirrored(), self.p_star, -self.u_star, self.gamma)
        on_left = s <= self.u_star
        return (np.where(on_left, lhs[0], rhs[0]), np.where(on_left, lhs[1], -rhs[1]),
                np.where(on_left, lhs[2], rhs[2]))

    def wave_speeds(self):
        """Sorted speeds of every wave edge: left head/tail, contact, right tail/head."""
        lh, lt, _ = left_wave(self.left, self.p_star, self.u_star, self.gamma)
        rh, rt, _ = left_wave(self.right.mirrored(), self.p_star, -self.u_star, self.gamma)
        return (lh, lt, self.u_star, -rt, -rh)

    def star_densities(self):
        """rho*_L and rho*_R on either side of the contact."""
        rho_l = left_wave(self.left, self.p_star, self.u_star, self.gamma)[2]
        rho_r = left_wave(self.right.mirrored(), self.p_star, -self.u_star, self.gamma)[2]
        return rho_l, rho_r


def solve_riemann(left, right, gamma):
    """Solve the Riemann problem between two States for an ideal gas with adiabatic index gamma."""
    p_star, u_star = star_state(left, right, gamma)
    return RiemannSolution(left, right, gamma, p_star, u_star)


SOD_DENSE = State(1.0, 0.0, 1.0)
SOD_LIGHT = State(0.125, 0.0, 0.1)


def sod_tube_valid_until(gamma=5.0 / 3.0, dense=SOD_DENSE, light=SOD_LIGHT, half_gap=0.5):
    """Time at which waves of neighbouring interfaces (a distance 2 half_gap apart) first meet.

    The two fans are mirror images, so they meet when the fastest wave edge has moved half_gap.
    """
    return half_gap / np.max(np.abs(solve_riemann(dense, light, gamma).wave_speeds()))


def _similarity(dx, t):
    """s = dx / t; at t = 0 the initial discontinuity (s = -inf left of it, +inf right)."""
    return dx / t if t > 0.0 else np.where(dx < 0.0, -np.inf, np.inf)


def sod_tube_exact(x, t, gamma=5.0 / 3.0, dense=SOD_DENSE, light=SOD_LIGHT):
    """rho, v_x, P at positions x in [0, 2) and time t for the periodic Sod tube.

    Dense gas on [0, 1), light gas on [1, 2). Points with 0.5 <= x < 1.5 follow the fan of the
    x = 1 interface (dense | light); the others follow the mirrored fan of x = 0 = 2
    (light | dense). Raises ValueError after the two fans interact (sod_tube_valid_until).
    """
    if t > sod_tube_valid_until(gamma, dense, light):
        raise ValueError(f"t = {t} is after the waves of the two interfaces meet")
    x = np.asarray(x, dtype=float)
    main = solve_riemann(dense, light, gamma).sample(_similarity(x - 1.0, t))
    second = solve_riemann(light, dense, gamma).sample(_similarity(np.mod(x + 0.5, 2.0) - 0.5, t))
    in_main = (x >= 0.5) & (x < 1.5)
    return tuple(np.where(in_main, a, b) for a, b in zip(main, second))
