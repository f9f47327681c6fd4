"""Capability screen of tuning condition sets (``within_capability``, hil.studies.tuning.screen)."""
from __future__ import annotations

import copy
import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest

from allocation.capability import StaticCapability
from hil.studies.tuning import load_study
from hil.studies.tuning.report_md import screen_lines
from hil.studies.tuning.spec import screen_for
from hil.studies.tuning.report import screen_json
from vessel_model.config import ConfigError, load_yaml
from vessel_model.params import milliampere

ROOT = Path(__file__).resolve().parents[2]
STUDY = ROOT / "scenarios" / "tuning" / "dp_gusts.yaml"


def _study(n=8, **over):
    """The shipped study, with ``n`` cases in each set: 8 (its earlier size, whose held-out case 3 lies beyond
    the envelope) unless asked."""
    data = copy.deepcopy(load_yaml(STUDY))
    data["conditions"]["n"] = n
    data["held_out"]["n"] = n
    data.update(over)
    return load_study(data=data, base_dir=STUDY.parent)


def test_the_shipped_study_screens_its_16_conditions():
    spec = _study(n=load_yaml(STUDY)["conditions"]["n"])
    kept, dropped = spec.screened({}, held_out=False)
    assert len(kept) == 16                                  # refilled to n
    assert [v.label for v in dropped] == ["dp_hold_wind#2", "dp_hold_wind#4", "dp_hold_wind#10"]
    assert all(v.condition == "thruster_2_lost" and v.wind_m_s > v.limit_m_s for v in dropped)
    kept, dropped = spec.screened({}, held_out=True)
    assert len(kept) == 16 and dropped == []


def test_held_out_case_beyond_the_envelope_is_dropped_listed_and_replaced():
    spec = _study()
    kept, dropped = spec.screened({}, held_out=True)
    assert len(kept) == 8                                   # refilled to n
    assert [v.label for v in dropped] == ["dp_hold_wind#3"]
    v = dropped[0]
    assert v.condition == "thruster_2_lost" and v.wind_m_s > v.limit_m_s
    assert 11.0 < v.limit_m_s < v.wind_m_s < 12.0
    assert "dp_hold_wind#3" not in [lab for lab, _ in kept]
    assert any(lab.startswith("dp_hold_wind#r1.") for lab, _ in kept)
    # cases() is the kept list
    assert [lab for lab, _ in spec.cases({}, held_out=True)] == [lab for lab, _ in kept]


def test_every_kept_case_is_inside_and_off_keeps_everything():
    spec = _study()
    for ho in (False, True):
        kept, _ = spec.screened({}, ho)
        for lab, case in kept:
            assert screen_for(0.8).judge(lab, case).inside
    off = _study(within_capability=False)
    kept, dropped = off.screened({}, held_out=True)
    assert dropped == [] and "dp_hold_wind#3" in [lab for lab, _ in kept] and len(kept) == 8


def test_limit_matches_the_capability_sweep_when_the_current_is_co_linear():
    spec = _study()
    lab, case = spec.cases({}, held_out=True)[0]
    scen = copy.deepcopy(case.scenario)
    scen["current"] = {"speed_m_s": 0.2, "from_deg": scen["wind"]["from_deg"]}
    scen["control"]["setpoint"]["heading_deg"] = 0.0
    sc = dataclasses.replace(case, scenario=scen)
    v = screen_for(0.8).judge("x", sc)
    params = milliampere()
    ref = StaticCapability(params).sweep(np.radians([scen["wind"]["from_deg"]]), 0.2, v.condition)[0]
    assert math.isclose(v.limit_m_s, ref.max_wind_m_s, rel_tol=1e-6)


def test_report_and_screened_json_list_the_dropped_case():
    spec = _study()
    js = screen_json(spec)
    assert [d["label"] for d in js["held_out"]["dropped"]] == ["dp_hold_wind#3"]
    assert len(js["held_out"]["kept"]) == 8 and js["within_capability"]["utilisation"] == 0.8
    text = "\n".join(screen_lines(spec))
    assert "dp_hold_wind#3" in text and "Level 1 limit" in text and "thruster_2_lost" in text


@pytest.mark.parametrize("value, key", [
    ({"utilisation": 0.0}, "within_capability.utilisation"),
    ({"utilisation": 1.5}, "within_capability.utilisation"),
    ({"refill": "yes"}, "within_capability.refill"),
    ({"margin": 1.0}, "within_capability.margin"),
    ("all", "within_capability"),
])
def test_bad_within_capability_names_the_key(value, key):
    with pytest.raises(ConfigError) as e:
        _study(within_capability=value)
    assert e.value.key == key
