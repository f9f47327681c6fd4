"""The runtime safety shield (hil.supervisor.shield): a scripted order into a quay is stopped before contact,
and the shield never touches the operator's authority."""
from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from hil.examples import folder
from hil.hmi import Arbiter, ProfileSegment, ScriptedProfile
from hil.loop import HmiClosedLoop, Scenario
from hil.supervisor import Perception, Supervisor, SupervisorConfig
from hil.supervisor.shield import SafetyShield, ShieldConfig, braking_track, path_track
from lookout.candidate_set import Candidate, CandidateSet
from lookout.scenes import scene_from_dict
from lookout.selector import Decision, freeze
from vessel_model.config import load_yaml


def _basin():
    d = load_yaml(folder("scene") / "harbour_demo_fire.yaml")
    d["quays"] = d["quays"][:3]             # quay faces at E = -100, E = +100 and N = 300
    d["piers"], d["boats"], d["buoys"], d["buildings"] = [], [], [], []
    return scene_from_dict(d, source="test basin", base_dir=folder("scene"))


def _leg_into_the_quay() -> CandidateSet:
    """One straight candidate 45 m ahead of a vessel heading east from E = 65: through the quay face at E = 100."""
    poly = np.linspace(0.0, 1.0, 10)[:, None] * np.array([45.0, 0.0])
    c = Candidate(id=1, endpoint_body_m=poly[-1], endpoint_px=np.array([-1.0, -1.0]), polyline_body_m=poly,
                  polyline_px=np.zeros((0, 2)), min_clearance_px=0.0)
    return CandidateSet(candidates=(c,), image_size=(640, 480))


class ScriptedOrderSupervisor(Supervisor):
    """The real supervisor (orders, BEV, shield) with its frame replaced by a scripted choice."""

    def perceive(self, t, pose_est, pose_true, nu=None, phase_a=None):
        cands = _leg_into_the_quay()
        d = Decision(choice_id=1, selector="scripted", votes=(1,))
        render = SimpleNamespace(hazards=[], image=np.zeros((1, 1, 3), np.uint8))   # no camera in this test
        return Perception(float(t), np.array(pose_est, dtype=float), render, None, cands, None,
                          freeze(cands, pose_est, t_alert=t), d, 0.0)


def _run(shield: bool, operator=None, duration_s: float = 45.0):
    scen = Scenario.from_dict({
        "name": "order_into_the_quay", "duration_s": duration_s, "dt_s": 0.1, "seed": 0,
        "initial": {"north_m": 0.0, "east_m": 60.0, "heading_deg": 90.0, "u_m_s": 1.0},
        "control": {"mode": "path", "waypoints": [[0.0, 60.0], [0.0, 80.0]], "speed_kn": 2.0}},
        source="test")
    params = scen.params()
    cfg = SupervisorConfig(latency_s=1.0, fallback_speed_kn=2.0, shield=shield)
    sup = ScriptedOrderSupervisor(_basin(), scen.path, selector_name="scripted", config=cfg, params=params)
    # the alert when the vessel passes E = 65 (t = 5 s)
    loop = HmiClosedLoop(scen, Arbiter(None, params), operator=operator, supervisor=sup,
                         alert=lambda t, x=None: t >= 5.0 - 1e-9, params=params)
    loop.run(progress=False)
    return loop, sup


@pytest.fixture(scope="module")
def shielded():
    return _run(True)


def test_the_shield_stops_a_scripted_order_into_a_quay_with_no_contact(shielded):
    loop, sup = shielded
    s = loop.summary()
    assert s["groundings"] == 0 and s["contacts"] == 0
    stops = [e for e in sup.events if e["event"] == "shield_stop"]
    assert stops, "the shield never stopped the order"
    first = stops[0]
    assert first["order"] == "fallback_path" and first["action"] == "hold" and "predicted contact" in first["reason"]
    # stopped with room to spare: the hull keeps the margin to the quay face (E = 100)
    assert s["min_clearance_m"] >= 0.5
    assert s["min_clearance_object"] == "quays[1]"
    # the stop is a hold at the pose of the stop; the voyage plan is never edited
    assert sup.order.value == "fallback_station"
    assert np.allclose(sup.voyage_plan.waypoints, [[0.0, 60.0], [0.0, 80.0]])
    assert sup.shield.checks > 0 and sup.shield.check_cpu_s / sup.shield.checks < 0.01   # CPU: the wall clock holds the queue


def test_without_the_shield_the_same_order_grounds_on_the_quay():
    loop, sup = _run(False)
    s = loop.summary()
    assert s["groundings"] >= 1 and s["min_clearance_object"] == "quays[1]" and s["max_depth_m"] > 0.5
    assert not [e for e in sup.events if e["event"].startswith("shield")]
    assert sup.shield is None


def test_the_shield_never_reduces_the_operators_weight(shielded):
    """The operator nudges the stick across the moment the shield acts: the blend's weights and alpha are the same
    with the shield on and off (the shield changes the autonomy's order only)."""
    t_stop = next(e["t"] for e in shielded[1].events if e["event"] == "shield_stop")
    tap = [ProfileSegment(start_s=t_stop - 1.0, end_s=t_stop + 1.5, tau_h=(0.0, 40.0, 0.0), ramp_s=0.2)]
    on_loop, on_sup = _run(True, ScriptedProfile(tap), duration_s=t_stop + 4.0)
    off_loop, _ = _run(False, ScriptedProfile(tap), duration_s=t_stop + 4.0)
    assert any(e["event"] == "shield_stop" and t_stop - 1.0 <= e["t"] <= t_stop + 1.5 for e in on_sup.events)
    for col in ("human_weight", "alpha", "joystick_active", "tau_h_x", "tau_h_y", "tau_h_n", "hmi_mode"):
        assert np.array_equal(on_loop.log[col], off_loop.log[col]), col
    active = on_loop.log["joystick_active"] > 0.5
    assert active.any() and on_loop.log["human_weight"][active].min() >= 0.5


def test_shield_tracks_and_config():
    pose = np.array([0.0, 0.0, 0.0])
    tr = path_track(pose, [[0.0, -5.0], [0.0, 30.0]], 6.0)
    assert np.allclose(tr[0], pose) and np.allclose(tr[-1, :2], [0.0, 6.0]) and math.isclose(tr[-1, 2], math.pi / 2)
    br = braking_track(pose, [1.0, 0.0], 3.0)
    assert np.allclose(br[-1], [3.0, 0.0, 0.0])
    assert np.allclose(braking_track(pose, [0.0, 0.0], 3.0), pose[None])
    for bad in ({"period_s": 0.5}, {"period_s": 0.0}, {"margin_m": -1.0}, {"enabled": "yes"}):
        with pytest.raises(ValueError):
            ShieldConfig(**bad)
    with pytest.raises(ValueError, match="shield_period_s"):
        SupervisorConfig(shield_period_s=0.3)


def test_stopping_distance_covers_the_fitted_braking():
    class _Bev:
        grid = None

    sh = SafetyShield.__new__(SafetyShield)
    sh.config = ShieldConfig()
    # 1 m/s: the DP hold's velocity time constant (3.4 s) plus the period and the reaction, plus the margin
    assert sh.stopping_distance_m(1.0) == pytest.approx(0.2 + 0.5 + 3.417 + 1.0)
    assert sh.stopping_distance_m(0.0) == pytest.approx(1.0)
