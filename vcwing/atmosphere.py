"""1976 U.S. Standard (International Standard) Atmosphere, 0-20 km.

The dissertation evaluates all aerodynamic forces in the 1976 ISA (Sec. 3.1) at the RCAM
segment-1 altitude of 1000 m, where it quotes rho = 1.112 kg/m^3 (Sec. 4.1).

Two layers of the 1976 model (U.S. Standard Atmosphere, 1976, NOAA/NASA/USAF) are
implemented, in geopotential altitude ``H``:

* troposphere, 0 <= H <= 11 km: T = T0 + L H with lapse rate L = -6.5 K/km and
  p = p0 (T/T0)^(-g0/(R L));
* tropopause, 11 km < H <= 20 km: T = 216.65 K and p = p11 exp(-g0 (H - 11 km)/(R T)).

Density follows from the ideal gas law rho = p/(R T), the speed of sound from
a = sqrt(gamma R T) and the dynamic viscosity from Sutherland's law (1976 constants).
The input ``h`` is the geometric altitude (the default) converted with
H = r0 h/(r0 + h), r0 = 6 356 766 m; pass ``geopotential=True`` to give ``H`` directly
(the difference at 1000 m is 0.16 m, at 20 km 63 m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Atmosphere", "isa", "H_MAX", "T0", "P0", "RHO0", "R_AIR", "GAMMA", "G0"]

G0 = 9.80665                     # m/s^2, standard gravity
R_STAR = 8.31432                 # J/(mol K), 1976 universal gas constant
M0 = 0.0289644                   # kg/mol, sea-level molar mass of air
R_AIR = R_STAR / M0              # J/(kg K) = 287.0531...
GAMMA = 1.4
T0 = 288.15                      # K
P0 = 101325.0                    # Pa
RHO0 = P0 / (R_AIR * T0)         # kg/m^3 = 1.2250
LAPSE = -0.0065                  # K/m (troposphere)
H_TROP = 11000.0                 # m geopotential, tropopause base
T_TROP = T0 + LAPSE * H_TROP     # 216.65 K
P_TROP = P0 * (T_TROP / T0) ** (-G0 / (R_AIR * LAPSE))  # 22632.06 Pa
R_EARTH = 6356766.0              # m, effective Earth radius of the 1976 model
H_MAX = 20000.0                  # m, upper end of the implemented range
SUTHERLAND_BETA = 1.458e-6       # kg/(m s K^0.5)
SUTHERLAND_S = 110.4             # K


@dataclass(frozen=True)
class Atmosphere:
    """Atmospheric state at altitude ``h`` (SI units; arrays when ``h`` is an array).

    Attributes: ``h`` [m] altitude as given, ``geopotential_altitude`` [m],
    ``temperature`` [K], ``pressure`` [Pa], ``density`` [kg/m^3], ``speed_of_sound``
    [m/s], ``dynamic_viscosity`` [Pa s].
    """

    h: float | np.ndarray
    geopotential_altitude: float | np.ndarray
    temperature: float | np.ndarray
    pressure: float | np.ndarray
    density: float | np.ndarray
    speed_of_sound: float | np.ndarray
    dynamic_viscosity: float | np.ndarray

    @property
    def kinematic_viscosity(self):
        """nu = mu/rho [m^2/s]."""
        return self.dynamic_viscosity / self.density

    def dynamic_pressure(self, V):
        """q = rho V^2 / 2 [Pa] for true airspeed ``V`` [m/s]."""
        return 0.5 * self.density * np.asarray(V, dtype=float) ** 2

    def mach(self, V):
        """Mach number of true airspeed ``V`` [m/s]."""
        return np.asarray(V, dtype=float) / self.speed_of_sound


def isa(h, *, geopotential: bool = False) -> Atmosphere:
    """1976 ISA at altitude ``h`` [m] (scalar or array), 0 <= h <= 20 000 m.

    ``h`` is geometric altitude unless ``geopotential=True``.  Raises ``ValueError``
    naming ``h`` and the valid range for NaN, infinite, negative or > 20 km input.

    >>> round(float(isa(1000.0).density), 4)
    1.1117
    """
    arr = np.asarray(h, dtype=float)
    bad = ~np.isfinite(arr) | (arr < 0.0) | (arr > H_MAX)
    if bad.any():
        first = float(arr[bad].flat[0]) if arr.ndim else float(arr)
        raise ValueError(f"h = {first!r} m is outside the 1976 ISA range implemented here: "
                         f"0 <= h <= {H_MAX:.0f} m (finite)")
    H = arr if geopotential else R_EARTH * arr / (R_EARTH + arr)
    trop = H <= H_TROP
    T = np.where(trop, T0 + LAPSE * H, T_TROP)
    p = np.where(trop,
                 P0 * (np.minimum(T, T0) / T0) ** (-G0 / (R_AIR * LAPSE)),
                 P_TROP * np.exp(-G0 * (H - H_TROP) / (R_AIR * T_TROP)))
    rho = p / (R_AIR * T)
    a = np.sqrt(GAMMA * R_AIR * T)
    mu = SUTHERLAND_BETA * T ** 1.5 / (T + SUTHERLAND_S)
    if arr.ndim == 0:
        return Atmosphere(float(arr), float(H), float(T), float(p), float(rho), float(a),
                          float(mu))
    return Atmosphere(arr, H, T, p, rho, a, mu)
