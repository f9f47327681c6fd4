"""BEV occupancy and metric gating: a known scene's grid, gaps narrower and wider than the hull plus margins,
candidates all around the vessel checked against the scene polygons, degraded sensors, the BEV image."""
import math
from pathlib import Path

import numpy as np
import pytest

from lookout.bev import (FREE, OCCUPIED, UNKNOWN, AroundParams, BevPerception, OccupancyGrid, TrackGate,
                         audit_against_truth, bev_config, gate_predicted, generate_around, grid_config, leg_track,
                         render_bev, turn_track)
from lookout.candidates import PredictedTracks
from lookout.geometry import ContactModel, Obstacle, ObstacleKind, ObstacleMap, hull_shape, obstacles_from_scene
from lookout.geometry.shapes import points_in_polygon
from lookout.overlay import candidate_colour, draw_overlay
from lookout.scenes import load_scene, render_scene
from lookout.selector.offline import Clearance
from lookout.sensors import LidarConfig, RadarConfig, SensorSuiteConfig, SimulatedLidar
from vessel_model.config import ConfigError
from vessel_model.params import milliampere

ROOT = Path(__file__).resolve().parents[2]
HULL = hull_shape(milliampere())
B = milliampere().hull.beam_m
DEMO = ROOT / "scenarios/scenes/harbour_demo_fire.yaml"


def box(n0, n1, e0, e1):
    return np.array([[n0, e0], [n1, e0], [n1, e1], [n0, e1]], float)


def fused(obstacles, pose, seconds=1.0, config=None, **inputs):
    """A BEV that watched the scene from ``pose`` for ``seconds`` (LiDAR at 10 Hz, radar once)."""
    bev = BevPerception(config or bev_config({}, {}), HULL, pose[:2], obstacles, seed=2)
    out = None
    for k in range(int(round(seconds * 10))):
        out = bev.step(0.1 * k, 0.1, {"pose": pose, **inputs})
    return bev, out


def test_occupancy_of_a_wall_free_before_occupied_at_unknown_behind():
    om = ObstacleMap.build([Obstacle("quays[0]", ObstacleKind.QUAY, box(10.0, 14.0, -60.0, 60.0))])
    pose = np.array([0.0, 0.0, 0.0])
    bev, out = fused(om, pose)
    g = bev.grid
    ahead = np.column_stack([np.arange(1.0, 9.5, 0.5), np.zeros(17)])
    assert np.all(g.state_at(ahead) == FREE)
    assert np.all(g.state_at([[10.1, e] for e in (-3.0, 0.0, 4.0)]) == OCCUPIED)   # the wall's face
    assert np.all(g.state_at([[12.5, e] for e in (-3.0, 0.0, 4.0)]) == UNKNOWN)    # behind the face: unseen
    assert g.state_at([[0.0, 0.0]])[0] == FREE                                     # under the own hull
    assert out["trust"].range_trusted and not out["trust"].station_keeping_only


def test_no_free_cell_inside_an_object_of_the_demo_scene():
    scene = load_scene(DEMO)
    om = obstacles_from_scene(scene)
    pose = np.array([148.0, 32.0, 0.0])
    frame = render_scene(scene, pose)
    bev, _ = fused(om, pose, 1.0, image=frame.image, water_mask=frame.water_mask, camera=frame.camera)
    g = bev.grid
    assert g.updates["camera"] == 10 and g.updates["lidar"] == 10 and g.updates["radar"] >= 1
    rows, cols = np.nonzero(g.free_mask())
    centres = g.cell_centres(rows, cols)
    for o in om.obstacles:
        if o.is_circle:
            inside = np.hypot(*(centres - o.centre).T) < o.radius_m
        else:
            a = o.polygon
            inside = points_in_polygon(centres, a, np.roll(a, -1, axis=0) - a)
        assert not inside.any(), o.name
    # the camera adds free water ahead that the range sensors leave unknown (their returns stop at the pier)
    counts = g.counts()
    assert counts["free"] > 100_000 and counts["occupied"] > 300


