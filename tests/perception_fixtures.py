"""Hand-drawn harbour frames with exact ground truth, for perception tests.

Independent of the scene renderer: boxes on the water plane are projected
with the camera and painted far to near; the ground-truth water mask is
"below the horizon and not covered by any object".
"""
from __future__ import annotations

import cv2
import numpy as np


def _box_faces(x0, x1, y0, y1, height):
    """Vertical faces and the top of a box standing on the water, body coords (x, y, z)."""
    z = -height
    c = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
    faces = []
    for (xa, ya), (xb, yb) in zip(c, c[1:] + c[:1]):
        faces.append(np.array([[xa, ya, 0], [xb, yb, 0], [xb, yb, z], [xa, ya, z]], float))
    faces.append(np.array([[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]], float))
    return faces


def draw_harbour(camera, seed=0, variant=0):
    """A synthetic harbour frame and its ground-truth water mask.

    Returns
    -------
    image : ndarray uint8 (H, W, 3) RGB
    water : ndarray bool (H, W)
    """
    rng = np.random.default_rng(seed)
    w, h = camera.image_size
    uu, vv = np.meshgrid(np.arange(w, dtype=float), np.arange(h, dtype=float))
    xy, below = camera.backproject(np.stack([uu, vv], axis=-1))
    dist = np.where(below, np.hypot(xy[..., 0] - camera.r_cb[0], xy[..., 1]), 1e4)
    horizon = camera.horizon_row()
    sky_t = np.clip(vv / max(1.0, horizon.max()), 0, 1)[..., None]
    sky = (1 - sky_t) * np.array([90, 140, 210]) + sky_t * np.array([200, 215, 235])
    far = np.clip(np.log(dist) / np.log(300.0), 0, 1)[..., None]
    near_water = np.array([[30, 60, 80], [35, 70, 60], [40, 55, 90]][variant % 3], float)
    far_water = np.array([120, 150, 175], float)
    water_col = (1 - far) * near_water + far * far_water
    img = np.where(below[..., None], water_col, sky)
    img += rng.normal(0, 4.0, img.shape)
    img = np.clip(img, 0, 255).astype(np.uint8)
    covered = np.zeros((h, w), np.uint8)

    boxes = [  # (x0, x1, y0, y1, height, colour)
        (120, 140, -200, 200, 12.0, (70, 95, 60)),        # far shore with trees
        (14, 70, -40, -14, 1.5, (130, 125, 120)),          # quay to port
        (24, 30, 7 + variant, 10 + variant, 1.8, (235, 235, 230)),  # white boat
        (45, 52, 15, 19, 2.5, (180, 40, 40)),              # red boat
        (18, 18.6, -4.3, -3.7, 0.9, (240, 120, 0)),        # buoy
    ]
    cam_x = camera.r_cb[0]
    boxes.sort(key=lambda b: -np.hypot(0.5 * (b[0] + b[1]) - cam_x, 0.5 * (b[2] + b[3])))
    for x0, x1, y0, y1, ht, col in boxes:
        for fi, face in enumerate(_box_faces(x0, x1, y0, y1, ht)):
            pix, _ = camera.project_body(face)
            if np.isnan(pix).any():
                continue
            poly = np.rint(pix).astype(np.int32).reshape(-1, 1, 2)
            shade = 0.8 if fi == 4 else (1.0 if fi % 2 == 0 else 0.9)
            cv2.fillPoly(img, [poly], tuple(int(c * shade) for c in col))
            cv2.fillPoly(covered, [poly], 1)
    water = below & (covered == 0)
    return img, water


def iou(a, b) -> float:
    a = np.asarray(a, bool)
    b = np.asarray(b, bool)
    union = (a | b).sum()
    return float((a & b).sum() / union) if union else 1.0


