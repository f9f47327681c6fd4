"""The plant core: the CasADi-buffer and the numpy backends are one model."""
import numpy as np
import pytest

from vessel_model import Plant, milliampere, wrap_angle


@pytest.mark.parametrize("n_sub", [1, 3])
def test_backends_agree_step_for_step(n_sub):
    rng = np.random.default_rng(7)
    kw = dict(x0=[1.0, -2.0, 3.0, 0.8, 0.1, -0.05], current=[0.05, -0.2], n_sub=n_sub)
    a, b = Plant(backend="casadi", **kw), Plant(backend="numpy", **kw)
    for k in range(200):
        u = {"f_cmd": rng.uniform(-350, 450, 4), "alpha_cmd": rng.uniform(-np.pi, np.pi, 4)}
        oa, ob = a.step(k * 0.05, 0.05, u), b.step(k * 0.05, 0.05, u)
        for key in ("x", "f", "alpha", "tau"):
            diff = oa[key] - ob[key]
            if key == "x":
                diff[2] = wrap_angle(diff[2])
            if key == "alpha":
                diff = wrap_angle(diff)
            np.testing.assert_allclose(diff, 0.0, atol=1e-9, err_msg=f"{key} at step {k}")
        assert -np.pi <= oa["x"][2] < np.pi


def test_actuator_limits_hold():
    tp = milliampere().thrusters
    p = Plant()
    prev = p.state.alpha.copy()
    for k in range(100):
        out = p.step(0.0, 0.05, {"f_cmd": np.full(4, 1e4), "alpha_cmd": np.full(4, 3.0)})
        assert np.all(out["f"] <= tp.thrust_curve_max_n + 1e-9)
        step = np.abs(wrap_angle(out["alpha"] - prev))
        assert np.all(step <= tp.azimuth_rate_max_rad_s * 0.05 + 1e-12)
        prev = out["alpha"]
    # first-order thrust lag: after 100 steps (5 s >> T = 0.3 s) the thrust sits at the curve limit
    np.testing.assert_allclose(out["f"], tp.thrust_curve_max_n, rtol=1e-6)


def test_bad_backend_is_named():
    with pytest.raises(ValueError, match="backend"):
        Plant(backend="fortran")
