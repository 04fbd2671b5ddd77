"""Spanwise camber-actuation laws delta_k(y) and their optimization (Sec. 3.2.3, 5.2, 6.5).

Sec. 3.2.3 actuates the right wing with ``+delta_k`` and the left wing with ``-delta_k``
(Eq 3.9) and lets ``delta_k`` grow linearly from 0 at ``b0`` to ``delta_c`` at ``bf``
(Eq 3.10, Figure 3.8).  Sec. 5.2.2 and 6.5 propose two things beyond it: the aileron's
maximum camber over the aileron span with smooth blends either side, and an optimized
distribution.  This module writes every distribution as

    delta_k(y) = delta_c * sign(y) * shape(|y|),       |shape| <= 1,

with ``y`` the signed spanwise station [m] in the wing frame (x aft, y right, z up,
Sec. 3.1), so that ``delta_c`` keeps its meaning (the largest actuation, reached where
``shape = 1``) and every law obeys the 6 %c camber limit of Sec. 3.2.2 at every station
as soon as ``|delta_c|`` does.  The laws:

* :class:`LinearLaw` -- Eq 3.10 (delegates to :func:`vcwing.camber.spanwise_delta_k`);
* :class:`TrapezoidLaw` -- a plateau with linear or cosine (C1) blends; the Sec. 6.5
  proposal is :func:`aileron_span_law`;
* :class:`SplineLaw` -- a clamped B-spline over ``[b0, semispan]`` (the optimizer's
  parameterization, :func:`spline_basis`).

The optimizers (:func:`optimize_max_roll`, :func:`optimize_min_drag`) drive the VLM of
:mod:`vcwing.vlm` through :func:`vcwing.vlm.solve` with ``delta_k`` given per wing strip and
use the exact linear sensitivities :func:`vcwing.vlm.camber_influence`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.interpolate import BSpline

__all__ = [
    "CamberLaw", "LinearLaw", "TrapezoidLaw", "SplineLaw", "aileron_span_law",
    "spline_basis", "blend",
]

_BLENDS = ("linear", "cosine")


def _finite(name, value):
    v = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return v


def blend(s, kind="cosine"):
    """Blend from 0 to 1 as ``s`` goes 0 -> 1 (clipped outside).

    ``kind="linear"``: ``s`` (C0 at the ends, the Eq 3.10 ramp); ``kind="cosine"``:
    ``(1 - cos(pi s))/2`` (C1: zero slope at both ends, so the spanwise load has no kink).
    """
    if kind not in _BLENDS:
        raise ValueError(f"blend kind must be one of {_BLENDS}, got {kind!r}")
    s = np.clip(_finite("s", s), 0.0, 1.0)
    return s if kind == "linear" else 0.5 * (1.0 - np.cos(np.pi * s))


@dataclass(frozen=True)
class CamberLaw:
    """Base of the spanwise laws: ``delta_k(y, delta_c) = delta_c sign(y) shape(|y|)``.

    Subclasses define :meth:`shape` on ``|y|`` [m] with values in [-1, 1].  ``semispan``
    is the wing semi-span [m] (projected, as the strip stations ``y`` are).
    """

    semispan: float

    def __post_init__(self):
        if not (np.isfinite(self.semispan) and self.semispan > 0):
            raise ValueError(f"semispan must be a positive finite length [m], "
                             f"got {self.semispan!r}")

    @property
    def label(self) -> str:
        return type(self).__name__

    def shape(self, abs_y):  # pragma: no cover - abstract
        raise NotImplementedError

    def _check_y(self, y):
        y = _finite("y", y)
        if np.any(np.abs(y) > self.semispan * (1 + 1e-9)):
            raise ValueError(f"y must lie within +-semispan = +-{self.semispan:.4g} m, "
                             f"got |y| up to {np.max(np.abs(y)):.4g} m")
        return y

    def delta_k(self, y, delta_c):
        """Actuation ``delta_k`` at signed stations ``y`` [m]: right wing (y > 0)
        ``+delta_c shape``, left wing ``-delta_c shape`` (Eq 3.9 convention)."""
        y = self._check_y(y)
        dc = float(_finite("delta_c", delta_c))
        return dc * np.sign(y) * self.shape(np.abs(y))


@dataclass(frozen=True)
class LinearLaw(CamberLaw):
    """Eq 3.10 / Figure 3.8: 0 inboard of ``b0``, linear from ``b0`` to ``bf``, ``delta_c``
    from ``bf`` to the tip.  Evaluated by :func:`vcwing.camber.spanwise_delta_k` (the one
    implementation of Eq 3.10)."""

    b0: float = 0.0
    bf: float = 0.0

    def __post_init__(self):
        super().__post_init__()
        if not (0 <= self.b0 < self.bf <= self.semispan * (1 + 1e-12)):
            raise ValueError(f"need 0 <= b0 < bf <= semispan ({self.semispan:.4g} m), "
                             f"got b0={self.b0!r}, bf={self.bf!r}")

    @property
    def label(self):
        return f"linear, Eq 3.10 (b0 = {self.b0:.3f} m, bf = {self.bf:.3f} m)"

    def shape(self, abs_y):
        from vcwing import camber

        abs_y = np.asarray(abs_y, dtype=float)
        return np.asarray(camber.spanwise_delta_k(abs_y, 1.0, self.b0, self.bf,
                                                  self.semispan), dtype=float)


@dataclass(frozen=True)
class TrapezoidLaw(CamberLaw):
    """Plateau law: 0 for ``|y| < y_a``, blend up over ``[y_a, y_b]``, 1 over
    ``[y_b, y_c]``, blend down over ``[y_c, y_d]``, 0 outboard of ``y_d``.

    ``blend="cosine"`` makes the actuation C1 (no kink); ``"linear"`` with
    ``y_c = y_d = semispan`` is Eq 3.10 with ``b0 = y_a``, ``bf = y_b``.
    """

    y_a: float = 0.0
    y_b: float = 0.0
    y_c: float = 0.0
    y_d: float = 0.0
    blend: str = "cosine"

    def __post_init__(self):
        super().__post_init__()
        pts = (self.y_a, self.y_b, self.y_c, self.y_d)
        if not (0 <= pts[0] <= pts[1] <= pts[2] <= pts[3] <= self.semispan * (1 + 1e-12)
                and pts[3] > pts[0]):
            raise ValueError("need 0 <= y_a <= y_b <= y_c <= y_d <= semispan "
                             f"({self.semispan:.4g} m) with a non-empty law, got {pts}")
        if self.blend not in _BLENDS:
            raise ValueError(f"blend must be one of {_BLENDS}, got {self.blend!r}")

    @property
    def label(self):
        return (f"plateau {self.y_b:.2f}-{self.y_c:.2f} m, {self.blend} blends "
                f"from {self.y_a:.2f} m and to {self.y_d:.2f} m")

    def shape(self, abs_y):
        a = np.asarray(abs_y, dtype=float)
        up = np.where(a >= self.y_b, 1.0,
                      blend((a - self.y_a) / max(self.y_b - self.y_a, 1e-300), self.blend))
        up = np.where(a < self.y_a, 0.0, up)
        down = np.where(a <= self.y_c, 1.0,
                        1.0 - blend((a - self.y_c) / max(self.y_d - self.y_c, 1e-300),
                                    self.blend))
        down = np.where(a > self.y_d, 0.0, down)
        return up * down


def aileron_span_law(y_inner, y_outer, semispan, *, blend_width=None, b0=0.0,
                     kind="cosine"):
    """The Sec. 6.5 proposal: full actuation over the aileron span ``[y_inner, y_outer]``
    [m] (the aileron's maximum camber over the same portion of the span, Sec. 5.2.2) with
    smooth blends either side.

    ``blend_width`` [m] defaults to the room available: inboard down to ``b0`` (the
    fuselage side), outboard to the tip, each capped at the aileron span.  Returns a
    :class:`TrapezoidLaw`.
    """
    if not (b0 <= y_inner < y_outer <= semispan):
        raise ValueError(f"need b0 <= y_inner < y_outer <= semispan, got b0={b0!r}, "
                         f"y_inner={y_inner!r}, y_outer={y_outer!r}, semispan={semispan!r}")
    span = y_outer - y_inner
    w_in = min(span, y_inner - b0) if blend_width is None else float(blend_width)
    w_out = min(span, semispan - y_outer) if blend_width is None else float(blend_width)
    if w_in < 0 or w_out < 0:
        raise ValueError(f"blend_width must be >= 0 m, got {blend_width!r}")
    return TrapezoidLaw(semispan, max(b0, y_inner - w_in), y_inner, y_outer,
                        min(semispan, y_outer + w_out), kind)


def _knots(b0, semispan, n_coeffs, degree):
    n_inner = n_coeffs - degree - 1
    if n_inner < 0:
        raise ValueError(f"n_coeffs must be >= degree + 1 = {degree + 1}, got {n_coeffs}")
    inner = np.linspace(b0, semispan, n_inner + 2)[1:-1]
    return np.r_[[b0] * (degree + 1), inner, [semispan] * (degree + 1)]


def spline_basis(abs_y, b0, semispan, n_coeffs, degree=3):
    """Clamped uniform B-spline basis on ``[b0, semispan]``: matrix ``(len(abs_y),
    n_coeffs)`` with rows zero inboard of ``b0``.  Rows are non-negative and sum to one on
    ``[b0, semispan]``, so coefficients bounded by the camber limit bound the law at every
    station (convex-hull property)."""
    a = _finite("abs_y", abs_y)
    if not (0 <= b0 < semispan):
        raise ValueError(f"need 0 <= b0 < semispan, got b0={b0!r}, semispan={semispan!r}")
    if int(degree) != degree or degree < 1:
        raise ValueError(f"degree must be a positive integer, got {degree!r}")
    if np.any(a < 0) or np.any(a > semispan * (1 + 1e-9)):
        raise ValueError(f"abs_y must lie in [0, semispan={semispan:.4g}] m")
    t = _knots(b0, semispan, int(n_coeffs), int(degree))
    x = np.clip(a, b0, semispan)
    B = BSpline.design_matrix(x, t, int(degree), extrapolate=False).toarray()
    B[a < b0] = 0.0
    return B


@dataclass(frozen=True)
class SplineLaw(CamberLaw):
    """B-spline law on ``[b0, semispan]`` with normalized coefficients ``coeffs`` in
    [-1, 1] (shape = sum c_i B_i(|y|)); zero inboard of ``b0``."""

    b0: float = 0.0
    coeffs: tuple = field(default=(1.0, 1.0, 1.0, 1.0))
    degree: int = 3

    def __post_init__(self):
        super().__post_init__()
        c = _finite("coeffs", self.coeffs)
        if c.ndim != 1 or len(c) < self.degree + 1:
            raise ValueError(f"coeffs must be a 1-D sequence of >= degree + 1 = "
                             f"{self.degree + 1} values, got {self.coeffs!r}")
        if np.any(np.abs(c) > 1 + 1e-9):
            raise ValueError(f"normalized coeffs must lie in [-1, 1], got {self.coeffs!r}")
        object.__setattr__(self, "coeffs", tuple(float(v) for v in c))

    @property
    def label(self):
        return f"B-spline, {len(self.coeffs)} coefficients from b0 = {self.b0:.3f} m"

    def shape(self, abs_y):
        B = spline_basis(abs_y, self.b0, self.semispan, len(self.coeffs), self.degree)
        return B @ np.asarray(self.coeffs)
