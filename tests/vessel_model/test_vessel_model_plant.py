"""The plant core: the CasADi-buffer and the numpy backends are one model."""
import dataclasses
import math

import numpy as np
import pytest

from vessel_model import Plant, milliampere, thruster_wrench, wrap_angle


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


def _wrench_loop(f, alpha, arms):
    """The achieved wrench as the plain loop over the thrusters (the reference order of operations)."""
    X = Y = N = 0.0
    for fi, ai, (lx, ly) in zip(f, alpha, arms):
        c, s = math.cos(ai), math.sin(ai)
        X += c * fi
        Y += s * fi
        N += (lx * s - ly * c) * fi
    return X, Y, N


@pytest.mark.parametrize("n_thr", [4, 3])
def test_achieved_wrench_is_the_plain_loop_bit_for_bit(n_thr):
    params = milliampere()
    tp = params.thrusters
    if n_thr != tp.n:
        keep = range(n_thr)
        params = dataclasses.replace(params, thrusters=dataclasses.replace(
            tp, positions_m=tuple(tp.positions_m[i] for i in keep),
            transit_angles_rad=tuple(tp.transit_angles_rad[i] for i in keep)))
    plant = Plant(params)
    rng = np.random.default_rng(3)
    for k in range(300):
        u = {"f_cmd": rng.uniform(-350, 450, n_thr), "alpha_cmd": rng.uniform(-np.pi, np.pi, n_thr)}
        if k % 50 == 0:
            u["f_cmd"][:] = 0.0
        out = plant.step(k * 0.05, 0.05, u)
        ref = _wrench_loop(out["f"].tolist(), out["alpha"].tolist(), plant._arms)
        assert out["tau"].tolist() == list(ref), k
        np.testing.assert_allclose(out["tau"], thruster_wrench(out["f"], out["alpha"], tp.positions[:n_thr]),
                                   atol=1e-9)


def test_outputs_are_copies_of_the_state():
    plant = Plant()
    u = {"f_cmd": np.full(4, 200.0), "alpha_cmd": np.full(4, 0.4)}
    out = plant.step(0.0, 0.05, u)
    again = plant.outputs()
    for key in ("x", "f", "alpha", "tau"):
        np.testing.assert_array_equal(out[key], again[key])
    x, f, tau = plant.state.x.copy(), plant.state.f.copy(), plant._tau.copy()
    for arr in out.values():
        arr[:] = 1e6                       # the caller's arrays are its own
    np.testing.assert_array_equal(plant.state.x, x)
    np.testing.assert_array_equal(plant.state.f, f)
    np.testing.assert_array_equal(plant.outputs()["tau"], tau)
    kept = plant.outputs()
    plant.step(0.05, 0.05, u)               # nor does the next step change what was returned before
    np.testing.assert_array_equal(kept["tau"], tau)
