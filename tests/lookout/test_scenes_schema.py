"""Scene files: strict loading, defaults, and one clear ConfigError per bad input."""
import math

import numpy as np
import pytest
import yaml

from lookout.camera import DEFAULT_CAMERA, Camera
from lookout.scenes import HAZARD_KINDS, HazardKind, SafeSide, load_scene, parse_colour, scene_from_dict
from vessel_model.config import ConfigError

from scenes_helpers import scene_files, wall_scene


def _write(tmp_path, data, name="scene.yaml"):
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


def test_shipped_scenes_cover_every_kind_three_times():
    files = scene_files()
    assert len(files) >= 12
    counts = {k: 0 for k in HAZARD_KINDS}
    for f in files:
        s = load_scene(f)
        assert s.name == f.stem
        for h in s.hazards:
            counts[h.kind.value] += 1
    assert all(counts[k] >= 3 for k in HAZARD_KINDS), counts


def test_demo_scene_basin_is_large_enough():
    s = load_scene(scene_files()[0].parent / "harbour_demo_fire.yaml")
    assert [h.kind for h in s.hazards] == [HazardKind.FIRE]
    # the quays enclose at least 300 m x 200 m of water around the transit lane E = 0
    quays = np.concatenate([q.polygon for q in s.quays])
    assert quays[:, 0].max() - quays[:, 0].min() >= 300
    assert s.ground_truth.safe_side is SafeSide.PORT


def test_minimal_scene_defaults(tmp_path):
    s = load_scene(_write(tmp_path, {"name": "x", "pose": [1.0, 2.0, 90.0]}))
    np.testing.assert_allclose(s.pose, [1.0, 2.0, math.pi / 2], rtol=0, atol=1e-12)
    assert s.camera is DEFAULT_CAMERA
    assert s.hazards == () and s.quays == ()


def test_camera_path_relative_to_scene(tmp_path):
    cam = Camera(K=np.array([[500.0, 0, 320], [0, 500, 240], [0, 0, 1]]), image_size=(640, 480),
                 R_cb=DEFAULT_CAMERA.R_cb, r_cb=np.array([1.0, 0.0, -2.0]))
    (tmp_path / "cams").mkdir()
    cam.to_yaml(tmp_path / "cams" / "small.yaml")
    s = load_scene(_write(tmp_path, {"name": "x", "pose": [0, 0, 0], "camera": "cams/small.yaml"}))
    assert s.camera.image_size == (640, 480)
    np.testing.assert_allclose(s.camera.K, cam.K)


def test_inline_camera(tmp_path):
    s = load_scene(_write(tmp_path, {"name": "x", "pose": [0, 0, 0], "camera": {
        "image_size": [320, 240], "camera_matrix": [[250, 0, 160], [0, 250, 120], [0, 0, 1]],
        "mount": {"pitch_deg": 5}, "r_cb_m": [1.0, 0.0, -2.0]}}))
    assert s.camera.image_size == (320, 240)


def test_colours():
    assert parse_colour("#ff8000") == (255.0, 128.0, 0.0)
    assert parse_colour([1, 2, 3]) == (1.0, 2.0, 3.0)
    assert parse_colour("white")[0] > 200
    with pytest.raises(ConfigError, match="colour"):
        parse_colour("ultraviolet", "colour", "f.yaml")
    with pytest.raises(ConfigError, match="0..255"):
        parse_colour([0, 0, 300], "colour", "f.yaml")


def test_sign_faces_default_pose_and_flag_flies_across():
    s = scene_from_dict(wall_scene(hazards=[{"kind": "sign", "position": [40.0, 0.0]},
                                            {"kind": "flag", "position": [30.0, 0.0]}]))
    sign, flag = s.hazards
    assert sign.facing == pytest.approx(math.pi)           # faces south, back to the vessel at the origin
    assert abs(math.cos(flag.facing - math.pi)) < 1e-9      # flies across the line of sight
    assert sign.text == "KEEP OUT"


@pytest.mark.parametrize("patch, key", [
    ({"colour_of_sea": 1}, "colour_of_sea"),
    ({"boats": [{"position": [10, 0], "lenght_m": 9}]}, "boats[0].lenght_m"),
    ({"hazards": [{"kind": "mob", "position": [10, 0], "text": "hi"}]}, "hazards[0].text"),
    ({"water": {"colour": "blue", "waves": 3}}, "water.waves"),
    ({"light": {"sun_elevation_deg": 30, "moon": 1}}, "light.moon"),
])
def test_unknown_keys_rejected(tmp_path, patch, key):
    data = wall_scene()
    data.update(patch)
    path = _write(tmp_path, data)
    with pytest.raises(ConfigError) as exc:
        load_scene(path)
    assert exc.value.key == key
    assert str(path) in str(exc.value)


@pytest.mark.parametrize("patch, key, match", [
    ({"pose": [0.0, float("nan"), 0.0]}, "pose", "finite"),
    ({"hazards": [{"kind": "fire", "position": [float("nan"), 1.0]}]}, "hazards[0].position", "finite"),
    ({"hazards": [{"kind": "dragon", "position": [1.0, 1.0]}]}, "hazards[0].kind", "fire"),
    ({"hazards": [{"kind": "flag"}]}, "hazards[0].position", "missing"),
    ({"boats": [{"heading_deg": 3}]}, "boats[0].position", "missing"),
    ({"quays": [{"polygon": [[0, 0], [1, 1]]}]}, "quays[0].polygon", "at least 3"),
    ({"quays": [{"polygon": [[0, 0], [1, 1], [2, 2]]}]}, "quays[0].polygon", "zero area"),
    ({"boats": [{"position": [1, 2], "length_m": -3}]}, "boats[0].length_m", "positive"),
    ({"seed": -1}, "seed", "non-negative"),
    ({"camera": "nowhere/cam.yaml"}, "camera", "not found"),
    ({"ground_truth": {"safe_side": "left"}}, "ground_truth.safe_side", "port"),
    ({"buildings": [{"polygon": [[0, 0], [5, 0], [5, 5], [0, 5]], "roof": "dome"}]}, "buildings[0].roof", "gable"),
    ({"piers": [{"start": [1, 1], "end": [1, 1]}]}, "piers[0].end", "0.5 m"),
])
def test_bad_values_named(tmp_path, patch, key, match):
    data = wall_scene()
    data.update(patch)
    with pytest.raises(ConfigError, match=match) as exc:
        load_scene(_write(tmp_path, data))
    assert exc.value.key == key


def test_missing_name_and_pose(tmp_path):
    with pytest.raises(ConfigError) as exc:
        load_scene(_write(tmp_path, {"pose": [0, 0, 0]}))
    assert exc.value.key == "name"
    with pytest.raises(ConfigError) as exc:
        load_scene(_write(tmp_path, {"name": "x"}))
    assert exc.value.key == "pose"


def test_not_a_mapping(tmp_path):
    p = tmp_path / "list.yaml"
    p.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match="mapping"):
        load_scene(p)
