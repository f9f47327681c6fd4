"""The supervisory block: one decision, frozen path, holds, voyage-plan integrity; the demo with a real VLM server."""
import json
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from guidance import Path as GPath
from hil.cli import main
from hil.hmi import BlendPhase, Mode
from hil.supervisor import Order, Supervisor, SupervisorConfig, fallback_path
from lookout.scenes import load_scene
from lookout.selector import get_selector

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from chat_server import chat_server, refused_url, selection_json  # noqa: E402,F401

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml"


class CountingSelector:
    """A real registry selector that counts its calls (one decision, no replanning)."""

    def __init__(self, name, latency_s=None):
        self.inner = get_selector(name)
        self.name = name
        self.calls = 0
        self.latency_s = latency_s

    def select(self, candidates, overlay=None):
        self.calls += 1
        assert overlay is not None and overlay.ndim == 3
        d = self.inner.select(candidates, overlay)
        if self.latency_s is not None:
            import dataclasses
            d = dataclasses.replace(d, latency_s=self.latency_s)
        return d


@pytest.fixture(scope="module")
def scene():
    return load_scene(SCENE)


def _voyage():
    return GPath([[30.0, 0.0], [280.0, 0.0]], 1.03)


def _step(sup, t, alert, pose, js=False, mode=Mode.AUTONOMY, phase=None):
    return sup.step(t, 0.05, {"alert": alert, "pose": np.asarray(pose, float), "joystick_active": js,
                              "mode": mode, "blend_phase": phase})


def test_one_decision_frozen_path_and_operator_handover(scene):
    voyage = _voyage()
    wp_before = voyage.waypoints.copy()
    sel = CountingSelector("forward")
    sup = Supervisor(scene, voyage, selector=sel, config=SupervisorConfig(latency_s=2.0, segmentation="ground_truth"))
    pose = [80.0, 0.0, 0.0]
    out = _step(sup, 0.0, False, pose)
    assert out["order"] is Order.VOYAGE and out["path"] is voyage
    out = _step(sup, 1.0, True, pose, mode=Mode.FALLBACK)
    assert out["order"] is Order.HOLD_AT_ALERT and out["order_changed"]
    np.testing.assert_allclose(out["station"], pose, atol=1e-12)
    assert out["decision"] is None  # still in flight
    out = _step(sup, 2.95, True, [80.5, 0.0, 0.0], mode=Mode.FALLBACK)
    assert out["order"] is Order.HOLD_AT_ALERT
    out = _step(sup, 3.0, True, [80.5, 0.0, 0.0], mode=Mode.FALLBACK)
    d = out["decision"]
    assert d is not None and d.choice_id >= 1 and sel.calls == 1
    from hil.supervisor import FLAT_OUTPUTS, flat_outputs
    flat = flat_outputs(out)
    assert tuple(flat) == FLAT_OUTPUTS and flat["order"] == 2.0 and flat["choice_id"] == d.choice_id
    assert flat["path_end_north"] == out["path"].waypoints[-1, 0] and np.isnan(flat["station_north"])
    assert out["order"] is Order.FALLBACK_PATH
    path = out["path"]
    assert path is not voyage
    frozen = sup.perception.plan.path_for(d.choice_id)
    np.testing.assert_allclose(path.waypoints, [frozen[0], frozen[-1]], atol=1e-12)
    np.testing.assert_allclose(path.speeds_m_s, 1.0 * 0.5144444, rtol=1e-5)
    # frozen in {n} with the pose at the alert (not the pose at the decision)
    anchor_n = np.array(pose[:2]) + np.array(sup.perception.candidates.get(d.choice_id).polyline_body_m[0])
    np.testing.assert_allclose(frozen[0], anchor_n, atol=1e-9)
    with pytest.raises(ValueError):
        path.waypoints[0, 0] = 1.0
    with pytest.raises(ValueError):
        voyage.waypoints[0, 0] = 1.0
    # the alert stays: no replanning
    for k in range(10):
        out = _step(sup, 3.05 + 0.05 * k, True, [81.0 + k, -1.0, -0.2], mode=Mode.FALLBACK)
        assert out["path"] is path and not out["order_changed"]
    assert sel.calls == 1
    # operator takes over, releases: hold once the phase-out starts, not before
    out = _step(sup, 5.0, True, [85.0, -2.0, -0.2], js=True, mode=Mode.SHARED)
    out = _step(sup, 9.0, True, [88.0, -5.0, -0.4], js=False, mode=Mode.MANUAL, phase=BlendPhase.HOLD)
    assert out["order"] is Order.FALLBACK_PATH
    out = _step(sup, 12.0, True, [89.0, -6.0, -0.4], js=False, mode=Mode.MANUAL, phase=BlendPhase.PHASE_OUT)
    assert out["order"] is Order.HOLD_AT_RELEASE and out["order_changed"]
    np.testing.assert_allclose(out["station"], [89.0, -6.0, -0.4], atol=1e-12)
    # the alert clears while the operator holds the stick: the voyage plan waits for the release
    out = _step(sup, 14.0, True, [89.0, -6.0, -0.4], js=True, mode=Mode.SHARED)
    out = _step(sup, 15.0, False, [89.5, -6.5, -0.4], js=True, mode=Mode.MANUAL)
    assert out["alert_active"] is False and out["order"] is Order.HOLD_AT_RELEASE
    out = _step(sup, 16.0, False, [90.0, -7.0, -0.4], js=False, mode=Mode.MANUAL, phase=BlendPhase.HOLD)
    assert out["order"] is Order.VOYAGE and out["path"] is voyage
    np.testing.assert_array_equal(voyage.waypoints, wp_before)
    names = [e["event"] for e in sup.events]
    assert names == ["alert", "decision", "fallback_started", "hold_at_release", "alert_cleared", "voyage_resumed"]
    assert sel.calls == 1


