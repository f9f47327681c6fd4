"""Wind model (Blendermann 1994 via Fossen 2021), gust spectra and series, scenario keys, plant and DP feed-forward."""
from __future__ import annotations

import math
import textwrap

import casadi as ca
import numpy as np
import pytest
from scipy.integrate import quad

from vessel_model import Plant, milliampere
from vessel_model.config import ConfigError
from vessel_model.gust import GustSeries, WindField, davenport_spectrum, harris_spectrum, norsok_spectrum
from vessel_model.params import load_params
from vessel_model.vessel import casadi_plant_step
from vessel_model.wind import casadi_wind_load, wind_coefficients, wind_load, wind_wrench, wind_wrench_at_rest


@pytest.fixture(scope="module")
def params():
    return milliampere()


@pytest.fixture(scope="module")
def w(params):
    return params.wind.vector()


def test_numpy_math_and_casadi_agree_to_1e_12(w):
    f = casadi_wind_load()
    rng = np.random.default_rng(11)
    n = 400
    psi, u, v = rng.uniform(-4, 4, n), rng.normal(0, 1.5, n), rng.normal(0, 0.6, n)
    V, fr = rng.uniform(0, 35, n), rng.uniform(-7, 7, n)
    vec = np.array(wind_load(psi, u, v, V, fr, w, ops=np))                     # (3, n) in one call
    for i in range(n):
        a = np.array(wind_load(psi[i], u[i], v[i], V[i], fr[i], tuple(w)))  # math
        b = np.array(f(psi[i], u[i], v[i], V[i], fr[i], w)).ravel()           # casadi
        np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(vec[:, i], a, rtol=1e-12, atol=1e-12)


def test_head_and_beam_wind_against_the_formulas(params, w):
    wp = params.wind
    q = 0.5 * wp.air_density_kg_m3 * 12.0 ** 2
    X, Y, N = wind_wrench_at_rest(0.0, 12.0, w)                  # from ahead
    assert X == pytest.approx(-q * wp.cd_l_af_bow * wp.frontal_area_m2, rel=1e-12)
    assert abs(Y) < 1e-9 and abs(N) < 1e-9
    X, Y, N = wind_wrench_at_rest(math.pi / 2, 12.0, w)          # from starboard: pushed to port
    assert Y == pytest.approx(-q * wp.cd_t * wp.lateral_area_m2, rel=1e-12)   # den = 1 on the beam
    assert abs(X) < 1e-9
    assert N == pytest.approx(Y * wp.length_overall_m * wp.lateral_centroid_x_m / wp.length_overall_m, abs=1e-9)
    X, Y, N = wind_wrench_at_rest(math.pi, 12.0, w)              # from astern: pushed ahead
    assert X == pytest.approx(q * wp.cd_l_af_stern * wp.frontal_area_m2, rel=1e-12)
    # starboard-bow wind turns the bow to port (N < 0); the mirror wind the other way
    Xs, Ys, Ns = wind_wrench_at_rest(math.radians(40), 12.0, w)
    Xp, Yp, Np = wind_wrench_at_rest(math.radians(-40), 12.0, w)
    assert Ns < 0 < Np and Ys < 0 < Yp
    assert Xs == pytest.approx(Xp, rel=1e-12) and Ys == pytest.approx(-Yp) and Ns == pytest.approx(-Np)


def test_coefficients_of_a_bow_stern_asymmetric_set_switch_at_the_beam():
    w = np.array([1.225, 2.0, 8.0, 5.0, 0.3, 0.9, 0.45, 0.50, 0.8])
    cx_a, _, _ = wind_coefficients(math.radians(89.0), w)
    cx_b, _, _ = wind_coefficients(math.radians(91.0), w)
    cx_c, _, _ = wind_coefficients(math.radians(89.0), w, ops=ca)
    assert float(cx_c) == pytest.approx(cx_a, rel=1e-14)
    # C_X = -CD_lAF cos(gamma)/den: bow value before the beam, stern value after
    assert cx_a / math.cos(math.radians(89.0)) == pytest.approx(
        -0.45 / (1 - 0.4 * (1 - 0.45 * 2 / 8 / 0.9) * math.sin(math.radians(178)) ** 2), rel=1e-12)
    assert cx_b / math.cos(math.radians(91.0)) == pytest.approx(
        -0.50 / (1 - 0.4 * (1 - 0.50 * 2 / 8 / 0.9) * math.sin(math.radians(182)) ** 2), rel=1e-12)


