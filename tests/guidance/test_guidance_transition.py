"""Station keeping -> path following: the DP hand-over of the motion controller.

A path ordered while station keeping (the demo's fallback leg after the hold
at the alert pose) is followed with DP (free-azimuth) allocation while its
speed is low, so the thrusters are not first swung into the transit sectors.
Closed loop through :class:`hil.loop.closed_loop.ClosedLoop`: real plant, sensors,
Kalman filter and the real QP allocator.
"""
import math

import numpy as np
import pytest

from guidance import MotionController, MotionMode, Path
from guidance.motion import MotionDesign
from hil.loop.closed_loop import ClosedLoop
from hil.loop.scenario import Scenario
from vessel_model import KNOT, milliampere

HOLD_S = 8.0          # the demo's decision latency
SETTLE_S = 10.0       # as hil.studies.demo.FALLBACK_SETTLE_S: turn and acceleration first


def _scenario():
    return Scenario.from_dict({
        "name": "transition", "duration_s": 120.0, "dt_s": 0.05, "seed": 3,
        "initial": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0, "u_m_s": 1.03},
        "current": {"speed_m_s": 0.05, "from_deg": 45.0},
        "sensors": {"gnss_rate_hz": 5.0, "gnss_noise_std_m": 0.05,
                    "compass_rate_hz": 10.0, "compass_noise_std_deg": 0.2},
        "control": {"mode": "dp", "setpoint": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0}}})


def _run(handover: bool, turn_deg: float) -> dict:
    """Brake from 2 kn into a DP hold for HOLD_S, then a 25 m leg at 1 kn turned ``turn_deg``."""
    loop = ClosedLoop(_scenario(), design=MotionDesign(dp_handover=handover))
    for _ in range(int(round(HOLD_S / loop.dt))):
        loop.step()
    x = loop.plant_out["x"]
    a = math.radians(turn_deg)
    start = np.array([x[0] + 1.5, x[1]])          # a bow anchor ahead of the vessel
    loop.motion.set_path(Path([start, start + 25.0 * np.array([math.cos(a), math.sin(a)])], [KNOT]))
    t0 = loop.t
    rows, f, alpha = [], [], []
    finished = False
    while loop.t < t0 + 80.0:
        ctx = loop.step()
        c = ctx["control"]
        f.append(ctx["plant"]["f"].copy())
        alpha.append(ctx["plant"]["alpha"].copy())
        if c["mode"] is not MotionMode.PATH_FOLLOWING:
            finished = True
            break
        rows.append((ctx["t"] - t0, c["cross_track_m"], c["alloc_mode"]))
    t = np.array([r[0] for r in rows])
    e = np.array([r[1] for r in rows])
    return {"t": t, "e": e, "alloc": [r[2] for r in rows], "finished": finished,
            "f": np.array(f), "alpha": np.array(alpha), "dt": loop.dt, "params": loop.params}


@pytest.fixture(scope="module")
def runs():
    return {(h, turn): _run(h, turn) for h, turn in ((True, -35.0), (True, 35.0), (False, -35.0))}


@pytest.mark.parametrize("turn", [-35.0, 35.0])
def test_path_after_station_keeping_tracks_closely(runs, turn):
    r = runs[(True, turn)]
    assert r["finished"], "the 25 m leg at 1 kn is completed"
    late = np.abs(r["e"][r["t"] >= SETTLE_S])
    assert late.size > 100
    assert late.max() < 0.75
    assert np.sqrt(np.mean(late ** 2)) < 0.25
    assert np.abs(r["e"][r["t"] >= 2.0 * SETTLE_S]).max() < 0.25
    # the whole leg: never much beyond the initial offset from the anchor (about 1 m)
    assert np.abs(r["e"]).max() < 1.5
    assert set(r["alloc"]) == {"dp"}, "the low-speed leg after a hold keeps the azimuths free"


@pytest.mark.parametrize("turn", [-35.0, 35.0])
def test_no_thrust_or_rate_violation_in_the_hand_over(runs, turn):
    r = runs[(True, turn)]
    tp = r["params"].thrusters
    assert np.all(r["f"] >= tp.thrust_curve_min_n - 1e-6)
    assert np.all(r["f"] <= tp.thrust_curve_max_n + 1e-6)
    d_alpha = np.abs(np.angle(np.exp(1j * np.diff(r["alpha"], axis=0))))
    assert d_alpha.max() <= tp.azimuth_rate_max_rad_s * r["dt"] * (1.0 + 1e-6)


