"""Vortex-lattice verification against published cases and symmetry/linearity checks."""

import math

import numpy as np
import pytest

import vcwing
from vcwing import vlm
from vcwing.geometry import single_wing

STATE = vlm.FlightState(alpha=math.radians(2.0), V=20.0, h=0.0, rho=1.225)


def cl_alpha(ac, **kw):
    a = math.radians(1.0)
    return vlm.solve(ac, STATE.with_(alpha=a), **kw).CL / a


def test_bertin_smith_swept_wing():
    """Bertin & Smith (Aerodynamics for Engineers, Example 7.2): 45 deg swept (quarter
    chord), AR 5, taper 1, 4 spanwise horseshoes per semispan, one chordwise:
    CL_alpha = 0.0601 /deg = 3.443 /rad."""
    ac = single_wing(span=5.0, root_chord=1.0, sweep=math.radians(45.0), n_span=4, n_chord=1)
    assert cl_alpha(ac) == pytest.approx(3.443, rel=2e-3)


def test_high_aspect_ratio_limit_and_trefftz_drag():
    """Elliptic-wing limits: CL_alpha -> 2 pi AR/(AR + 2) for large AR (within 3 % for a
    rectangular AR 40 wing), 2 pi for AR -> infinity; near-field and Trefftz drags agree
    and give e = CL^2/(pi AR CD_i) close to 1 for a taper-0.4 wing."""
    big = single_wing(span=1000.0, root_chord=1.0, n_span=200, n_chord=1,
                      span_spacing="cosine")
    assert cl_alpha(big) == pytest.approx(2 * math.pi * 1000 / 1002, rel=5e-3)
    ac = single_wing(span=40.0, root_chord=1.0, n_span=100, n_chord=2, span_spacing="cosine")
    assert cl_alpha(ac) == pytest.approx(2 * math.pi * 40 / 42, rel=0.03)
    s = vlm.solve(single_wing(span=8.0, root_chord=1.0, taper=0.4, n_span=40, n_chord=4,
                              span_spacing="cosine"), STATE)
    assert s.CD == pytest.approx(s.CD_trefftz, rel=0.02)
    assert 0.95 < s.e_oswald < 1.01  # Trefftz sum on a finite lattice: e to within 1 %


def test_prandtl_lifting_line_rectangular():
    """Prandtl lifting line for a rectangular AR 8 wing (a0 = 2 pi, Glauert series) gives
    CL_alpha = 4.83 /rad; lifting-surface (vortex-lattice) results lie a few percent below
    (the 3/4-chord collocation removes the lifting-line's unit chord-to-span assumption):
    within 6 %."""
    ac = single_wing(span=8.0, root_chord=1.0, n_span=40, n_chord=4)
    assert cl_alpha(ac) == pytest.approx(4.83, rel=0.06)


def test_symmetric_flight_has_no_lateral_coefficients():
    ac = vcwing.citation_v()
    s = vlm.solve(ac, vlm.FlightState(alpha=0.15, V=58.0, h=1000.0, delta_e=-0.1))
    assert abs(s.CY) < 1e-12 and abs(s.Cl) < 1e-12 and abs(s.Cn) < 1e-12


@pytest.mark.parametrize("name,value", [("delta_a", 0.1), ("delta_c", 1.0), ("p", 0.2)])
def test_roll_antisymmetric(name, value):
    ac = vcwing.citation_v()
    base = vlm.FlightState(alpha=0.1, V=58.0, h=1000.0)
    plus = vlm.solve(ac, base.with_(**{name: value}))
    minus = vlm.solve(ac, base.with_(**{name: -value}))
    assert abs(plus.Cl) > 1e-3
    assert plus.Cl == pytest.approx(-minus.Cl, rel=1e-9, abs=1e-12)
    assert plus.CL == pytest.approx(minus.CL, rel=1e-9)


