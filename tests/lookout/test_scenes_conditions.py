"""Fog and night in the scene renderer: the keys, their checks, and frames the camera health check rejects."""
from pathlib import Path

import numpy as np
import pytest
import yaml

from lookout.scenes import Conditions, load_scene, render_scene, scene_from_dict, scene_with_conditions
from lookout.sensors import frame_health
from vessel_model.config import ConfigError

ROOT = Path(__file__).resolve().parents[2]
DEMO = ROOT / "scenarios/scenes/harbour_demo_fire.yaml"
POSE = [148.0, 32.0, 0.0]


def demo_dict(**extra):
    d = yaml.safe_load(DEMO.read_text())
    d.update(extra)
    return d


def test_keys_in_a_scene_file_are_folded_into_the_light():
    sc = scene_from_dict(demo_dict(weather={"fog_visibility_m": 40}, lighting="night"), "fog.yaml",
                         base_dir=DEMO.parent)
    assert sc.conditions == Conditions(fog_visibility_m=40.0, lighting="night")
    assert sc.haze.visibility_m == 40.0 and sc.light.brightness < 0.2
    clear = sc.clear_day
    assert clear.conditions.clear_day and clear.haze.visibility_m == load_scene(DEMO).haze.visibility_m


@pytest.mark.parametrize("extra, key", [({"weather": {"fog_visibility_m": -5}}, "weather.fog_visibility_m"),
                                        ({"weather": {"fog_visibility_m": 0}}, "weather.fog_visibility_m"),
                                        ({"weather": {"fog_visibility_m": "thick"}}, "weather.fog_visibility_m"),
                                        ({"weather": {"rain_mm_h": 3}}, "weather.rain_mm_h"),
                                        ({"weather": {"fog_colour": "mauve"}}, "weather.fog_colour"),
                                        ({"weather": "foggy"}, "weather"),
                                        ({"lighting": "twilight"}, "lighting")])
def test_bad_weather_and_lighting_name_the_file_and_key(extra, key):
    with pytest.raises(ConfigError) as e:
        scene_from_dict(demo_dict(**extra), "bad.yaml", base_dir=DEMO.parent)
    assert e.value.key == key and str(e.value).startswith("bad.yaml: key")


def test_scenario_overrides_start_from_the_clear_day():
    sc = load_scene(DEMO)
    assert scene_with_conditions(sc, {"duration_s": 10}) is sc            # nothing to change: the same object
    fog = scene_with_conditions(sc, {"weather": {"fog_visibility_m": 60}}, "scenario.yaml")
    night = scene_with_conditions(fog, {"weather": None, "lighting": "night"})
    assert night.conditions == Conditions(fog_visibility_m=60.0, lighting="night")   # weather: null keeps the fog
    day = scene_with_conditions(night, {"weather": {"fog_visibility_m": None}, "lighting": "day"})
    assert day.conditions.clear_day and day.haze == sc.haze and day.light == sc.light
    with pytest.raises(ConfigError, match="scenario.yaml: key 'scene_lighting'"):
        scene_with_conditions(sc, {"lighting": "dark"}, "scenario.yaml", prefix="scene_")


def test_fog_and_night_frames_are_degraded_and_detected():
    sc = load_scene(DEMO)
    day = render_scene(sc, POSE)
    fog = render_scene(scene_with_conditions(sc, {"weather": {"fog_visibility_m": 40}}), POSE)
    night_scene = scene_with_conditions(sc, {"lighting": "night"})
    night = render_scene(night_scene, POSE)
    assert frame_health(day.image).usable
    assert frame_health(fog.image).reason == "fogged"
    assert frame_health(night.image).reason == "dark"
    # fog washes out the far quays: the upper half moves to the fog colour and loses its spread
    assert fog.image[:360, :900].std() < 0.5 * day.image[:360, :900].std()      # (left of the fire)
    # the fire still burns at night: its pixels stay bright and red
    fire = [h for h in night.hazards if h["kind"] == "fire"][0]
    u0, v0, u1, v1 = fire["bbox"]
    patch = night.image[v0:v1 + 1, u0:u1 + 1].reshape(-1, 3).astype(int)
    assert patch[:, 0].max() > 200 and np.median(night.image) < 30
    # the same ground truth, and a reproducible noise for the same pose
    np.testing.assert_array_equal(night.water_mask, day.water_mask)
    np.testing.assert_array_equal(render_scene(night_scene, POSE).image, night.image)
    assert not np.array_equal(render_scene(night_scene, [148.0, 32.5, 0.0]).image[:50], night.image[:50])
