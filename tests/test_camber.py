"""Tests of vcwing.camber: NACA mean lines, actuation, spanwise law, flaps, Table 5.2."""

import numpy as np
import pytest

from vcwing import camber as cb
from vcwing import data

X = np.linspace(0.0, 1.0, 2001)


def t52_columns():
    """Published Table 5.2: delta_a [deg], aileron max camber [%c], delta_c, variable [%c]."""
    df = data.table("5.2")
    return (df["delta_a_deg"].to_numpy(float), df["camber_aileron"].to_numpy(float),
            df["delta_c"].to_numpy(float), df["camber_variable"].to_numpy(float))


# ------------------------------------------------------------------ standard 5-digit line
def test_standard_23012_maximum():
    """Abbott & von Doenhoff 23012: 1.839 %c at x = 0.1499 (to 0.0005 %c, 1e-4 c)."""
    mc = cb.max_camber(0.0)
    assert mc.percent == pytest.approx(1.839, abs=5e-4)
    assert mc.x == pytest.approx(0.1499, abs=1e-4)
    # the exact maximum is the maximum of a fine sampling
    z = cb.naca5_camber(X)
    assert z.max() == pytest.approx(mc.value, abs=1e-8)
    assert X[np.argmax(z)] == pytest.approx(mc.x, abs=1e-3)


def test_standard_line_is_c1_continuous_at_m():
    m = cb.NACA23012.m
    e = 1e-9
    zl, zr = cb.naca5_camber([m - e, m + e])
    sl, sr = cb.naca5_slope([m - e, m + e])
    assert zl == pytest.approx(zr, abs=1e-8)
    assert sl == pytest.approx(sr, abs=1e-7)
    # zero slope at the maximum (Eq 3.7 is the zero of Eq 3.6a)
    assert cb.naca5_slope(cb.naca5_max_camber_position(m)) == pytest.approx(0, abs=1e-12)


def test_slope_is_derivative_of_camber():
    for form in cb.FORMS:
        x = np.linspace(0.01, 0.99, 97)
        x = x[np.abs(x - 0.15) > 0.01]  # away from the printed jump
        h = 1e-6
        num = (cb.naca5_camber(x + h, 0.3, form=form)
               - cb.naca5_camber(x - h, 0.3, form=form)) / (2 * h)
        assert np.allclose(num, cb.naca5_slope(x, 0.3, form=form), atol=1e-6)


def test_ends_and_table_3_2_defaults():
    t = data.table("3.2").set_index("parameter")["value"]
    vals = {name: float(t[name]) for name in ("p", "m", "k")}
    assert cb.NACA23012.p == pytest.approx(vals["p"])
    assert cb.NACA23012.m == pytest.approx(vals["m"])
    assert cb.NACA23012.k == pytest.approx(vals["k"])
    for form in cb.FORMS:
        assert cb.naca5_camber([0.0, 1.0], 1.7, form=form) == pytest.approx([0, 0], abs=1e-15)


def test_defining_relations_reproduce_tabulated_constants():
    """m from p = m(1 - sqrt(m/3)), k from design cl 0.3: A&vD rounding (0.1 %, 0.3 %)."""
    par = cb.naca5_parameters(0.15, cl_design=0.3)
    assert par.m == pytest.approx(cb.NACA23012.m, rel=1e-3)
    assert par.k == pytest.approx(cb.NACA23012.k, rel=3e-3)
    assert cb.naca5_max_camber_position(par.m) == pytest.approx(0.15, abs=1e-12)


def test_thin_airfoil_design_cl_scales_with_delta_k():
    """Camber actuation k' = k(1 + dk) scales the mean line linearly (Eq 3.8)."""
    for form in cb.FORMS:
        z0 = cb.naca5_camber(X, 0.0, form=form)
        for dk in (-1.0, -0.4, 1.3, 2.25):
            assert np.allclose(cb.naca5_camber(X, dk, form=form), (1 + dk) * z0, atol=1e-15)
    assert np.all(cb.naca5_camber(X, -1.0) == 0)


def test_broadcast_per_strip():
    dk = np.array([[0.0], [1.0], [-2.0]])
    z = cb.naca5_camber(X, dk)
    assert z.shape == (3, X.size)
    assert np.allclose(z[1], 2 * z[0]) and np.allclose(z[2], -z[0])


# ------------------------------------------------------------------ printed form
def test_printed_form_jump_at_p():
    p, m, k = cb.NACA23012.p, cb.NACA23012.m, cb.NACA23012.k
    e = 1e-12
    zl, zr = cb.naca5_camber([p, p + e], form="printed")
    assert zr - zl == pytest.approx(k / 6 * m**3 * (1 - p) - zl, abs=1e-9)
    assert 100 * (zr - zl) == pytest.approx(1.877 - 1.839, abs=2e-3)
    # identical to the standard line ahead of p
    xa = X[X <= p]
    assert np.array_equal(cb.naca5_camber(xa, form="printed"), cb.naca5_camber(xa))


