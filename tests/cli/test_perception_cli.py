"""``semantic-lookout candidates``: outputs, the gate re-checked from the files, and every bad input."""
import json
import os
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from hil.cli import main
from lookout import DEFAULT_CAMERA, Camera

from perception_fixtures import build_classifier_onnx, build_colour_segmenter_onnx, draw_harbour, iou



def write_rgb(path, img):
    assert cv2.imwrite(str(path), cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    return path


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli_in")
    img, water = draw_harbour(DEFAULT_CAMERA, seed=2, variant=0)
    write_rgb(d / "frame.png", img)
    cv2.imwrite(str(d / "mask.png"), water.astype(np.uint8) * 255)
    DEFAULT_CAMERA.to_yaml(d / "camera.yaml")
    return {"dir": d, "image": d / "frame.png", "mask": d / "mask.png", "camera": d / "camera.yaml",
            "water": water, "rgb": img}


def run_cli(args, capsys):
    rc = main(["candidates", *map(str, args)])
    cap = capsys.readouterr()
    return rc, cap.out, cap.err


def pinhole_px(points_xy, cam_dict):
    K = np.array(cam_dict["camera_matrix"], float)
    R = np.array(cam_dict["R_cb"], float)
    r = np.array(cam_dict["r_cb_m"], float)
    p = np.column_stack([points_xy, np.zeros(len(points_xy))])
    pc = (p - r) @ R.T
    hom = pc @ K.T
    return hom[:, :2] / hom[:, 2:3], pc[:, 2]


def recheck(out_dir, cam_dict):
    """The gate of Algorithm 1 re-checked from the written files only."""
    data = json.loads((out_dir / "candidates.json").read_text())
    mask = cv2.imread(str(out_dir / "water_mask.png"), cv2.IMREAD_GRAYSCALE) > 127
    w, h = data["image_size"]
    assert mask.shape == (h, w)
    band = data["params"]["bottom_band_px"]
    wb = mask.copy()
    wb[-band:] = True
    dist = cv2.distanceTransform(wb.astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    assert data["station_keeping_id"] == 0
    assert [c["id"] for c in data["candidates"]] == list(range(1, len(data["candidates"]) + 1))
    for c in data["candidates"]:
        body = np.array(c["polyline_body_m"])
        px = np.array(c["polyline_px"])
        pix, z = pinhole_px(body, cam_dict)
        inside = (z > 0) & (pix[:, 0] >= 0) & (pix[:, 0] <= w - 1) & (pix[:, 1] >= 0) & (pix[:, 1] <= h - 1)
        k0 = len(body) - len(px)
        assert not inside[:k0].any() and inside[k0:].all()
        np.testing.assert_allclose(pix[k0:], px, atol=0.05)
        np.testing.assert_allclose(c["endpoint_px"], px[-1], atol=0.01)
        rows, cols = np.rint(px[:, 1]).astype(int), np.rint(px[:, 0]).astype(int)
        assert wb[rows, cols].all()
        assert dist[rows, cols].min() >= data["d_min_px"]
        np.testing.assert_allclose(c["min_clearance_px"], dist[rows, cols].min(), atol=2e-3)
    return data


def test_candidates_from_a_mask_file(inputs, tmp_path, capsys):
    out = tmp_path / "out"
    rc, so, _ = run_cli([inputs["image"], "--camera", inputs["camera"], "--water-mask", inputs["mask"],
                         "--out", out], capsys)
    assert rc == 0 and "candidate" in so
    assert sorted(p.name for p in out.iterdir()) == ["candidates.json", "overlay.png", "water_mask.png"]
    data = recheck(out, yaml.safe_load(inputs["camera"].read_text()))
    assert len(data["candidates"]) == 15 and data["d_min_px"] == 40
    np.testing.assert_array_equal(cv2.imread(str(out / "water_mask.png"), 0) > 127, inputs["water"])
    ov = cv2.imread(str(out / "overlay.png"))
    assert ov.shape == (720, 1280, 3)
    assert (ov != cv2.imread(str(inputs["image"]))).any()


def test_candidates_with_the_classical_segmenter_and_options(inputs, tmp_path, capsys):
    out = tmp_path / "out"
    rc, _, _ = run_cli([inputs["image"], "--camera", inputs["camera"], "--segmenter", "classical",
                        "--k", "7", "--d-min", "25", "--out", out], capsys)
    assert rc == 0
    data = recheck(out, yaml.safe_load(inputs["camera"].read_text()))
    assert len(data["candidates"]) == 7 and data["d_min_px"] == 25 and data["params"]["segmenter"] == "classical"
    assert iou(cv2.imread(str(out / "water_mask.png"), 0) > 127, inputs["water"]) >= 0.9


def test_candidates_with_an_onnx_segmenter(inputs, tmp_path, capsys):
    model = build_colour_segmenter_onnx(tmp_path / "seg.onnx")
    out = tmp_path / "out"
    rc, _, _ = run_cli([inputs["image"], "--camera", inputs["camera"], "--segmenter", f"onnx:{model}",
                        "--out", out], capsys)
    assert rc == 0
    recheck(out, yaml.safe_load(inputs["camera"].read_text()))


def test_no_water_gives_an_empty_list(inputs, tmp_path, capsys):
    cv2.imwrite(str(tmp_path / "none.png"), np.zeros((720, 1280), np.uint8))
    out = tmp_path / "out"
    rc, so, _ = run_cli([inputs["image"], "--camera", inputs["camera"], "--water-mask", tmp_path / "none.png",
                         "--out", out], capsys)
    assert rc == 0 and so.startswith("0 candidate")
    assert json.loads((out / "candidates.json").read_text())["candidates"] == []


def test_distorted_calibration_is_undistorted_first(inputs, tmp_path, capsys):
    cam = yaml.safe_load(inputs["camera"].read_text())
    cam["distortion"] = [-0.08, 0.01, 0.0, 0.0, 0.0]
    (tmp_path / "cam.yaml").write_text(yaml.safe_dump(cam))
    # make the frame the distorted view: remap the rectified drawing through the distortion
    K = np.array(cam["camera_matrix"])
    dist = np.array(cam["distortion"])
    uu, vv = np.meshgrid(np.arange(1280, dtype=np.float32), np.arange(720, dtype=np.float32))
    pts = cv2.undistortPoints(np.stack([uu.ravel(), vv.ravel()], 1)[:, None, :], K, dist, P=K).reshape(720, 1280, 2)
    distorted = cv2.remap(inputs["rgb"], pts[..., 0], pts[..., 1], cv2.INTER_LINEAR)
    write_rgb(tmp_path / "distorted.png", distorted)
    out = tmp_path / "out"
    rc, so, _ = run_cli([tmp_path / "distorted.png", "--camera", tmp_path / "cam.yaml", "--out", out], capsys)
    assert rc == 0 and "undistorted" in so
    data = recheck(out, cam)  # pixels refer to the undistorted frame: the plain pinhole holds
    assert data["params"]["undistorted"] is True
    mask = cv2.imread(str(out / "water_mask.png"), 0) > 127
    inner = np.s_[40:-40, 60:-60]  # the undistorted frame loses its rim
    assert iou(mask[inner], inputs["water"][inner]) >= 0.9


# ------------------------------------------------------------------------------------ bad input
def _cam(tmp_path, name, drop=(), **changes):
    cam = yaml.safe_load(yaml.safe_dump(DEFAULT_CAMERA.to_dict()))
    for key in drop:
        cam.pop(key)
    cam.update(changes)
    p = tmp_path / name
    p.write_text(yaml.safe_dump(cam))
    return p


BAD = {
    "unreadable image": (lambda d, i: [d / "junk.png", "--camera", i["camera"]], "not a readable image"),
    "empty image": (lambda d, i: [d / "empty.png", "--camera", i["camera"]], "not a readable image"),
    "missing image": (lambda d, i: [d / "nope.png", "--camera", i["camera"]], "image file not found"),
    "image size differs": (lambda d, i: [d / "small.png", "--camera", i["camera"]],
                           "image is 640x360 px but the calibration"),
    "mask of another size": (lambda d, i: [i["image"], "--camera", i["camera"], "--water-mask", d / "small_mask.png"],
                             "mask is 640x360 px, expected 1280x720"),
    "singular K": (lambda d, i: [i["image"], "--camera", _cam(d, "sing.yaml", camera_matrix=[[900, 0, 640], [0, 0, 360], [0, 0, 1]])],
                   "non-singular intrinsic matrix"),
    "camera looking backwards": (lambda d, i: [i["image"], "--camera", _cam(d, "back.yaml", drop=("R_cb",), mount={"pitch_deg": 5, "yaw_deg": 180})],
                                 "looks backwards"),
    "camera below water": (lambda d, i: [i["image"], "--camera", _cam(d, "under.yaml", r_cb_m=[1.5, 0.0, 0.5])],
                           "above the waterline"),
    "onnx classifier": (lambda d, i: [i["image"], "--camera", i["camera"], "--segmenter", f"onnx:{d / 'cls.onnx'}"],
                        "expected a segmentation output"),
    "onnx wrong input": (lambda d, i: [i["image"], "--camera", i["camera"], "--segmenter", f"onnx:{d / 'small.onnx'}"],
                         "expected one image input of shape [1, 3, 384, 512]"),
    "onnx garbage": (lambda d, i: [i["image"], "--camera", i["camera"], "--segmenter", f"onnx:{d / 'junk.onnx'}"],
                     "not a loadable ONNX model"),
    "unknown segmenter": (lambda d, i: [i["image"], "--camera", i["camera"], "--segmenter", "magic"],
                          "expected 'classical' or 'onnx:PATH'"),
    "negative k": (lambda d, i: [i["image"], "--camera", i["camera"], "--k", "-1"], "--k: expected an integer 0..20"),
    "negative d-min": (lambda d, i: [i["image"], "--camera", i["camera"], "--d-min", "-3"], "--d-min must be"),
}


@pytest.fixture(scope="module")
def bad_dir(tmp_path_factory, inputs):
    d = tmp_path_factory.mktemp("bad")
    (d / "junk.png").write_bytes(b"\x89PNG not really" * 20)
    (d / "empty.png").write_bytes(b"")
    write_rgb(d / "small.png", cv2.resize(inputs["rgb"], (640, 360)))
    cv2.imwrite(str(d / "small_mask.png"), np.full((360, 640), 255, np.uint8))
    build_classifier_onnx(d / "cls.onnx")
    build_colour_segmenter_onnx(d / "small.onnx", input_shape=(1, 3, 224, 224))
    (d / "junk.onnx").write_bytes(b"\x08\x07garbage" * 30)
    return d


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_exits_2_with_one_message_and_no_output(case, bad_dir, inputs, tmp_path, capsys):
    make_args, message = BAD[case]
    args = make_args(bad_dir, inputs)
    out = tmp_path / "out"
    rc, so, err = run_cli([*args, "--out", out], capsys)
    assert rc == 2
    assert message in err
    assert err.count("error:") == 1 and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_out_that_is_a_file(inputs, tmp_path, capsys):
    target = tmp_path / "taken"
    target.write_text("x")
    rc, _, err = run_cli([inputs["image"], "--camera", inputs["camera"], "--out", target], capsys)
    assert rc == 2 and "not a directory" in err and target.read_text() == "x"


def test_console_script_runs(inputs, tmp_path):
    """The installed ``semantic-lookout`` entry point, as a user runs it."""
    exe = Path(sys.executable).with_name("semantic-lookout")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = tmp_path / "out"
    res = subprocess.run([str(exe), "candidates", str(inputs["image"]), "--camera", str(inputs["camera"]),
                          "--water-mask", str(inputs["mask"]), "--out", str(out)],
                         capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    assert res.returncode == 0, res.stderr
    assert (out / "candidates.json").is_file()
    res = subprocess.run([str(exe), "candidates", str(inputs["image"]), "--camera", str(inputs["camera"]),
                          "--water-mask", str(inputs["mask"]), "--k", "3", "--d-min", "nan", "--out", str(out / "x")],
                         capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
    assert res.returncode == 2 and "--d-min" in res.stderr and not (out / "x").exists()
    loaded = Camera.from_yaml(inputs["camera"])
    assert loaded.image_size == (1280, 720)
