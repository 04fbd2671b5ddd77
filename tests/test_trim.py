"""Level-flight trim (Eq 4.1, Table 4.1)."""

import math

import pytest

import vcwing
from vcwing import data, trim, vlm


def coefficients(column):
    t = data.table("4.2").set_index("derivative")[column]
    return {k: t[k] for k in trim.LINEAR_KEYS}


def test_linear_trim_reproduces_dissertation():
    """Eq 4.1 with the Tornado column of Table 4.2 gives the Table 4.1 state (alpha 10.39,
    delta_e -10.48 deg; the coefficients are rounded: 0.02 deg); the published column
    gives 9.78 / -17.52 deg (Sec. 4.1.3)."""
    ac = vcwing.citation_v()
    t41 = data.table("4.1").set_index("parameter")["value"]
    tr = trim.level_flight(ac, t41["m"], t41["V"], t41["h"], method="linear",
                           coefficients=coefficients("tornado"))
    assert tr.alpha_deg == pytest.approx(t41["alpha_deg"], abs=0.02)
    assert tr.delta_e_deg == pytest.approx(t41["delta_e_deg"], abs=0.03)
    assert tr.CL_required == pytest.approx(1.064, abs=1e-3)  # reading notes item 5
    pub = trim.level_flight(ac, t41["m"], t41["V"], t41["h"], method="linear",
                            coefficients=coefficients("published"))
    assert pub.alpha_deg == pytest.approx(9.776, abs=0.03)
    assert pub.delta_e_deg == pytest.approx(-17.52, abs=0.05)


def test_vlm_trim_balances_lift_and_moment():
    ac = vcwing.citation_v(span_factor=0.5, chord_factor=0.5)
    tr = trim.level_flight(ac, 6895.0, 58.0, 1000.0)
    check = vlm.solve(ac, tr.state)  # independent re-solve
    assert check.CL == pytest.approx(tr.CL_required, abs=1e-8)
    assert abs(check.Cm) < 1e-8
    assert 0.1 < tr.alpha < 0.2 and tr.delta_e < 0  # nose-up trim, trailing edge up
    assert tr.iterations < 10


def test_trim_bad_input_and_out_of_range():
    ac = vcwing.citation_v(span_factor=0.5, chord_factor=0.5)
    with pytest.raises(ValueError, match="mass"):
        trim.level_flight(ac, -1.0, 58.0, 1000.0)
    with pytest.raises(ValueError, match="V"):
        trim.level_flight(ac, 6895.0, 0.0, 1000.0)
    with pytest.raises(ValueError, match="finite"):
        trim.level_flight(ac, math.nan, 58.0, 1000.0)
    with pytest.raises(ValueError, match="delta_e|diverged"):
        trim.level_flight(ac, 6895.0, 25.0, 1000.0)  # far below stall speed
    with pytest.raises(ValueError, match="coefficients"):
        trim.level_flight(ac, 6895.0, 58.0, 1000.0, method="linear")


def test_forward_cg_needs_more_up_elevator_and_is_more_stable():
    # static stability: moving the moment reference forward makes Cm_alpha more negative
    # and needs a more negative (trailing-edge-up) trim elevator; the trim alpha rises
    # because the tail then carries more down-load
    t = {x: trim.level_flight(vcwing.citation_v(overrides={("cg", "x"): x}), 6895, 58, 1000)
         for x in (-0.479, -0.215)}
    assert t[-0.479].delta_e < t[-0.215].delta_e
    assert t[-0.479].alpha > t[-0.215].alpha
    # moment transfer at one state: Cm(P) - Cm(O) = (x_O - x_P) CZ / c with CZ = -Fz/(qS),
    # CZ = -(CL cos a + CD sin a); its alpha derivative from the lattice derivatives
    st = t[-0.215].state
    ac = {x: vcwing.citation_v(overrides={("cg", "x"): x}) for x in t}
    d = {x: vlm.derivatives(ac[x], st) for x in t}
    s0 = vlm.solve(ac[-0.215], st)
    a = st.alpha
    cz_a = -(d[-0.215].loc["CL", "alpha"] * math.cos(a) - s0.CL * math.sin(a)
             + d[-0.215].loc["CD", "alpha"] * math.sin(a) + s0.CD * math.cos(a))
    dcm = d[-0.479].loc["Cm", "alpha"] - d[-0.215].loc["Cm", "alpha"]
    assert dcm == pytest.approx((-0.215 + 0.479) * cz_a / ac[-0.215].c, rel=1e-6)