def test_printed_sampled_maximum_and_exact_supremum():
    mc = cb.max_camber(0.0, form="printed", method="sampled")
    assert mc.percent == pytest.approx(1.855, abs=5e-4) and mc.x == pytest.approx(0.16)
    sup = cb.max_camber(0.0, form="printed", method="exact")
    assert sup.x == pytest.approx(cb.NACA23012.p)
    z = cb.naca5_camber(X, form="printed")
    assert z.max() <= sup.value + 1e-15 and z.max() > sup.value - 1e-4


def test_standard_form_rejects_inconsistent_p():
    cb.naca5_camber(X, p=0.15)  # Table 3.2's p is consistent with m = 0.2025
    with pytest.raises(ValueError, match="p = 0.3"):
        cb.naca5_camber(X, p=0.3)
    cb.naca5_camber(X, p=0.3, form="printed")  # Figure 3.5


# ------------------------------------------------------------------ Table 5.2
def test_table_5_2_variable_camber_column():
    """Printed form sampled on 0:0.01:1 gives 1.855(1 + dc), to 0.05 %c (Table 5.2)."""
    _, _, dc, pub = t52_columns()
    ours = cb.max_camber(dc, form="printed", method="sampled").percent
    assert np.max(np.abs(ours - pub)) < 0.05
    assert np.allclose(ours, ours[0] * (1 + dc))
    # the standard line is 0.88 % lower (1.839 vs 1.855): more than the tolerance at dc >= 1
    std = cb.max_camber(dc).percent
    assert np.allclose(std / ours, 1.839 / 1.855, rtol=5e-4)


def test_table_5_2_aileron_column_is_sheared_te_drop():
    """0.32c sheared flap, hinge 0.68c: max |z| = 0.32 tan(da) for da > 0, to 0.05 %c."""
    da_deg, pub, _, _ = t52_columns()
    da = np.radians(da_deg)
    ours = cb.max_camber(0.0, form="printed", method="sampled", flap_hinge=0.68,
                         flap_delta=da)
    assert np.max(np.abs(ours.percent - pub)) < 0.05
    # the hypothesis of the notes: trailing-edge drop, base camber irrelevant
    on = da > 0
    assert np.allclose(ours.value[on], 0.32 * np.tan(da[on]), atol=1e-12)
    assert np.all(ours.x[on] == 1.0)
    # a rigidly rotated flap does not reproduce the column (off by 1.4 %c at 25 deg)
    rot = cb.max_camber(0.0, form="printed", method="sampled", flap_hinge=0.68,
                        flap_delta=da, flap_model="rotated")
    assert np.max(np.abs(rot.percent - pub)) > 1.0
    # antisymmetric: a trailing-edge-up deflection gives the opposite camber
    neg = cb.max_camber(0.0, form="printed", method="sampled", flap_hinge=0.68,
                        flap_delta=-da[on])
    assert np.allclose(neg.value, -ours.value[on])


def test_deflected_chord_reference_smaller_than_te_drop():
    da = np.radians([5.0, 25.0])
    d = cb.max_camber(0.0, flap_hinge=0.68, flap_delta=da, reference="deflected_chord")
    # small-angle estimate: camber at the hinge = z_b(h) + h (1 - h) tan(da)
    zb = cb.naca5_camber(0.68)
    est = (zb + 0.68 * 0.32 * np.tan(da)) / np.sqrt(1 + (0.32 * np.tan(da)) ** 2)
    assert np.allclose(d.value, est, rtol=0.02)
    assert np.all(d.x == pytest.approx(0.68, abs=1e-3))


def test_flap_deflection_inverse():
    for model in cb.FLAP_MODELS:
        delta = cb.flap_deflection_for_max_camber(0.06, 0.68, model=model)
        drop = -cb.flap_camber(1.0, 0.68, delta, model=model)
        assert drop == pytest.approx(0.06, abs=1e-14)
    assert np.degrees(cb.flap_deflection_for_max_camber(0.06, 0.68)) == pytest.approx(
        10.62, abs=0.01)


