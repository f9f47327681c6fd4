"""Analytic references for the vessel model, numpy vs CasADi agreement, bad parameter files."""
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from vessel_model import (ConfigError, Plant, Vessel, casadi_plant_step, load_params, milliampere)
from vessel_model.dynamics import hull_vector


@pytest.fixture(scope="module")
def params():
    return milliampere()


def d11(h, u):
    """Surge damping d11(u) of ARCHITECTURE.md."""
    return -h.Xu - h.Xuu * abs(u) - h.Xuuu * u * u


@pytest.mark.parametrize("X", [20.0, 150.0, 400.0, 900.0, -150.0])
def test_pure_surge_steady_speed_solves_force_balance(params, X):
    vessel = Vessel(params)
    h = params.hull
    x = np.zeros(6)
    dt = 1.0
    for _ in range(int(1500 / dt)):
        x = vessel.step(x, [X, 0.0, 0.0], dt)
    u = x[3]
    # Steady state: X = d11(u) u, no sway or yaw from a pure surge force.
    assert d11(h, u) * u == pytest.approx(X, rel=1e-6)
    u_ref = brentq(lambda w: d11(h, w) * w - X, -5.0, 5.0, xtol=1e-14)
    assert u == pytest.approx(u_ref, rel=1e-6)
    assert abs(x[4]) < 1e-9 and abs(x[5]) < 1e-9 and abs(x[2]) < 1e-9


@pytest.mark.parametrize("X", [20.0, 150.0, 900.0])
def test_steady_surge_speed_helper(params, X):
    h = params.hull
    u_ref = brentq(lambda w: d11(h, w) * w - X, -5.0, 5.0, xtol=1e-14)
    assert Vessel(params).steady_surge_speed(X) == pytest.approx(u_ref, rel=1e-9)


def test_steady_surge_speed_helper_astern(params):
    h = params.hull
    u_ref = brentq(lambda w: d11(h, w) * w + 150.0, -5.0, 5.0, xtol=1e-14)
    assert Vessel(params).steady_surge_speed(-150.0) == pytest.approx(u_ref, rel=1e-9)


@pytest.mark.parametrize("nu0", [
    (1.5, 0.0, 0.0), (1.03, 0.0, 0.0), (0.51, 0.0, 0.0), (-1.0, 0.0, 0.0),
    (0.0, 0.5, 0.0), (0.0, -0.5, 0.0), (0.0, 0.0, 0.2), (0.0, 0.0, -0.2),
    (1.0, 0.3, 0.1), (-0.8, -0.3, 0.15), (0.5, -0.5, -0.2),
])
def test_without_input_the_vessel_comes_to_rest(params, nu0):
    vessel = Vessel(params)
    x = np.array([0.0, 0.0, 0.3, *nu0])
    dt = 1.0
    speed0 = math.hypot(nu0[0], nu0[1])
    peak = 0.0
    for _ in range(int(2000 / dt)):
        x = vessel.step(x, [0.0, 0.0, 0.0], dt)
        peak = max(peak, math.hypot(x[3], x[4]))
    # Yaw couples into sway and surge (Coriolis), but no speed is created from nothing.
    assert peak <= speed0 + 0.05
    np.testing.assert_allclose(x[3:], 0.0, atol=1e-4)


def test_pure_surge_decay_is_monotone(params):
    vessel = Vessel(params)
    x = np.array([0.0, 0.0, 0.0, 1.2, 0.0, 0.0])
    prev = x[3]
    for _ in range(1000):
        x = vessel.step(x, [0.0, 0.0, 0.0], 0.5)
        assert 0.0 <= x[3] <= prev
        prev = x[3]


def test_numpy_and_casadi_derivatives_agree(params, rng):
    vessel = Vessel(params)
    f = vessel.casadi_function()
    p = hull_vector(params.hull)
    for _ in range(50):
        x = rng.uniform([-50, -50, -math.pi, -1.5, -0.7, -0.3], [50, 50, math.pi, 1.5, 0.7, 0.3])
        tau = rng.uniform(-800, 800, 3)
        vc = rng.uniform(-0.3, 0.3, 2)
        xd_np = vessel.derivatives(x, tau, vc)
        xd_ca = np.array(f(x, tau, vc, p)).ravel()
        np.testing.assert_allclose(xd_np, xd_ca, rtol=1e-9, atol=1e-9)


def test_numpy_and_casadi_plant_step_agree(params, rng):
    F = casadi_plant_step(params, n_sub=2)
    p = hull_vector(params.hull)
    for _ in range(20):
        x0 = rng.uniform([-5, -5, -3.0, -1.0, -0.4, -0.2], [5, 5, 3.0, 1.0, 0.4, 0.2])
        a0 = rng.uniform(-math.pi, math.pi, 4)
        f0 = rng.uniform(-200, 300, 4)
        f_cmd = rng.uniform(-300, 300, 4)
        a_cmd = rng.uniform(-math.pi, math.pi, 4)
        vc = rng.uniform(-0.2, 0.2, 2)
        plant = Plant(params, x0=x0, current=vc, alpha0=a0, n_sub=2)
        plant.state.f = f0.copy()
        out = plant.step(0.0, 0.05, {"f_cmd": f_cmd, "alpha_cmd": a_cmd})
        xn, fn, an = F(x0, f0, a0, f_cmd, a_cmd, vc, p, 0.05)
        np.testing.assert_allclose(out["x"], np.array(xn).ravel(), rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(out["f"], np.array(fn).ravel(), rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(out["alpha"], np.array(an).ravel(), rtol=1e-9, atol=1e-9)


GOOD = """
name: test
hull: {m11: 1, m22: 2, m23: 0, m32: 0, m33: 3, Xu: -1, Xuu: 0, Xuuu: 0, Yv: -1, Yvv: 0, Yvvv: 0,
       Yr: 0, Yrv: 0, Yvr: 0, Yrr: 0, Nv: 0, Nvv: 0, Nrv: 0, Nr: -1, Nvr: 0, Nrr: 0}
thrusters:
  positions_m: [[1.0, 0.5], [1.0, -0.5], [-1.0, -0.5], [-1.0, 0.5]]
"""


def test_good_parameter_file_loads(tmp_path):
    f = tmp_path / "v.yaml"
    f.write_text(GOOD)
    p = load_params(f)
    assert p.hull.m33 == 3.0 and p.thrusters.n == 4


@pytest.mark.parametrize("change, key", [
    (("name: test", "name: test\ncolour: red"), "colour"),
    (("Xu: -1, ", ""), "hull.Xu"),
    (("m22: 2", "m22: .nan"), "hull.m22"),
    (("m22: 2", "m22: heavy"), "hull.m22"),
    (("[-1.0, 0.5]]", "[-1.0]]"), "thrusters.positions_m"),
    (("positions_m:", "positions_m: [[1, 0]]\n  thrust_max_n: -5\n  old_positions:"), "thrusters.old_positions"),
])
def test_bad_parameter_files_name_file_and_key(tmp_path, change, key):
    f = tmp_path / "bad.yaml"
    f.write_text(GOOD.replace(*change))
    with pytest.raises(ConfigError) as err:
        load_params(f)
    assert err.value.key == key
    assert "bad.yaml" in str(err.value)


def test_missing_parameter_file(tmp_path):
    with pytest.raises(ConfigError) as err:
        load_params(tmp_path / "nope.yaml")
    assert "nope.yaml" in str(err.value)