def test_hand_over_beats_the_transit_start(runs):
    on, off = runs[(True, -35.0)], runs[(False, -35.0)]
    late_on = np.abs(on["e"][on["t"] >= SETTLE_S]).max()
    late_off = np.abs(off["e"][off["t"] >= SETTLE_S]).max()
    # (0.5 before the allocator's anticipation and spread, issue 14: they shrank the transit
    # start's late error from 0.65 m to 0.31 m, the hand-over's from 0.24 m to 0.19 m)
    assert late_on < 0.75 * late_off
    rms = [np.sqrt(np.mean(r["e"][r["t"] >= SETTLE_S] ** 2)) for r in (on, off)]
    assert rms[0] < 0.5 * rms[1]
    assert "transit" in off["alloc"]


def _follow(mc, eta, nu=(0.0, 0.0, 0.0)):
    return mc.step(0.0, mc.dt, {"eta": np.asarray(eta, dtype=float), "nu": np.asarray(nu, dtype=float)})


def test_hand_over_only_after_station_keeping_and_at_low_speed():
    p = milliampere()
    slow = Path([[0.0, 0.0], [30.0, 0.0]], [KNOT])
    fast = Path([[0.0, 0.0], [30.0, 0.0]], [2.0 * KNOT])
    two = Path([[0.0, 0.0], [30.0, 0.0], [60.0, 0.0]], [KNOT, 2.0 * KNOT])
    # a path ordered before anything else: transit, as before
    mc = MotionController(p, 0.05)
    mc.set_path(slow)
    assert _follow(mc, [1.0, 0.0, 0.0])["alloc_mode"] == "transit"
    # from station keeping at 1 kn: DP allocation
    mc = MotionController(p, 0.05)
    mc.set_station([0.0, 0.0], 0.0)
    _follow(mc, [0.0, 0.0, 0.0])
    mc.set_path(slow)
    assert _follow(mc, [1.0, 0.0, 0.0])["alloc_mode"] == "dp"
    # from station keeping at 2 kn: transit
    mc.set_station([0.0, 0.0], 0.0)
    mc.set_path(fast)
    assert _follow(mc, [1.0, 0.0, 0.0])["alloc_mode"] == "transit"
    # a faster leg ends the hand-over for good
    mc.set_station([0.0, 0.0], 0.0)
    mc.set_path(two)
    assert _follow(mc, [1.0, 0.0, 0.0])["alloc_mode"] == "dp"
    assert _follow(mc, [35.0, 0.0, 0.0])["alloc_mode"] == "transit"
    assert _follow(mc, [40.0, 0.0, 0.0])["alloc_mode"] == "transit"
    # switched off: transit
    mc = MotionController(p, 0.05, MotionDesign(dp_handover=False))
    mc.set_station([0.0, 0.0], 0.0)
    mc.set_path(slow)
    assert _follow(mc, [1.0, 0.0, 0.0])["alloc_mode"] == "transit"


def test_hand_over_cross_track_force_is_a_pd_along_the_path_normal():
    p = milliampere()
    h = p.hull
    design = MotionDesign()
    wn = design.dp_handover_sway.omega_n
    kp, kd = h.m22 * wn * wn, 2.0 * wn * h.m22 + h.Yv      # pole placement, d22 = -Yv
    mc = MotionController(p, 0.05, design)
    assert mc.handover_kp == pytest.approx(kp, rel=1e-12)
    assert mc.handover_kd == pytest.approx(kd, rel=1e-12)
    mc.set_station([0.0, 0.0], 0.0)
    mc.set_path(Path([[0.0, 0.0], [30.0, 0.0]], [KNOT]))
    # 1 m to starboard of a northbound leg, sliding further at 0.1 m/s, heading north
    out = _follow(mc, [5.0, 1.0, 0.0], [0.0, 0.1, 0.0])
    assert out["cross_track_m"] == pytest.approx(1.0, abs=1e-12)
    assert out["tau"][1] == pytest.approx(-(kp * 1.0 + kd * 0.1), rel=1e-9)
    # heading east (90 deg off the leg): the same normal force is a surge force
    outs = []
    for east in (1.0, 0.0):
        m = MotionController(p, 0.05, design)
        m.set_station([0.0, 0.0], 0.0)
        m.set_path(Path([[0.0, 0.0], [30.0, 0.0]], [KNOT]))
        outs.append(_follow(m, [5.0, east, math.pi / 2]))
    assert outs[0]["tau"][1] == pytest.approx(0.0, abs=1e-9)
    assert outs[0]["tau"][0] - outs[1]["tau"][0] == pytest.approx(-kp * 1.0, rel=1e-9)