def test_load_is_zero_without_wind_and_the_relative_wind_wrench_at_rest(w):
    assert wind_load(0.3, 1.2, -0.2, 0.0, 1.0, tuple(w)) == (0.0, 0.0, 0.0)
    np.testing.assert_allclose(wind_load(0.3, 0.0, 0.0, 9.0, 1.0, tuple(w)),
                               wind_wrench(0.3, 0.0, 0.0, 9.0, 1.0, tuple(w)), rtol=1e-14)


def test_plant_with_wind_numpy_and_casadi_agree_and_zero_wind_is_the_old_model(params):
    inputs = {"f_cmd": np.full(4, 120.0), "alpha_cmd": np.array([0.4, 0.5, 0.6, 0.7]),
              "wind": np.array([14.0, 2.0])}
    a = Plant(params, backend="numpy", n_sub=2)
    b = Plant(params, backend="casadi", n_sub=2)
    for _ in range(100):
        oa = a.step(0.0, 0.05, inputs)
        ob = b.step(0.0, 0.05, inputs)
    np.testing.assert_allclose(oa["x"], ob["x"], rtol=1e-9, atol=1e-10)
    # the wind moved it: compare with the same commands without wind
    c = Plant(params, backend="casadi", n_sub=2)
    z = Plant(params, backend="casadi", n_sub=2)
    calm = dict(inputs, wind=np.array([0.0, 2.0]))
    none = {k: v for k, v in inputs.items() if k != "wind"}
    for _ in range(100):
        oc = c.step(0.0, 0.05, calm)
        oz = z.step(0.0, 0.05, none)
    assert np.array_equal(oc["x"], oz["x"])
    assert np.linalg.norm(ob["x"][:2] - oz["x"][:2]) > 0.5
    # the generated step without the wind input is the same function as before
    F = casadi_plant_step(params, 1)
    assert F.n_in() == 8 and casadi_plant_step(params, 1, wind=True).n_in() == 9


def test_vessel_file_without_wind_rejects_wind(tmp_path):
    from vessel_model.params import DEFAULT_PARAMS_FILE
    import yaml
    data = yaml.safe_load(DEFAULT_PARAMS_FILE.read_text())
    del data["wind"]
    p = tmp_path / "nowind.yaml"
    p.write_text(yaml.safe_dump(data))
    params = load_params(p)
    assert params.wind is None
    with pytest.raises(ValueError, match="no 'wind' section"):
        Plant(params).step(0.0, 0.05, {"f_cmd": np.zeros(4), "alpha_cmd": np.zeros(4), "wind": [5.0, 0.0]})
    data["wind"] = {"frontal_area_m2": -1.0, "lateral_area_m2": 8.0, "length_overall_m": 5.0}
    p.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match="wind.*frontal_area_m2"):
        load_params(p)


def test_davenport_variance_is_analytic_and_the_series_has_the_band_variance():
    U = 12.0
    var, _ = quad(lambda f: davenport_spectrum(f, U), 0, np.inf, limit=400)
    assert var == pytest.approx(6 * 0.0026 * U * U, rel=1e-6)      # sigma^2 = 6 kappa U^2
    for name, fun in (("norsok", norsok_spectrum), ("harris", harris_spectrum), ("davenport", davenport_spectrum)):
        g = GustSeries(U, name, seed=5)
        band, _ = quad(lambda f: fun(f, U), g.f_lo, g.f_hi, limit=400)
        assert g.variance == pytest.approx(band, rel=0.05)
        x = g(np.arange(0.0, 20000.0, 1.0))
        assert abs(x.mean()) < 0.1 * math.sqrt(band)
        assert x.var() == pytest.approx(band, rel=0.2)


def test_gusts_are_seeded_and_scale_with_the_mean():
    t = np.linspace(0, 300, 601)
    a, b = GustSeries(8.0, "norsok", 3)(t), GustSeries(8.0, "norsok", 3)(t)
    assert np.array_equal(a, b)
    assert not np.allclose(a, GustSeries(8.0, "norsok", 4)(t))
    hi = GustSeries(16.0, "norsok", 3)(t)
    assert np.corrcoef(a, hi)[0, 1] > 0.9 and hi.std() > a.std()
    f = WindField(8.0, 1.0, GustSeries(8.0, "harris", 1), ramp_s=10.0)
    assert f.at(0.0) == (0.0, 1.0)
    assert f.at(5.0)[0] == pytest.approx(0.5 * (8.0 + GustSeries(8.0, "harris", 1)(5.0)))
    with pytest.raises(ValueError, match="unknown gust spectrum"):
        GustSeries(8.0, "kaimal", 1)


