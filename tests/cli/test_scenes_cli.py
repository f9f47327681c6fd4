"""``semantic-lookout render-scene``: output files, their formats, and bad input (exit 2, no output)."""
import json
import math

import cv2
import numpy as np
import pytest
import yaml

from hil.cli import main
from lookout.camera import Camera
from lookout.scenes import load_scene, render_scene

from scenes_helpers import SCENE_DIR, wall_scene

SCENE = SCENE_DIR / "mob_ahead.yaml"


def test_render_scene_writes_four_files(tmp_path):
    out = tmp_path / "out"
    assert main(["render-scene", str(SCENE), "--out", str(out)]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["camera.yaml", "image.png", "scene.json", "water_mask.png"]
    scene = load_scene(SCENE)
    frame = render_scene(scene)
    img = cv2.cvtColor(cv2.imread(str(out / "image.png")), cv2.COLOR_BGR2RGB)
    np.testing.assert_array_equal(img, frame.image)
    mask = cv2.imread(str(out / "water_mask.png"), cv2.IMREAD_UNCHANGED)
    assert mask.dtype == np.uint8 and set(np.unique(mask)) <= {0, 255}
    np.testing.assert_array_equal(mask == 255, frame.water_mask)
    cam = Camera.from_yaml(out / "camera.yaml")
    np.testing.assert_allclose(cam.K, scene.camera.K)
    np.testing.assert_allclose(cam.R_cb, scene.camera.R_cb, atol=1e-12)
    np.testing.assert_allclose(cam.r_cb, scene.camera.r_cb)
    meta = json.loads((out / "scene.json").read_text())
    assert meta["pose"] == pytest.approx([scene.pose[0], scene.pose[1], math.degrees(scene.pose[2])])
    assert [h["kind"] for h in meta["hazards"]] == [h.kind.value for h in scene.hazards]
    for h, hz in zip(meta["hazards"], scene.hazards):
        assert h["position"] == pytest.approx(list(hz.position))
        assert h["visible"] is True
    assert meta["ground_truth"]["safe_side"] == "station_keeping"


def test_render_scene_pose_option(tmp_path):
    out = tmp_path / "o"
    assert main(["render-scene", str(SCENE), "--pose", "110,-4,15", "--out", str(out)]) == 0
    meta = json.loads((out / "scene.json").read_text())
    assert meta["pose"] == pytest.approx([110.0, -4.0, 15.0])
    pb = meta["hazards"][0]["position_body"]
    c, s = math.cos(math.radians(15)), math.sin(math.radians(15))
    dn, de = 120.0 - 110.0, -1.5 + 4.0
    assert pb == pytest.approx([c * dn + s * de, -s * dn + c * de])
    # a negative north coordinate needs the --pose=... form (argparse)
    out2 = tmp_path / "neg"
    assert main(["render-scene", str(SCENE), "--pose=-10,0,0", "--out", str(out2)]) == 0


@pytest.mark.parametrize("pose", ["1,2", "a,b,c", "1,2,nan", "1,,3"])
def test_bad_pose_exit_2_no_output(tmp_path, capsys, pose):
    out = tmp_path / "o"
    assert main(["render-scene", str(SCENE), "--pose", pose, "--out", str(out)]) == 2
    assert "--pose" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize("patch, key", [
    ({"unknown_thing": 1}, "unknown_thing"),
    ({"hazards": [{"kind": "fire", "position": [".nan", 3.0]}]}, "hazards[0].position"),
    ({"pose": None}, "pose"),
])
def test_bad_scene_exit_2_no_output(tmp_path, capsys, patch, key):
    data = wall_scene()
    data.update(patch)
    if data.get("pose") is None:
        del data["pose"]
    text = yaml.safe_dump(data).replace("'.nan'", ".nan")
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = tmp_path / "o"
    assert main(["render-scene", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and key in err
    assert err.count("\n") == 1          # one clear message
    assert not out.exists()


def test_missing_scene_file(tmp_path, capsys):
    out = tmp_path / "o"
    assert main(["render-scene", str(tmp_path / "nope.yaml"), "--out", str(out)]) == 2
    assert "not found" in capsys.readouterr().err
    assert not out.exists()


def test_out_is_a_file(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["render-scene", str(SCENE), "--out", str(f)]) == 2
    assert f.read_text() == "x"


def test_unwritable_out_dir_exit_2(tmp_path, capsys):
    import os
    if os.geteuid() == 0:
        # root ignores directory permissions: make --out's parent a file instead
        parent = tmp_path / "plain_file"
        parent.write_text("x")
        out = parent / "sub"
    else:
        locked = tmp_path / "locked"
        locked.mkdir()
        locked.chmod(0o500)
        out = locked / "sub"
    assert main(["render-scene", str(SCENE), "--out", str(out)]) == 2
    assert "--out" in capsys.readouterr().err