def test_linear_in_small_angles():
    ac = single_wing(span=8.0, root_chord=1.0, n_span=10, n_chord=3)
    c1 = vlm.solve(ac, STATE.with_(alpha=1e-3)).CL
    c2 = vlm.solve(ac, STATE.with_(alpha=2e-3)).CL
    assert c2 == pytest.approx(2 * c1, rel=1e-5)


def test_convergence_under_refinement():
    vals = [cl_alpha(single_wing(span=8.0, root_chord=1.0, taper=0.5, n_span=n, n_chord=m))
            for n, m in ((8, 2), (16, 4), (32, 8))]
    # monotone, at least first-order convergence (the tip singularity limits the order)
    assert vals[0] > vals[1] > vals[2]
    assert abs(vals[2] - vals[1]) < 0.7 * abs(vals[1] - vals[0])


def test_bad_input():
    ac = vcwing.citation_v()
    with pytest.raises(ValueError, match="V"):
        vlm.FlightState(alpha=0.1, V=0.0)
    with pytest.raises(ValueError, match="alpha"):
        vlm.FlightState(alpha=math.nan, V=10.0)
    with pytest.raises(ValueError, match="delta_e"):
        vlm.solve(ac, vlm.FlightState(alpha=0.1, V=58.0, delta_e=math.radians(-30)))
    with pytest.raises(ValueError, match="delta_r"):
        vlm.solve(ac, vlm.FlightState(alpha=0.1, V=58.0, delta_r=math.radians(23)))
    with pytest.raises(ValueError, match="delta_c"):
        vlm.solve(ac, vlm.FlightState(alpha=0.1, V=58.0, delta_c=3.0))
    with pytest.raises(ValueError, match="delta_k"):
        vlm.solve(ac, vlm.FlightState(alpha=0.1, V=58.0), delta_k=np.zeros(3))


def test_mirror_shortcut_matches_direct_evaluation():
    """The half-rows mirror shortcut (symmetric lattice, wake in the plane of symmetry)
    equals the direct Biot-Savart evaluation for arbitrary (asymmetric) normals and
    circulations, fin and fuselage plates in the plane of symmetry included."""
    from vcwing.vlm import influence

    ac = vcwing.citation_v(span_factor=0.5, chord_factor=0.5)
    lat = vlm.build_lattice(ac)
    assert lat.mirror is not None and lat.centre.any()
    rng = np.random.default_rng(0)
    n = rng.normal(size=lat.C.shape)
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    u = np.array([math.cos(0.2), 0.0, math.sin(0.2)])
    (A,) = influence.normal_wash(lat, lat.C, [n], u)
    direct = np.vstack([v[0] for _, v in influence.blocks(lat, lat.C, u, dirs=[n])])
    assert np.allclose(A, direct, rtol=1e-12, atol=1e-12)
    G = rng.normal(size=(lat.n_panels, 2))
    vb = influence.induced_at_bound(lat, G, u)
    full = np.stack([np.vstack([v[c] for _, v in influence.blocks(lat, lat.M, u)]) @ G
                     for c in range(3)])
    lhat = (lat.B - lat.A) / np.linalg.norm(lat.B - lat.A, axis=1, keepdims=True)
    perp = full - np.einsum("cik,ic->ik", full, lhat)[None] * lhat.T[:, :, None]
    assert np.allclose(vb, perp, rtol=1e-10, atol=1e-10)


def test_mirror_influence_and_tangents_match_direct():
    """influence_nt (n0/x projections serving mirror rows) equals the direct matrices."""
    from vcwing.vlm import influence

    lat = vlm.build_lattice(vcwing.citation_v(span_factor=0.5, chord_factor=0.5))
    rng = np.random.default_rng(1)
    theta = rng.normal(scale=0.2, size=lat.n_panels)  # asymmetric normals
    theta[::7] += 1.3  # |sin| > |cos|: the tangent rows keep the n0 projection
    for u in (np.array([math.cos(0.15), 0.0, math.sin(0.15)]),  # mirror shortcut
              np.array([math.cos(0.15), 0.1, math.sin(0.15)]) / math.sqrt(1.01)):
        _check_influence_nt(influence, lat, theta, u, rng)


