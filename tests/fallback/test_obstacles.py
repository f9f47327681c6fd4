"""The obstacle campaign's runner (hil.fallback.obstacles): today's contact on the pier scene, and what stops it."""
from __future__ import annotations

import pytest

from hil.fallback.obstacles import LAYOUTS, case_geometry, check_case, run_case
from vessel_model.config import ConfigError

# the demo harbour: the fire on the boat at the head of the N 158 pier, the vessel 6 m south of the pier,
# slow (0.5 kn); the oracle's camera candidate crosses the pier
PIER = {"base_scene": "demo", "alert_pose": [152.0, 40.0, 5.0], "selector": "oracle", "initial_speed_kn": 0.5,
        "current_speed_m_s": 0.0, "horizon_s": 30.0}


def test_camera_mode_without_the_shield_reproduces_the_contact_on_the_pier_scene():
    r = run_case({**PIER, "perception_mode": "camera", "shield": False})
    assert r["contacts"] >= 1 and r["min_clearance_object"] == "piers[3]" and r["min_clearance_m"] < -0.5
    assert r["unsafe_offered"] >= 1 and r["chosen_true_clearance_m"] < 0.0   # the chosen leg crosses the pier
    assert r["shield_stops"] == 0


@pytest.mark.parametrize("mode", ["camera", "bev"])
def test_the_shield_or_the_bev_gate_keeps_the_hull_off_the_pier(mode):
    r = run_case({**PIER, "perception_mode": mode, "shield": True})
    assert r["contacts"] == 0 and r["groundings"] == 0 and r["min_clearance_m"] > 0.0
    if mode == "bev":
        assert r["unsafe_accepts"] == 0 and r["unsafe_offered"] == 0    # no offered leg comes within 1 m


def test_geometry_draw_is_seeded_and_overridable():
    a, b = case_geometry({"geometry": 3}), case_geometry({"geometry": 3})
    assert a == b and a["layout"] == LAYOUTS[3]
    assert 8.0 <= a["hazard_distance_m"] <= 40.0 and 0.0 <= a["current_speed_m_s"] <= 0.3
    assert case_geometry({"geometry": 3, "hazard_distance_m": 9.0})["hazard_distance_m"] == 9.0


@pytest.mark.parametrize("bad,key", [({"perception_mode": "lidar"}, "perception_mode"), ({"layout": "x"}, "layout"),
                                     ({"selector": "vlm"}, "selector"), ({"hazard_distance_m": 2.0}, "hazard_distance_m"),
                                     ({"base_scene": "demo"}, "alert_pose"), ({"shield": "yes"}, "shield")])
def test_bad_cases_name_the_key(bad, key):
    with pytest.raises(ConfigError, match=key):
        check_case(bad, "case.yaml")