# ------------------------------------------------------------------ delta_k limits
def test_delta_k_limits():
    lo, hi = cb.delta_k_limits(form="printed")  # exact 6 %c limit, sampled as Tornado
    assert hi == pytest.approx(2.234, abs=5e-4) and lo == pytest.approx(-4.234, abs=5e-4)
    assert cb.max_camber(hi, form="printed", method="sampled", limit="exact").value == \
        pytest.approx(0.06, abs=1e-12)
    lo_s, hi_s = cb.delta_k_limits(form="standard")
    assert hi_s == pytest.approx(2.263, abs=5e-4)
    assert cb.max_camber(hi_s, limit="exact").value == pytest.approx(0.06, abs=1e-12)
    assert cb.max_camber(lo_s, limit="exact").value == pytest.approx(-0.06, abs=1e-12)
    with pytest.raises(ValueError, match="outside"):
        cb.max_camber(hi_s + 1e-6, limit="exact")
    assert cb.delta_k_limits(limit="published") == (-4.25, 2.25)
    # the published 2.25 passes the published range but exceeds 6 %c in the printed form
    cb.check_delta_k(2.25)
    with pytest.raises(ValueError, match="2.25"):
        cb.check_delta_k(2.25, limit="exact", form="printed")
    cb.check_delta_k(2.25, limit="exact", form="standard", method="exact")


@pytest.mark.parametrize("bad", [2.3, -4.3, [0.0, 5.0]])
def test_out_of_range_delta_k(bad):
    with pytest.raises(ValueError, match=r"delta_k .* outside .*\[-4.2500, 2.2500\]"):
        cb.naca5_camber(X, bad)
    with pytest.raises(ValueError, match="delta_k"):
        cb.max_camber(bad)


def test_nan_and_bad_x():
    for bad in (np.nan, np.inf):
        with pytest.raises(ValueError, match="delta_k must be finite"):
            cb.naca5_camber(X, bad)
        with pytest.raises(ValueError, match="x must be finite"):
            cb.naca5_camber([0.1, bad])
    for bad in (-0.01, 1.01):
        with pytest.raises(ValueError, match=r"x \(chord fraction\) must lie in \[0, 1\]"):
            cb.naca5_slope([0.5, bad])
        with pytest.raises(ValueError, match="x"):
            cb.naca4_camber(bad, 0.02, 0.4)
    with pytest.raises(ValueError, match="form"):
        cb.naca5_camber(X, form="textbook")
    with pytest.raises(ValueError, match="method"):
        cb.max_camber(0.0, method="guess")


# ------------------------------------------------------------------ NACA 4-digit
def test_naca4_mean_line():
    m, p = cb.naca4_parameters("2412")
    assert (m, p) == (0.02, 0.4)
    z = cb.naca4_camber(X, m, p)
    assert z.max() == pytest.approx(m, abs=1e-9) and X[np.argmax(z)] == pytest.approx(p)
    e = 1e-9
    s = cb.naca4_slope([p - e, p + e], m, p)
    assert s[0] == pytest.approx(s[1], abs=1e-6)
    h = 1e-6
    xs = np.linspace(0.05, 0.95, 19)
    num = (cb.naca4_camber(xs + h, m, p) - cb.naca4_camber(xs - h, m, p)) / (2 * h)
    assert np.allclose(num, cb.naca4_slope(xs, m, p), atol=1e-7)
    assert np.all(cb.naca4_camber(X, *cb.naca4_parameters("0012")) == 0)
    with pytest.raises(ValueError, match="designation"):
        cb.naca4_parameters("23012")


# ------------------------------------------------------------------ spanwise law
def test_spanwise_delta_k_eq_3_10():
    b0, bf, s = 1.0, 5.0, 8.5
    y = np.array([-8.5, -5.0, -3.0, -1.0, -0.5, 0.0, 0.5, 1.0, 3.0, 5.0, 7.0, 8.5])
    dk = cb.spanwise_delta_k(y, 2.0, b0, bf, s)
    assert np.allclose(dk, [-2, -2, -1, 0, 0, 0, 0, 0, 1, 2, 2, 2])
    # antisymmetry, linearity in delta_c, continuity at b0 and bf
    yy = np.linspace(-s, s, 1001)
    d = cb.spanwise_delta_k(yy, 1.5, b0, bf, s)
    assert np.allclose(d, -d[::-1])
    assert np.allclose(cb.spanwise_delta_k(yy, 3.0, b0, bf, s), 2 * d)
    assert np.max(np.abs(np.diff(d))) <= 1.5 / (bf - b0) * (yy[1] - yy[0]) + 1e-12
    sym = cb.spanwise_delta_k(yy, 1.5, b0, bf, s, mode="symmetric")
    assert np.allclose(sym, sym[::-1]) and np.allclose(sym, np.abs(d))


def test_spanwise_bad_input():
    with pytest.raises(ValueError, match="b0"):
        cb.spanwise_delta_k(1.0, 1.0, 5.0, 1.0, 8.5)
    with pytest.raises(ValueError, match="semispan"):
        cb.spanwise_delta_k(9.0, 1.0, 1.0, 5.0, 8.5)
    with pytest.raises(ValueError, match="y must be finite"):
        cb.spanwise_delta_k(np.nan, 1.0, 1.0, 5.0, 8.5)
    with pytest.raises(ValueError, match="mode"):
        cb.spanwise_delta_k(1.0, 1.0, 1.0, 5.0, 8.5, mode="left")


