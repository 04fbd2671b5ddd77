"""Vortex-lattice aerodynamics of a whole aircraft (Sec. 3.2.1; Tornado-style lattice).

Modules: :mod:`~vcwing.vlm.state` (FlightState), :mod:`~vcwing.vlm.lattice` (panels),
:mod:`~vcwing.vlm.influence` (Biot-Savart, chunked), :mod:`~vcwing.vlm.solve` (solution,
forces, strips, Trefftz drag), :mod:`~vcwing.vlm.derivatives` (exact linearization with
one LU factorization: stability and control derivatives, strip lift slopes, camber
influence), :mod:`~vcwing.vlm.tornado` (Tornado's default reference quantities, for
reading its published coefficients), :mod:`~vcwing.vlm.report` (tables of Sec. 4.1).
Axes and sign conventions: see :mod:`vcwing.vlm.solve`.
"""

from .derivatives import (
    DERIVATIVE_INPUTS,
    camber_influence,
    derivatives,
    linearize,
    strip_lift_slopes,
)
from .lattice import Lattice, build_lattice
from .solve import COEFFICIENTS, Solution, solve, trefftz_drag
from .state import FlightState

__all__ = ["FlightState", "Lattice", "Solution", "build_lattice", "solve", "derivatives",
           "linearize", "strip_lift_slopes", "camber_influence", "trefftz_drag",
           "COEFFICIENTS", "DERIVATIVE_INPUTS"]
