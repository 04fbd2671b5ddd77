"""1976 ISA against the U.S. Standard Atmosphere 1976 tables (geometric altitude)."""

import numpy as np
import pytest

from vcwing.atmosphere import GAMMA, R_AIR, isa

# U.S. Standard Atmosphere 1976, Table I (geometric altitude Z): T [K], p [Pa], rho [kg/m3],
# a [m/s], mu [Pa s] -- printed to 5 significant figures
TABLE_1976 = {
    0.0: (288.150, 101325.0, 1.2250, 340.29, 1.7894e-5),
    1000.0: (281.651, 89876.0, 1.1117, 336.43, 1.7579e-5),
    11000.0: (216.774, 22700.0, 0.36480, 295.15, 1.4223e-5),
    20000.0: (216.650, 5529.3, 0.088910, 295.07, 1.4216e-5),
}


@pytest.mark.parametrize("h", sorted(TABLE_1976))
def test_against_1976_table(h):
    T, p, rho, a, mu = TABLE_1976[h]
    s = isa(h)
    assert s.temperature == pytest.approx(T, abs=2e-3)
    assert s.pressure == pytest.approx(p, rel=2e-5)
    assert s.density == pytest.approx(rho, rel=5e-5)
    assert s.speed_of_sound == pytest.approx(a, abs=0.01)
    assert s.dynamic_viscosity == pytest.approx(mu, rel=5e-4)


def test_density_1000m_as_in_dissertation():
    # Sec. 4.1 quotes 1.112 kg/m3 at 1000 m; 1976 ISA gives 1.1117
    assert isa(1000.0).density == pytest.approx(1.1117, abs=1e-4)


def test_geopotential_option_and_tropopause_base():
    s = isa(11000.0, geopotential=True)
    assert s.temperature == pytest.approx(216.65, abs=1e-9)
    assert s.pressure == pytest.approx(22632.06, rel=1e-6)
    assert isa(1000.0).geopotential_altitude == pytest.approx(999.84, abs=0.01)


def test_physics_relations_vectorized():
    h = np.linspace(0.0, 20000.0, 401)
    s = isa(h)
    assert s.density.shape == h.shape
    np.testing.assert_allclose(s.pressure, s.density * R_AIR * s.temperature, rtol=1e-12)
    np.testing.assert_allclose(s.speed_of_sound, np.sqrt(GAMMA * R_AIR * s.temperature))
    assert (np.diff(s.pressure) < 0).all() and (np.diff(s.density) < 0).all()
    # continuity at the tropopause (no jump between the layers)
    H = 11000.0
    lo, hi = isa(H - 1e-6, geopotential=True), isa(H + 1e-6, geopotential=True)
    assert hi.pressure == pytest.approx(lo.pressure, rel=1e-9)
    # hydrostatic balance dp/dH = -rho g0 (geopotential)
    Hs = np.array([500.0, 5000.0, 15000.0])
    dp = (isa(Hs + 0.5, geopotential=True).pressure
          - isa(Hs - 0.5, geopotential=True).pressure)
    np.testing.assert_allclose(dp, -isa(Hs, geopotential=True).density * 9.80665, rtol=1e-6)
    # scalar in, floats out
    assert isinstance(isa(500.0).density, float)


def test_dynamic_pressure_and_mach():
    s = isa(1000.0)
    assert s.dynamic_pressure(58.0) == pytest.approx(0.5 * s.density * 58.0 ** 2)
    assert s.mach(58.0) == pytest.approx(58.0 / s.speed_of_sound)
    assert s.kinematic_viscosity == pytest.approx(s.dynamic_viscosity / s.density)


@pytest.mark.parametrize("h", [-1.0, 20000.1, float("nan"), float("inf")])
def test_out_of_range(h):
    with pytest.raises(ValueError, match=r"h = .* outside .*0 <= h <= 20000 m"):
        isa(h)


def test_out_of_range_in_array():
    with pytest.raises(ValueError, match="h = 25000.0"):
        isa(np.array([0.0, 25000.0]))
