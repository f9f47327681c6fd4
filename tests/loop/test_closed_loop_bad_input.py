"""Scenario files: strict loading, one clear error naming file and key, exit 2, nothing written."""
import math
from pathlib import Path

import pytest
import yaml

from hil.cli import main
from hil.loop.scenario import ControlMode, Scenario
from vessel_model import ConfigError, KNOT

ROOT = Path(__file__).resolve().parents[2]


def base_dp():
    return yaml.safe_load((ROOT / "scenarios" / "dp_hold.yaml").read_text())


def base_path():
    return yaml.safe_load((ROOT / "scenarios" / "los_transit.yaml").read_text())


def test_shipped_scenarios_load():
    dp = Scenario.from_yaml(ROOT / "scenarios" / "dp_hold.yaml")
    assert dp.control.mode is ControlMode.DP and dp.duration_s == 180.0 and dp.dt_s == 0.05
    assert dp.initial.north_m == 5.0 and dp.initial.east_m == 5.0
    assert math.degrees(dp.initial.x[2]) == pytest.approx(20.0)
    # 0.2 m/s from the east: the water moves west.
    assert dp.current.velocity_n == pytest.approx([0.0, -0.2], abs=1e-12)
    los = Scenario.from_yaml(ROOT / "scenarios" / "los_transit.yaml")
    p = los.path
    assert p.n_waypoints == 4
    assert all(40.0 <= L <= 120.0 for L in p.leg_lengths)
    assert max(abs(math.degrees(a)) for a in p.turn_angles()) > 60.0
    assert p.speeds_m_s == pytest.approx([2 * KNOT, 2 * KNOT, 1 * KNOT])


def test_extra_sections_can_be_popped_and_the_rest_loaded():
    data = base_dp()
    data["alert"] = {"t_s": 10.0}
    with pytest.raises(ConfigError):
        Scenario.from_dict(dict(data), source="demo.yaml")
    mine = data.pop("alert")
    assert Scenario.from_dict(data, source="demo.yaml").name == "dp_hold" and mine == {"t_s": 10.0}


def mutate(data, path, value):
    d = data
    for k in path[:-1]:
        d = d[k]
    if value is DELETE:
        del d[path[-1]]
    else:
        d[path[-1]] = value
    return data


DELETE = object()

CASES = [
    ("unknown top-level key", base_dp, ("colour",), "red", "colour"),
    ("unknown nested key", base_dp, ("initial", "heading"), 3.0, "initial.heading"),
    ("missing field", base_dp, ("duration_s",), DELETE, "duration_s"),
    ("missing nested field", base_dp, ("initial", "north_m"), DELETE, "initial.north_m"),
    ("NaN", base_dp, ("current", "speed_m_s"), float("nan"), "current.speed_m_s"),
    ("NaN waypoint", base_path, ("control", "waypoints", 1, 0), float("nan"), "control.waypoints"),
    ("negative step", base_dp, ("dt_s",), -0.05, "dt_s"),
    ("zero step", base_dp, ("dt_s",), 0.0, "dt_s"),
    ("negative duration", base_dp, ("duration_s",), -1.0, "duration_s"),
    ("bad substeps", base_dp, ("plant_substeps",), 0, "plant_substeps"),
    ("short leg", base_path, ("control", "waypoints", 2), [104.0, 3.0], "control.waypoints[2]"),
    ("one waypoint", base_path, ("control", "waypoints"), [[0.0, 0.0]], "control.waypoints"),
    ("wrong speed count", base_path, ("control", "speed_kn"), [2.0, 1.0], "control.speed_kn"),
    ("negative speed", base_path, ("control", "speed_kn"), -2.0, "control.speed_kn"),
    ("unknown mode", base_dp, ("control", "mode"), "hover", "control.mode"),
    ("path key in dp mode", base_dp, ("control", "waypoints"), [[0, 0], [50, 0]], "control.waypoints"),
    ("negative sensor noise", base_dp, ("sensors", "gnss_noise_std_m"), -1.0, "sensors.gnss_noise_std_m"),
    ("zero sensor rate", base_dp, ("sensors", "compass_rate_hz"), 0.0, "sensors.compass_rate_hz"),
    ("missing vessel file", base_dp, ("vessel",), "nowhere.yaml", "vessel"),
    ("wrong azimuth count", base_dp, ("initial", "azimuth_deg"), [0.0, 0.0], "initial.azimuth_deg"),
]


@pytest.mark.parametrize("what, make, path, value, key", CASES, ids=[c[0] for c in CASES])
def test_bad_scenario_is_rejected_with_file_and_key(tmp_path, what, make, path, value, key):
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(mutate(make(), path, value)))
    with pytest.raises(ConfigError) as err:
        Scenario.from_yaml(f)
    assert err.value.key is not None and err.value.key.startswith(key)
    assert str(f) in str(err.value)


@pytest.mark.parametrize("what, make, path, value, key", [CASES[i] for i in (0, 2, 4, 6, 10)],
                         ids=[CASES[i][0] for i in (0, 2, 4, 6, 10)])
def test_cli_exits_2_and_writes_nothing(tmp_path, capsys, what, make, path, value, key):
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(mutate(make(), path, value)))
    out = tmp_path / "out"
    assert main(["simulate", str(f), "--out", str(out), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "bad.yaml" in err and key in err
    assert not out.exists()


def test_cli_missing_file_and_not_yaml(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["simulate", str(tmp_path / "none.yaml"), "--out", str(out)]) == 2
    f = tmp_path / "junk.yaml"
    f.write_text("name: [unclosed\n")
    assert main(["simulate", str(f), "--out", str(out)]) == 2
    assert not out.exists()
    assert "none.yaml" in capsys.readouterr().err


def test_tune_rejects_bad_bandwidth(tmp_path, capsys):
    assert main(["tune", "dp", "--bandwidth", "-1", "--out", str(tmp_path / "t")]) == 2
    assert not (tmp_path / "t").exists()
