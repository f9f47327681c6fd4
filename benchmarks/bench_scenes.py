"""Benchmark of the synthetic harbour renderer (lookout.scenes) at 1280x720.

Renders every shipped scene (``scenarios/scenes``) from a sequence of poses
along its heading (as the closed loop would) and prints one JSON object:
median / p90 wall time per frame and per-frame CPU time for each scene and
overall, the one-off set-up time per scene (pose-independent caches), and
the ratio of the overall median to the 50 ms target.

    .venv/bin/python benchmarks/bench_scenes.py [--frames 20] [--threads 1]
"""
from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from pathlib import Path

import cv2
import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from lookout.scenes import SceneRenderer, load_scene  # noqa: E402

TARGET_MS = 50.0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=20, help="frames per scene (default 20)")
    ap.add_argument("--threads", type=int, default=None, help="cv2.setNumThreads (default: OpenCV's choice)")
    ap.add_argument("--scenes", default=str(REPO / "scenarios" / "scenes"), help="folder of scene files")
    args = ap.parse_args(argv)
    if args.threads is not None:
        cv2.setNumThreads(args.threads)
    per_scene = {}
    all_wall, all_cpu = [], []
    for path in sorted(Path(args.scenes).glob("*.yaml")):
        scene = load_scene(path)
        t0 = time.perf_counter()
        r = SceneRenderer(scene)
        setup = time.perf_counter() - t0
        r.render()  # warm-up
        wall, cpu = [], []
        for k in range(args.frames):
            c, s = math.cos(scene.pose[2]), math.sin(scene.pose[2])
            d = 0.5 * k                     # 0.5 m per frame ahead, slowly turning
            pose = scene.pose + np.array([c * d, s * d, math.radians(0.3 * k)])
            w0, c0 = time.perf_counter(), time.process_time()
            r.render(pose)
            wall.append((time.perf_counter() - w0) * 1e3)
            cpu.append((time.process_time() - c0) * 1e3)
        per_scene[scene.name] = {"median_ms": round(statistics.median(wall), 2),
                                 "p90_ms": round(float(np.percentile(wall, 90)), 2),
                                 "median_cpu_ms": round(statistics.median(cpu), 2),
                                 "setup_ms": round(setup * 1e3, 1),
                                 "objects": len(r._objects)}
        all_wall += wall
        all_cpu += cpu
    med = statistics.median(all_wall)
    out = {"benchmark": "lookout.scenes.render_scene", "image_size": [1280, 720], "frames_per_scene": args.frames,
           "opencv_threads": cv2.getNumThreads(), "n_scenes": len(per_scene),
           "median_ms": round(med, 2), "p90_ms": round(float(np.percentile(all_wall, 90)), 2),
           "median_cpu_ms": round(statistics.median(all_cpu), 2),
           "target_ms": TARGET_MS, "median_over_target": round(med / TARGET_MS, 3),
           "scenes": per_scene}
    print(json.dumps(out, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
