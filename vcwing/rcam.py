"""The RCAM approach and landing trajectory (Appendix F, Table F.1).

GARTEUR FM(AG08) (1997) define the Research Civil Aircraft Model (RCAM) approach: a level
leg at 1000 m with an engine failure and restart, a coordinated 90 deg turn, descents on
6 deg and 3 deg glide slopes and a flare at 30 m.  The dissertation (Sec. 2.2) evaluates
everything at the start of segment 1 (h = 1000 m, V_APP = 58 m/s, Table 4.1).

Axes: Earth frame E of Table F.1, x north, y east, z down [m]; altitude h = -z_E.
Track angle chi is measured from north towards east (chi = 90 deg flies east), flight
path angle gamma is positive climbing.

Table F.1 gives points only.  Between points the path is straight, except segment 4
(coordinated turn), drawn as the quarter circle tangent to the eastbound leg and to the
northbound centre line y_E = 0 (radius |y_E| of point 4), followed by the straight leg
to point 5.  :func:`turn_radius` gives the radius implied by the quoted heading rate or
bank angle for comparison.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from . import data

__all__ = ["waypoints", "segments", "path", "turn_radius", "plot_trajectory",
           "trajectory_figure"]

G0 = 9.80665


def waypoints() -> pd.DataFrame:
    """Points 1-8 of Table F.1: segment, x, y, z [m] (Earth frame, z down), h [m]
    (altitude = -z), description."""
    f1 = data.table("F.1")
    out = pd.DataFrame({"segment": f1["segment"], "x": f1["xE"], "y": f1["yE"], "z": f1["zE"],
                        "h": -f1["zE"], "description": f1["description"]})
    out.attrs = {"source": f1.attrs["source"], "units": {"x": "m", "y": "m", "z": "m", "h": "m"}}
    return out


def _speeds(n: int) -> np.ndarray:
    """Nominal airspeed per segment (Appendix F): V_APP up to point 6, then V_REF."""
    v_app = data.quoted("V_approach").value
    v_ref = data.quoted("V_ref").value
    return np.where(np.arange(1, n + 1) < 6, v_app, v_ref)


def segments() -> pd.DataFrame:
    """Segments i -> i+1 of Table F.1 (seven legs; point 8 is the end).

    Columns: segment, description, x0, y0, h0, x1, y1, h1 [m], ground_distance [m]
    (straight-line, between the points), dh [m], gamma_deg (flight path angle of the
    straight line, negative descending), chi_deg (track of the straight line, from north),
    V [m/s] (V_APP = 58 m/s to point 6, V_REF = 55 m/s after, Appendix F).
    """
    w = waypoints()
    a, b = w.iloc[:-1].reset_index(drop=True), w.iloc[1:].reset_index(drop=True)
    dx, dy, dh = b["x"] - a["x"], b["y"] - a["y"], b["h"] - a["h"]
    ground = np.hypot(dx, dy)
    out = pd.DataFrame({
        "segment": a["segment"], "description": a["description"],
        "x0": a["x"], "y0": a["y"], "h0": a["h"], "x1": b["x"], "y1": b["y"], "h1": b["h"],
        "ground_distance": ground, "dh": dh,
        "gamma_deg": np.degrees(np.arctan2(dh, ground)),
        "chi_deg": np.degrees(np.arctan2(dy, dx)) % 360.0,
        "V": _speeds(len(a)),
    })
    out.attrs = {"source": w.attrs["source"],
                 "units": {"x0": "m", "y0": "m", "h0": "m", "x1": "m", "y1": "m", "h1": "m",
                           "ground_distance": "m", "dh": "m", "gamma_deg": "deg",
                           "chi_deg": "deg", "V": "m/s"}}
    return out


def turn_radius(V, *, heading_rate=None, bank=None) -> float:
    """Radius [m] of a coordinated level turn at airspeed ``V`` [m/s], from the heading
    rate [rad/s] (R = V/psi_dot) or from the bank angle [rad] (R = V^2/(g tan phi))."""
    V = float(V)
    if not V > 0:
        raise ValueError(f"V = {V!r} m/s must be > 0")
    if (heading_rate is None) == (bank is None):
        raise ValueError("give exactly one of heading_rate [rad/s] or bank [rad]")
    if heading_rate is not None:
        if not heading_rate > 0:
            raise ValueError(f"heading_rate = {heading_rate!r} rad/s must be > 0")
        return V / heading_rate
    if not 0 < bank < np.pi / 2:
        raise ValueError(f"bank = {bank!r} rad must be in (0, pi/2)")
    return V ** 2 / (G0 * np.tan(bank))


def path(n_arc: int = 60) -> pd.DataFrame:
    """Dense path through the waypoints: columns x, y, z, h [m] and segment.

    Straight lines between points, except the coordinated turn of segment 4: a quarter
    circle (``n_arc`` points) from the eastbound leg onto the northbound centre line,
    radius |y_E(4)|, centred at (x4 + R, y4), then straight to point 5.
    """
    if int(n_arc) < 2:
        raise ValueError(f"n_arc = {n_arc!r} must be >= 2")
    w = waypoints()
    x, y, h = (w[c].to_numpy(float) for c in ("x", "y", "h"))
    pts, seg = [], []
    for i in range(len(w) - 1):
        if w["description"].iloc[i] == "coordinated turn":
            R = abs(y[i + 1] - y[i])
            th = np.linspace(0.0, np.pi / 2, int(n_arc))
            # left turn from east (+y) to north (+x); centre to the left of the motion
            xc, yc = x[i] + R, y[i]
            arc = np.column_stack([xc - R * np.cos(th), yc + R * np.sin(th),
                                   np.full_like(th, h[i])])
            pts.append(arc)
            seg += [w["segment"].iloc[i]] * len(arc)
        else:
            pts.append([[x[i], y[i], h[i]]])
            seg.append(w["segment"].iloc[i])
    pts.append([[x[-1], y[-1], h[-1]]])
    seg.append(w["segment"].iloc[-1])
    p = np.vstack(pts)
    return pd.DataFrame({"x": p[:, 0], "y": p[:, 1], "z": -p[:, 2], "h": p[:, 2],
                         "segment": seg})


def plot_trajectory(ax=None, *, annotate: bool = True):
    """3-D matplotlib plot of the trajectory (x north, y east, altitude up) with the
    waypoints numbered as in Table F.1.  Returns the Axes3D."""
    import matplotlib.pyplot as plt

    if ax is None:
        fig = plt.figure(figsize=(8, 5.5))
        ax = fig.add_subplot(projection="3d")
    p, w = path(), waypoints()
    ax.plot(p["y"] / 1e3, p["x"] / 1e3, p["h"], lw=2, color="C0", label="RCAM path")
    ax.plot(p["y"] / 1e3, p["x"] / 1e3, np.zeros(len(p)), lw=1, color="0.6", ls="--",
            label="ground track")
    ax.scatter(w["y"] / 1e3, w["x"] / 1e3, w["h"], color="C3", s=20, depthshade=False)
    if annotate:
        for _, r in w.iterrows():
            ax.text(r["y"] / 1e3, r["x"] / 1e3, r["h"] + 40, str(r["segment"]), fontsize=9)
    ax.set_xlabel("$y_E$ (east) [km]")
    ax.set_ylabel("$x_E$ (north) [km]")
    ax.set_zlabel("altitude $h = -z_E$ [m]")
    ax.legend(loc="upper left")
    return ax


def trajectory_figure():
    """Interactive plotly version of :func:`plot_trajectory` (a ``go.Figure``)."""
    import plotly.graph_objects as go

    p, w = path(), waypoints()
    fig = go.Figure([
        go.Scatter3d(x=p["y"] / 1e3, y=p["x"] / 1e3, z=p["h"], mode="lines",
                     line={"width": 5}, name="RCAM path"),
        go.Scatter3d(x=p["y"] / 1e3, y=p["x"] / 1e3, z=np.zeros(len(p)), mode="lines",
                     line={"width": 2, "dash": "dash", "color": "gray"}, name="ground track"),
        go.Scatter3d(x=w["y"] / 1e3, y=w["x"] / 1e3, z=w["h"], mode="markers+text",
                     text=[f"{s}" for s in w["segment"]], name="points (Table F.1)",
                     hovertext=w["description"], marker={"size": 4}),
    ])
    fig.update_layout(scene={"xaxis_title": "y_E east [km]", "yaxis_title": "x_E north [km]",
                             "zaxis_title": "altitude [m]"},
                      margin={"l": 0, "r": 0, "t": 30, "b": 0},
                      title="RCAM approach trajectory (Table F.1)")
    return fig