def test_a_segmenter_that_takes_the_quay_for_water_opens_no_land():
    """The worst segmenter (everything below the horizon is water) over 5 s beside a quay: the LiDAR's returns
    on the wall end the camera's free water, no cell on land becomes free, no candidate enters the quay."""
    scene = load_scene(ROOT / "scenarios/scenes/sign_port_quay.yaml")
    om = obstacles_from_scene(scene)
    frame = render_scene(scene)
    pose = np.asarray(frame.pose, float)
    W, H = frame.camera.image_size
    all_water = np.arange(H)[:, None] > frame.camera.horizon_row(np.arange(W) + 0.5)[None, :] + 1
    assert (all_water & ~frame.water_mask).mean() > 0.05                 # 5.8 % of the frame is false water
    bev, _ = fused(om, pose, 5.0, image=frame.image, water_mask=all_water, camera=frame.camera)
    g = bev.grid
    centres = g.cell_centres(*np.nonzero(g.free_mask()))
    for o in om.obstacles:
        if o.land:
            a = o.polygon
            assert not points_in_polygon(centres, a, np.roll(a, -1, axis=0) - a).any(), o.name
    audit = audit_against_truth(generate_around(g, HULL, pose), ContactModel(om, HULL))
    assert audit.unsafe_accepts == 0 and audit.min_true_clearance_m >= 1.0


def test_camera_water_mask_frees_the_water_ahead_only():
    scene = load_scene(ROOT / "scenarios/scenes/nominal_basin.yaml")
    frame = render_scene(scene)
    pose = np.asarray(frame.pose, float)
    g = OccupancyGrid(grid_config({}), pose[:2])
    for _ in range(6):
        g.update_camera(frame.water_mask, frame.camera, pose)
    c, s = math.cos(pose[2]), math.sin(pose[2])
    ahead = pose[:2] + np.outer([8.0, 15.0, 25.0], [c, s])
    astern = pose[:2] - np.outer([8.0, 15.0], [c, s])
    assert np.all(g.state_at(ahead) == FREE)
    assert np.all(g.state_at(astern) == UNKNOWN)
    with pytest.raises(ValueError, match="image size"):
        g.update_camera(frame.water_mask[:10], frame.camera, pose)


@pytest.mark.parametrize("gap_m, passes", [(B + 2 * 1.0 - 0.3, False), (B + 2 * 1.0 + 4.0, True)])
def test_gating_through_a_gap(gap_m, passes):
    """A leg north through a gap between two piers: rejected when the gap is narrower than the beam plus two
    margins, accepted when it is wide enough for the gate's conservative bound."""
    om = ObstacleMap.build([Obstacle("piers[0]", ObstacleKind.PIER, box(20.0, 24.0, -40.0, -gap_m / 2)),
                            Obstacle("piers[1]", ObstacleKind.PIER, box(20.0, 24.0, gap_m / 2, 40.0))])
    pose = np.array([0.0, 0.0, 0.0])
    bev, _ = fused(om, pose, 2.0)
    poses, _ = leg_track(pose, [30.0, 0.0])
    gate = TrackGate(bev.grid, HULL, margin_m=1.0)
    verdict = gate.check(poses)
    assert verdict.clear is passes and gate.track_clear(poses) is passes
    truth = ContactModel(om, HULL).clearance_many(verdict.poses).min()
    assert truth == pytest.approx((gap_m - B) / 2, abs=0.02)          # the true margin at the gap
    if not passes:
        assert 14.0 < verdict.poses[verdict.first_blocked, 0] < 24.0   # blocked near the gap, not before
    # a leg that stops short of the gap is clear either way
    assert gate.track_clear(leg_track(pose, [10.0, 0.0])[0])


def test_candidates_all_around_numbered_and_never_touching_the_scene():
    scene = load_scene(DEMO)
    om = obstacles_from_scene(scene)
    model = ContactModel(om, HULL)
    for pose in ([148.0, 32.0, 0.0], [150.0, 40.0, 0.3], [120.0, 47.0, 0.0], [150.0, -88.0, math.pi],
                 [62.0, -58.0, -0.5]):
        pose = np.array(pose)
        bev, _ = fused(om, pose)
        res = generate_around(bev.grid, HULL, pose, AroundParams())
        assert [c.id for c in res.candidates] == list(range(1, res.K + 1)) and res.K >= 5
        audit = audit_against_truth(res, model)
        assert audit.unsafe_accepts == 0, (pose, audit)
        assert audit.min_true_clearance_m >= 1.0, (pose, audit)
        assert audit.false_reject_rate is not None and audit.false_reject_rate < 0.5
    # at the alert pose the set covers the beams and astern, not only the camera fan
    res = generate_around(fused(om, np.array([148.0, 32.0, 0.0]))[0].grid, HULL, [148.0, 32.0, 0.0])
    bearings = np.degrees([c.bearing_rad for c in res.candidates])
    assert (np.abs(bearings) > 150).any() and (bearings > 60).any() and (bearings < -60).any()


