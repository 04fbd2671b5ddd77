"""Figures and tables of the vortex-lattice sections of the book (Sec. 3.2.1, 4.1;
Appendices A and E).

One function per figure or table; each computes with :mod:`vcwing.vlm`,
:mod:`vcwing.trim` and :mod:`vcwing.vlm.report` and returns a matplotlib ``Figure``
(titled "Figure N.M: ..." like the dissertation, units on every axis) or a pandas
``DataFrame`` (published values read from ``data/`` beside ours).  Numbers for the prose
come from the ``*_summary`` functions (dicts).

All results are for :func:`vcwing.citation_v` at segment 1 of the RCAM approach (Table 4.1:
h = 1000 m, V = 58 m/s, m = 6895 kg); coefficients of the whole aircraft about the CG of
Table D.1, lift and drag in wind axes, moments in body axes (Sec. 3.1), derivatives per
rad.  The shared solves are cached in :func:`context`, so a notebook pays for each once.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from vcwing import data, trim, vlm
from vcwing.citation import citation_v
from vcwing.vlm import report

__all__ = [
    "Context", "context", "table_4_1", "trim_summary", "VARIANTS", "table_4_1b",
    "variants_summary", "figure_4_1", "loading_summary", "discretization", "figure_4_2",
    "discretization_summary", "alpha_sweep", "figure_4_3_4", "table_4_2", "table_4_3",
    "LATERAL_VARIANTS", "table_4_3b", "table_4_3c", "lateral_summary",
]

WAKE_X = (1.0, 0.0, 0.0)
#: Table 4.1b: name -> (citation_v keywords, wake direction; None = free stream)
VARIANTS = {
    "default (no fuselage plates), free-stream wake": ({}, None),
    "default, wake fixed along x (AVL)": ({}, WAKE_X),
    "horizontal fuselage plate": ({"fuselage": "horizontal"}, None),
    "both plates (Sec. 3.2.1)": ({"fuselage": "both"}, None),
    "both plates, wake fixed along x": ({"fuselage": "both"}, WAKE_X),
    "default, vortex core 0.02 m": ({"vortex_core": 0.02}, None),
    "both plates, vortex core 0.02 m": ({"fuselage": "both", "vortex_core": 0.02}, None),
    "default, vortex core 0.05 m": ({"vortex_core": 0.05}, None),
    "both plates, vortex core 0.05 m": ({"fuselage": "both", "vortex_core": 0.05}, None),
}
#: Table 4.3b: name -> citation_v keywords
LATERAL_VARIANTS = {
    "default (no fuselage plates)": {},
    "vertical fuselage plate": {"fuselage": "vertical"},
    "both plates (Sec. 3.2.1)": {"fuselage": "both"},
    "both plates, vortex core 0.05 m": {"fuselage": "both", "vortex_core": 0.05},
    "fin as one partition (Figure A.1)": {"fin_split": False},
}


def _plt():
    import matplotlib.pyplot as plt

    return plt


@dataclass(frozen=True)
class Context:
    """Shared inputs and solutions: aircraft ``ac`` and its lattice ``lat``; Table 4.1
    (``t41``) mass, speed and height; ``state41`` the published trim state; ``tr`` our
    trim (:func:`vcwing.trim.level_flight`); ``coef`` the Eq 4.1 coefficients of the
    Tornado and published columns of Table 4.2; ``d41`` our derivatives at ``state41``
    and ``s41`` its solution."""

    ac: object
    lat: object
    t41: pd.Series
    mass: float
    V: float
    h: float
    state41: vlm.FlightState
    tr: trim.Trim
    coef: dict
    d41: pd.DataFrame
    s41: object


@lru_cache(maxsize=1)
def context() -> Context:
    """The default Citation V at the Table 4.1 state (cached)."""
    t41 = data.table("4.1").set_index("parameter")["value"]
    t42 = data.table("4.2").set_index("derivative")
    ac = citation_v()
    mass, V, h = float(t41["m"]), float(t41["V"]), float(t41["h"])
    s41 = vlm.FlightState(alpha=math.radians(t41["alpha_deg"]), V=V, h=h,
                          delta_e=math.radians(t41["delta_e_deg"]))
    coef = {c: {k: float(t42.loc[k, c]) for k in trim.LINEAR_KEYS}
            for c in ("tornado", "published")}
    lat = vlm.build_lattice(ac)
    return Context(ac=ac, lat=lat, t41=t41, mass=mass, V=V, h=h, state41=s41,
                   tr=trim.level_flight(ac, mass, V, h), coef=coef,
                   d41=vlm.derivatives(ac, s41), s41=vlm.solve(ac, s41, lattice=lat))


def _ctx(ctx):
    return context() if ctx is None else ctx


@lru_cache(maxsize=1)
def _trim_models():
    c = context()
    lin = {k: trim.level_flight(c.ac, c.mass, c.V, c.h, method="linear", coefficients=v)
           for k, v in c.coef.items()}
    ours = report.linear_coefficients(c.ac, c.tr.state)
    lin["ours"] = trim.level_flight(c.ac, c.mass, c.V, c.h, method="linear",
                                    coefficients=ours)
    swap = dict(ours, Cm_alpha=c.coef["tornado"]["Cm_alpha"])
    lin["swap_Cm_alpha"] = trim.level_flight(c.ac, c.mass, c.V, c.h, method="linear",
                                             coefficients=swap)
    swap2 = dict(swap, Cm0=c.coef["tornado"]["Cm0"], Cm_de=c.coef["tornado"]["Cm_de"])
    lin["swap_Cm"] = trim.level_flight(c.ac, c.mass, c.V, c.h, method="linear",
                                       coefficients=swap2)
    return lin, ours


def table_4_1(ctx=None) -> pd.DataFrame:
    """Table 4.1: trim alpha and delta_e [deg], published beside Eq 4.1 with the Tornado
    and published columns of Table 4.2, our lattice trim (Newton) and Eq 4.1 with our
    coefficients."""
    c = _ctx(ctx)
    lin, _ = _trim_models()
    cols = {"published (Table 4.1)": (c.t41["alpha_deg"], c.t41["delta_e_deg"]),
            "Eq 4.1, Tornado column of Table 4.2": lin["tornado"],
            "Eq 4.1, published column of Table 4.2": lin["published"],
            "ours: VLM trim (Newton)": c.tr,
            "ours: Eq 4.1 with our coefficients": lin["ours"]}
    return pd.DataFrame({k: list(v) if isinstance(v, tuple) else [v.alpha_deg, v.delta_e_deg]
                         for k, v in cols.items()},
                        index=["alpha [deg]", "delta_e [deg]"]).round(2)


def trim_summary(ctx=None) -> dict:
    """Numbers for the Sec. 4.1.0 prose: misses of our trim [deg], the Eq 4.1 trims
    (``Trim`` objects: tornado, published, ours, swap_Cm_alpha, swap_Cm) and our Eq 4.1
    coefficients ``ours``."""
    c = _ctx(ctx)
    lin, ours = _trim_models()
    return {"d_alpha": c.tr.alpha_deg - c.t41["alpha_deg"],
            "d_delta_e": c.tr.delta_e_deg - c.t41["delta_e_deg"], "lin": lin, "ours": ours,
            "CL_required": c.tr.CL_required, "iterations": c.tr.iterations}


@lru_cache(maxsize=1)
def table_4_1b() -> pd.DataFrame:
    """Table 4.1b (not in the dissertation): trim and static stability of the
    :data:`VARIANTS` (fuselage plates, wake direction, finite vortex core), each at its
    own trim state (:func:`vcwing.vlm.report.model_variants`)."""
    c = context()
    return report.model_variants(VARIANTS, c.mass, c.V, c.h)


def variants_summary() -> dict:
    """Numbers for the Table 4.1b prose: the angle above which the wing-root wake passes
    through the horizontal fuselage plate [deg], the geometry behind it [m], and the misses
    of every variant against Table 4.1 / the Tornado column of Table 4.2."""
    c = context()
    fh = citation_v(fuselage="horizontal").surface("fuselage_h")
    wing = c.ac.surface("wing")
    wing_te_x = wing.apex[0] + wing.root_chord
    plate_te_x = fh.apex[0] + fh.root_chord
    var = table_4_1b()
    miss = pd.DataFrame({
        "delta_e miss [deg]": var["delta_e [deg]"] - c.t41["delta_e_deg"],
        "alpha miss [deg]": var["alpha [deg]"] - c.t41["alpha_deg"],
        "CL_alpha vs Tornado [%]": 100 * (var["CL_alpha [1/rad]"]
                                          / c.coef["tornado"]["CL_alpha"] - 1)})
    return {"a_cross_deg": math.degrees(math.atan2(fh.apex[2], plate_te_x - wing_te_x)),
            "wing_te_x": wing_te_x, "plate_te_x": plate_te_x, "plate_z": fh.apex[2],
            "miss": miss, "var": var,
            "panel_chord_root": wing.root_chord / wing.partitions[0].n_chord}


def figure_4_1(ctx=None):
    """Figure 4.1: wing span loading c cl [m] and strip cl at the Table 4.1 state (and our
    trim), beside the elliptic loading of the same area; NACA 23012 CLmax."""
    plt = _plt()
    c = _ctx(ctx)
    wl = report.wing_loading(c.s41)
    semi = wl.attrs["semispan"]
    area = 2 * float((wl.c_cl * wl.dy).sum())
    yy = np.linspace(0, semi, 300)
    trl = report.wing_loading(c.tr.solution)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    axs[0].step(np.r_[0, wl.y + 0.5 * wl.dy] / semi * 100, np.r_[wl.c_cl.iloc[0], wl.c_cl],
                where="pre", color="C0", label=f"VLM, Table 4.1 state ($C_L$ = {c.s41.CL:.3f})")
    axs[0].plot(trl.eta, trl.c_cl, "C2.", label=f"VLM, our trim (α = {c.tr.alpha_deg:.2f}°)")
    axs[0].plot(yy / semi * 100, report.elliptic_loading(yy, semi, area), "k--",
                label="elliptic, same area")
    axs[0].set_ylabel("spanwise load $c\\,c_l$ [m]")
    axs[1].plot(wl.eta, wl.cl, "C0o-", ms=3, label="strip $c_l$")
    axs[1].axhline(data.quoted("CLmax_23012").value, color="C3", ls=":",
                   label="$C_{L_{max}}$ NACA 23012")
    axs[1].set_ylim(0, 2.0)
    axs[1].set_ylabel("strip lift coefficient $c_l$ [-]")
    for ax in axs:
        ax.set_xlabel("spanwise position y/(b/2) [%]")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Figure 4.1: wing span loading, h = {c.h:.0f} m, V = {c.V:.0f} m/s, "
                 f"α = {c.t41['alpha_deg']:.2f}°, δe = {c.t41['delta_e_deg']:.2f}° "
                 "(Table 4.1)")
    fig.tight_layout()
    return fig


def loading_summary(ctx=None) -> dict:
    """Numbers for the Sec. 4.1.1 prose: wing CL (area under Figure 4.1 / S), largest strip
    cl, inboard (0-50 % semispan) share of the wing lift, ours and elliptic, excess over
    the required aircraft CL [%], and the horizontal tail's CL at the Table 4.1 state."""
    c = _ctx(ctx)
    wl = report.wing_loading(c.s41)
    area = 2 * float((wl.c_cl * wl.dy).sum())
    CLw = area / c.ac.S
    return {"CL_wing": CLw, "cl_max": float(wl.cl.max()),
            "inboard": 2 * float((wl.c_cl * wl.dy)[wl.eta <= 50].sum()) / area,
            "inboard_elliptic": (2 / math.pi) * (math.asin(0.5) + 0.5 * math.sqrt(0.75)),
            "excess_pct": 100 * (CLw / c.tr.CL_required - 1),
            "CL_htail": float(report.surface_breakdown(c.s41).loc["htail", "CL"])}


