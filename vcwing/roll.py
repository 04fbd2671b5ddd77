"""Variable camber against ailerons: roll authority, coupling and roll performance (Sec. 5.2).

Two halves:

* **Roll dynamics** (beyond the dissertation, which stops at the rolling-moment
  coefficient): the one-degree-of-freedom roll model

      Ixx dp/dt = q S b (Cl_p p b/(2V) + Cl_c),      dphi/dt = p,

  body axes (x forward, y right, z down; p > 0 rolls the right wing down), ``Cl_c`` the
  rolling-moment coefficient of the control (aileron or camber) held constant from t = 0.
  Its solution is ``p(t) = p_ss (1 - exp(-t/tau))`` with the steady roll rate
  ``p_ss b/(2V) = -Cl_c / Cl_p`` and roll time constant ``tau = -2 V Ixx/(q S b^2 Cl_p)``;
  :class:`RollModel` gives both, the bank angle, the time to a bank angle (closed form via
  the Lambert W function) and a numerical integration that checks it.

* **Aerodynamic sweeps** against :mod:`vcwing.vlm`: strip loads (Figure 5.5), Cl, Cn, CY,
  CL, CD, Cm against maximum camber (Figures 5.6-5.8, G.1-G.3) for the aileron and any
  spanwise camber law of :mod:`vcwing.camber_design`, and the smoothness measures.

Sign convention of the dissertation (Sec. 3.2.3): positive ``delta_c`` (and positive
``delta_a``) give a negative rolling moment (right wing lift up, roll to the left).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.special import lambertw

__all__ = [
    "RollModel", "assumed_ixx", "steady_roll_parameter",
]


def _positive(name, value, unit):
    v = float(value)
    if not (np.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be a positive finite number [{unit}], got {value!r}")
    return v


def assumed_ixx(mass, span, radius_of_gyration=0.25):
    """Roll moment of inertia ``Ixx = mass (R_x span/2)^2`` [kg m^2] from a
    non-dimensional radius of gyration ``R_x`` (about the body x axis through the CG).

    **Assumed**: the dissertation gives no inertias.  ``R_x = 0.25`` is a value typical of
    twin-jet business aircraft with fuel in the wings; treat the roll time constant, which
    is proportional to ``Ixx``, as uncertain by the band of ``R_x`` (0.20-0.32) the book
    shows.  The steady roll rate does not depend on ``Ixx``.
    """
    m = _positive("mass", mass, "kg")
    b = _positive("span", span, "m")
    r = _positive("radius_of_gyration", radius_of_gyration, "-")
    if r >= 0.5:
        raise ValueError(f"radius_of_gyration is a fraction of the semi-span, expected in "
                         f"(0, 0.5), got {radius_of_gyration!r}")
    return m * (r * b / 2.0) ** 2


def steady_roll_parameter(Cl_control, Cl_p):
    """Steady roll-rate parameter ``p b/(2V) = -Cl_control / Cl_p`` (1-DOF roll).

    ``Cl_control`` is the rolling-moment coefficient of the control (``Cl_delta delta``),
    ``Cl_p`` the roll damping derivative per unit ``p b/(2V)`` (negative for a stable
    aircraft).  Vectorized over ``Cl_control``.
    """
    Clp = float(Cl_p)
    if not (np.isfinite(Clp) and Clp < 0):
        raise ValueError(f"Cl_p must be negative (roll damping), got {Cl_p!r}")
    return -np.asarray(Cl_control, dtype=float) / Clp


@dataclass(frozen=True)
class RollModel:
    """One-degree-of-freedom roll model (body axes, x forward, z down).

    Parameters: ``Ixx`` [kg m^2], dynamic pressure ``q`` [Pa], reference area ``S`` [m^2],
    span ``b`` [m], airspeed ``V`` [m/s], roll damping ``Cl_p`` [-] per unit ``p b/(2V)``.
    Methods take the control's rolling-moment coefficient ``Cl_c`` (held from t = 0,
    bank angle and rate zero at t = 0); rates in rad/s, angles in rad.
    """

    Ixx: float
    q: float
    S: float
    b: float
    V: float
    Cl_p: float

    def __post_init__(self):
        _positive("Ixx", self.Ixx, "kg m^2")
        _positive("q", self.q, "Pa")
        _positive("S", self.S, "m^2")
        _positive("b", self.b, "m")
        _positive("V", self.V, "m/s")
        if not (np.isfinite(self.Cl_p) and self.Cl_p < 0):
            raise ValueError(f"Cl_p must be negative (roll damping), got {self.Cl_p!r}")

    @property
    def L_p(self) -> float:
        """Dimensional roll damping ``L_p = q S b^2 Cl_p / (2 V Ixx)`` [1/s] (negative)."""
        return self.q * self.S * self.b ** 2 * self.Cl_p / (2.0 * self.V * self.Ixx)

    @property
    def tau(self) -> float:
        """Roll time constant ``-1/L_p`` [s]."""
        return -1.0 / self.L_p

    def steady_rate(self, Cl_c):
        """Steady roll rate ``p_ss = -(2V/b) Cl_c / Cl_p`` [rad/s]."""
        return steady_roll_parameter(Cl_c, self.Cl_p) * 2.0 * self.V / self.b

    def roll_rate(self, t, Cl_c):
        """``p(t) = p_ss (1 - exp(-t/tau))`` [rad/s]."""
        t = np.asarray(t, dtype=float)
        return self.steady_rate(Cl_c) * -np.expm1(-t / self.tau)

    def bank_angle(self, t, Cl_c):
        """``phi(t) = p_ss (t - tau (1 - exp(-t/tau)))`` [rad] (analytic solution)."""
        t = np.asarray(t, dtype=float)
        return self.steady_rate(Cl_c) * (t + self.tau * np.expm1(-t / self.tau))

    def time_to_bank(self, phi, Cl_c):
        """Time [s] to reach bank angle ``|phi|`` [rad] from wings level.

        Closed form: with ``a = |phi| / (|p_ss| tau)``, ``t = tau (a + 1 + W0(-e^-(a+1)))``
        (principal branch of the Lambert W function).  ``inf`` if ``Cl_c = 0``.
        """
        phi = np.abs(np.asarray(phi, dtype=float))
        p = np.abs(np.asarray(self.steady_rate(Cl_c), dtype=float))
        with np.errstate(divide="ignore", invalid="ignore"):
            a = phi / (p * self.tau)
            w = np.real(lambertw(-np.exp(-(a + 1.0)), 0))
            t = self.tau * (a + 1.0 + w)
        t = np.where(p > 0, t, np.inf)
        return np.where(phi > 0, t, 0.0)[()]

    def simulate(self, t_end, Cl_c, *, actuator_tau=0.0, n=401):
        """Integrate the roll model numerically (``solve_ivp``, RK45, rtol 1e-10).

        ``actuator_tau`` [s] optionally makes the control a first-order lag
        ``dCl/dt = (Cl_c - Cl)/actuator_tau`` (0: a step, the analytic case).
        Returns ``(t, phi, p)`` arrays [s, rad, rad/s].
        """
        t_end = _positive("t_end", t_end, "s")
        if actuator_tau < 0:
            raise ValueError(f"actuator_tau must be >= 0 s, got {actuator_tau!r}")
        k = self.q * self.S * self.b / self.Ixx
        Lp = self.L_p
        Clc = float(Cl_c)

        def rhs(_t, x):
            phi, p, cl = x
            dcl = 0.0 if actuator_tau == 0 else (Clc - cl) / actuator_tau
            return [p, Lp * p + k * cl, dcl]

        x0 = [0.0, 0.0, Clc if actuator_tau == 0 else 0.0]
        t = np.linspace(0.0, t_end, int(n))
        sol = solve_ivp(rhs, (0.0, t_end), x0, t_eval=t, rtol=1e-10, atol=1e-12)
        if not sol.success:  # pragma: no cover - smooth linear ODE
            raise RuntimeError(f"roll integration failed: {sol.message}")
        return sol.t, sol.y[0], sol.y[1]