def test_candidate_set_for_the_selectors_and_the_bev_image():
    scene = load_scene(DEMO)
    om = obstacles_from_scene(scene)
    pose = np.array([148.0, 32.0, 0.0])
    bev, _ = fused(om, pose)
    res = generate_around(bev.grid, HULL, pose)
    cs = res.to_candidate_set(scene.camera)
    assert cs.ids == [c.id for c in res.candidates]
    best = max(res.candidates, key=lambda c: (c.min_clearance_m, -c.id))
    assert Clearance().choose(cs) == best.id                     # ranked by the metric clearance
    visible = [c for c in cs if len(c.polyline_px)]
    assert visible and len(visible) < cs.K                       # some are out of the camera's view
    type(cs).from_dict(cs.to_dict())                             # a valid candidates.json
    # the camera overlay numbers the candidates in view with the same colours
    frame = render_scene(scene, pose)
    over = draw_overlay(frame.image, cs)
    for c in visible:
        u, v = np.rint(c.endpoint_px).astype(int)
        patch = over[max(v - 4, 0):v + 5, max(u - 4, 0):u + 5].reshape(-1, 3).astype(int)
        assert (np.abs(patch - candidate_colour(c.id)).sum(axis=1) < 10).any(), c.id
    img = render_bev(bev.grid, pose, HULL, res, truth=om)
    assert img.shape == (640, 640, 3) and img.dtype == np.uint8
    # each numbered disc is drawn in the candidate's overlay colour at its endpoint
    for c in res.candidates[:5]:
        d = c.endpoint_n - pose[:2]
        u, v = int(round(320 + d[1] / 0.125)), int(round(320 - d[0] / 0.125))
        patch = img[v - 6:v + 7, u - 6:u + 7].reshape(-1, 3)
        assert (np.abs(patch.astype(int) - candidate_colour(c.id)).sum(axis=1) < 10).any(), c.id


def test_turn_to_look_and_predicted_tracks_are_gated():
    om = ObstacleMap.build([Obstacle("quays[0]", ObstacleKind.QUAY, box(3.6, 8.0, -30.0, 30.0))])
    pose = np.array([0.0, 0.0, math.pi / 2])                   # heading east, the quay 2.2 m off the port side
    bev, _ = fused(om, pose)
    gate = TrackGate(bev.grid, HULL)
    assert not gate.check(turn_track(pose, -math.pi / 2)).clear   # turning to look north: the bow 1.1 m off
    t = np.linspace(0.0, 20.0, 21)
    # {b}: straight ahead (east, along the quay at 2.2 m) and to port (north, into it); id 0 stays
    tracks = PredictedTracks(t_s=t, tracks_body_m=np.stack([np.column_stack([0.5 * t, np.zeros(21)]),
                                                            np.column_stack([np.zeros(21), -0.5 * t])]),
                             headings_rad=None, station_body_m=np.zeros((21, 2)), anchor_body_m=np.zeros(2),
                             t_anchor_s=0.0)
    v = gate_predicted(gate, pose, tracks)
    assert v.clear.tolist() == [True, False]
    assert v.min_clearance_m[0] < 2.2 - 1.4 + 1.0 and v.min_clearance_m[1] < 0
    far = ObstacleMap.build([Obstacle("quays[0]", ObstacleKind.QUAY, box(-30.0, -26.0, -30.0, 30.0))])
    bev2, _ = fused(far, pose)
    v2 = gate_predicted(TrackGate(bev2.grid, HULL), pose, tracks)
    assert v2.clear.tolist() == [True, True] and v2.station_clear