@lru_cache(maxsize=1)
def discretization() -> pd.DataFrame:
    """The Figure 4.2 study (:func:`vcwing.vlm.report.discretization_study`): wing span
    factors 0.5-5 (10-105 strips per half wing), chord factors 0.2-2 (2-20 panels)."""
    return report.discretization_study(
        lambda sf, cf: citation_v(span_factor=sf, chord_factor=cf), context().state41,
        span_factors=(0.5, 1, 2, 3, 5), chord_factors=(0.2, 0.4, 0.6, 1.0, 1.5, 2.0))


def figure_4_2():
    """Figure 4.2: difference [%] of the wing and aircraft CL from the finest lattice
    against chordwise panels (21 spanwise) and spanwise panels per half wing (10
    chordwise), at the Table 4.1 state; dotted: the dissertation's choice."""
    plt = _plt()
    study = discretization()
    Q = data.quoted
    fig, axs = plt.subplots(1, 2, figsize=(11, 3.8))
    for ax, kind, key, lab, q in (
            (axs[0], "chord", "n_chord", "chordwise panels [-]", "chord_panels"),
            (axs[1], "span", "n_span", "spanwise panels per half wing [-]", "span_panels")):
        sub = study[study.refined == kind]
        ref = sub.iloc[-1]
        ax.plot(sub[key], 100 * (sub.CL_wing / ref.CL_wing - 1), "C0o-", label="wing $C_L$")
        ax.plot(sub[key], 100 * (sub.CL / ref.CL - 1), "C1s--", label="aircraft $C_L$")
        ax.axvline(Q(q).value, color="0.5", ls=":", label="dissertation's choice")
        ax.set_xlabel(lab)
        ax.set_ylabel("difference from the finest lattice [%]")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle("Figure 4.2: lift coefficient against the number of panels "
                 "(Table 4.1 state; reference: the finest lattice of each sweep)")
    fig.tight_layout()
    return fig


