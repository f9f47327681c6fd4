"""The ``perception`` section of a demo scenario: mode camera | bev, the BEV and range sensors, strict keys."""
from __future__ import annotations

import pytest

from hil.examples import folder
from hil.loop import load_demo
from vessel_model.config import ConfigError, load_yaml


def _demo(tmp_path, perception=None, supervisor=None):
    data = load_yaml(folder("scenario") / "demo_harbour.yaml")
    data["scene"] = str(folder("scenario") / data["scene"])
    if perception is not None:
        data["perception"] = perception
    if supervisor is not None:
        data["supervisor"] = {**data.get("supervisor", {}), **supervisor}
    return load_demo(tmp_path / "demo.yaml", data)


def test_modes_and_sensor_settings_are_parsed(tmp_path):
    s = _demo(tmp_path, {"mode": "camera"})
    assert s.perception.mode == "camera" and s.supervisor.shield is True
    s = _demo(tmp_path, {"mode": "bev", "sensors": {"lidar": {"resolution_deg": 1.0, "rate_hz": 5}, "radar": None},
                         "candidates": {"k": 12}})
    assert s.perception.mode == "bev" and s.perception.around.k == 12
    assert s.perception.bev.sensors.radar is None and s.perception.bev.sensors.lidar.rate_hz == 5
    assert _demo(tmp_path, supervisor={"shield": False}).supervisor.shield is False


@pytest.mark.parametrize("perception,key", [
    ({"mode": "lidar"}, "perception.mode"),
    ({"mode": "bev", "colour": 1}, "perception"),
    ({"sensors": {"lidar": {"max_range_m": -5}}}, "perception.sensors.lidar.max_range_m"),
    ({"sensors": {"lidar": {"resolution_deg": 0}}}, "perception.sensors.lidar.resolution_deg"),
    ({"sensors": {"lidar": {"fov_deg": 400}}}, "perception.sensors.lidar.fov_deg"),
    ({"candidates": {"k": 0}}, "perception.candidates.k"),
])
def test_bad_perception_names_the_file_and_key(tmp_path, perception, key):
    with pytest.raises(ConfigError) as exc:
        _demo(tmp_path, perception)
    assert key in str(exc.value) and "demo.yaml" in str(exc.value)


def test_unknown_mode_exits_2_with_one_line(tmp_path, capsys):
    import yaml

    from hil.cli import main
    data = load_yaml(folder("scenario") / "demo_harbour.yaml")
    data["scene"] = str(folder("scenario") / data["scene"])
    data["perception"] = {"mode": "radar-only"}
    p = tmp_path / "bad_mode.yaml"
    p.write_text(yaml.safe_dump(data))
    rc = main(["demo", "--scenario", str(p), "--out", str(tmp_path / "o"), "--no-plots"])
    err = capsys.readouterr().err.strip()
    assert rc == 2 and len(err.splitlines()) == 1
    assert "bad_mode.yaml" in err and "perception.mode" in err
