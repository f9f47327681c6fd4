"""Offline selectors, the registry and voting rules on hand-made candidate sets."""
from __future__ import annotations

import numpy as np
import pytest

from lookout.candidate_set import CandidateSet
from lookout.selector import (CallRecord, Decision, FallbackReason, Oracle, aggregate_calls, get_selector,
                              selector_names, strict_majority)
from selector_fixtures import FAN, make_set

EMPTY = CandidateSet(candidates=(), image_size=(1280, 720))


@pytest.mark.parametrize("name, expected", [
    ("keep-station", 0),
    ("keep-course", 3),      # bearing +5 deg is the smallest |bearing|
    ("keep-starboard", 5),   # +40 deg
    ("forward", 3),          # x = 4 + 30 cos(5 deg) is the largest
    ("clearance", 3),        # 120 px
])
def test_baselines_on_fan(name, expected):
    d = get_selector(name).select(FAN)
    assert d.choice_id == expected
    assert d.selector == name and d.votes == (expected,)
    assert d.fallback_reason is None and d.prompt_sha256 is None and d.calls == ()


def test_baselines_differ_when_geometry_differs():
    cands = make_set([(10.0, -2.0), (30.0, 1.0), (12.0, 9.0)], clearances=[90.0, 40.0, 60.0])
    assert get_selector("keep-course").select(cands).choice_id == 2      # bearing atan(1/26) smallest
    assert get_selector("keep-starboard").select(cands).choice_id == 3
    assert get_selector("forward").select(cands).choice_id == 2
    assert get_selector("clearance").select(cands).choice_id == 1


def test_ties_go_to_smaller_id():
    cands = make_set([(20.0, -5.0), (20.0, 5.0)], clearances=[50.0, 50.0])
    assert get_selector("keep-course").select(cands).choice_id == 1
    assert get_selector("clearance").select(cands).choice_id == 1
    assert get_selector("forward").select(cands).choice_id == 1


@pytest.mark.parametrize("name", ["keep-station", "keep-course", "keep-starboard", "forward", "clearance"])
def test_empty_set_is_station_keeping(name):
    d = get_selector(name).select(EMPTY)
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.NO_CANDIDATES


def test_oracle_moves_away_from_hazard():
    # hazard ahead to port: the oracle takes the most starboard-and-away path
    cands = make_set([(30.0, -20.0), (30.0, 0.0), (25.0, 20.0)])
    d = get_selector("oracle", hazards_body_m=[[20.0, -8.0]]).select(cands)
    assert d.choice_id == 3 and d.selector == "oracle"


def test_oracle_keeps_station_when_all_paths_approach():
    cands = make_set([(30.0, -3.0), (30.0, 3.0)])
    oracle = Oracle(hazards_body_m=[20.0, 0.0])
    d = oracle.select(cands)
    assert d.choice_id == 0 and d.fallback_reason is None
    s = oracle.standoffs(cands)
    assert s[0] == pytest.approx(16.0)   # the anchor (4, 0) stays 16 m from the hazard


def test_oracle_nearest_hazard_counts():
    cands = make_set([(30.0, -20.0), (30.0, 20.0)])
    # two hazards, one on each side; the starboard one is nearer the starboard path's end
    s = Oracle(hazards_body_m=[[19.0, -22.0], [23.0, 14.0]]).standoffs(cands)
    U, t = 1852.0 / 3600.0, 30.0
    for cid, end in ((1, (30.0, -20.0)), (2, (30.0, 20.0))):
        a, p = np.array([4.0, 0.0]), np.array(end)
        x = a + U * t * (p - a) / np.linalg.norm(p - a)
        expect = min(np.hypot(*(x - [19.0, -22.0])), np.hypot(*(x - [23.0, 14.0])))
        assert s[cid] == pytest.approx(expect, rel=1e-12)


def test_oracle_without_hazard_is_an_error():
    with pytest.raises(ValueError, match="no hazard"):
        get_selector("oracle")
    with pytest.raises(ValueError, match="shape"):
        Oracle(hazards_body_m=np.zeros((0, 2)))