SCEN = """
name: w
duration_s: 60.0
initial: {north_m: 0.0, east_m: 0.0, heading_deg: 0.0}
control: {mode: dp, setpoint: {north_m: 0.0, east_m: 0.0, heading_deg: 0.0}}
"""


@pytest.mark.parametrize("wind, key", [
    ("{speed_m_s: -1, from_deg: 0}", "wind.speed_m_s"),
    ("{speed_m_s: 5}", "wind.from_deg"),
    ("{speed_m_s: 5, from_deg: 0, gusts: {}}", "wind.gusts"),
    ("{speed_m_s: 5, from_deg: 0, gust: {spectrum: kaimal}}", "wind.gust.spectrum"),
    ("{speed_m_s: 5, from_deg: 0, gust: {spectrum: norsok, seed: -2}}", "wind.gust.seed"),
    ("[5, 0]", "wind"),
])
def test_scenario_wind_key_is_validated(tmp_path, wind, key):
    from hil.loop.scenario import Scenario
    p = tmp_path / "s.yaml"
    p.write_text(SCEN + f"wind: {wind}\n")
    with pytest.raises(ConfigError) as exc:
        Scenario.from_yaml(p)
    assert exc.value.key == key and str(p) in str(exc.value)


def test_dp_wind_feedforward_reduces_the_position_error(tmp_path):
    from hil.loop.closed_loop import ClosedLoop
    from hil.loop.scenario import Scenario
    rms = {}
    for ff in (False, True):
        text = textwrap.dedent(f"""
            name: dp_wind
            duration_s: 60.0
            initial: {{north_m: 0.0, east_m: 0.0, heading_deg: 0.0}}
            wind: {{speed_m_s: 9.0, from_deg: 60.0, gust: {{spectrum: norsok, seed: 3}}}}
            control: {{mode: dp, setpoint: {{north_m: 0.0, east_m: 0.0, heading_deg: 0.0}},
                      wind_feedforward: {str(ff).lower()}}}
            """)
        p = tmp_path / f"dp_{ff}.yaml"
        p.write_text(text)
        sc = Scenario.from_yaml(p)
        assert sc.wind.gust.spectrum == "norsok" and sc.control.wind_feedforward is ff
        loop = ClosedLoop(sc)
        log = loop.run(progress=False)
        d = log.data
        assert np.all(d["wind_speed"][d["t"] > 10] > 0) and np.allclose(d["wind_from"], math.radians(60))
        rms[ff] = loop.summary()["dp_position_error_rms_m"]
    assert rms[True] < 0.25 * rms[False]


def test_coefficients_from_the_components_equal_the_trigonometric_ones(w):
    """wind_wrench takes cos and sin of the relative angle from the relative wind's components; the
    coefficients equal those of cos(gamma), sin(gamma), sin(2 gamma) to round-off, and a vessel at rest in
    calm air gets no load and no NaN."""
    from vessel_model.wind import relative_wind

    rng = np.random.default_rng(5)
    for _ in range(500):
        psi, u, v = rng.uniform(-4, 4), rng.normal(0, 1.5), rng.normal(0, 0.6)
        speed, fr = rng.uniform(0, 30), rng.uniform(-7, 7)
        V, gamma, urw, vrw = relative_wind(psi, u, v, speed, fr)
        by_trig = wind_coefficients(gamma, tuple(w))
        by_parts = wind_coefficients(gamma, tuple(w), cos_sin=(urw / V, -vrw / V))
        np.testing.assert_allclose(by_parts, by_trig, rtol=1e-12, atol=1e-14)
    assert wind_wrench(0.3, 0.0, 0.0, 0.0, 1.0, tuple(w)) == (0.0, 0.0, 0.0)
    f = casadi_wind_load()
    assert np.all(np.isfinite(np.array(f(0.3, 0.0, 0.0, 0.0, 1.0, w))))
