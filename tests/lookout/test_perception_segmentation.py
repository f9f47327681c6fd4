"""Water segmentation: ONNX path with graphs built here, the classical default, mask files."""
from pathlib import Path

import cv2
import numpy as np
import pytest

from lookout import (DEFAULT_CAMERA, ClassicalSegmenter, MaskFileSegmenter, OnnxSegmenter, generate_candidates,
                     make_segmenter, render_scene)
from lookout.scenes import load_scene
from lookout.segmentation import IMAGENET_MEAN, IMAGENET_STD
from vessel_model.config import ConfigError

from perception_fixtures import build_classifier_onnx, build_colour_segmenter_onnx, draw_harbour, iou, textured


@pytest.fixture(scope="session")
def onnx_models(tmp_path_factory):
    d = tmp_path_factory.mktemp("onnx")
    return {
        "seg": build_colour_segmenter_onnx(d / "seg.onnx"),
        "seg_full": build_colour_segmenter_onnx(d / "seg_full.onnx", out_stride=1),
        "wrong_input": build_colour_segmenter_onnx(d / "wrong_input.onnx", input_shape=(1, 3, 224, 224)),
        "two_classes": build_colour_segmenter_onnx(d / "two.onnx", n_classes=2),
        "dynamic": build_colour_segmenter_onnx(d / "dynamic.onnx", dynamic=True),
        "classifier": build_classifier_onnx(d / "classifier.onnx"),
        "dir": d,
    }


def split_image(h=300, w=400, split=120):
    """Red above ``split`` rows, blue below: the colour segmenter calls the blue part water."""
    img = np.zeros((h, w, 3), np.uint8)
    img[:split] = (220, 30, 20)
    img[split:] = (20, 40, 200)
    return img


# ----------------------------------------------------------------------------------------- ONNX
def test_onnx_segmenter_reads_names_and_finds_water(onnx_models):
    seg = OnnxSegmenter(onnx_models["seg"])
    assert seg.input_name == "image" and seg.output_name == "logits"
    assert seg.input_shape == [1, 3, 384, 512]
    img = split_image()
    mask = seg.water_mask(img)
    assert mask.shape == (300, 400) and mask.dtype == bool
    truth = np.zeros((300, 400), bool)
    truth[120:] = True
    assert iou(mask, truth) > 0.97  # only the boundary rows may differ (logits at 1/4 resolution)
    assert mask[:100].sum() == 0 and mask[140:].all()


def test_onnx_preprocessing_is_imagenet_normalisation(onnx_models):
    """With full-resolution logits the water decision is exactly x_B - x_R + 0.1 > x_R - x_B on the normalised input."""
    seg = OnnxSegmenter(onnx_models["seg_full"])
    r = np.random.default_rng(0)
    img = r.integers(0, 256, (384, 512, 3), dtype=np.uint8)
    img = cv2.GaussianBlur(img, (0, 0), 3)  # smooth, so that no decision sits on a knife edge
    logits = seg.logits(img)
    x = (img.astype(np.float32) / 255.0 - IMAGENET_MEAN) / IMAGENET_STD
    np.testing.assert_allclose(logits[..., 1], x[..., 2] - x[..., 0] + 0.1, atol=1e-4)
    np.testing.assert_allclose(logits[..., 0], x[..., 0] - x[..., 2], atol=1e-4)
    np.testing.assert_array_equal(seg.water_mask(img), np.argmax(logits, axis=2) == 1)


def test_onnx_model_with_dynamic_dimensions_is_fed_384x512(onnx_models):
    seg = OnnxSegmenter(onnx_models["dynamic"])
    assert seg.input_shape == ["batch", 3, "height", "width"]
    truth = np.zeros((300, 400), bool)
    truth[120:] = True
    assert iou(seg.water_mask(split_image()), truth) > 0.97


@pytest.mark.parametrize("name, match", [
    ("wrong_input", r"\[1, 3, 224, 224\].*expected one image input of shape \[1, 3, 384, 512\]"),
    ("two_classes", r"expected a segmentation output of shape \[1, 3, h, w\]"),
    ("classifier", r"expected a segmentation output of shape \[1, 3, h, w\]"),
])
def test_onnx_model_of_the_wrong_kind_is_refused(onnx_models, name, match):
    with pytest.raises(ConfigError, match=match):
        OnnxSegmenter(onnx_models[name])


def test_onnx_file_that_is_not_a_model(onnx_models):
    junk = onnx_models["dir"] / "junk.onnx"
    junk.write_bytes(b"this is not a protobuf" * 10)
    with pytest.raises(ConfigError, match="not a loadable ONNX model"):
        OnnxSegmenter(junk)
    with pytest.raises(ConfigError, match="not found"):
        OnnxSegmenter(onnx_models["dir"] / "missing.onnx")


def test_make_segmenter_specs(onnx_models):
    assert isinstance(make_segmenter("classical", DEFAULT_CAMERA), ClassicalSegmenter)
    assert isinstance(make_segmenter(f"onnx:{onnx_models['seg']}"), OnnxSegmenter)
    with pytest.raises(ValueError, match="expected 'classical' or 'onnx:PATH'"):
        make_segmenter("wasr")


