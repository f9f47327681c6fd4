"""Level 3 DP capability: the runner's search on real closed-loop runs, a lost thruster, the command on the campaign."""
from __future__ import annotations

import copy
import csv
import json
import math

import numpy as np
import pytest

from hil.studies.capability.level3 import (LostThrusterAllocator, Level3Settings, base_scenario, check_case, run_case,
                                   trial)
from hil.cli import main
from hil.loop.scenario import Scenario
from vessel_model import milliampere
from vessel_model.config import ConfigError

SHORT = Level3Settings(duration_s=40.0, ramp_s=8.0, current_m_s=0.2, tol_m_s=0.5)


def _scenario(direction_deg, condition="intact", speed=None):
    sc = base_scenario(SHORT)
    sc["wind"]["from_deg"] = direction_deg
    sc["capability"]["condition"] = condition
    if speed is not None:
        sc["wind"]["speed_m_s"] = speed
    return sc


def _trial(direction_deg, speed, condition="intact"):
    from allocation import AzimuthAllocator

    sc = _scenario(direction_deg, condition, speed)
    sc.pop("capability")
    sc["current"]["from_deg"] = direction_deg
    s = Scenario.from_dict(sc, source="t")
    p = s.params()
    alloc = (AzimuthAllocator(p, s.dt_s) if condition == "intact" else
             LostThrusterAllocator(p, s.dt_s, int(condition.split("_")[1]) - 1, np.zeros(4)))
    return trial(s, p, alloc, 5.0, math.radians(3.0))


def test_runner_brackets_the_limit_between_a_run_that_holds_and_one_that_fails():
    r = run_case(_scenario(90.0), None, False, radius_m=5.0, heading_band_deg=3.0, tol_m_s=0.5)
    assert r["complete"] and r["limiting"] in ("position", "heading")
    assert 0 < r["max_wind_m_s"] < r["first_failure_m_s"] <= r["max_wind_m_s"] + 0.5 + 1e-9
    # the dynamics cost something: no more than the static limit at full thrust
    assert r["max_wind_m_s"] <= 1.02 * r["level1_full_thrust_m_s"]
    assert _trial(90.0, r["max_wind_m_s"])["holds"]
    bad = _trial(90.0, r["first_failure_m_s"])
    assert not bad["holds"] and bad["t_end"] < SHORT.duration_s
    assert r["max_position_m"] <= 5.0 and r["runs"] >= 3


def test_a_lost_thruster_has_no_thrust_and_the_rest_holds_less():
    from allocation import AzimuthAllocator

    p = milliampere()
    alloc = LostThrusterAllocator(p, 0.05, 0, np.array([0.1, 0.2, 0.3, 0.4]))
    for _ in range(200):   # azimuths turn at their rate limit first
        res = alloc.allocate([150.0, -80.0, 40.0])
        assert res.f[0] == 0.0 and res.alpha[0] == pytest.approx(0.1)
    assert res.feasible
    np.testing.assert_allclose(res.tau, [150.0, -80.0, 40.0], atol=1e-3)
    # three thrusters cannot give what four can: a pure sway force of 850 N
    for _ in range(200):
        res = alloc.allocate([0.0, 850.0, 0.0])
    ref = AzimuthAllocator(p, 0.05)
    for _ in range(200):
        full = ref.allocate([0.0, 850.0, 0.0])
    assert full.feasible and not res.feasible
    # the same weather: three thrusters let the vessel drift further than four
    intact = _trial(300.0, 10.0)
    lost = _trial(300.0, 10.0, "thruster_1_lost")
    assert intact["holds"] and lost["max_position_m"] > 1.5 * intact["max_position_m"]


def test_case_validator_names_the_key():
    sc = _scenario(30.0, "thruster_9_lost")
    with pytest.raises(ConfigError) as exc:
        check_case(sc, "case.yaml")
    assert exc.value.key == "capability.condition"
    sc = copy.deepcopy(_scenario(30.0))
    sc["capability"]["bogus"] = 1
    with pytest.raises(ConfigError, match="capability.bogus"):
        check_case(sc, "case.yaml")


def test_command_level3_on_the_campaign_in_process(tmp_path):
    out = tmp_path / "l3"
    assert main(["capability", "--level", "3", "--directions", "4", "--duration-s", "20", "--workers", "1",
                 "--current-m-s", "0.1", "--out", str(out)]) == 0
    with open(out / "capability.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["level"] for r in rows] == ["1"] * 4 + ["3"] * 4
    doc = json.loads((out / "capability.json").read_text())
    ratios = doc["level3_over_level1"]["intact"]
    assert set(ratios) == {"0", "90", "180", "270"}
    assert all(0.3 < v < 1.3 for v in ratios.values())
    assert doc["level3"]["engine"].startswith("hil.studies.campaign") and doc["level3"]["closed_loop_runs"] >= 12
    # the campaign's own records stay beside the results (resumable)
    camp = json.loads((out / "level3" / "campaign.json").read_text())
    assert camp["runner"] == "dp_capability" and camp["counts"]["ok"] == 4
    # port/starboard symmetric hull: beam winds from either side within the search tolerance
    l3 = {float(r["direction_deg"]): float(r["max_wind_m_s"]) for r in rows if r["level"] == "3"}
    assert l3[90.0] == pytest.approx(l3[270.0], abs=0.5 + 0.05 * l3[90.0])
    assert not (out / "INCOMPLETE.json").exists()