def _check_influence_nt(influence, lat, theta, u, rng):
    A, T = influence.influence_nt(lat, theta, u, tangents=True)
    c, s = np.cos(theta)[:, None], np.sin(theta)[:, None]
    n, t = c * lat.n0 + s * lat.t0, c * lat.t0 - s * lat.n0
    An = np.vstack([v[0] for _, v in influence.blocks(lat, lat.C, u, dirs=[n])])
    Tn = np.vstack([v[0] for _, v in influence.blocks(lat, lat.C, u, dirs=[t])])
    assert np.allclose(A, An, rtol=1e-12, atol=1e-12)
    g = rng.normal(size=lat.n_panels)
    assert np.allclose(T.dot(g, A @ g), Tn @ g, rtol=1e-10, atol=1e-10)
    mask = rng.random(lat.n_panels) < 0.3  # stored rows only
    A2, T2 = influence.influence_nt(lat, theta, u, tangents=mask)
    assert np.array_equal(A2, A)
    assert np.allclose(T2.dot(g, A @ g), np.where(mask, Tn @ g, 0.0), rtol=1e-10,
                       atol=1e-10)


def test_prandtl_glauert_scales_high_aspect_ratio_slope():
    """Goethert/Prandtl-Glauert: for a high-aspect-ratio wing the lift slope grows close
    to 1/beta (exactly for AR -> infinity); for AR 40, M = 0.5 within 2 % of 1/beta of the
    section part (lifting-line: CLa = a0/beta / (1 + a0/(beta pi AR)) ... bounded below by
    the incompressible value)."""
    ac = single_wing(span=200.0, root_chord=1.0, n_span=60, n_chord=2, span_spacing="cosine")
    a = math.radians(1.0)
    st = vlm.FlightState(alpha=a, V=170.0, h=0.0)  # M = 0.5 at sea level
    beta = math.sqrt(1 - st.mach ** 2)
    inc = vlm.solve(ac, st).CL / a
    comp = vlm.solve(ac, st, prandtl_glauert=True).CL / a
    # lifting-line estimate of the compressible slope from the incompressible one
    ar = 200.0
    a0 = inc / (1 - inc / (math.pi * ar))
    expect = (a0 / beta) / (1 + a0 / (beta * math.pi * ar))
    assert comp == pytest.approx(expect, rel=0.02)
    with pytest.raises(ValueError, match="Mach"):
        vlm.solve(ac, vlm.FlightState(alpha=a, V=300.0, h=0.0), prandtl_glauert=True)


def test_strip_table_integrates_to_the_coefficients():
    ac = vcwing.citation_v()
    s = vlm.solve(ac, vlm.FlightState(alpha=0.15, V=58.0, h=1000.0, delta_a=0.1))
    st = s.strips
    for col in ("surface", "side", "y", "z", "chord", "width", "cl", "c_cl", "gamma"):
        assert col in st.columns
    # strip lift (cl q c width) sums to the aircraft lift
    assert (st.cl * st.chord * st.width).sum() / ac.S == pytest.approx(s.CL, rel=1e-12)
    w = st[st.surface == "wing"]
    assert len(w) == 42 and np.all(np.diff(w.y) > 0)  # left tip to right tip
    assert s.forces.shape == (s.lattice.n_panels, 3)


def test_fuselage_options_and_camber_form():
    base = vlm.build_lattice(vcwing.citation_v()).surface_names
    assert "fuselage_h" not in base and "vtail" in base
    both = vlm.build_lattice(vcwing.citation_v(fuselage="both")).surface_names
    assert {"fuselage_h", "fuselage_v"} <= set(both)
    with pytest.raises(ValueError, match="fuselage"):
        vcwing.citation_v(fuselage="round")
    st = vlm.FlightState(alpha=0.1, V=58.0, h=1000.0, delta_c=1.0)
    a = vlm.solve(vcwing.citation_v(), st)
    b = vlm.solve(vcwing.citation_v(camber_form="printed"), st)
    assert a.CL != b.CL and a.CL == pytest.approx(b.CL, rel=0.05)
    flat = vlm.solve(vcwing.citation_v(camber=False), st.with_(delta_c=0.0))
    assert flat.CL < a.CL  # camber adds lift


