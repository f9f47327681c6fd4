"""Dynamics-aware candidates: predicted anchor and tracks, oracle on the tracks, frozen legs, bad input."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from hil.supervisor.predict import TrackPredictor
from lookout.candidate_set import CandidateSet
from lookout.candidates import generate_candidates
from lookout.risk import maneuver_positions
from lookout.scenes import load_scene, render_scene
from lookout.selector import freeze, get_selector

ROOT = Path(__file__).resolve().parents[2]
POSE = np.array([148.1, 32.05, 0.03])


@pytest.fixture(scope="module")
def frame():
    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    r = render_scene(scene, pose=POSE)
    return r, np.asarray(r.water_mask, dtype=bool)


@pytest.fixture(scope="module")
def dyn(frame):
    r, mask = frame
    pred = TrackPredictor([1.03, 0.0], 8.0)
    return pred, generate_candidates(mask, r.camera, model="dynamics", predictor=pred, k=10)


def test_anchor_is_the_predicted_stopping_point_and_polylines_are_tracks(dyn):
    pred, cs = dyn
    assert 0 < cs.K <= 10 and cs.model == "dynamics"
    a = pred.anchor_body_m
    assert 1.0 < a[0] < 4.0 and abs(a[1]) < 0.2        # braking from 2 kn stops short of the 4 m bow anchor
    ends = np.array([c.endpoint_body_m for c in cs])
    want = pred.predict(ends)
    for i, c in enumerate(cs):
        np.testing.assert_allclose(c.anchor, a)
        np.testing.assert_allclose(c.polyline_body_m, want.tracks_body_m[i])   # the polyline is the prediction
        np.testing.assert_allclose(c.polyline_body_m[0], [0.0, 0.0], atol=1e-12)  # from the vessel at the frame
        assert np.all(np.diff(c.track_t_s) > 0) and c.track_t_s[0] == 0.0
        assert np.hypot(*(c.polyline_body_m[-1] - c.endpoint_body_m)) < 1.0     # it ends on its endpoint
    # the straight legs would start at the predicted anchor: bearing and length are measured from there
    c = cs.candidates[0]
    assert c.length_m == pytest.approx(float(np.hypot(*(c.endpoint_body_m - a))))


def test_straight_model_is_unchanged_by_default(frame):
    r, mask = frame
    a = generate_candidates(mask, r.camera, k=8)
    b = generate_candidates(mask, r.camera, k=8, model="straight")
    assert a.to_dict() == b.to_dict() and a.model == "straight"
    np.testing.assert_allclose(a.candidates[0].polyline_body_m[0], [4.0, 0.0])


def test_oracle_and_relief_use_the_predicted_track(dyn):
    _, cs = dyn
    hz = np.array([[17.19, 9.44]])
    o = get_selector("oracle", hazards_body_m=hz, horizon_s=30.0)
    sd = o.standoffs(cs)
    T = cs.params["t_anchor_s"] + 30.0   # 30 s into the maneuver, which starts when the decision arrives
    assert cs.params["t_anchor_s"] > 0 and o.score_time_s(cs) == T
    x0 = maneuver_positions(cs, 0, T)[0]
    want = [np.interp(T, cs.station_track_t_s, cs.station_track_body_m[:, i]) for i in (0, 1)]
    np.testing.assert_allclose(x0, want, atol=1e-12)
    assert x0[0] > 0.1                   # station keeping from 2 kn: still ahead of the alert pose then
    assert sd[0] == pytest.approx(float(np.hypot(*(hz[0] - x0))))
    c = cs.candidates[0]
    xc = maneuver_positions(cs, c.id, T)[0]
    assert sd[c.id] == pytest.approx(float(np.hypot(*(hz[0] - xc))))
    best = o.choose(cs)
    assert sd[best] >= max(sd.values()) - 1e-12


def test_round_trip_and_frozen_leg_from_the_predicted_anchor(frame):
    from hil.supervisor import fallback_path
    r, mask = frame
    pred = TrackPredictor([1.03, 0.0], 8.0)
    cs = generate_candidates(mask, r.camera, model="dynamics", predictor=pred, k=6,
                             turn_primitives_deg=(-60.0, 30.0))
    back = CandidateSet.from_dict(cs.to_dict())
    assert back.to_dict() == cs.to_dict()
    turns = [c for c in back if c.is_turn]
    assert [round(np.degrees(c.heading_change_rad)) for c in turns] == [-60, 30]
    assert [c.id for c in turns] == [cs.K - 1, cs.K]                  # numbered after the gated candidates
    plan = freeze(cs, POSE)
    path = fallback_path(plan, 1, 0.5144, 7.5, candidates=cs)
    from lookout.camera import body_to_world
    np.testing.assert_allclose(path.waypoints[0], body_to_world(pred.anchor_body_m, POSE)[0])
    assert fallback_path(plan, turns[0].id, 0.5144, candidates=cs) is None    # a turn is station keeping


def test_dynamics_without_a_predictor_and_unknown_model_are_errors(frame):
    r, mask = frame
    with pytest.raises(ValueError, match="predictor"):
        generate_candidates(mask, r.camera, model="dynamics")
    with pytest.raises(ValueError, match="model"):
        generate_candidates(mask, r.camera, model="curvy")
    with pytest.raises(ValueError, match="turn_primitives_deg"):
        generate_candidates(mask, r.camera, turn_primitives_deg=(30.0,))


def _scenario(tmp_path, **edits):
    data = yaml.safe_load((ROOT / "scenarios" / "demo_harbour.yaml").read_text())
    data["scene"] = str(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    for section, kv in edits.items():
        data.setdefault(section, {}).update(kv)
    p = tmp_path / "s.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


@pytest.mark.parametrize("edits,key", [
    ({"candidates": {"model": "curvy"}}, "candidates.model"),
    ({"supervisor": {"replan_period_s": 0.0}}, "replan_period_s"),
    ({"supervisor": {"replan_period_s": -2.0}}, "replan_period_s"),
    ({"supervisor": {"replan_margin": 1.5}}, "replan_margin"),
    ({"candidates": {"model": "dynamics", "turn_primitives_deg": [30.0]}}, "candidates.turn_primitives_deg"),
])
def test_demo_bad_input_exits_2_naming_the_key(tmp_path, capsys, edits, key):
    from hil.cli import main
    rc = main(["demo", "--scenario", str(_scenario(tmp_path, **edits)), "--out", str(tmp_path / "o"), "--no-frames"])
    assert rc == 2
    err = capsys.readouterr().err
    assert key in err and "s.yaml" in err


def test_safety_first_oracle_never_trades_the_near_term():
    """oracle-safe: among choices not closer than station keeping at 30 s, the most standoff at 60 s."""
    from lookout.candidate_set import Candidate

    from hil.supervisor.selectors import SafetyFirstOracle
    t = np.array([0.0, 30.0, 60.0, 90.0])
    sk = np.zeros((4, 2))

    def cand(cid, track):
        tr = np.asarray(track, dtype=float)
        return Candidate(id=cid, endpoint_body_m=tr[-1], endpoint_px=np.zeros(2), polyline_body_m=tr,
                         polyline_px=np.zeros((4, 2)), min_clearance_px=50.0, anchor_body_m=np.zeros(2),
                         track_t_s=t)
    # hazard 20 m ahead; 1: closer at 30 s, far at 60 s; 2: as station keeping at 30 s, farther at 60 s
    c1 = cand(1, [[0, 0], [5, 0], [-30, 0], [-30, 0]])
    c2 = cand(2, [[0, 0], [0, 0], [-8, 0], [-8, 0]])
    cs = CandidateSet(candidates=(c1, c2), image_size=(160, 90), params={"model": "dynamics"},
                      station_track_body_m=sk, station_track_t_s=t)
    hz = np.array([[20.0, 0.0]])
    assert get_selector("oracle", hazards_body_m=hz, horizon_s=60.0).choose(cs) == 1   # the far term only
    assert SafetyFirstOracle(hz, horizon_s=30.0).choose(cs) == 2
    assert SafetyFirstOracle(hz, horizon_s=30.0).select(cs).selector == "oracle-safe"


def _synthetic_set(t, tracks, t_anchor_s=None):
    from lookout.candidate_set import Candidate
    cands = []
    for cid, tr in enumerate(tracks, start=1):
        tr = np.asarray(tr, dtype=float)
        cands.append(Candidate(id=cid, endpoint_body_m=tr[-1], endpoint_px=np.zeros(2), polyline_body_m=tr,
                               polyline_px=np.zeros((len(t), 2)), min_clearance_px=50.0, anchor_body_m=tr[1],
                               track_t_s=np.asarray(t, dtype=float)))
    params = {"model": "dynamics"}
    if t_anchor_s is not None:
        params["t_anchor_s"] = t_anchor_s
    return CandidateSet(candidates=tuple(cands), image_size=(160, 90), params=params,
                        station_track_body_m=np.zeros((len(t), 2)), station_track_t_s=np.asarray(t, dtype=float))


def test_oracle_horizon_counts_from_the_decision():
    """Every choice follows the same track until the decision arrives (t_anchor_s): the oracle's horizon is time
    into the maneuver, so a latency as long as the horizon does not leave every score equal (station keeping by
    the tie rule)."""
    from hil.supervisor.selectors import SafetyFirstOracle
    t = np.array([0.0, 30.0, 60.0, 90.0])
    # hazard 20 m ahead; the decision arrives at 30 s; 1 then backs away 12 m in 30 s, 2 goes on toward it
    c1 = [[0, 0], [0, 0], [-12, 0], [-20, 0]]
    c2 = [[0, 0], [0, 0], [6, 0], [10, 0]]
    hz = np.array([[20.0, 0.0]])
    cs = _synthetic_set(t, [c1, c2], t_anchor_s=30.0)
    o = get_selector("oracle", hazards_body_m=hz, horizon_s=30.0)
    assert o.score_time_s(cs) == 60.0
    assert o.standoffs(cs) == pytest.approx({0: 20.0, 1: 32.0, 2: 14.0})
    assert o.choose(cs) == 1
    assert SafetyFirstOracle(hz, horizon_s=30.0).choose(cs) == 1     # not worse at 30 s into the leg, best at 60 s
    # counted from the frame (a set without t_anchor_s: the paper's kinematics start at the frame), all tie at 30 s
    flat = _synthetic_set(t, [c1, c2])
    assert o.score_time_s(flat) == 30.0
    assert o.standoffs(flat) == pytest.approx({0: 20.0, 1: 20.0, 2: 20.0}) and o.choose(flat) == 0


def test_straight_set_scores_from_the_frame(frame):
    r, mask = frame
    cs = generate_candidates(mask, r.camera, k=8)
    hz = np.array([[17.19, 9.44]])
    o = get_selector("oracle", hazards_body_m=hz, horizon_s=30.0)
    assert o.score_time_s(cs) == 30.0
    from lookout.risk import min_standoff
    want = min_standoff(np.array([4.0, 0.0]), np.array([c.endpoint_body_m for c in cs]), hz, 30.0)
    np.testing.assert_allclose([o.standoffs(cs)[c.id] for c in cs], want)
