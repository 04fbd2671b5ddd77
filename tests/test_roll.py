"""Tests of vcwing.roll and vcwing.camber_design: roll dynamics against the analytic
solution, the spanwise laws, and (with the VLM) symmetry, the camber limit and the
reproduction numbers of Sec. 5.2."""

import numpy as np
import pytest

from vcwing import camber_design as cd
from vcwing import roll

SEMI = 8.51  # m, a semi-span for the pure-law tests (Table C.1: b = 17.02 m)


# ----------------------------------------------------------------- roll dynamics
@pytest.fixture
def model():
    return roll.RollModel(Ixx=roll.assumed_ixx(6895.0, 17.02), q=0.5 * 1.112 * 58.0**2,
                          S=34.002, b=17.02, V=58.0, Cl_p=-0.55)


def test_roll_model_matches_analytic_solution(model):
    t, phi, p = model.simulate(6.0, -0.02)
    assert np.max(np.abs(phi - model.bank_angle(t, -0.02))) < 1e-8
    assert np.max(np.abs(p - model.roll_rate(t, -0.02))) < 1e-8


def test_steady_rate_and_time_constant(model):
    # p b/(2V) = -Cl_c / Cl_p, tau = -2 V Ixx / (q S b^2 Cl_p)
    assert roll.steady_roll_parameter(-0.02, -0.55) == pytest.approx(-0.02 / 0.55)
    assert model.steady_rate(-0.02) == pytest.approx(-0.02 / 0.55 * 2 * 58 / 17.02)
    tau = -2 * 58.0 * model.Ixx / (model.q * 34.002 * 17.02**2 * -0.55)
    assert model.tau == pytest.approx(tau, rel=1e-12)
    # p(tau) = (1 - 1/e) p_ss
    assert model.roll_rate(model.tau, 1e-2) == pytest.approx(
        (1 - np.exp(-1)) * model.steady_rate(1e-2), rel=1e-12)


def test_time_to_bank_inverts_bank_angle(model):
    phi = np.radians([1.0, 10.0, 30.0, 60.0])
    t = model.time_to_bank(phi, -0.02)
    assert np.all(np.diff(t) > 0)
    np.testing.assert_allclose(np.abs(model.bank_angle(t, -0.02)), phi, rtol=1e-10)
    # long times: phi -> p_ss (t - tau)
    big = model.time_to_bank(np.radians(3000.0), -0.02)
    assert big == pytest.approx(np.radians(3000.0) / abs(model.steady_rate(-0.02))
                                + model.tau, rel=1e-9)
    assert model.time_to_bank(0.1, 0.0) == np.inf


def test_actuator_lag_slows_roll(model):
    t, phi, _ = model.simulate(4.0, -0.02, actuator_tau=0.5)
    assert np.all(np.abs(phi) <= np.abs(model.bank_angle(t, -0.02)) + 1e-12)


@pytest.mark.parametrize("kwargs", [dict(Ixx=-1.0), dict(Cl_p=0.3), dict(V=0.0)])
def test_roll_model_rejects_bad_input(kwargs):
    base = dict(Ixx=1e4, q=1e3, S=34.0, b=17.0, V=58.0, Cl_p=-0.5)
    base.update(kwargs)
    with pytest.raises(ValueError, match=next(iter(kwargs))):
        roll.RollModel(**base)


def test_assumed_ixx():
    assert roll.assumed_ixx(1000.0, 10.0, 0.2) == pytest.approx(1000.0)
    with pytest.raises(ValueError, match="radius_of_gyration"):
        roll.assumed_ixx(1000.0, 10.0, 0.7)


# ----------------------------------------------------------------- spanwise laws
def test_linear_law_is_eq_3_10():
    from vcwing import camber

    law = cd.LinearLaw(SEMI, b0=0.86, bf=SEMI)
    y = np.linspace(-SEMI, SEMI, 41)
    np.testing.assert_allclose(law.delta_k(y, 2.25),
                               camber.spanwise_delta_k(y, 2.25, 0.86, SEMI, SEMI), atol=1e-15)
    # the same ramp as a linear trapezoid
    trap = cd.TrapezoidLaw(SEMI, 0.86, SEMI, SEMI, SEMI, blend="linear")
    np.testing.assert_allclose(trap.delta_k(y, 2.25), law.delta_k(y, 2.25), atol=1e-12)


