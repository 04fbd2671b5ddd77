"""RCAM trajectory of Table F.1."""

import numpy as np
import pytest

from vcwing import data, rcam


def test_waypoints_from_table_F1():
    w = rcam.waypoints()
    f = data.table("F.1")
    assert len(w) == 8
    np.testing.assert_array_equal(w["h"], -f["zE"])
    assert w["h"].iloc[0] == data.parameter("4.1", "h")  # segment 1 is the flight state


def test_segments_geometry():
    s = rcam.segments()
    assert len(s) == 7
    # level legs fly east (track 90 deg, quoted for point 1), descents fly north
    np.testing.assert_allclose(s["chi_deg"].iloc[:3], data.quoted("rcam_track_deg").value)
    np.testing.assert_allclose(s["chi_deg"].iloc[4:], 0.0)
    np.testing.assert_allclose(s["gamma_deg"].iloc[:4], 0.0)
    assert s["gamma_deg"].iloc[4] == pytest.approx(-data.quoted("rcam_glide_1_deg").value,
                                                   abs=0.01)
    assert s["gamma_deg"].iloc[5] == pytest.approx(-data.quoted("rcam_glide_2_deg").value,
                                                   abs=0.01)
    # the last leg ends at the flare height
    assert s["h1"].iloc[-1] == data.quoted("rcam_flare_height").value
    assert (s["V"].iloc[:5] == data.quoted("V_approach").value).all()
    assert (s["V"].iloc[5:] == data.quoted("V_ref").value).all()
    np.testing.assert_allclose(s["ground_distance"],
                               np.hypot(s["x1"] - s["x0"], s["y1"] - s["y0"]))


def test_path_turn_is_tangent_quarter_circle():
    p = rcam.path(n_arc=41)
    turn = p[p["segment"] == 4][["x", "y"]].to_numpy()
    w = rcam.waypoints()
    R = abs(w["y"].iloc[4] - w["y"].iloc[3])
    centre = np.array([w["x"].iloc[3] + R, w["y"].iloc[3]])
    np.testing.assert_allclose(np.hypot(*(turn - centre).T), R)
    np.testing.assert_allclose(turn[-1], [w["x"].iloc[3] + R, w["y"].iloc[4]])
    # path passes through every waypoint, ends at the flare point
    for _, r in w.iterrows():
        assert np.min(np.hypot(p["x"] - r["x"], p["y"] - r["y"])) < 1e-9
    assert p["h"].iloc[-1] == 30.0
    with pytest.raises(ValueError, match="n_arc"):
        rcam.path(n_arc=1)


def test_turn_radius():
    V = data.quoted("V_approach").value
    rate = np.radians(data.quoted("rcam_turn_rate").value)
    assert rcam.turn_radius(V, heading_rate=rate) == pytest.approx(V / rate)
    bank = np.radians(data.quoted("rcam_bank_deg").value)
    R = rcam.turn_radius(V, bank=bank)
    # coordinated turn: tan(phi) = V^2/(g R)
    assert np.tan(bank) == pytest.approx(V ** 2 / (9.80665 * R))
    with pytest.raises(ValueError, match="exactly one"):
        rcam.turn_radius(V)
    with pytest.raises(ValueError, match="V = -1"):
        rcam.turn_radius(-1.0, bank=0.1)
    with pytest.raises(ValueError, match="bank"):
        rcam.turn_radius(V, bank=2.0)


def test_plots():
    ax = rcam.plot_trajectory()
    assert "altitude" in ax.get_zlabel()
    fig = rcam.trajectory_figure()
    assert len(fig.data) == 3 and fig.data[0].z.max() == 1000.0
