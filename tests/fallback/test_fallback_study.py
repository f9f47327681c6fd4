"""The fire-geometry study runner: case validation and the 'relief possible' judgement (no closed loop here)."""
from __future__ import annotations

import math

import pytest

from hil.fallback.study import check_case, relief_possible, study_scene
from vessel_model.config import ConfigError


@pytest.mark.parametrize("case,key", [({"hazard_distance_m": 0.0}, "hazard_distance_m"),
                                      ({"methods": ["zigzag"]}, "methods"),
                                      ({"replan_margin": 1.5}, "replan_margin"),
                                      ({"colour": "red"}, "colour")])
def test_bad_case_names_the_key(case, key):
    with pytest.raises(ConfigError, match=key):
        check_case(case, "case.yaml")


def test_relief_possible_follows_the_decision_chain():
    # a fire far off the starboard bow: a leg to port gains within a short latency
    assert relief_possible(math.radians(35.0), 40.0, 0.514, 2.0)[0]
    # dead ahead at 10 m, 2 kn, 30 s latency: the one decision by 60 s only sees the forward fan
    ok, best = relief_possible(0.0, 10.0, 1.03, 30.0)
    assert not ok and best <= 0.0
    # the same geometry with an 8 s latency: turn, look, leave in time
    assert relief_possible(0.0, 10.0, 1.03, 8.0)[0]


def test_study_scene_has_the_fire_and_a_burning_boat():
    sc = study_scene((120.0, 10.0))
    assert [h.kind.value for h in sc.hazards] == ["fire"] and len(sc.boats) == 1
    assert not sc.piers and len(sc.quays) == 3