def discretization_summary() -> dict:
    """Numbers for the Figure 4.2 prose: panel counts of the finest lattices and the wing
    CL error [%] of the 21 x 10 lattice against each."""
    s = discretization()
    ref_s = s[s.refined == "span"].iloc[-1]
    ref_c = s[s.refined == "chord"].iloc[-1]
    base = s[(s.refined == "span") & (s.factor == 1)].iloc[0]
    return {"N_span": int(ref_s.N), "N_chord": int(ref_c.N),
            "n_span_max": int(ref_s.n_span), "n_chord_max": int(ref_c.n_chord),
            "err_span": 100 * (base.CL_wing / ref_s.CL_wing - 1),
            "err_chord": 100 * (base.CL_wing / ref_c.CL_wing - 1)}


@lru_cache(maxsize=1)
def alpha_sweep() -> pd.DataFrame:
    """CL and Cm about the CG against alpha [deg] (delta_e = 0, the Figure 4.3-4.4 range
    quoted in Sec. 4.1.3, steps of 2.5 deg)."""
    c = context()
    Q = data.quoted
    al = np.arange(Q("alpha_sweep_min_deg").value, Q("alpha_sweep_max_deg").value + 0.1, 2.5)
    sols = [vlm.solve(c.ac, c.state41.with_(alpha=math.radians(a), delta_e=0.0),
                      lattice=c.lat) for a in al]
    return pd.DataFrame({"alpha_deg": al, "CL": [s.CL for s in sols],
                         "Cm": [s.Cm for s in sols]})


