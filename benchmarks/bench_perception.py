"""Perception timings for a 1280x720 frame; prints one JSON object.

    .venv/bin/python benchmarks/bench_perception.py [--repeat 30]

Measures (wall-clock median / 90th percentile / minimum and the median process CPU time
over --repeat runs, milliseconds; on a shared machine the CPU time is the steadier figure):

- ``candidates``: sampling, projection, gating and thinning (``generate_candidates``
  given the clearance map; segmentation excluded), N_raw = 1200, N_l = 48;
- ``clearance``: the exact Euclidean distance transform with the bottom band;
- ``candidates_with_clearance``: both together, as the ``candidates`` command runs them;
- ``classical_segmentation``: :class:`lookout.ClassicalSegmenter`;
- ``onnx_segmentation``: :class:`lookout.OnnxSegmenter` on a small convolutional
  graph of eWaSR's input size 1x3x384x512 (three stride-2 3x3 convolutions, 16/32/64
  channels, 1x1 head; built here with ``onnx.helper``), pre- and post-processing included;
- ``overlay``: :func:`lookout.draw_overlay`;
- ``reference_numpy``: a fixed numpy workload, so that runs on differently loaded
  machines compare through ``relative_to_reference`` (CPU time / reference CPU time).

The frame is the first scene of ``scenarios/scenes/`` rendered by ``lookout.render_scene``
(its ground-truth water mask feeds the candidate timings).
Ratios within one run are meaningful; absolute figures depend on the machine's load.
"""
from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]  # the repository first: runs from any directory


def _timeit(fn, repeat):
    """Wall-clock and process-CPU milliseconds per call (CPU time is less sensitive to other load)."""
    fn()  # warm-up
    wall, cpu = [], []
    for _ in range(repeat):
        c0, t0 = time.process_time(), time.perf_counter()
        fn()
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
    wall = np.array(wall)
    return {"median_ms": round(float(np.median(wall)), 3), "p90_ms": round(float(np.percentile(wall, 90)), 3),
            "min_ms": round(float(wall.min()), 3), "cpu_median_ms": round(float(np.median(cpu)), 3),
            "runs": int(repeat)}


def _frame():
    """A rendered shipped scene (the first in name order) or, without the renderer, the tests' drawing."""
    from lookout import DEFAULT_CAMERA

    scenes = sorted((ROOT / "scenarios" / "scenes").glob("*.yaml"))
    if scenes:
        from lookout.scenes import load_scene, render_scene

        frame = render_scene(load_scene(scenes[0]))
        return frame.image, frame.water_mask, frame.camera, f"rendered scenarios/scenes/{scenes[0].name}"
    from perception_fixtures import draw_harbour

    img, water = draw_harbour(DEFAULT_CAMERA, seed=0, variant=0)
    return img, water, DEFAULT_CAMERA, "hand-drawn harbour (tests/perception_fixtures.py)"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=30)
    args = ap.parse_args(argv)

    import cv2

    from lookout import ClassicalSegmenter, OnnxSegmenter, draw_overlay, generate_candidates
    from lookout.candidates import CandidateParams
    from lookout.clearance import water_clearance
    from perception_fixtures import build_conv_segmenter_onnx

    img, water, cam, source = _frame()
    p = CandidateParams()
    clearance = water_clearance(water)
    cset = generate_candidates(water, cam, clearance=clearance)
    seg = ClassicalSegmenter(cam)
    res = {
        "frame": {"size": list(cam.image_size), "source": source},
        "params": {"n_raw": p.n_raw, "n_line": p.n_line, "k": p.k, "d_min_px": p.d_min_px,
                   "n_survivors": cset.params["n_survivors"], "K": cset.K},
        "candidates": _timeit(lambda: generate_candidates(water, cam, clearance=clearance), args.repeat),
        "clearance": _timeit(lambda: water_clearance(water), args.repeat),
        "candidates_with_clearance": _timeit(lambda: generate_candidates(water, cam), args.repeat),
        "classical_segmentation": _timeit(lambda: seg.water_mask(img), args.repeat),
        "overlay": _timeit(lambda: draw_overlay(img, cset), args.repeat),
    }
    with tempfile.TemporaryDirectory() as d:
        model = build_conv_segmenter_onnx(Path(d) / "conv.onnx")
        onnx_seg = OnnxSegmenter(model)
        res["onnx_segmentation"] = _timeit(lambda: onnx_seg.water_mask(img), max(5, args.repeat // 3))
        res["onnx_segmentation"]["model"] = "3x conv3x3 stride 2 (16/32/64) + 1x1 head, input 1x3x384x512"
    ref_a = np.random.default_rng(0).random(300_000)
    res["reference_numpy"] = _timeit(lambda: np.cumsum(np.sort(ref_a) * 1.5 + 1.0), args.repeat)
    res["reference_numpy"]["what"] = "sort + arithmetic of 300k float64 (single thread): a machine-speed yardstick"
    res["relative_to_reference"] = {k: round(res[k]["cpu_median_ms"] / res["reference_numpy"]["cpu_median_ms"], 3)
                                    for k in ("candidates", "clearance", "classical_segmentation",
                                              "onnx_segmentation", "overlay")}
    res["targets_ms"] = {"candidates": 20.0, "classical_segmentation": 50.0}
    res["ratios"] = {"candidates_over_target": round(res["candidates"]["median_ms"] / 20.0, 3),
                     "classical_over_target": round(res["classical_segmentation"]["median_ms"] / 50.0, 3),
                     "candidates_cpu_over_target": round(res["candidates"]["cpu_median_ms"] / 20.0, 3),
                     "classical_cpu_over_target": round(res["classical_segmentation"]["cpu_median_ms"] / 50.0, 3)}
    res["machine"] = {"load_average_1min": round(__import__("os").getloadavg()[0], 2)}
    res["machine"].update({"python": platform.python_version(), "cpu_count": __import__("os").cpu_count(),
                      "opencv": cv2.__version__})
    print(json.dumps(res, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