# ------------------------------------------------------------------------------------ mask file
def test_mask_file_segmenter(tmp_path):
    m = np.zeros((50, 60), np.uint8)
    m[20:] = 255
    cv2.imwrite(str(tmp_path / "m.png"), m)
    seg = MaskFileSegmenter(tmp_path / "m.png")
    out = seg.water_mask(np.zeros((50, 60, 3), np.uint8))
    np.testing.assert_array_equal(out, m > 0)
    with pytest.raises(ConfigError, match="expected the same size"):
        seg.water_mask(np.zeros((40, 60, 3), np.uint8))


# ------------------------------------------------------------------------------------ classical
@pytest.mark.parametrize("variant", range(6))
def test_classical_on_drawn_harbours(variant):
    img, truth = draw_harbour(DEFAULT_CAMERA, seed=variant, variant=variant)
    mask = ClassicalSegmenter(DEFAULT_CAMERA).water_mask(img)
    assert mask.shape == truth.shape and mask.dtype == bool
    assert iou(mask, truth) >= 0.9
    # nothing above the horizon is water
    rows = np.arange(720)[:, None]
    assert not (mask & (rows < DEFAULT_CAMERA.horizon_row()[None, :])).any()


@pytest.mark.parametrize("variant", range(3))
def test_classical_on_textured_water(variant):
    """Photo-like noise and wave streaks on the water: the fill tolerance adapts to the water's texture."""
    img, truth = draw_harbour(DEFAULT_CAMERA, seed=variant, variant=variant)
    seg = ClassicalSegmenter(DEFAULT_CAMERA)
    assert iou(seg.water_mask(textured(img, truth, seed=variant)), truth) >= 0.9
    assert seg.last_flood_tolerance > 3.0


def test_classical_is_deterministic_and_scales():
    img, truth = draw_harbour(DEFAULT_CAMERA, seed=3, variant=0)
    seg = ClassicalSegmenter(DEFAULT_CAMERA)
    np.testing.assert_array_equal(seg.water_mask(img), seg.water_mask(img))
    half = cv2.resize(img, (640, 360), interpolation=cv2.INTER_AREA)
    m_half = seg.water_mask(half)  # the camera is rescaled to the frame
    t_half = cv2.resize(truth.astype(np.uint8), (640, 360), interpolation=cv2.INTER_NEAREST) > 0
    assert iou(m_half, t_half) >= 0.9


def test_classical_without_camera_estimates_the_horizon():
    img, truth = draw_harbour(DEFAULT_CAMERA, seed=4, variant=0)
    assert iou(ClassicalSegmenter().water_mask(img), truth) >= 0.85


def test_classical_rejects_non_images():
    with pytest.raises(ValueError, match="RGB uint8"):
        ClassicalSegmenter().water_mask(np.zeros((10, 10), np.uint8))


# ------------------------------------------------------------------------ rendered harbour scenes
SCENES = sorted((Path(__file__).resolve().parents[2] / "scenarios" / "scenes").glob("*.yaml"))


def test_enough_scenes_are_shipped():
    assert len(SCENES) >= 12


@pytest.fixture(scope="session")
def rendered():
    return {p.stem: render_scene(load_scene(p)) for p in SCENES}


@pytest.mark.parametrize("scene", [p.stem for p in SCENES])
def test_classical_iou_on_every_shipped_scene(scene, rendered):
    frame = rendered[scene]
    mask = ClassicalSegmenter(frame.camera).water_mask(frame.image)
    assert iou(mask, frame.water_mask) >= 0.9


@pytest.mark.parametrize("scene", [p.stem for p in SCENES[::3]])
def test_candidates_from_the_classical_mask_stay_on_true_water(scene, rendered):
    frame = rendered[scene]
    mask = ClassicalSegmenter(frame.camera).water_mask(frame.image)
    cset = generate_candidates(mask, frame.camera)
    truth = frame.water_mask.copy()
    truth[-cset.params["bottom_band_px"]:] = True
    for c in cset:
        cols = np.rint(c.polyline_px[:, 0]).astype(int)
        rows = np.rint(c.polyline_px[:, 1]).astype(int)
        assert truth[rows, cols].all(), f"candidate {c.id} leaves the true water"


def test_classical_rejects_unknown_options():
    with pytest.raises(ValueError, match="denoise must be one of"):
        ClassicalSegmenter(denoise="gaussian")
    with pytest.raises(TypeError):
        ClassicalSegmenter(DEFAULT_CAMERA, tolerance=3)


@pytest.mark.parametrize("scene", [p.stem for p in SCENES[1::4]])
def test_classical_iou_from_other_poses(scene):
    """The closed loop renders from wherever the vessel is: moved and turned from the scene's pose."""
    sc = load_scene(next(p for p in SCENES if p.stem == scene))
    base = np.asarray(render_scene(sc).pose, float)
    r = np.random.default_rng(len(scene))
    for _ in range(2):
        pose = base + [r.uniform(-6, 6), r.uniform(-6, 6), np.deg2rad(r.uniform(-25, 25))]
        frame = render_scene(sc, pose)
        assert iou(ClassicalSegmenter(frame.camera).water_mask(frame.image), frame.water_mask) >= 0.9