def test_degraded_sensors_leave_station_keeping_only():
    om = ObstacleMap.build([Obstacle("quays[0]", ObstacleKind.QUAY, box(10.0, 14.0, -60.0, 60.0))])
    pose = np.array([0.0, 0.0, 0.0])
    bad = bev_config({}, {"lidar": {"dropout_prob": 0.9}, "radar": {"clutter_prob": 0.4}})
    bev, out = fused(om, pose, 1.5, config=bad, image=np.zeros((72, 128, 3), np.uint8),
                     water_mask=np.ones((720, 1280), bool), camera=load_scene(DEMO).camera)
    trust = out["trust"]
    assert trust.station_keeping_only and not trust.range_trusted and trust.trusted == ()
    assert set(trust.degraded) == {"lidar", "radar", "camera"}
    assert "clutter" in trust.degraded["radar"] and trust.degraded["camera"] == "camera: black"
    assert "no trustworthy sensor" in trust.reason
    assert bev.grid.counts()["free"] == 0                      # nothing was fused
    res = generate_around(bev.grid, HULL, pose)
    assert res.K == 0 and not res.station_clear
    plain = render_bev(bev.grid, pose, HULL, res)
    noted = render_bev(bev.grid, pose, HULL, res, trust=trust)       # a second caption line names the sensors
    assert (noted[28:60, :300] != plain[28:60, :300]).any()
    # the LiDAR alone (radar off) keeps the BEV usable
    ok = bev_config({}, {"radar": None})
    bev2, out2 = fused(om, pose, 0.5, config=ok)
    assert out2["trust"].trusted == ("lidar",) and not out2["trust"].station_keeping_only


def test_sensor_events_on_degradation_and_recovery():
    om = ObstacleMap.build([Obstacle("quays[0]", ObstacleKind.QUAY, box(10.0, 14.0, -60.0, 60.0))])
    good = SimulatedLidar(LidarConfig(), om, seed=1)
    bad = SimulatedLidar(LidarConfig(dropout_prob=0.95), om, seed=1)
    cfg = bev_config({}, {})
    bev = BevPerception(cfg, HULL, [0.0, 0.0], sensors=[good])
    events = []
    for k in range(30):
        bev.sensors[0] = bad if 10 <= k < 20 else good
        events += bev.step(0.1 * k, 0.1, {"pose": [0.0, 0.0, 0.0]})["events"]
    assert [(e["event"], round(e["t_s"], 1)) for e in events] == [("sensor_degraded", 1.0), ("sensor_recovered", 2.0)]


@pytest.mark.parametrize("data, key", [({"resolution_m": 0}, "perception.bev.resolution_m"),
                                       ({"size_m": -5}, "perception.bev.size_m"),
                                       ({"l_free_lidar": 0.4}, "perception.bev.l_free_lidar"),
                                       ({"stale_s": 0}, "perception.bev.stale_s"),
                                       ({"use_camera": "yes"}, "perception.bev.use_camera"),
                                       ({"grid": 1}, "perception.bev.grid")])
def test_bad_bev_config_names_the_key(data, key):
    with pytest.raises(ConfigError) as e:
        bev_config(data, {}, "scenario.yaml")
    assert e.value.key == key and "scenario.yaml" in str(e.value)


def test_suite_without_sensors_is_not_trusted():
    cfg = bev_config({}, {"lidar": None, "radar": None})
    assert cfg.sensors == SensorSuiteConfig(lidar=None, radar=None)
    bev = BevPerception(cfg, HULL, [0.0, 0.0], ObstacleMap.build([]))
    out = bev.step(0.0, 0.1, {"pose": [0.0, 0.0, 0.0]})
    assert out["trust"].station_keeping_only and not out["updated"]
    assert RadarConfig().n_bearings == 360


def test_grid_keeps_its_cells_in_the_world_when_it_recentres():
    g = OccupancyGrid(grid_config({"size_m": 40.0}), [0.0, 0.0])
    g.update_own_hull(HULL.outline_world([0.0, 0.0, 0.0]))
    g.update_own_hull(HULL.outline_world([0.0, 0.0, 0.0]))
    assert g.state_at([[0.0, 0.0]])[0] == FREE
    assert not g.ensure_inside([5.0, 0.0], margin_m=10.0)           # far from the border: no shift
    assert g.ensure_inside([15.0, 3.0], margin_m=10.0)
    assert g.state_at([[0.0, 0.0], [15.0, 3.0]]).tolist() == [FREE, UNKNOWN]   # the same world cell, still free
    g.recentre([200.0, 0.0])                                        # everything falls off
    assert g.counts()["free"] == 0