# ------------------------------------------------------------------ flaps
def test_flap_models():
    h, d = 0.7, np.radians(20.0)
    dz = cb.flap_camber(X, h, d)
    assert np.all(dz[X <= h] == 0)
    assert dz[-1] == pytest.approx(-(1 - h) * np.tan(d))
    assert cb.flap_camber(1.0, h, d, model="rotated") == pytest.approx(-(1 - h) * np.sin(d))
    s = cb.flap_slope(X, h, d)
    assert np.all(s[X > h] == pytest.approx(-np.tan(d))) and np.all(s[X <= h] == 0)
    # rotated flap keeps its length; sheared keeps x
    z0 = cb.naca5_camber(X)
    Xr, Zr = cb.flap_geometry(X, z0, h, d, model="rotated")
    aft = X >= h
    seg = np.hypot(np.diff(Xr[aft]), np.diff(Zr[aft])).sum()
    seg0 = np.hypot(np.diff(X[aft]), np.diff(z0[aft])).sum()
    assert seg == pytest.approx(seg0, rel=1e-12)
    Xs, Zs = cb.flap_geometry(X, z0, h, d)
    assert np.array_equal(Xs, X) and np.allclose(Zs, z0 + dz)


def test_mean_line_slope_with_flap():
    h, d = 0.68, np.radians(10.0)
    x = np.array([0.3, 0.8, 0.95])
    s0 = cb.naca5_slope(x)
    ss = cb.mean_line_slope(x, flap_hinge=h, flap_delta=d)
    sr = cb.mean_line_slope(x, flap_hinge=h, flap_delta=d, flap_model="rotated")
    assert ss[0] == s0[0] == sr[0]
    assert np.allclose(ss[1:], s0[1:] - np.tan(d))
    # rotated: the local slope angle is turned by exactly -delta
    assert np.allclose(np.arctan(sr[1:]) - np.arctan(s0[1:]), -d)
    # check against the rotated geometry numerically
    xs = np.linspace(0.75, 0.99, 200)
    Xr, Zr = cb.mean_line(xs, flap_hinge=h, flap_delta=d, flap_model="rotated")
    num = np.gradient(Zr, Xr)
    ana = cb.mean_line_slope(xs, flap_hinge=h, flap_delta=d, flap_model="rotated")
    assert np.allclose(num[2:-2], ana[2:-2], atol=1e-6)


@pytest.mark.parametrize("hinge", [0.0, 1.0, -0.2, 1.5, np.nan])
def test_bad_hinge(hinge):
    with pytest.raises(ValueError, match="hinge"):
        cb.flap_camber(X, hinge, 0.1)


def test_bad_flap_delta_and_model():
    with pytest.raises(ValueError, match="delta"):
        cb.flap_camber(X, 0.7, np.pi / 2)
    with pytest.raises(ValueError, match="delta"):
        cb.flap_slope(X, 0.7, np.nan)
    with pytest.raises(ValueError, match="model"):
        cb.flap_camber(X, 0.7, 0.1, model="split")
    with pytest.raises(ValueError, match="reference"):
        cb.max_camber(0.0, flap_hinge=0.7, flap_delta=0.1, reference="mean")


def test_actuated_parameters_eq_3_5():
    par = cb.actuated_parameters(0.5, "m")
    assert par.m == pytest.approx(1.5 * cb.NACA23012.m)
    assert (par.p, par.k) == (cb.NACA23012.p, cb.NACA23012.k)
    with pytest.raises(ValueError, match="parameter"):
        cb.actuated_parameters(0.5, "q")


def test_thickness_and_profile():
    """NACA 00t thickness: maximum t at x = 0.30 (to 0.1 %); profile encloses the mean line."""
    yt = cb.naca_thickness(X, 0.12)
    assert 2 * yt.max() == pytest.approx(0.12, rel=1e-3)
    assert X[np.argmax(yt)] == pytest.approx(0.30, abs=0.01)
    assert cb.naca_thickness(1.0, 0.12, closed_te=True) == pytest.approx(0, abs=1e-4)
    xu, zu, xl, zl = cb.naca5_profile(X, 0.12)
    assert np.allclose(0.5 * (xu + xl), X) and np.allclose(0.5 * (zu + zl), cb.naca5_camber(X))
    assert np.all(zu >= zl)
    with pytest.raises(ValueError, match="t "):
        cb.naca_thickness(X, 0.0)
