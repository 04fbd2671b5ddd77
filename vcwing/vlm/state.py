"""Flight state of the vortex-lattice model (Table 4.1 layout)."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np


@dataclass(frozen=True)
class FlightState:
    """Aerodynamic state: ``alpha``, ``beta`` [rad]; true airspeed ``V`` [m/s]; altitude
    ``h`` [m] (ISA density, ``vcwing.atmosphere.isa``); body rates ``p``, ``q``, ``r``
    [rad/s] about the body axes of Sec. 3.1 (x forward, y right, z down); control inputs
    ``delta_e``, ``delta_a``, ``delta_r`` [rad] and the camber actuation ``delta_c`` [-]
    with the sign conventions of Sec. 3.1 (elevator and right aileron trailing edge down,
    rudder trailing edge left, right-wing camber up are positive).

    ``rho`` overrides the ISA density when given (kg/m^3); ``mach`` is computed from ISA.
    """

    alpha: float
    V: float
    h: float = 0.0
    beta: float = 0.0
    p: float = 0.0
    q: float = 0.0
    r: float = 0.0
    delta_e: float = 0.0
    delta_a: float = 0.0
    delta_r: float = 0.0
    delta_c: float = 0.0
    rho: float | None = None

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if v is None:
                continue
            if isinstance(v, bool) or not np.isscalar(v) or not np.isfinite(float(v)):
                raise ValueError(f"FlightState.{f.name} must be a finite number, got {v!r}")
        if not self.V > 0:
            raise ValueError(f"FlightState.V must be > 0 m/s, got {self.V!r}")
        if not -2000.0 <= self.h <= 20000.0:
            raise ValueError(f"FlightState.h must be in [-2000, 20000] m, got {self.h!r}")
        half = math.pi / 2
        if not -half < self.alpha < half:
            raise ValueError(f"FlightState.alpha must be in (-pi/2, pi/2) rad, got "
                             f"{self.alpha!r}")
        if not -half < self.beta < half:
            raise ValueError(f"FlightState.beta must be in (-pi/2, pi/2) rad, got "
                             f"{self.beta!r}")
        if self.rho is not None and not self.rho > 0:
            raise ValueError(f"FlightState.rho must be > 0 kg/m^3, got {self.rho!r}")

    @property
    def density(self) -> float:
        if self.rho is not None:
            return float(self.rho)
        from ..atmosphere import isa
        return float(isa(self.h).density)

    @property
    def speed_of_sound(self) -> float:
        from ..atmosphere import isa
        return float(isa(self.h).speed_of_sound)

    @property
    def mach(self) -> float:
        return self.V / self.speed_of_sound

    @property
    def dynamic_pressure(self) -> float:
        return 0.5 * self.density * self.V ** 2

    def with_(self, **changes) -> FlightState:
        """Copy with some fields changed (``state.with_(alpha=0.1)``)."""
        return replace(self, **changes)

    def freestream(self) -> np.ndarray:
        """Free-stream velocity [m/s] in the wing frame (x aft, y right, z up):
        V (cos a cos b, -sin b, sin a cos b)."""
        a, b = self.alpha, self.beta
        return self.V * np.array([math.cos(a) * math.cos(b), -math.sin(b),
                                  math.sin(a) * math.cos(b)])

    def omega(self) -> np.ndarray:
        """Body rates in the wing frame: (-p, q, -r) [rad/s]."""
        return np.array([-self.p, self.q, -self.r])