class DriftThenLeg:
    """A kinematic track predictor (the interface of lookout.candidates): the vessel drifts ahead at u0 until the
    decision arrives (latency), then runs a straight leg to each endpoint at 0.5 m/s and holds there."""

    def __init__(self, u0=0.3, latency_s=6.0, speed=0.5, horizon_s=90.0, dt=0.5):
        self.t = np.arange(0.0, horizon_s + dt / 2, dt)
        self.latency_s, self.speed = latency_s, speed
        self.drift = np.column_stack([np.minimum(self.t, latency_s) * u0, np.zeros_like(self.t)])
        self.anchor_body_m = self.drift[-1].copy()

    def predict(self, ends):
        after = np.maximum(self.t - self.latency_s, 0.0)
        d = ends - self.anchor_body_m
        L = np.hypot(d[:, 0], d[:, 1])
        frac = np.minimum(after[None, :] * self.speed / np.maximum(L, 1e-9)[:, None], 1.0)
        tracks = self.anchor_body_m + frac[..., None] * d[:, None, :]
        return PredictedTracks(t_s=self.t, tracks_body_m=tracks, headings_rad=None, station_body_m=self.drift,
                               anchor_body_m=self.anchor_body_m, t_anchor_s=self.latency_s)


def test_dynamics_aware_candidates_gate_the_whole_predicted_track():
    scene = load_scene(DEMO)
    om = obstacles_from_scene(scene)
    pose = np.array([148.0, 32.0, 0.0])
    bev, _ = fused(om, pose)
    pred = DriftThenLeg()
    res = generate_around(bev.grid, HULL, pose, predictor=pred)
    assert res.K == 15 and res.station_clear and res.t_anchor_s == 6.0
    np.testing.assert_allclose(res.anchor_body_m, [1.8, 0.0])
    truth = ContactModel(om, HULL)
    for c in res.candidates:
        assert len(c.poses) == len(pred.t)                          # the predicted track itself, hold included
        assert truth.clearance_many(c.poses).min() >= 1.0
        assert TrackGate(bev.grid, HULL).track_clear(c.poses)
    cs = res.to_candidate_set(scene.camera)
    assert cs.params["t_anchor_s"] == 6.0 and cs.station_track_body_m.shape == (len(pred.t), 2)
    np.testing.assert_allclose(cs.get(1).anchor, [1.8, 0.0])
    # drifting 8 m ahead during the latency ends with the hull 0.1 m from the pier's head (E = 40): every
    # track shares that hold, so nothing survives, station keeping included
    pose = np.array([150.0, 38.5, 0.0])
    bev, _ = fused(om, pose)
    res = generate_around(bev.grid, HULL, pose, predictor=DriftThenLeg(u0=1.0, latency_s=8.0))
    assert res.K == 0 and not res.station_clear
    assert generate_around(bev.grid, HULL, pose, predictor=DriftThenLeg(u0=0.0)).K > 0   # no drift: legs exist


def test_replayed_scans_are_fused_once_and_go_stale(tmp_path):
    from lookout.sensors import ReplaySensor, write_scans

    om = ObstacleMap.build([Obstacle("quays[0]", ObstacleKind.QUAY, box(10.0, 14.0, -60.0, 60.0))])
    lidar = SimulatedLidar(LidarConfig(), om, seed=1)
    write_scans(tmp_path / "lidar.jsonl", [lidar.scan(0.1 * k, [0.0, 0.0, 0.0]) for k in range(5)], lidar.config)
    bev = BevPerception(bev_config({}, {}), HULL, [0.0, 0.0], sensors=[ReplaySensor(tmp_path / "lidar.jsonl")])
    trust = [bev.step(0.05 * k, 0.05, {"pose": [0.0, 0.0, 0.0]})["trust"] for k in range(100)]
    assert bev.scans_fused["lidar"] == 5                        # five recorded scans, each once
    assert trust[20].trusted == ("lidar",)
    assert trust[-1].station_keeping_only and trust[-1].stale == ("lidar", "camera")   # the log ended 4.6 s ago
