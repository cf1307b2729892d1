"""Sedov-Taylor similarity solution for a point blast in a uniform, cold medium (spherical).

References: Sedov (1959), Similarity and Dimensional Methods in Mechanics, ch. IV; Landau &
Lifshitz, Fluid Mechanics, sec. 106 (strong explosion); Kamm & Timmes (2007), LA-UR-07-2849.

The shock radius is R(t) = xi0 (E t^2 / rho0)^(1/5) (dimensional analysis, Sedov ch. IV).
Behind the shock, with lambda = r / R and dR/dt = (2/5) R / t, the flow is self-similar:
    v = (dR/dt) f(lambda),  rho = rho0 g(lambda),  P = rho0 (dR/dt)^2 h(lambda).
Substituting into the spherical Euler equations (continuity, momentum, adiabatic flow) gives
three ODEs in lambda (similarity_rhs), integrated with scipy from the strong-shock
(Rankine-Hugoniot) values at lambda = 1 (Landau & Lifshitz sec. 106)
    f(1) = 2 / (gamma + 1),  g(1) = (gamma + 1) / (gamma - 1),  h(1) = 2 / (gamma + 1)
down to lambda = LAMBDA_MIN. Closer to the centre the leading-order power laws of the ODEs,
f ~ lambda / gamma, g ~ lambda^(3/(gamma-1)), h ~ const, are continued from LAMBDA_MIN.
Energy conservation, E = 4 pi R^3 rho0 (dR/dt)^2 I with
I = int_0^1 lambda^2 (g f^2 / 2 + h / (gamma - 1)) dlambda, fixes xi0 = (16 pi I / 25)^(-1/5)
(Sedov ch. IV; xi0 = 1.15167 for gamma = 5/3).
"""

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

ALPHA = 0.4  # R ~ t^alpha for a point blast in a uniform medium (Sedov 1959, ch. IV)
# Inner end of the integration. Inwards integration of f/lambda -> 1/gamma is unstable (an error
# mode grows like a power of 1/lambda: 1e-8 relative at lambda = 0.01, 30% at 4e-5 for
# gamma = 5/3), so inside LAMBDA_MIN the centre asymptotics are used instead.
LAMBDA_MIN = 1e-2


def similarity_rhs(lam, y, gamma):
    """d(f, ln g, ln h, I)/dlambda of the similarity ODEs (derivation in the module docstring).

    With D = f - lambda, c^2 = gamma h / g, k1 = (1 - alpha)/alpha and k2 = 2 k1, eliminating
    g' and h' from the three conservation laws gives
      f' = [k1 f D - (h/g)(k2 - 2 gamma f / lambda)] / (D^2 - c^2)     (momentum)
      (ln g)' = -(f' + 2 f / lambda) / D                                (continuity)
      (ln h)' = k2 / D + gamma (ln g)'                                  (adiabatic flow)
    and I' = -lambda^2 (g f^2 / 2 + h / (gamma - 1)) accumulates the energy integral inwards.
    Logarithms keep g ~ lambda^(3/(gamma-1)) accurate down to the centre.
    """
    f, g, h = y[0], np.exp(y[1]), np.exp(y[2])
    d, k1 = f - lam, (1.0 - ALPHA) / ALPHA
    df = (k1 * f * d - (h / g) * (2.0 * k1 - 2.0 * gamma * f / lam)) / (d * d - gamma * h / g)
    dlng = -(df + 2.0 * f / lam) / d
    return [df, dlng, 2.0 * k1 / d + gamma * dlng, -lam * lam * (0.5 * g * f * f + h / (gamma - 1.0))]


def shock_values(gamma):
    """f, g, h just behind a strong shock (Rankine-Hugoniot with p0 = 0; Landau & Lifshitz sec. 106)."""
    return 2.0 / (gamma + 1.0), (gamma + 1.0) / (gamma - 1.0), 2.0 / (gamma + 1.0)


@dataclass(frozen=True)
class SedovBlast:
    """A blast of energy E in gas of density rho0 at rest (any consistent units)."""

    energy: float
    rho0: float
    gamma: float = 5.0 / 3.0

    def __post_init__(self):
        f1, g1, h1 = shock_values(self.gamma)
        sol = solve_ivp(similarity_rhs, (1.0, LAMBDA_MIN), [f1, np.log(g1), np.log(h1), 0.0],
                        method="DOP853", rtol=1e-12, atol=1e-14, dense_output=True,
                        args=(self.gamma,))
        if not sol.success:
            raise RuntimeError(f"Sedov similarity ODE failed: {sol.message}")
        inner = LAMBDA_MIN**3 / 3.0 * np.exp(sol.y[2, -1]) / (self.gamma - 1.0)  # h ~ const inside
        energy_integral = sol.y[3, -1] + inner
        object.__setattr__(self, "_profile", sol.sol)
        object.__setattr__(self, "xi0", (4.0 * np.pi * ALPHA**2 * energy_integral) ** -0.2)

    def shock_radius(self, t):
        """R(t) = xi0 (E t^2 / rho0)^(1/5) (Sedov 1959, ch. IV)."""
        return self.xi0 * (self.energy * t * t / self.rho0) ** 0.2

    def shock_speed(self, t):
        """dR/dt = (2/5) R / t."""
        return ALPHA * self.shock_radius(t) / t

    def dimensionless(self, lam):
        """f, g, h at lambda = r / R in [0, 1] (centre asymptotics inside LAMBDA_MIN)."""
        lam = np.clip(np.asarray(lam, dtype=float), 0.0, 1.0)
        f, ln_g, ln_h, _ = self._profile(np.maximum(lam, LAMBDA_MIN))
        scale = np.minimum(lam / LAMBDA_MIN, 1.0)  # 1 outside LAMBDA_MIN
        return f * scale, np.exp(ln_g) * scale ** (3.0 / (self.gamma - 1.0)), np.exp(ln_h)

    def profiles(self, r, t, p_ambient=0.0):
        """rho, v_r, P at radii r and time t > 0; the undisturbed gas (rho0, 0, p_ambient) outside R."""
        r = np.asarray(r, dtype=float)
        radius, speed = self.shock_radius(t), self.shock_speed(t)
        f, g, h = self.dimensionless(r / radius)
        inside = r < radius
        return (np.where(inside, self.rho0 * g, self.rho0), np.where(inside, speed * f, 0.0),
                np.where(inside, self.rho0 * speed**2 * h, p_ambient))