def test_laws_are_antisymmetric_and_bounded():
    y = np.linspace(0, SEMI, 200)
    laws = [cd.LinearLaw(SEMI, b0=0.86, bf=SEMI),
            cd.aileron_span_law(4.76, 7.36, SEMI, b0=0.86),
            cd.SplineLaw(SEMI, b0=0.86, coeffs=(0.0, 0.3, -0.5, 1.0, 1.0))]
    for law in laws:
        right, left = law.delta_k(y, 1.7), law.delta_k(-y, 1.7)
        np.testing.assert_allclose(left, -right, atol=1e-15)
        assert np.max(np.abs(right)) <= 1.7 * (1 + 1e-12)
        # linear in delta_c
        np.testing.assert_allclose(law.delta_k(y, -0.85), -0.5 * right, atol=1e-14)


def test_aileron_span_law_plateau_and_c1_blends():
    law = cd.aileron_span_law(4.76, 7.36, SEMI, b0=0.86)
    y = np.linspace(4.76, 7.36, 30)
    np.testing.assert_allclose(law.shape(y), 1.0)
    assert law.shape(np.array([0.5]))[0] == 0.0
    # C1: one-sided slopes vanish at the blend ends
    h = 1e-6
    for y0 in (law.y_a, law.y_b, law.y_c):
        s = (law.shape(np.array([y0 + h])) - law.shape(np.array([y0 - h])))[0] / (2 * h)
        assert abs(s) < 1e-4


def test_spline_basis_partition_of_unity():
    y = np.linspace(0, SEMI, 101)
    B = cd.spline_basis(y, 0.86, SEMI, 7)
    inside = y >= 0.86
    np.testing.assert_allclose(B[inside].sum(axis=1), 1.0, atol=1e-12)
    assert np.all(B >= -1e-15)
    assert np.all(B[~inside] == 0)
    with pytest.raises(ValueError, match="n_coeffs"):
        cd.spline_basis(y, 0.86, SEMI, 2)


@pytest.mark.parametrize("bad", [dict(b0=5.0, bf=4.0), dict(b0=-1.0, bf=4.0)])
def test_linear_law_rejects_bad_stations(bad):
    with pytest.raises(ValueError, match="b0"):
        cd.LinearLaw(SEMI, **bad)


def test_law_rejects_station_off_the_wing():
    with pytest.raises(ValueError, match="semispan"):
        cd.LinearLaw(SEMI, b0=0.86, bf=SEMI).delta_k([9.0], 1.0)


def test_quadratic_response_is_exact_for_quadratics():
    rng = np.random.default_rng(1)
    n = 4
    A = rng.normal(size=(n, n))
    H = A + A.T
    g = rng.normal(size=n)

    class R:
        def __init__(self, x):
            self.CL = 0.3 + g @ x + 0.5 * x @ H @ x
            self.CD = x @ x
            self.CY = self.Cl = self.Cm = self.Cn = 0.0

    resp = cd.fit_quadratic_response(R, n, h=0.7)
    x = rng.normal(size=n)
    assert resp.value(x, "CL") == pytest.approx(R(x).CL, rel=1e-10)
    np.testing.assert_allclose(resp.grad(x, "CD"), 2 * x, atol=1e-10)
    with pytest.raises(ValueError, match="coefficient"):
        resp.value(x, "CX")


def test_antisymmetric_limit():
    # published range -4.25..2.25 -> |delta_k| <= 2.25 on both wings; exact 6 %c (printed,
    # sampled) 2.2345 (Sec. 3.2.2, reading notes: 6 %c is delta_c = 2.234)
    assert cd.antisymmetric_limit("published") == pytest.approx(2.25)
    assert cd.antisymmetric_limit("exact") == pytest.approx(2.2345, abs=5e-4)
