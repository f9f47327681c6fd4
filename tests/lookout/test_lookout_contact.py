"""Contact model: analytic clearances and overlaps of the hull rectangle against polygons and circles."""
import math
from pathlib import Path

import numpy as np
import pytest

from lookout.geometry import (ContactModel, ContactMonitor, Obstacle, ObstacleKind, ObstacleMap, hull_shape,
                              obstacles_from_scene)
from lookout.scenes import load_scene, scene_from_dict
from vessel_model.config import ConfigError
from vessel_model.params import milliampere

ROOT = Path(__file__).resolve().parents[2]
HULL = hull_shape(milliampere())
L, B = milliampere().hull.length_m, milliampere().hull.beam_m


def box(n0, n1, e0, e1):
    return np.array([[n0, e0], [n1, e0], [n1, e1], [n0, e1]], float)


def model(*obstacles):
    return ContactModel(ObstacleMap.build(list(obstacles)), HULL)


def test_hull_is_the_parameter_rectangle_and_its_disk_cover_contains_it():
    assert HULL.length_m == L and HULL.beam_m == B
    np.testing.assert_allclose(np.sort(np.abs(HULL.outline_body_m), axis=0)[-1], [L / 2, B / 2])
    # every point of the rectangle lies in some cover disk
    x, y = np.meshgrid(np.linspace(-L / 2, L / 2, 41), np.linspace(-B / 2, B / 2, 21))
    pts = np.column_stack([x.ravel(), y.ravel()])
    d = np.linalg.norm(pts[:, None, :] - HULL.disk_centres_body_m[None], axis=2).min(axis=1)
    assert d.max() <= HULL.disk_radius_m + 1e-9
    assert 0 < HULL.cover_overshoot_m <= 0.1


@pytest.mark.parametrize("pose, gap", [([0.0, 0.0, 0.0], 1.0),                    # bow face x = 2.5 to N = 3.5
                                       ([0.0, 0.0, math.pi / 2], 3.5 - B / 2),     # beam to the square
                                       ([5.5 + 1.0 + L / 2, 0.0, math.pi], 1.0)])  # from beyond, heading south
def test_clearance_to_a_square(pose, gap):
    m = model(Obstacle("sq", ObstacleKind.PIER, box(3.5, 5.5, -1.0, 1.0)))
    c = m.clearance(pose)
    assert c.name == "sq" and c.kind == "pier" and not c.land
    assert c.distance_m == pytest.approx(gap, abs=1e-9)


def test_clearance_to_an_oblique_edge_is_the_corner_distance():
    # a wall whose face is the line N + E = 6; the hull's nearest corner is (2.5, 1.4): (6 - 3.9) / sqrt 2
    wall = np.array([[6.0, 0.0], [40.0, -34.0], [40.0, 40.0], [-34.0, 40.0]])
    c = model(Obstacle("wall", ObstacleKind.QUAY, wall)).clearance([0.0, 0.0, 0.0])
    assert c.land
    assert c.distance_m == pytest.approx((6.0 - (L / 2 + B / 2)) / math.sqrt(2), abs=1e-9)


def test_face_penetration_depth():
    # square N 2.2..4, E -1..1 overlaps the bow face (x = 2.5) by 0.3 m
    m = model(Obstacle("sq", ObstacleKind.BOAT, box(2.2, 4.0, -1.0, 1.0)))
    c = m.clearance([0.0, 0.0, 0.0])
    assert c.distance_m == pytest.approx(-0.3, abs=0.02)
    (k,) = m.contacts([0.0, 0.0, 0.0])
    assert k.name == "sq" and not k.grounding and k.depth_m == pytest.approx(0.3, abs=0.02)


def test_corner_penetration_into_a_wall():
    # hull turned 45 deg; its farthest corner reaches N = (L / 2 + B / 2) cos 45 deg; the wall face is N = 2.5
    reach = (L / 2 + B / 2) * math.cos(math.pi / 4)
    m = model(Obstacle("quay", ObstacleKind.QUAY, box(2.5, 50.0, -50.0, 50.0)))
    (k,) = m.contacts([0.0, 0.0, math.pi / 4])
    assert k.grounding
    assert k.depth_m == pytest.approx(reach - 2.5, abs=0.005)


def test_a_thin_pier_crossed_through_the_middle_is_overlap_without_vertices_inside():
    # the pier (1 m wide) crosses the hull amidships; no vertex of either lies inside the other. The
    # deepest point: the pier's edge on the centreline, half a beam inside the hull's sides
    m = model(Obstacle("pier", ObstacleKind.PIER, box(-0.5, 0.5, -20.0, 20.0)))
    c = m.clearance([0.0, 0.0, 0.0])
    assert c.distance_m == pytest.approx(-B / 2, abs=0.02)


def test_hull_inside_a_large_land_polygon_and_inside_a_concave_notch():
    land = model(Obstacle("island", ObstacleKind.QUAY, box(-100.0, 100.0, -100.0, 100.0)))
    assert land.clearance([0.0, 0.0, 0.0]).distance_m == pytest.approx(-(100.0 - B / 2), abs=0.02)
    # a U-shaped quay: the hull in the notch (4 m clear ahead and 2 m either side) is not in contact
    u = np.array([[-10.0, -10.0], [20.0, -10.0], [20.0, 10.0], [-10.0, 10.0], [-10.0, 1.4 + 2.0],
                  [2.5 + 4.0, 1.4 + 2.0], [2.5 + 4.0, -1.4 - 2.0], [-10.0, -1.4 - 2.0]])
    c = model(Obstacle("u", ObstacleKind.QUAY, u)).clearance([0.0, 0.0, 0.0])
    assert c.distance_m == pytest.approx(2.0, abs=1e-9)


