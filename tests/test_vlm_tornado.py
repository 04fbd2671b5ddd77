"""Tornado's reference quantities (vcwing.vlm.tornado): analytic trapezoid values, the
geometric-MAC identity, and the Citation V references of Table C.1."""

import math

import pytest

import vcwing
from vcwing import data
from vcwing.geometry import single_wing
from vcwing.vlm.tornado import percent_mac_point, tornado_reference


def test_single_trapezoid_matches_textbook_mac():
    # one straight-tapered panel: MAC = 2/3 cr (1 + l + l^2) / (1 + l), at
    # eta = (1 + 2 l) / (3 (1 + l)) of the semispan (e.g. Raymer, Fig. 7.5)
    cr, lam, s, sweep = 2.0, 0.4, 5.0, math.radians(20.0)
    w = single_wing(2 * s, cr, taper=lam, sweep=sweep)
    ref = tornado_reference(w)
    assert ref.S_ref == pytest.approx(s * cr * (1 + lam))
    assert ref.b_ref == pytest.approx(2 * s)
    assert ref.C_mac == pytest.approx(2 / 3 * cr * (1 + lam + lam**2) / (1 + lam))
    eta = (1 + 2 * lam) / (3 * (1 + lam))
    y = eta * s  # quarter-chord line swept by `sweep` from the root leading edge at x = 0
    x_le_expected = y * math.tan(sweep) + 0.25 * (cr - cr * (1 - (1 - lam) * eta))
    assert ref.mac_pos[0] == pytest.approx(x_le_expected)
    assert ref.mac_pos[1] == 0.0  # mirrored wing: Tornado zeroes y


def test_c_mac_is_the_geometric_mac_of_the_citation_wing():
    wing = vcwing.citation_v().surface("wing")
    ref = tornado_reference(wing)
    assert ref.C_mac == pytest.approx(float(wing.mac()["mac"]), rel=1e-6)
    # ... and it differs from the Cessna MAC of Table C.1 by about 12 %
    assert ref.C_mac / data.parameter("C.1", "c_w") == pytest.approx(1.12, abs=0.01)


def test_citation_references_reproduce_table_c1_area_and_span():
    ref = tornado_reference(vcwing.citation_v())
    assert ref.S_ref == pytest.approx(data.parameter("C.1", "S_w"), rel=1e-3)
    assert ref.b_ref == pytest.approx(data.parameter("C.1", "b_w"), rel=1e-3)


def test_percent_mac_point_moves_along_x_by_the_mac():
    ac = vcwing.citation_v()
    ref = tornado_reference(ac)
    p0, p25 = percent_mac_point(ac, 0.0), percent_mac_point(ac, 25.0)
    assert p0 == pytest.approx(ref.mac_pos)
    assert p25[0] - p0[0] == pytest.approx(0.25 * ref.C_mac)
    assert p25[1:] == pytest.approx(p0[1:])


@pytest.mark.parametrize("bad", [float("nan"), 250.0, -150.0])
def test_percent_mac_point_rejects_bad_percent(bad):
    with pytest.raises(ValueError, match="percent"):
        percent_mac_point(vcwing.citation_v(), bad)


def test_rejects_a_non_wing():
    with pytest.raises(ValueError, match="Surface or an Aircraft"):
        tornado_reference("wing")