# ------------------------------------------------------------------ small ONNX graphs (onnx.helper)
def textured(image, water, seed=0, noise=10.0, streaks=0.12):
    """The frame with photo-like texture on the water: grey-level noise and horizontal wave streaks."""
    r = np.random.default_rng(seed)
    h, w = water.shape
    streak = cv2.resize(r.normal(0, 1, (h // 4, 12)), (w, h))
    out = image.astype(float) * (1 + streaks * streak[..., None]) + r.normal(0, noise, image.shape)
    out = np.clip(out, 0, 255).astype(np.uint8)
    out[~water] = image[~water]
    return out


def build_colour_segmenter_onnx(path, input_shape=(1, 3, 384, 512), out_stride=4, n_classes=3, dynamic=False):
    """A tiny segmentation-like ONNX model: average pooling then a 1x1 convolution.

    On the normalised input x (RGB / 255, ImageNet mean / std) it outputs the
    logits obstacle = x_R - x_B, water = x_B - x_R + 0.1, sky = -10 at 1/``out_stride``
    resolution: blue pixels come out as water (class 1), red ones as obstacle.
    """
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    w = np.zeros((n_classes, 3, 1, 1), np.float32)
    b = np.zeros(n_classes, np.float32)
    w[0, 0], w[0, 2] = 1.0, -1.0
    if n_classes > 1:
        w[1, 0], w[1, 2], b[1] = -1.0, 1.0, 0.1
    if n_classes > 2:
        b[2] = -10.0
    n, c, h, wd = input_shape
    out_shape = [n, n_classes, h // out_stride, wd // out_stride]
    in_shape = list(input_shape)
    if dynamic:
        in_shape = ["batch", 3, "height", "width"]
        out_shape = ["batch", n_classes, "oh", "ow"]
    nodes = [
        helper.make_node("AveragePool", ["image"], ["pooled"], kernel_shape=[out_stride, out_stride],
                         strides=[out_stride, out_stride]),
        helper.make_node("Conv", ["pooled", "W", "B"], ["logits"], kernel_shape=[1, 1]),
    ]
    graph = helper.make_graph(
        nodes, "colour_segmenter",
        [helper.make_tensor_value_info("image", TensorProto.FLOAT, in_shape)],
        [helper.make_tensor_value_info("logits", TensorProto.FLOAT, out_shape)],
        initializer=[numpy_helper.from_array(w, "W"), numpy_helper.from_array(b, "B")])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path


def build_classifier_onnx(path, input_shape=(1, 3, 384, 512), n_out=1000):
    """An image classifier (global pooling + Gemm): the right input, but not a segmentation output."""
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    rng = np.random.default_rng(3)
    wt = rng.normal(0, 0.1, (3, n_out)).astype(np.float32)
    nodes = [helper.make_node("GlobalAveragePool", ["image"], ["g"]),
             helper.make_node("Flatten", ["g"], ["f"]),
             helper.make_node("MatMul", ["f", "Wt"], ["scores"])]
    graph = helper.make_graph(
        nodes, "classifier",
        [helper.make_tensor_value_info("image", TensorProto.FLOAT, list(input_shape))],
        [helper.make_tensor_value_info("scores", TensorProto.FLOAT, [input_shape[0], n_out])],
        initializer=[numpy_helper.from_array(wt, "Wt")])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path


def build_conv_segmenter_onnx(path, widths=(16, 32, 64), input_shape=(1, 3, 384, 512)):
    """A small encoder of eWaSR's input size (stride-2 3x3 convolutions with ReLU, 1x1 head, 3 classes).

    For timing onnxruntime on a 1x3x384x512 input; the weights are seeded noise.
    """
    import onnx
    from onnx import TensorProto, helper, numpy_helper

    rng = np.random.default_rng(7)
    nodes, inits = [], []
    prev, cin = "image", 3
    for i, cout in enumerate(widths):
        wname, bname, out = f"W{i}", f"B{i}", f"h{i}"
        inits += [numpy_helper.from_array(rng.normal(0, np.sqrt(2 / (9 * cin)), (cout, cin, 3, 3)).astype(np.float32), wname),
                  numpy_helper.from_array(np.zeros(cout, np.float32), bname)]
        nodes += [helper.make_node("Conv", [prev, wname, bname], [out + "c"], kernel_shape=[3, 3], strides=[2, 2],
                                   pads=[1, 1, 1, 1]),
                  helper.make_node("Relu", [out + "c"], [out])]
        prev, cin = out, cout
    inits += [numpy_helper.from_array(rng.normal(0, 0.1, (3, cin, 1, 1)).astype(np.float32), "Wh"),
              numpy_helper.from_array(np.zeros(3, np.float32), "Bh")]
    nodes.append(helper.make_node("Conv", [prev, "Wh", "Bh"], ["logits"], kernel_shape=[1, 1]))
    s = 2 ** len(widths)
    graph = helper.make_graph(
        nodes, "conv_segmenter",
        [helper.make_tensor_value_info("image", TensorProto.FLOAT, list(input_shape))],
        [helper.make_tensor_value_info("logits", TensorProto.FLOAT, [1, 3, input_shape[2] // s, input_shape[3] // s])],
        initializer=inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)])
    model.ir_version = 8
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path