# a buoy amidships: its points (+-0.5, 0) lie half a beam inside both sides (the deepest point)
@pytest.mark.parametrize("centre_e, expected", [(2.4, 0.5), (1.6, -0.3), (0.0, -B / 2)])
def test_circle_clearance_and_depth(centre_e, expected):
    m = model(Obstacle("buoy", ObstacleKind.BUOY, centre=np.array([0.0, centre_e]), radius_m=0.5))
    assert m.clearance([0.0, 0.0, 0.0]).distance_m == pytest.approx(expected, abs=0.02)


def test_brute_force_agrees_with_the_clearance_on_random_poses(rng):
    import shapely

    tri = np.array([[8.0, -3.0], [12.0, 1.0], [7.0, 4.0]])
    obs = [Obstacle("tri", ObstacleKind.BOAT, tri), Obstacle("sq", ObstacleKind.PIER, box(-9.0, -5.0, -2.0, 6.0)),
           Obstacle("b", ObstacleKind.BUOY, centre=np.array([0.0, 9.0]), radius_m=0.7)]
    m = model(*obs)
    shp = [shapely.Polygon(tri), shapely.Polygon(box(-9.0, -5.0, -2.0, 6.0)), shapely.Point(0.0, 9.0).buffer(0.7, 256)]
    for _ in range(200):
        pose = np.array([rng.uniform(-12, 14), rng.uniform(-6, 12), rng.uniform(-np.pi, np.pi)])
        d = m.distances(pose)
        hull = shapely.Polygon(HULL.outline_world(pose))
        for k, s in enumerate(shp):
            if hull.intersects(s):
                assert d[k] <= 1e-9
            else:
                assert d[k] == pytest.approx(hull.distance(s), abs=2e-3)


def test_monitor_events_and_summary_along_a_track_into_a_pier():
    pier = Obstacle("piers[0]", ObstacleKind.PIER, box(10.0, 13.0, -20.0, 20.0))
    m = model(pier, Obstacle("quays[0]", ObstacleKind.QUAY, box(-200.0, -150.0, -200.0, 200.0)))
    mon = ContactMonitor(m, margin_m=1.0)
    dt = 0.05
    events = []
    exact = []
    # north at 1 m/s for 20 s from N = 0: the bow (x = 2.5) touches N = 10 at t = 7.5 s
    for k in range(400):
        t = k * dt
        out = mon.step(t, dt, {"x": [t, 0.0, 0.0, 1.0, 0.0, 0.0]})
        events += out["events"]
        exact.append(m.clearance([t, 0.0, 0.0]).distance_m)
        assert out["clearance"].distance_m <= exact[-1] + 1e-9      # never optimistic
    kinds = [e["event"] for e in events]
    assert kinds[:2] == ["clearance_below", "contact"]
    first = events[1]
    assert first["object"] == "piers[0]" and first["t_s"] == pytest.approx(10.0 - 2.5, abs=1.5 * dt)
    s = mon.summary()
    assert s["contacts"] == 1 and s["groundings"] == 0
    assert s["min_clearance_m"] == pytest.approx(min(exact), abs=1e-9)
    assert s["min_clearance_object"] == "piers[0]"
    # in contact from t = 7.5 s (bow at N = 10) until the stern (x = -2.5) leaves N = 13 at t = 15.5 s
    assert s["time_in_contact_s"] == pytest.approx(15.5 - 7.5, abs=2 * dt)
    assert "contact_end" in kinds
    assert s["clearance_exact_share"] < 1.0


def test_scene_obstacles_name_the_burning_boat_and_land():
    om = obstacles_from_scene(load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml"))
    burning = [o for o in om.obstacles if o.hazard == "fire"]
    assert [o.name for o in burning] == ["boats[10]"] and burning[0].kind is ObstacleKind.BOAT
    kinds = {o.kind for o in om.obstacles}
    assert {ObstacleKind.QUAY, ObstacleKind.PIER, ObstacleKind.BOAT, ObstacleKind.BUOY, ObstacleKind.BUILDING} <= kinds
    assert all(o.land == (o.kind in (ObstacleKind.QUAY, ObstacleKind.BUILDING)) for o in om.obstacles)


def test_loose_hazards_are_circles():
    sc = scene_from_dict({"name": "h", "pose": [0, 0, 0],
                          "hazards": [{"kind": "mob", "position": [20, 0]}, {"kind": "flag", "position": [0, 20]}]})
    om = obstacles_from_scene(sc)
    assert [(o.name, o.hazard, o.is_circle) for o in om.obstacles] == [("hazards[0]", "mob", True),
                                                                        ("hazards[1]", "flag", True)]


@pytest.mark.parametrize("poly, message", [
    ([[0, 0], [10, 0], [10, 10], [5, 0.0], [0, 10]], "self-intersecting"),
    ([[0, 0], [10, 0], [10, 10], [0, 8], [12, 4]], "self-intersecting"),
])
def test_self_intersecting_scene_polygon_is_rejected_with_file_and_key(poly, message):
    with pytest.raises(ConfigError, match=r"bad\.yaml: key 'quays\[0\]\.polygon'.*" + message):
        scene_from_dict({"name": "x", "pose": [0, 0, 0], "quays": [{"polygon": poly}]}, source="bad.yaml")


def test_non_finite_and_bad_obstacles_are_rejected():
    with pytest.raises(ConfigError, match=r"key 'o\.polygon'.*finite"):
        ObstacleMap.build([Obstacle("o", ObstacleKind.PIER, np.array([[0, 0], [1, 0], [np.nan, 1]]))], "mem")
    with pytest.raises(ConfigError, match=r"key 'b\.radius_m'.*positive"):
        ObstacleMap.build([Obstacle("b", ObstacleKind.BUOY, centre=np.zeros(2), radius_m=0.0)], "mem")
