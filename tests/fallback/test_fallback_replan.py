"""Receding-horizon re-decision: hysteresis, voyage-plan integrity, events, turn-to-look primitives."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

from guidance import Path as GPath
from hil.hmi import Mode
from hil.supervisor import Order, Supervisor, SupervisorConfig, replaces
from lookout.scenes import load_scene
from lookout.selector import get_selector

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("margin", [0.0, 0.05, 0.5, 1.0])
@pytest.mark.parametrize("score", [-1.0, -0.3, 0.0, 1e-9, 0.7, 1.0])
def test_hysteresis_never_flips_on_equal_scores(margin, score):
    assert not replaces(score, score, margin)
    assert not replaces(float("nan"), score, margin) and not replaces(score, float("inf"), margin)
    assert replaces(score + margin + 1e-6, score, margin)     # a gain beyond the margin does replace
    if margin > 0:
        assert not replaces(score + 0.5 * margin, score, margin)   # inside the margin: keep


class SameConfidence:
    """A real offline selector whose every decision carries the same confidence (a VLM-like score)."""

    name = "forward"

    def __init__(self):
        self.inner = get_selector("forward")
        self.calls = 0

    def select(self, candidates, overlay=None):
        self.calls += 1
        return dataclasses.replace(self.inner.select(candidates, overlay), confidence=0.7)


def test_equal_confidence_never_replaces_and_the_voyage_plan_is_untouched():
    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    voyage = GPath([[30.0, 32.0], [280.0, 32.0]], 1.03)
    wp0 = voyage.waypoints.copy()
    sel = SameConfidence()
    sup = Supervisor(scene, voyage, selector=sel, config=SupervisorConfig(latency_s=2.0, replan_period_s=3.0,
                                                                          replan_margin=0.0,
                                                                          segmentation="ground_truth"))
    pose = np.array([120.0, 32.0, 0.0])
    first_path = None
    for k in range(int(20.0 / 0.05)):
        t = k * 0.05
        out = sup.step(t, 0.05, {"alert": True, "pose": pose, "nu": np.array([0.5, 0.0, 0.0]),
                                 "mode": Mode.FALLBACK, "joystick_active": False})
        if out["order"] is Order.FALLBACK_PATH and first_path is None:
            first_path = out["path"]
        if out["path"] is not None and out["order"] is Order.FALLBACK_PATH:
            pose = pose + np.array([0.5 * 0.05, 0.0, 0.0])   # the vessel moves on (no plant needed here)
    ev = [e for e in sup.events if e["event"] == "redecision"]
    assert len(ev) >= 3 and sel.calls == 1 + len([e for e in sup.events if e["event"] == "redecision_frame"])
    assert all(e["score_new"] == e["score_current"] == 0.7 and not e["replaced"] for e in ev)
    assert not [e for e in sup.events if e["event"] == "fallback_replaced"]
    assert sup.path is first_path                              # the first choice is still the order
    assert sup.voyage_plan is voyage and np.array_equal(voyage.waypoints, wp0)
    assert len(sup.frames) == 1 + len(ev)                      # every frame kept (memory of earlier candidates)


def test_no_redecision_while_the_operator_has_the_joystick():
    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    sup = Supervisor(scene, GPath([[30.0, 32.0], [280.0, 32.0]], 1.03), selector=SameConfidence(),
                     config=SupervisorConfig(latency_s=1.0, replan_period_s=1.0, segmentation="ground_truth"))
    pose = np.array([120.0, 32.0, 0.0])
    for k in range(int(8.0 / 0.05)):
        t = k * 0.05
        sup.step(t, 0.05, {"alert": True, "pose": pose, "mode": Mode.FALLBACK, "joystick_active": t >= 2.5})
    names = [e["event"] for e in sup.events]
    assert "redecision_frame" in names
    assert all(e["t"] < 2.5 for e in sup.events if e["event"].startswith("redecision"))


@pytest.fixture(scope="module")
def replan_demo(tmp_path_factory):
    from hil.loop import load_demo
    from hil.studies.demo import run_demo
    out = tmp_path_factory.mktemp("replan")
    setup = load_demo(ROOT / "scenarios" / "demo_harbour_replan.yaml")
    return run_demo(setup, out, progress=False, frames=False), out, setup


def test_replan_demo_events_follow_the_hysteresis_and_never_edit_the_plan(replan_demo):
    s, out, setup = replan_demo
    assert s["complete"] and s["voyage_plan_unchanged"]
    doc = json.loads((out / "events.json").read_text())
    assert doc["voyage_plan_before"] == doc["voyage_plan_after"]
    ev = doc["events"]
    red = [e for e in ev if e["event"] == "redecision"]
    assert red, "the re-decision ran"
    m = setup.supervisor.replan_margin
    for e in red:
        assert e["replaced"] == (replaces(e["score_new"], e["score_current"], m) and e["fallback_reason"] is None)
    rep_t = [e["t"] for e in ev if e["event"] == "fallback_replaced"]
    assert rep_t == [e["t"] for e in red if e["replaced"]]
    t_over = next(e["t"] for e in ev if e["event"] == "override_started")
    assert all(e["t"] < t_over for e in ev if e["event"].startswith("redecision"))
    # the first choice of the oracle with turn primitives turns the vessel to look (station keeping + heading change)
    start = next(e for e in ev if e["event"] == "fallback_started")
    if start["path"] is None:
        assert start["order"] == "fallback_station"
        assert abs(start["station"][2] - doc["fallback_plan"]["station_heading_rad"]) > np.radians(20)
    assert s["relief_closed_loop_m"]["60"] is not None


class FailsAfterFirst(SameConfidence):
    """Decides once, then raises (a broken selector at every re-decision)."""

    def select(self, candidates, overlay=None):
        if self.calls >= 1:
            self.calls += 1
            raise RuntimeError("selector down")
        return dataclasses.replace(super().select(candidates, overlay), confidence=0.0)


def test_a_failed_redecision_never_replaces_the_order():
    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    sup = Supervisor(scene, GPath([[30.0, 32.0], [280.0, 32.0]], 1.03), selector=FailsAfterFirst(),
                     config=SupervisorConfig(latency_s=1.0, replan_period_s=2.0, replan_margin=0.0,
                                             segmentation="ground_truth"))
    pose = np.array([120.0, 32.0, 0.0])
    for k in range(int(9.0 / 0.05)):
        out = sup.step(k * 0.05, 0.05, {"alert": True, "pose": pose, "mode": Mode.FALLBACK, "joystick_active": False})
    first = next(e for e in sup.events if e["event"] == "fallback_started")
    red = [e for e in sup.events if e["event"] == "redecision"]
    assert red and all(e["fallback_reason"] == "no_candidates" and not e["replaced"] for e in red)
    assert sum(e["event"] == "perception_failed" for e in sup.events) == len(red)
    assert out["order"].value == first["order"]
