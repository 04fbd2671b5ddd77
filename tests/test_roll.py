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
            self.CY = self.Cl = self.Cm = self.Cn = self.CD_trefftz = 0.0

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


# ----------------------------------------------------------------- with the VLM
@pytest.fixture(scope="module")
def cit():
    import vcwing
    from vcwing import data, vlm

    t41 = data.table("4.1").set_index("parameter")["value"]
    ac = vcwing.citation_v()
    st = vlm.FlightState(alpha=np.radians(t41["alpha_deg"]), V=t41["V"], h=t41["h"],
                         delta_e=np.radians(t41["delta_e_deg"]))
    return ac, st


def test_cached_solver_matches_vlm_solve(cit):
    from dataclasses import replace

    from vcwing import vlm, vlm_cache

    ac, st = cit
    s = vlm_cache.solver(ac, st)
    for state in (replace(st, delta_a=0.15, p=0.05), replace(st, delta_c=-1.3)):
        a, b = s.solve(state), vlm.solve(ac, state)
        for k in vlm.COEFFICIENTS + ("CD_trefftz",):
            assert getattr(a, k) == pytest.approx(getattr(b, k), rel=1e-10, abs=1e-14)
        np.testing.assert_allclose(a.strips["cl"], b.strips["cl"], rtol=1e-10, atol=1e-13)
    with pytest.raises(ValueError, match="alpha"):
        s.solve(replace(st, alpha=0.1))


def test_cl_odd_and_longitudinal_even_in_delta_c(cit):
    # mirror symmetry of the aircraft: Cl, Cn, CY odd and CL, CD, Cm even in delta_c, for
    # Eq 3.10 and for any antisymmetric law (round-off tolerance)
    from vcwing import camber_design as cd

    ac, st = cit
    b0, bf, semi = cd.actuation_stations(ac)
    for law in (None, cd.aileron_span_law(4.75, 7.34, semi, b0=b0)):
        p = roll.solve_control(ac, st, "camber", 1.7, law=law)
        m = roll.solve_control(ac, st, "camber", -1.7, law=law)
        for k in ("Cl", "Cn", "CY"):
            assert getattr(p, k) == pytest.approx(-getattr(m, k), rel=1e-9, abs=1e-15)
        for k in ("CL", "CD", "Cm", "CD_trefftz"):
            assert getattr(p, k) == pytest.approx(getattr(m, k), rel=1e-9)
        assert abs(p.Cl) > 1e-3


def test_roll_damping_matches_exact_linearization(cit):
    from vcwing import vlm

    ac, st = cit
    exact = vlm.derivatives(ac, st).loc["Cl", "p"]
    assert exact < 0
    assert roll.roll_damping(ac, st) == pytest.approx(exact, rel=1e-6)


def test_camber_roll_moment_reproduces_published_ratio(cit):
    # Sec. 5.2.2: camber at delta_c = 2.25 gives (1 - 0.44) of the aileron's rolling moment
    # at 11 deg; with the dissertation's own (Tornado) Cl_da of Table 4.3 that is the
    # implied camber rolling moment.  Ours agrees within 3 % (the aileron of our lattice is
    # stronger than Tornado's, which is why our ratio is lower: see the notebook).
    from vcwing import data

    ac, st = cit
    da6, dc6 = roll.equivalent_deflections()
    q = data.quoted("roll_effectiveness_deficit").value / 100
    cl_da_tornado = data.table("4.3").set_index("derivative").loc["Cl_da", "tornado"]
    implied = (1 - q) * abs(cl_da_tornado) * da6
    ours = abs(roll.solve_control(ac, st, "camber", dc6).Cl - roll.solve(ac, st).Cl)
    assert ours == pytest.approx(implied, rel=0.03)


def test_optimizer_respects_camber_limit_at_every_strip(cit):
    ac, st = cit
    design = cd.spline_design(ac, st, n_coeffs=5)
    lim = cd.antisymmetric_limit("published")
    best = cd.optimize_max_roll(design)
    assert best.success
    assert np.max(np.abs(best.delta_k)) <= lim + 1e-12
    y = np.linspace(0, design.semispan, 400)
    assert np.max(np.abs(best.law.delta_k(y, lim))) <= lim * (1 + 1e-12)
    # model verified by the full solve; Eq 3.10 lies in the spline space -> optimum >= it
    assert best.coefficients["Cl"] == pytest.approx(best.predicted["Cl"], rel=1e-4)
    lin = roll.solve_control(ac, st, "camber", lim)
    assert abs(best.coefficients["Cl"]) >= abs(lin.Cl) * 0.999
    # least induced drag at the linear law's rolling moment: no worse than the linear law
    low = cd.optimize_min_drag(design, lin.Cl)
    assert np.max(np.abs(low.delta_k)) <= lim + 1e-12
    assert low.coefficients["Cl"] == pytest.approx(lin.Cl, rel=1e-4)
    assert low.coefficients["CD_trefftz"] <= lin.CD_trefftz + 1e-7


