"""Motion controller on the real vessel model with ideal allocation (tau applied as asked).

The closed-loop tests with the real allocator, thrusters and navigation are in
tests/loop/; these isolate the guidance laws.
"""
import math

import numpy as np
import pytest

from guidance import (DPController, MotionController, MotionMode, Path, linear_damping,
                      natural_frequency, pid_gains, LoopDesign)
from vessel_model import Vessel, milliampere


@pytest.fixture(scope="module")
def params():
    return milliampere()


def test_linear_damping_matches_model_jacobian(params):
    from guidance.tuning import linearize_hull
    A, _ = linearize_hull(Vessel(params), np.zeros(6), np.zeros(3))
    np.testing.assert_allclose(-params.M @ A[3:, 3:], linear_damping(params), rtol=1e-9, atol=1e-9)


def test_pole_placement_gains(params):
    design = LoopDesign(0.2, damping=1.0, integral_ratio=0.1)
    wn = natural_frequency(0.2, 1.0)
    assert wn == pytest.approx(0.2 * 1.5538, rel=1e-3)
    kp, ki, kd = pid_gains(100.0, 5.0, design)
    assert kp == pytest.approx(100.0 * wn ** 2)
    assert kd == pytest.approx(2 * wn * 100.0 - 5.0)
    assert ki == pytest.approx(0.1 * wn * kp)
    dp = DPController(params, 0.05)
    # Linear closed loop M e'' + (D_L + Kd) e' + Kp e = 0 has the designed poles.
    M, DL = params.M, linear_damping(params)
    A = np.block([[np.zeros((3, 3)), np.eye(3)],
                  [-np.linalg.solve(M, dp.Kp), -np.linalg.solve(M, DL + dp.Kd)]])
    poles = np.sort_complex(np.linalg.eigvals(A))
    want = np.sort_complex(np.repeat(-np.array([dp.design.surge.omega_n, dp.design.sway.omega_n,
                                                 dp.design.yaw.omega_n]), 2))
    np.testing.assert_allclose(poles.real, want.real, rtol=1e-3, atol=1e-4)


def run(mc, x, seconds, current=(0.0, 0.0), dt=0.05):
    vessel = Vessel(mc.params)
    rows = []
    for k in range(int(round(seconds / dt))):
        out = mc.step(k * dt, dt, {"eta": x[:3], "nu": x[3:]})
        rows.append((x.copy(), out))
        x = vessel.step(x, out["tau"], dt, current=np.asarray(current))
    return x, rows


def test_dp_holds_station_against_current(params):
    mc = MotionController(params, 0.05)
    mc.set_station([0.0, 0.0], 0.0)
    x0 = np.array([5.0, 5.0, math.radians(20.0), 0.0, 0.0, 0.0])
    x, rows = run(mc, x0, 150.0, current=(0.0, -0.2))
    assert rows[0][1]["mode"] is MotionMode.STATION_KEEPING and rows[0][1]["alloc_mode"] == "dp"
    assert math.hypot(x[0], x[1]) < 0.05
    assert abs(x[2]) < math.radians(0.5)
    assert all(np.all(np.abs(o["tau"]) <= mc.dp.tau_max + 1e-9) for _, o in rows)


def test_path_following_then_station_at_last_waypoint(params):
    path = Path([[0, 0], [60, 0], [60, 50]], [1.0, 0.5])
    mc = MotionController(params, 0.05)
    mc.set_path(path)
    x, rows = run(mc, np.zeros(6), 260.0)
    modes = [o["mode"] for _, o in rows]
    assert modes[0] is MotionMode.PATH_FOLLOWING and rows[0][1]["alloc_mode"] == "transit"
    assert modes[-1] is MotionMode.STATION_KEEPING and rows[-1][1]["finished"]
    assert rows[-1][1]["waypoints_reached"] == 3
    np.testing.assert_allclose(rows[-1][1]["station"], [60.0, 50.0, math.pi / 2], atol=1e-12)
    assert math.hypot(x[0] - 60.0, x[1] - 50.0) < 0.5
    # Speed on the first leg settles at its commanded value.
    u_mid = [r[0][3] for r in rows[int(40 / 0.05):int(50 / 0.05)]]
    assert np.mean(u_mid) == pytest.approx(1.0, abs=0.03)
    # Straight first leg: cross-track stays small.
    assert max(abs(o["cross_track_m"]) for _, o in rows[:int(40 / 0.05)]) < 0.1


def test_controller_without_orders_holds_where_it_is(params):
    mc = MotionController(params, 0.05)
    x, rows = run(mc, np.array([3.0, -2.0, 1.0, 0.0, 0.0, 0.0]), 20.0)
    assert rows[0][1]["mode"] is MotionMode.STATION_KEEPING
    np.testing.assert_allclose(rows[0][1]["station"], [3.0, -2.0, 1.0])
    assert math.hypot(x[0] - 3.0, x[1] + 2.0) < 0.01


def test_orders_can_change_mid_run(params):
    """Station keeping, then a frozen fallback path, then station keeping again (the HMI demo's use)."""
    mc = MotionController(params, 0.05)
    mc.set_station([0.0, 0.0], 0.0)
    x, rows = run(mc, np.zeros(6), 5.0)
    path = Path([[x[0], x[1]], [x[0] + 30.0, x[1] + 10.0]], 0.5144)
    mc.set_path(path)
    x, rows = run(mc, x, 120.0)
    assert rows[0][1]["mode"] is MotionMode.PATH_FOLLOWING
    assert rows[0][1]["U_d"] == pytest.approx(0.5144)
    assert rows[-1][1]["mode"] is MotionMode.STATION_KEEPING        # reached the end and holds
    assert math.hypot(x[0] - path.end[0], x[1] - path.end[1]) < 0.5
    mc.set_station(x[:2], float(x[2]))
    out = mc.step(0.0, 0.05, {"eta": x[:3], "nu": x[3:]})
    assert out["mode"] is MotionMode.STATION_KEEPING and out["alloc_mode"] == "dp"
