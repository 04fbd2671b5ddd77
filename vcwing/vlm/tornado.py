"""Tornado's reference quantities, computed the way Tornado computes them (Sec. 3.2.1).

The dissertation ran Tornado (Melin 2000; the 2007-2010 Bristol releases) and read its
coefficients.  Unless the user overrides them in Tornado's ``config.m`` (whose shipped
defaults for ``S_ref``, ``b_ref``, ``C_mac`` and ``mac_pos`` are empty), Tornado derives
the reference quantities from the partitions of the *first* wing, in the partition planes
(spans in plane, no cos(dihedral)):

* ``S_ref`` -- the sum of the partition areas b (c_root + c_tip) / 2, both sides;
* ``b_ref`` -- twice the sum of the partition spans;
* ``C_mac`` -- the area-weighted mean of the partition MACs, sum(A_i MAC_i) / sum(A_i),
  which is exactly the geometric MAC int c^2 ds / int c ds of the planform (independent of
  sweep and dihedral);
* ``mac_pos`` -- the area-weighted mean of the partitions' MAC leading-edge points, with
  y set to 0 for a mirrored wing.

Tornado normalizes pitching moments by ``C_mac`` and the rates by ``b_ref`` and ``C_mac``,
and its reference-point menu can place the moment reference at a percentage of this MAC
(``ref_point = mac_pos + [pct C_mac / 100, 0, 0]``).  For the Citation V lattice of
Appendix A this gives S_ref = 34.02 m^2 and b_ref = 17.02 m (the printed 34.002 m^2 and
17.02 m of Table C.1), but C_mac = 2.279 m, not the 2.032 m Cessna MAC of Table C.1: a
Cm read from Tornado with these defaults is per 2.279 m.  Which reference the dissertation
used is not stated; the book uses these functions to show what each choice implies
(Sec. 4.1: Table 4.2's Cm rows; Sec. 5.3: K_aero(2,2) = q S_w c Cm_alpha).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..geometry import Aircraft, Surface

__all__ = ["TornadoReference", "tornado_reference", "percent_mac_point"]


@dataclass(frozen=True)
class TornadoReference:
    """Tornado's reference quantities of one wing: ``S_ref`` [m^2], ``b_ref`` [m],
    ``C_mac`` [m], ``mac_pos`` (x, y, z) [m] in the wing frame (x aft, y right, z up), the
    leading edge of the MAC."""

    S_ref: float
    b_ref: float
    C_mac: float
    mac_pos: tuple[float, float, float]


def _surface(wing: Surface | Aircraft) -> Surface:
    if isinstance(wing, Aircraft):
        return wing.surfaces[0]  # Tornado: the first wing is the main wing
    if isinstance(wing, Surface):
        return wing
    raise ValueError(f"wing must be a Surface or an Aircraft, got {type(wing).__name__}")


def tornado_reference(wing: Surface | Aircraft) -> TornadoReference:
    """Reference quantities of ``wing`` (a Surface, or an Aircraft's first surface) as
    Tornado computes them when ``config.m`` leaves them empty (module docstring)."""
    w = _surface(wing)
    st = w.stations()
    c0, c1 = st["chord"][:-1], st["chord"][1:]
    b = np.array([p.span for p in w.partitions])
    area = b * (c0 + c1) / 2.0
    mac_i = 2.0 / 3.0 * (c0 * c0 + c0 * c1 + c1 * c1) / (c0 + c1)
    eta = (c0 + 2.0 * c1) / (3.0 * (c0 + c1))  # MAC station of each partition, of its span
    le = st["le"]
    # leading edge of each partition's MAC: on the partition's straight leading edge
    start = le[:-1] + eta[:, None] * (le[1:] - le[:-1])
    side = 2.0 if w.mirrored else 1.0
    pos = area @ start / area.sum()
    if w.mirrored:
        pos[1] = 0.0
    return TornadoReference(S_ref=float(side * area.sum()), b_ref=float(side * b.sum()),
                            C_mac=float(area @ mac_i / area.sum()),
                            mac_pos=tuple(float(v) for v in pos))


def percent_mac_point(wing: Surface | Aircraft, percent: float) -> tuple[float, float, float]:
    """Tornado's "move reference point to percent of MAC": ``mac_pos + [percent C_mac /
    100, 0, 0]`` [m] (wing frame).  ``percent`` must be finite, within -100 .. 200."""
    percent = float(percent)
    if not np.isfinite(percent) or not -100.0 <= percent <= 200.0:
        raise ValueError(f"percent must be a finite number in [-100, 200] (% of MAC), "
                         f"got {percent!r}")
    ref = tornado_reference(wing)
    x, y, z = ref.mac_pos
    return (x + percent * ref.C_mac / 100.0, y, z)
