"""Contacts measured in the closed loop: the hull against the scene's objects every step (hil.loop.contacts)."""
from __future__ import annotations

import json
import math

import numpy as np

from hil.examples import folder
from hil.loop import CONTACT_KEYS, ClosedLoop, Scenario, contact_watch, write_results
from lookout.scenes import scene_from_dict
from vessel_model.config import load_yaml


def _basin():
    d = load_yaml(folder("scene") / "harbour_demo_fire.yaml")
    d["quays"] = d["quays"][:3]             # quay faces at E = -100, E = +100 and N = 300
    d["piers"], d["boats"], d["buoys"], d["buildings"] = [], [], [], []
    return scene_from_dict(d, source="test basin", base_dir=folder("scene"))


def _transit_east(east0: float, duration_s: float):
    return Scenario.from_dict({
        "name": "into_the_quay", "duration_s": duration_s, "dt_s": 0.1, "seed": 0,
        "initial": {"north_m": 0.0, "east_m": east0, "heading_deg": 90.0, "u_m_s": 1.0},
        "control": {"mode": "path", "waypoints": [[0.0, east0], [0.0, east0 + 200.0]], "speed_kn": 2.0}},
        source="test")


def test_a_transit_into_the_quay_is_a_grounding_with_its_depth_and_time(tmp_path):
    scen = _transit_east(80.0, 40.0)
    watch = contact_watch(_basin(), scen.params())
    loop = ClosedLoop(scen, contacts=watch)
    log = loop.run(progress=False)
    s = loop.summary()
    assert set(CONTACT_KEYS) <= set(s)
    half_length = scen.params().hull.length_m / 2
    # the bow reaches the quay face (E = 100) when the reference point is half a hull length short of it
    k = int(np.argmax(log["east"] + half_length > 100.0))
    grounding = [e for e in watch.events if e["event"] == "grounding"]
    assert len(grounding) == 1 and grounding[0]["object"] == "quays[1]" and grounding[0]["kind"] == "quay"
    assert abs(grounding[0]["t"] - log["t"][k]) <= 0.1 + 1e-9
    assert s["groundings"] == 1 and s["contacts"] == 0
    assert s["min_clearance_m"] < 0 and s["min_clearance_object"] == "quays[1]"
    # depth: how far the bow went past the face (the plant has no contact model: it keeps going)
    assert s["max_depth_m"] == np.float64(s["max_depth_m"])
    assert abs(s["max_depth_m"] - (log["east"].max() + half_length - 100.0)) < 0.05
    assert s["time_in_contact_s"] > 0.0
    below = [e for e in watch.events if e["event"] == "clearance_below"]
    assert below and below[0]["t"] < grounding[0]["t"] and below[0]["margin_m"] == 1.0
    # the log column is the signed clearance; a contact stays visible beside `complete`
    assert np.nanmin(log["clearance_m"]) < 0
    write_results(tmp_path, log, s)
    doc = json.loads((tmp_path / "summary.json").read_text())
    assert doc["complete"] is True and doc["groundings"] == 1


def test_open_water_run_has_no_contact_and_its_minimum_clearance():
    scen = _transit_east(-50.0, 20.0)
    loop = ClosedLoop(scen, contacts=contact_watch(_basin(), scen.params()))
    log = loop.run(progress=False)
    s = loop.summary()
    assert s["contacts"] == 0 and s["groundings"] == 0 and s["time_in_contact_s"] == 0.0
    # nearest: the west quay face (E = -100) astern at the start, the stern half a hull length behind the centre
    L = scen.params().hull.length_m
    assert s["min_clearance_object"] == "quays[0]"
    assert math.isclose(s["min_clearance_m"], float(log["east"].min()) + 100.0 - L / 2, abs_tol=0.05)


def test_without_a_scene_nothing_is_measured():
    scen = _transit_east(0.0, 1.0)
    loop = ClosedLoop(scen)
    loop.run(progress=False)
    assert "clearance_m" not in loop.log.columns and "contacts" not in loop.summary()