def test_measured_latency_and_station_keeping_choice(scene):
    sel = CountingSelector("keep-station", latency_s=3.25)
    sup = Supervisor(scene, _voyage(), selector=sel, config=SupervisorConfig(latency_s=None))
    _step(sup, 10.0, True, [80.0, 0.0, 0.0], mode=Mode.FALLBACK)
    assert sup.t_decision == pytest.approx(13.25)
    out = _step(sup, 13.25, True, [80.2, 0.0, 0.0], mode=Mode.FALLBACK)
    assert out["order"] is Order.FALLBACK_STATION and out["path"] is None
    np.testing.assert_allclose(out["station"], [80.0, 0.0, 0.0], atol=1e-12)  # the alert pose
    dec = [e for e in sup.events if e["event"] == "decision"][0]
    assert dec["latency_s"] == pytest.approx(3.25) and dec["choice_id"] == 0


def test_oracle_gets_the_scene_hazards(scene):
    sup = Supervisor(scene, _voyage(), selector_name="oracle", config=SupervisorConfig(latency_s=0.0))
    out = _step(sup, 0.0, True, [80.0, 0.0, 0.0], mode=Mode.FALLBACK)
    assert out["decision"].selector == "oracle"
    assert sup.perception.candidates.K > 0


def test_fallback_path_short_leg_gets_a_smaller_acceptance_radius(scene):
    class Plan:
        def path_for(self, cid):
            return None if cid == 0 else np.array([[0.0, 0.0], [4.0, 4.0], [8.0, 8.0]])
    p = fallback_path(Plan(), 1, 0.5, 7.5)
    assert isinstance(p, GPath) and p.acceptance_radius == pytest.approx(0.5 * np.hypot(8, 8))
    assert fallback_path(Plan(), 0, 0.5) is None


def test_config_errors():
    from vessel_model.config import ConfigError
    with pytest.raises(ConfigError, match="segmentation"):
        SupervisorConfig.from_dict({"segmentation": "magic"}, source="s.yaml")
    with pytest.raises(ConfigError, match="supervisor.latencys"):
        SupervisorConfig.from_dict({"latencys": 1}, source="s.yaml")
    assert SupervisorConfig.from_dict({"latency_s": "measured"}).latency_s is None


def _short_demo(tmp_path, **changes):
    data = yaml.safe_load((ROOT / "scenarios" / "demo_harbour.yaml").read_text())
    data["scene"] = str(SCENE)
    data["duration_s"] = 120.0
    data["operator"].update({"start_s": 90.0, "release_s": 105.0})
    for k, v in changes.items():
        data[k] = v
    path = tmp_path / "short_demo.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_demo_with_a_real_vlm_server(tmp_path, chat_server):
    srv = chat_server([selection_json(choice_id=3, see="boat on fire at a pier head to starboard",
                                      implications="heat and smoke near the lane",
                                      action="move away to port slowly")])
    scen = _short_demo(tmp_path)
    out = tmp_path / "vlm"
    rc = main(["demo", "--out", str(out), "--scenario", str(scen), "--vlm-url", srv.url, "--model", "test-vlm",
               "--decision-latency", "5", "--no-plots", "--request-option", "reasoning_effort=low"])
    assert rc == 0
    assert len(srv.requests) == 1  # one decision
    assert srv.requests[0].image_urls[0].startswith("data:image/")
    assert srv.requests[0].body["reasoning_effort"] == "low"
    doc = json.loads((out / "events.json").read_text())
    dec = [e for e in doc["events"] if e["event"] == "decision"][0]
    assert dec["choice_id"] == 3 and dec["selector"].startswith("vlm") and dec["latency_s"] == 5.0
    assert dec["action"] == "move away to port slowly"
    assert dec["request_options"] == {"reasoning_effort": "low"} and dec["prompt_id"] == "conservative.v3"
    fb = [e for e in doc["events"] if e["event"] == "fallback_started"][0]
    assert fb["order"] == "fallback_path" and len(fb["path"]) == 2
    # the vessel follows the frozen path at the anomaly speed
    import csv
    with open(out / "log.csv") as fh:
        rows = list(csv.DictReader(fh))
    t = np.array([float(r["t"]) for r in rows])
    u = np.array([float(r["u"]) for r in rows])
    order = np.array([int(r["order"]) for r in rows])
    on_path = (order == 2) & (t > fb["t"] + 25.0) & (t < 90.0)
    assert on_path.sum() > 50
    assert np.mean(u[on_path]) == pytest.approx(0.5144, abs=0.12)
    assert doc["voyage_plan_before"] == doc["voyage_plan_after"]