def test_registry_errors():
    assert "oracle" in selector_names() and "vlm" in selector_names()
    with pytest.raises(ValueError, match="unknown selector"):
        get_selector("keep-port")
    with pytest.raises(TypeError, match="unrecognized keyword"):
        get_selector("keep-course", votes=3)
    with pytest.raises(TypeError, match="base_url"):
        get_selector("vlm", model="m")
    sel = get_selector("vlm:qwen2.5-vl", base_url="http://127.0.0.1:1/v1")
    assert sel.name == "vlm:qwen2.5-vl"


def _call(vote, valid=True, reason=None, see=None):
    parsed = {"see": see, "implications": "i", "action": "a", "choice_id": vote, "confidence": 0.5} if valid else None
    return CallRecord(raw="", valid=valid, choice_id=vote if valid else 0, latency_s=0.1, reason=reason, parsed=parsed)


def test_strict_majority_rule():
    assert strict_majority([3, 3, 1]) == 3
    assert strict_majority([1, 2, 3]) is None
    assert strict_majority([1, 1, 2, 2]) is None           # 2 is not > floor(4/2)
    assert strict_majority([2, 2, 2, 1]) == 2
    assert strict_majority([4]) == 4
    assert strict_majority([]) is None


def test_aggregate_reasons():
    T, H, I, O = (FallbackReason.TIMEOUT, FallbackReason.HTTP_ERROR, FallbackReason.INVALID_JSON,
                  FallbackReason.OUT_OF_RANGE)
    # the model validly chose 0 by majority: no fallback reason
    assert aggregate_calls([_call(0), _call(0), _call(2)])[:2] == (0, None)
    # forced zeros made the majority: dominant failure reason
    assert aggregate_calls([_call(0, False, T), _call(0, False, T), _call(2)])[:2] == (0, T)
    assert aggregate_calls([_call(0, False, O), _call(0), _call(2)])[:2] == (0, O)
    # tie between failure kinds: precedence timeout > http_error > invalid_json > out_of_range
    assert aggregate_calls([_call(0, False, I), _call(0, False, H), _call(2)])[:2] == (0, H)
    assert aggregate_calls([_call(0, False, O), _call(0, False, I), _call(0, False, T)])[:2] == (0, T)
    # a valid majority survives one failed call
    choice, reason, text = aggregate_calls([_call(2, see="x"), _call(0, False, T), _call(2, see="y")])
    assert (choice, reason, text.parsed["see"]) == (2, None, "x")
    assert aggregate_calls([_call(1), _call(2), _call(0, False, T)])[:2] == (0, FallbackReason.NO_MAJORITY)
    with pytest.raises(ValueError):
        aggregate_calls([])


def test_decision_json_round_trip(tmp_path):
    d = get_selector("keep-course").select(FAN)
    path = d.to_json(tmp_path / "sub" / "DECISION.json")
    back = Decision.from_json(path)
    assert back.to_dict() == d.to_dict()
    keys = set(d.to_dict())
    assert keys == {"choice_id", "selector", "votes", "fallback_reason", "see", "implications", "action",
                    "confidence", "latency_s", "prompt_sha256", "prompt_id", "request_options", "calls"}
    assert not list(tmp_path.glob("sub/*.part"))


def test_hazards_from_scene_json(tmp_path):
    import json
    import math

    from lookout.selector.scene_hazards import hazards_from_scene
    from vessel_model.config import ConfigError

    p = tmp_path / "scene.json"
    p.write_text(json.dumps({"pose": [10.0, 0.0, 90.0],
                             "hazards": [{"kind": "fire", "position": [0.0, 20.0], "position_body": [20.0, 10.0]}]}))
    np.testing.assert_allclose(hazards_from_scene(p), [[20.0, 10.0]])            # as written at the render pose
    # an explicit alert pose moves the world position into {b}: heading north from the origin
    np.testing.assert_allclose(hazards_from_scene(p, [0.0, 0.0, 0.0]), [[0.0, 20.0]], atol=1e-12)
    np.testing.assert_allclose(hazards_from_scene(p, [0.0, 0.0, math.pi / 2]), [[20.0, 0.0]], atol=1e-12)
    p.write_text(json.dumps({"hazards": []}))
    with pytest.raises(ConfigError, match="hazards"):
        hazards_from_scene(p)
    p.write_text(json.dumps({"hazards": [{"position": [1.0, 2.0]}]}))
    with pytest.raises(ConfigError, match="pose"):
        hazards_from_scene(p)
    with pytest.raises(ConfigError, match="not found"):
        hazards_from_scene(tmp_path / "nope.json")