def test_equal_roll_comparison_matches_target(cit):
    ac, st = cit
    target = roll.solve_control(ac, st, "camber", 1.0).Cl
    tab = roll.equal_roll_comparison(ac, st, target, {"aileron": ("aileron", None),
                                                      "camber": ("camber", None)})
    np.testing.assert_allclose(tab["Cl"], target, rtol=1e-6)
    assert tab.loc["camber", "setting"] == pytest.approx(1.0, rel=1e-6)
    # the aileron's added load has the larger strip-to-strip step (its edges)
    assert tab.loc["aileron", "max_jump"] > tab.loc["camber", "max_jump"]


# ----------------------------------------------------------------- max-camber axis
def test_max_camber_axis_mappings():
    from vcwing import data

    t = data.table("5.2")
    da = np.radians(t["delta_a_deg"].to_numpy())
    # 'table' reproduces Table 5.2 at its rows, signed by the control
    np.testing.assert_allclose(roll.max_camber_pct(da, "aileron", mapping="table"),
                               np.sign(da) * t["camber_aileron"], atol=1e-12)
    np.testing.assert_allclose(roll.max_camber_pct(-t["delta_c"], "camber", mapping="table"),
                               -np.sign(t["delta_c"]) * t["camber_variable"], atol=1e-12)
    # 'linear': the Sec. 5.2 equivalences (11 deg, 2.25) sit at 6 %c
    da6, dc6 = roll.equivalent_deflections()
    assert roll.max_camber_pct(da6, "aileron") == pytest.approx(6.0)
    assert roll.max_camber_pct(-dc6, "camber") == pytest.approx(-6.0)
    # 'increment': camber change z0 delta_c with the printed, sampled z0 = 1.855 %c
    # (Table 5.2, row 0) to its 4 printed digits
    z0 = t["camber_variable"].iloc[0]
    assert roll.max_camber_pct(1.0, "camber", mapping="increment") == pytest.approx(z0,
                                                                                   abs=5e-4)
    # an aileron increases the maximum camber less than its trailing-edge drop (Table 5.2)
    inc = roll.max_camber_pct(da[1:3], "aileron", mapping="increment", hinge=0.68)
    assert np.all((inc > 0) & (inc < t["camber_aileron"].to_numpy()[1:3]))
    with pytest.raises(ValueError, match="mapping"):
        roll.max_camber_pct(0.1, "aileron", mapping="other")
    with pytest.raises(ValueError, match="Table 5.2"):
        roll.max_camber_pct(3.0, "camber", mapping="table")


def test_solve_falls_back_to_vlm_when_cache_breaks(cit, monkeypatch):
    from vcwing import vlm, vlm_cache

    ac, st = cit

    def broken(*_a, **_k):
        raise TypeError("internals changed")

    monkeypatch.setattr(roll, "_CACHE_BROKEN", False)
    monkeypatch.setattr(vlm_cache, "solver", broken)
    with pytest.warns(RuntimeWarning, match="vlm_cache"):
        r = roll.solve(ac, st)
    assert r.CL == pytest.approx(vlm.solve(ac, st).CL, rel=1e-12)


def test_coupling_deficits_decomposition(cit):
    # deficit = 1 - (Cl_c/Cl_a) kappa_c/kappa_a exactly; Cl's coupling ratio is 1; with
    # Table 4.3's Tornado aileron the Cl deficit is the published 44 % within 3 points and
    # the Cn deficit (our coupling ratio kept) the published "about 40 %" within 5 points;
    # the per-surface side forces add up to CY q S.
    from vcwing import data

    ac, st = cit
    d = roll.coupling_deficits(ac, st)
    r = d.loc["Cl", "camber"] / d.loc["Cl", "aileron"]
    np.testing.assert_allclose(d["deficit_pct"], 100 * (1 - r * d["kappa_ratio"]), rtol=1e-12)
    assert d.loc["Cl", "kappa_ratio"] == pytest.approx(1.0, abs=1e-12)
    q44 = data.quoted("roll_effectiveness_deficit").value
    q40 = data.quoted("yaw_sideforce_coupling_deficit").value
    assert d.loc["Cl", "deficit_ref_aileron_pct"] == pytest.approx(q44, abs=3.0)
    assert d.loc["Cn", "deficit_ref_aileron_pct"] == pytest.approx(q40, abs=5.0)
    sf = d.attrs["side_force_N"]
    assert sf["aileron"].sum() == pytest.approx(d.loc["CY", "aileron"] * st.dynamic_pressure
                                                * ac.S, rel=1e-9)
    with pytest.raises(ValueError, match="reference"):
        roll.coupling_deficits(ac, st, reference="avl")