def test_demo_with_an_unreachable_vlm_keeps_station(tmp_path):
    scen = _short_demo(tmp_path)
    out = tmp_path / "down"
    rc = main(["demo", "--out", str(out), "--scenario", str(scen), "--vlm-url", refused_url(), "--model", "m",
               "--no-plots"])
    assert rc == 0
    doc = json.loads((out / "events.json").read_text())
    dec = [e for e in doc["events"] if e["event"] == "decision"][0]
    assert dec["choice_id"] == 0 and dec["fallback_reason"] in ("http_error", "timeout")
    fb = [e for e in doc["events"] if e["event"] == "fallback_started"][0]
    assert fb["order"] == "fallback_station"


def test_demo_voyage_resumes_only_after_alert_clear_and_release(tmp_path):
    """Alert clears during the manual phase: the voyage plan comes back only once the operator lets go."""
    data_alert = {"time_s": 48.0, "clear_s": 95.0}
    scen = _short_demo(tmp_path, alert=data_alert)
    out = tmp_path / "clear"
    rc = main(["demo", "--out", str(out), "--scenario", str(scen), "--selector", "keep-station", "--no-plots"])
    assert rc == 0
    doc = json.loads((out / "events.json").read_text())
    ev = {}
    for e in doc["events"]:
        ev.setdefault(e["event"], e["t"])
    assert ev["override_started"] < ev["alert_cleared"] < ev["voyage_resumed"]
    # released is the release time, voyage_resumed follows the operator letting go (never while active)
    assert ev["voyage_resumed"] >= ev["released"] - 1e-9
    import csv
    with open(out / "log.csv") as fh:
        rows = list(csv.DictReader(fh))
    t = np.array([float(r["t"]) for r in rows])
    order = np.array([int(r["order"]) for r in rows])
    active = np.array([int(r["joystick_active"]) for r in rows]) > 0
    mode = np.array([int(r["mode"]) for r in rows])
    assert not np.any((order == 0) & active & (t > ev["alert"]))  # no voyage order while the human steers
    assert order[-1] == 0 and mode[-1] == 0  # AUTONOMY on the voyage plan at the end
    assert doc["voyage_plan_before"] == doc["voyage_plan_after"]


def test_a_perception_fault_is_a_named_station_keeping_decision(monkeypatch, tmp_path):
    """A segmenter that raises at the alert must not stop the loop: decision 0, said why."""
    import json

    import lookout.segmentation as seg
    from hil.loop import load_demo
    from hil.studies.demo import run_demo

    def broken(self, image):
        raise RuntimeError("sensor frame corrupted")

    monkeypatch.setattr(seg.ClassicalSegmenter, "water_mask", broken)
    demo = load_demo("scenarios/demo_harbour.yaml")
    run_demo(demo, tmp_path, progress=False, frames=False)
    events = json.loads((tmp_path / "events.json").read_text())["events"]
    names = [e["event"] for e in events]
    assert "perception_failed" in names
    failed = next(e for e in events if e["event"] == "perception_failed")
    assert "sensor frame corrupted" in failed["error"]
    decision = next(e for e in events if e["event"] == "decision")
    assert decision["choice_id"] == 0
    assert decision["selector"] == "oracle"
    assert decision["fallback_reason"] == "no_candidates"
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["complete"] is True


def test_bev_demo_asks_the_vlm_with_both_images(tmp_path, chat_server):
    """perception.mode bev: the VLM gets the bev prompt, the camera overlay and the numbered BEV map."""
    srv = chat_server([selection_json(choice_id=2, see="fire at the pier head, open water astern",
                                      implications="keep away from the heat", action="back away slowly")])
    scen = _short_demo(tmp_path, perception={"mode": "bev", "sensors": {"lidar": {"resolution_deg": 1.0}}})
    out = tmp_path / "vlm_bev"
    rc = main(["demo", "--out", str(out), "--scenario", str(scen), "--vlm-url", srv.url, "--model", "test-vlm",
               "--decision-latency", "5", "--no-plots"])
    assert rc == 0
    assert len(srv.requests) == 1
    assert len(srv.requests[0].image_urls) == 2 and all(u.startswith("data:image/") for u in srv.requests[0].image_urls)
    doc = json.loads((out / "events.json").read_text())
    dec = [e for e in doc["events"] if e["event"] == "decision"][0]
    assert dec["choice_id"] == 2 and dec["prompt_id"].startswith("bev.")
    s = json.loads((out / "summary.json").read_text())
    assert s["perception_mode"] == "bev" and s["shield"] is True and s["contacts"] == 0 and s["groundings"] == 0
    assert (out / "bev_alert.png").is_file()
