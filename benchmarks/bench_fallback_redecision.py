"""Cost of one receding-horizon re-decision: render + segment + candidates + offline select.

What the supervisor does at every re-decision frame (hil.supervisor.Supervisor.perceive):
render the synthetic camera at the pose, the classical water segmentation,
the dynamics-aware candidates with the turn-to-look primitives (clearance map
and track predictor included) and the ground-truth oracle's selection; the VLM
call is excluded (a model's latency is modelled in simulated time). Poses along
the demo's fallback (the late-operator replan scenario) at 1 kn.

Prints one JSON object: per stage the median process CPU time
(``time.process_time``, which a loaded machine inflates less) and the median
wall time (``time.perf_counter``), the totals, the 1-minute load average and
the verdict against the target (total wall median <= 60 ms; ``meets_target_cpu``
says whether the CPU median meets it, i.e. whether an idle core would).

    python benchmarks/bench_fallback_redecision.py [--repeats 30]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TARGET_MS = 60.0
STAGES = ("render", "segment", "candidates", "select")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=30, help="timed re-decisions (after one warm-up call)")
    args = ap.parse_args()

    from hil.supervisor.predict import TrackPredictor
    from lookout.camera import world_to_body
    from lookout.candidates import generate_candidates
    from lookout.scenes import load_scene, render_scene
    from lookout.segmentation import ClassicalSegmenter
    from lookout.selector import get_selector

    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    hazard_n = np.asarray(scene.hazards[0].position, dtype=float)
    poses = [np.array([148.1 + 0.4 * i, 32.0 - 0.6 * i, np.radians(-5.0 * (i % 12))]) for i in range(args.repeats)]
    seg = None
    wall = {k: [] for k in STAGES + ("total",)}
    cpu = {k: [] for k in STAGES + ("total",)}
    ks = []
    for i, pose in enumerate([poses[0]] + poses):  # the first call warms the caches and is not counted
        marks = [(time.perf_counter(), time.process_time())]
        r = render_scene(scene, pose=pose)
        marks.append((time.perf_counter(), time.process_time()))
        if seg is None:
            seg = ClassicalSegmenter(camera=r.camera)
        mask = seg.water_mask(r.image)
        marks.append((time.perf_counter(), time.process_time()))
        phase_a = {"mode": "path", "wa": (0.0, 0.0), "wb": (20.0, -8.0), "speed_m_s": 0.5144}
        # as the supervisor builds it: tracks to the oracle's 60 s horizon counted from the decision (8 s)
        pred = TrackPredictor([0.51, 0.0], 8.0, phase_a=phase_a, horizon_s=8.0 + 60.0)
        pred.turn_lookahead_delay_s = 12.0
        cands = generate_candidates(mask, r.camera, model="dynamics", predictor=pred,
                                    turn_primitives_deg=(-60.0, -30.0, 30.0, 60.0))
        marks.append((time.perf_counter(), time.process_time()))
        oracle = get_selector("oracle", hazards_body_m=world_to_body(hazard_n[None], pose), horizon_s=30.0)
        oracle.select(cands)
        marks.append((time.perf_counter(), time.process_time()))
        if i == 0:
            continue
        for j, k in enumerate(STAGES):
            wall[k].append(1e3 * (marks[j + 1][0] - marks[j][0]))
            cpu[k].append(1e3 * (marks[j + 1][1] - marks[j][1]))
        wall["total"].append(1e3 * (marks[-1][0] - marks[0][0]))
        cpu["total"].append(1e3 * (marks[-1][1] - marks[0][1]))
        ks.append(cands.K)
    med = lambda d: {k: round(statistics.median(v), 2) for k, v in d.items()}  # noqa: E731
    out = {"benchmark": "fallback_redecision", "repeats": args.repeats,
           "cpu_median_ms": med(cpu), "wall_median_ms": med(wall),
           "wall_p90_ms": {k: round(float(np.percentile(v, 90)), 2) for k, v in wall.items()},
           "load_average_1min": round(os.getloadavg()[0], 2), "cpu_count": os.cpu_count(),
           "K_median": statistics.median(ks), "target_ms": TARGET_MS,
           "meets_target": statistics.median(wall["total"]) <= TARGET_MS,
           "meets_target_cpu": statistics.median(cpu["total"]) <= TARGET_MS}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