def figure_4_3_4():
    """Figures 4.3 and 4.4: aircraft CL and Cm (about the CG) against alpha [deg],
    delta_e = 0; the published and Tornado linear models of Table 4.2; dotted red: the
    quoted stall angle."""
    plt = _plt()
    c = context()
    sw = alpha_sweep()
    al = np.radians(sw.alpha_deg)
    fig, axs = plt.subplots(1, 2, figsize=(11, 4))
    for col, style, lab in (("published", "k--", "published"), ("tornado", "C1:", "Tornado")):
        k = c.coef[col]
        axs[0].plot(sw.alpha_deg, k["CL0"] + k["CL_alpha"] * al, style,
                    label=f"Table 4.2, {lab} (linear)")
        axs[1].plot(sw.alpha_deg, k["Cm0"] + k["Cm_alpha"] * al, style,
                    label=f"Table 4.2, {lab} (linear)")
    axs[0].plot(sw.alpha_deg, sw.CL, "C0o-", ms=4, label="VLM (ours)")
    axs[1].plot(sw.alpha_deg, sw.Cm, "C0o-", ms=4, label="VLM (ours)")
    for ax, lab in zip(axs, ("lift coefficient $C_L$ [-]", "pitching moment $C_m$ about "
                             "the CG [-]"), strict=True):
        ax.axvline(data.quoted("alpha_stall_deg").value, color="C3", lw=0.8, ls=":")
        ax.set_xlabel("angle of attack α [deg]")
        ax.set_ylabel(lab)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Figures 4.3 and 4.4: $C_L$ and $C_m$ against α (δe = 0, V = {c.V:.0f} "
                 f"m/s, h = {c.h:.0f} m)")
    fig.tight_layout()
    return fig