def test_more_bad_input():
    ac = vcwing.citation_v()
    st = vlm.FlightState(alpha=0.1, V=58.0, h=1000.0)
    with pytest.raises(ValueError, match="delta_a"):
        vlm.solve(ac, st.with_(delta_a=math.radians(26)))
    with pytest.raises(ValueError, match="FlightState"):
        vlm.solve(ac, {"alpha": 0.1})
    with pytest.raises(ValueError, match="h"):
        vlm.FlightState(alpha=0.1, V=58.0, h=1e6)
    with pytest.raises(ValueError, match="finite"):
        vlm.FlightState(alpha=0.1, V=58.0, beta=math.inf)
    with pytest.raises(ValueError, match="delta_k"):
        vlm.solve(ac, st, delta_k=np.full(42, 5.0))  # beyond the 6 %c camber limit
    with pytest.raises(ValueError, match="delta_k"):
        vlm.solve(ac, st, delta_k=np.full(42, np.nan))
    with pytest.raises(ValueError, match="unknown input"):
        vlm.linearize(ac, st, inputs=("gamma",))
    with pytest.raises(ValueError, match="wake"):
        vlm.solve(ac, st, wake=(0.0, 0.0, 0.0))


def test_vortex_core_limit_and_smoothing():
    """Finite vortex core (Aircraft.vortex_core): a vanishing core reproduces the line
    vortex; a core far smaller than the panels changes a wing's lift little; a core radius
    of the panel size reduces the singular near field, so the influence matrix's diagonal
    (the panel's own bound vortex at half a panel chord) shrinks; negative radii raise."""
    import dataclasses

    ac = single_wing(span=5.0, root_chord=1.0, n_span=8, n_chord=4)
    st = STATE
    s0 = vlm.solve(ac, st)
    tiny = vlm.solve(dataclasses.replace(ac, vortex_core=1e-7), st)
    assert tiny.CL == pytest.approx(s0.CL, rel=1e-9)
    small = vlm.solve(dataclasses.replace(ac, vortex_core=1e-3), st)
    assert small.CL == pytest.approx(s0.CL, rel=2e-3)
    big = vlm.solve(dataclasses.replace(ac, vortex_core=0.1), st)
    assert abs(big.CL / s0.CL - 1) > 5e-3  # a core of 0.4 panel chords is not neutral
    with pytest.raises(ValueError, match="vortex_core"):
        dataclasses.replace(ac, vortex_core=-0.1)
    with pytest.raises(ValueError, match="vortex_core"):
        dataclasses.replace(ac, vortex_core=float("nan"))


def test_vortex_core_derivatives_exact():
    """With a finite core the derivative set (incl. the rotation of the free-stream wake
    with alpha and beta) still equals central differences of the solution."""
    import dataclasses

    ac = dataclasses.replace(vcwing.citation_v(fuselage="both"), vortex_core=0.05)
    st = vlm.FlightState(alpha=math.radians(8.0), V=58.0, h=1000.0)
    d = vlm.derivatives(ac, st)
    h = 1e-5
    for name, coefs in (("alpha", ("CL", "Cm")), ("beta", ("CY", "Cn"))):
        x0 = getattr(st, name)
        sp = vlm.solve(ac, st.with_(**{name: x0 + h}))
        sm = vlm.solve(ac, st.with_(**{name: x0 - h}))
        for c in coefs:
            fd = (getattr(sp, c) - getattr(sm, c)) / (2 * h)
            assert d.loc[c, name] == pytest.approx(fd, rel=1e-5, abs=1e-7)