def table_4_2(ctx=None) -> pd.DataFrame:
    """Table 4.2: longitudinal coefficients at the Table 4.1 state beside the published
    and Tornado columns (signed relative differences [%])."""
    c = _ctx(ctx)
    return report.longitudinal_table(c.ac, c.state41, d=c.d41)


def table_4_3(ctx=None) -> pd.DataFrame:
    """Table 4.3: lateral derivatives at the Table 4.1 state (body axes, per rad)."""
    c = _ctx(ctx)
    return report.lateral_table(c.ac, c.state41, d=c.d41)


@lru_cache(maxsize=1)
def table_4_3b() -> pd.DataFrame:
    """Table 4.3b (not in the dissertation): sideslip and rudder derivatives of the
    :data:`LATERAL_VARIANTS` at the Table 4.1 state."""
    c = context()
    rows = {}
    for name, kw in LATERAL_VARIANTS.items():
        dz = vlm.linearize(citation_v(**kw), c.state41, inputs=("beta", "delta_r")).coef
        rows[name] = {"CY_beta": dz.loc["CY", "beta"], "Cl_beta": dz.loc["Cl", "beta"],
                      "Cn_beta": dz.loc["Cn", "beta"], "CY_dr": dz.loc["CY", "delta_r"],
                      "Cn_dr": dz.loc["Cn", "delta_r"]}
    return pd.DataFrame(rows).T


@lru_cache(maxsize=1)
def table_4_3c(hb: float = 1e-4) -> pd.DataFrame:
    """Table 4.3c: sideslip derivatives of the default model by surface (each surface's
    panel forces; central differences with beta = +-hb rad)."""
    c = context()
    bp = report.surface_breakdown(vlm.solve(c.ac, c.state41.with_(beta=hb), lattice=c.lat))
    bm = report.surface_breakdown(vlm.solve(c.ac, c.state41.with_(beta=-hb), lattice=c.lat))
    return ((bp - bm) / (2 * hb))[["CY", "Cl", "Cn"]]


def lateral_summary() -> dict:
    """Numbers for the Sec. 4.1.4 prose: distance [mm] of the single-partition fin's
    nearest collocation row from the tail's root vortex lines."""
    c = context()
    lat1 = vlm.build_lattice(citation_v(fin_split=False))
    zc = lat1.C[lat1.surface == lat1.surface_names.index("vtail"), 2]
    return {"gap_mm": 1000 * float(np.min(np.abs(zc - c.ac.surface("htail").apex[2])))}
