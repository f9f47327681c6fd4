"""BEV timings and gating quality; prints one JSON object.

    .venv/bin/python benchmarks/bench_bev.py [--frames 100] [--repeat 300]

Measures (wall-clock median / 90th percentile and the median process CPU time, milliseconds):

- ``frame``: one 10 Hz perception frame on the demo harbour (``harbour_demo_fire``) along the
  demo's transit (N = 104 -> 160 m at E = 32 m, 2 kn): a LiDAR scan (900 rays, 0.4 deg), a radar
  sweep (360 bearings; the radar turns at 0.8 Hz, so a real frame has one only every 12th frame:
  here every frame has one, the worst case), the grid update of both (free polygon, returns,
  echoes) and the own-hull update. Target <= 5 ms. Three passes over the transit; the figures are
  those of the pass with the smallest median (``pass_medians_ms`` lists all three: on a loaded
  machine the others show the load). Also each part alone, and ``frame_scheduled``:
  :meth:`lookout.bev.BevPerception.step` with the sensors on their own rates.
- ``track_check``: the shield's question on the fused grid, :meth:`lookout.bev.TrackGate.track_clear`
  of a predicted track (a 10 m leg ahead, a stopping distance plus the margin; and a 90 deg turn on
  the spot followed by 5 m), each time on a new grid version so that the distance field of the
  track's window is computed again (the worst case: the grid changes at 10 Hz, the shield checks
  at 5 Hz). Target <= 0.2 ms.
- ``decision``: :func:`lookout.bev.generate_around` (72 bearings x 4 radii to 35 m, gated, thinned to 15).
- ``gating``: the false-reject rate of the BEV gate against the scene polygons
  (:func:`lookout.bev.audit_against_truth`) on the 19 shipped scenes at their default poses and on
  8 poses of the demo harbour beside its piers, moored boats and quays, after 1 s of LiDAR and one
  radar sweep (``range``) and with the camera's ground-truth water mask of that second too
  (``range+camera``): raw endpoints the truth says are clear (hull + 1.0 m) that the gate rejected,
  and the unsafe accepts (accepted although the hull + 1.0 m would touch an object: must be 0).
- ``frame_health``: the fog statistic of :func:`lookout.sensors.frame_health` (edge energy / brightness)
  on the shipped scenes by clear day, at dusk and in fog (60 m, 40 m).
"""
from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT)]  # the repository first: runs from any directory

DEMO_POSES = [(148.0, 32.0, 0.0), (150.0, 40.0, 0.3), (120.0, 47.0, 0.0), (150.0, -88.0, math.pi),
              (62.0, -58.0, -0.5), (200.0, 62.0, 0.0), (130.0, 72.0, -1.2), (230.0, -90.0, math.pi / 2)]


def _stats(samples_ms, cpu_ms=None) -> dict:
    a = np.asarray(samples_ms)
    out = {"median_ms": round(float(np.median(a)), 4), "p90_ms": round(float(np.percentile(a, 90)), 4),
           "min_ms": round(float(a.min()), 4), "runs": int(len(a))}
    if cpu_ms is not None:
        out["cpu_median_ms"] = round(float(np.median(cpu_ms)), 4)
    return out


def _timeit(fn, repeat):
    fn()
    wall, cpu = [], []
    for _ in range(repeat):
        c0, t0 = time.process_time(), time.perf_counter()
        fn()
        wall.append((time.perf_counter() - t0) * 1e3)
        cpu.append((time.process_time() - c0) * 1e3)
    return _stats(wall, cpu)


def bench_frame(frames: int) -> dict:
    from lookout.bev import BevPerception, OccupancyGrid, bev_config
    from lookout.geometry import hull_shape, obstacles_from_scene
    from lookout.scenes import load_scene
    from lookout.sensors import SimulatedLidar, SimulatedRadar
    from vessel_model.params import milliampere

    scene = load_scene(ROOT / "scenarios/scenes/harbour_demo_fire.yaml")
    om = obstacles_from_scene(scene)
    hull = hull_shape(milliampere())
    cfg = bev_config({}, {})
    lidar = SimulatedLidar(cfg.sensors.lidar, om, seed=1)
    radar = SimulatedRadar(cfg.sensors.radar, om, seed=2)
    north = np.linspace(104.25, 160.0, frames)
    poses = np.column_stack([north, np.full(frames, 32.0), np.zeros(frames)])
    passes = []
    for _ in range(3):               # three passes over the transit; the quietest one is reported
        grid = OccupancyGrid(cfg.grid, poses[0, :2])
        parts = {"lidar_scan": [], "radar_sweep": [], "grid_update": [], "frame": []}
        cpu = []
        for k, pose in enumerate(poses):
            c0 = time.process_time()
            t0 = time.perf_counter()
            s = lidar.scan(0.1 * k, pose)
            t1 = time.perf_counter()
            r = radar.scan(0.1 * k, pose)
            t2 = time.perf_counter()
            grid.ensure_inside(pose[:2], cfg.recentre_margin_m)
            grid.update_scan(s)
            grid.update_scan(r)
            grid.update_own_hull(hull.outline_world(pose))
            t3 = time.perf_counter()
            cpu.append((time.process_time() - c0) * 1e3)
            if k == 0:
                continue       # warm-up
            parts["lidar_scan"].append((t1 - t0) * 1e3)
            parts["radar_sweep"].append((t2 - t1) * 1e3)
            parts["grid_update"].append((t3 - t2) * 1e3)
            parts["frame"].append((t3 - t0) * 1e3)
        passes.append((float(np.median(parts["frame"])), parts, cpu))
    medians = [round(p[0], 4) for p in passes]
    _, parts, cpu = min(passes, key=lambda p: p[0])
    out = {k: _stats(v) for k, v in parts.items()}
    out["frame"]["cpu_median_ms"] = round(float(np.median(cpu[1:])), 4)
    out["frame"]["target_ms"] = 5.0
    out["frame"]["holds"] = bool(out["frame"]["median_ms"] <= 5.0)
    out["frame"]["pass_medians_ms"] = medians
    out["rays"] = {"lidar": int(s.n), "radar": int(r.n)}
    bev = BevPerception(cfg, hull, poses[0, :2], om, seed=1)
    wall = []
    for k, pose in enumerate(poses):
        t0 = time.perf_counter()
        bev.step(0.1 * k, 0.1, {"pose": pose})
        wall.append((time.perf_counter() - t0) * 1e3)
    out["frame_scheduled"] = _stats(wall[1:])
    out["frame_scheduled"]["scans_fused"] = dict(bev.scans_fused)
    out["_state"] = (bev, hull, om, poses[-1])
    return out


def bench_track(state, repeat: int) -> dict:
    from lookout.bev import TrackGate, generate_around, leg_track, turn_track

    bev, hull, om, pose = state
    grid = bev.grid
    gate = TrackGate(grid, hull, margin_m=1.0)
    leg = leg_track(pose, pose[:2] + 10.0 * np.array([math.cos(pose[2]), math.sin(pose[2])]))[0]
    turn = turn_track(pose, math.pi / 2, ahead_m=5.0)
    out = {}
    for name, track in (("leg_10m", leg), ("turn_90deg_then_5m", turn)):
        def fresh(track=track):
            grid.version += 1            # a new grid: the window's distance field is computed again
            return gate.track_clear(track)

        out[name] = _timeit(fresh, repeat)
        out[name]["cached_field"] = _timeit(lambda track=track: gate.track_clear(track), repeat)
        out[name]["samples"] = int(len(gate.densify(track)))
        out[name]["clear"] = bool(gate.track_clear(track))
    out["target_ms"] = 0.2
    out["holds"] = bool(max(out[n]["median_ms"] for n in ("leg_10m", "turn_90deg_then_5m")) <= 0.2)

    def decide():
        grid.version += 1
        return generate_around(grid, hull, pose)

    out["decision_generate_around"] = _timeit(decide, max(5, repeat // 30))
    return out


def bench_gating() -> dict:
    from lookout.bev import AroundParams, BevPerception, audit_against_truth, bev_config, generate_around
    from lookout.geometry import ContactModel, hull_shape, obstacles_from_scene
    from lookout.scenes import load_scene, render_scene
    from vessel_model.params import milliampere

    hull = hull_shape(milliampere())
    cases = [(p, None) for p in sorted((ROOT / "scenarios/scenes").glob("*.yaml"))]
    demo = ROOT / "scenarios/scenes/harbour_demo_fire.yaml"
    cases += [(demo, np.array(p)) for p in DEMO_POSES]
    out = {}
    for mode in ("range", "range+camera"):
        rows = []
        for path, pose in cases:
            scene = load_scene(path)
            pose = scene.pose.copy() if pose is None else pose
            om = obstacles_from_scene(scene)
            bev = BevPerception(bev_config({}, {}), hull, pose[:2], om, seed=3)
            frame = render_scene(scene, pose) if mode == "range+camera" else None
            for k in range(10):
                inputs = {"pose": pose}
                if frame is not None:
                    inputs.update(image=frame.image, water_mask=frame.water_mask, camera=frame.camera)
                bev.step(0.1 * k, 0.1, inputs)
            res = generate_around(bev.grid, hull, pose, AroundParams())
            a = audit_against_truth(res, ContactModel(om, hull))
            rows.append({"scene": path.stem, "pose": [round(float(v), 3) for v in pose], **a.to_dict(), "K": res.K})
        tc = sum(r["truth_clear"] for r in rows)
        fr = sum(r["false_rejects"] for r in rows)
        out[mode] = {"cases": len(rows), "raw_endpoints": sum(r["raw"] for r in rows), "truth_clear": tc,
                     "accepted": sum(r["accepted"] for r in rows), "false_rejects": fr,
                     "false_reject_rate": round(fr / tc, 4) if tc else None,
                     "unsafe_accepts": sum(r["unsafe_accepts"] for r in rows),
                     "min_true_clearance_m": round(min(r["min_true_clearance_m"] for r in rows), 3),
                     "cases_station_only": sum(1 for r in rows if r["K"] == 0),
                     "worst_false_reject_cases": sorted(
                         [{"scene": r["scene"], "pose": r["pose"], "false_reject_rate": r["false_reject_rate"]}
                          for r in rows if r["false_reject_rate"] is not None],
                         key=lambda r: -r["false_reject_rate"])[:4]}
    return out


def bench_frame_health() -> dict:
    from lookout.scenes import load_scene, render_scene, scene_with_conditions
    from lookout.sensors import frame_health

    conds = {"day": {}, "dusk": {"lighting": "dusk"}, "night": {"lighting": "night"},
             "fog_60m": {"weather": {"fog_visibility_m": 60}}, "fog_40m": {"weather": {"fog_visibility_m": 40}}}
    out = {}
    for name, d in conds.items():
        ratios, verdicts = [], {}
        for path in sorted((ROOT / "scenarios/scenes").glob("*.yaml")):
            h = frame_health(render_scene(scene_with_conditions(load_scene(path), d)).image)
            ratios.append(h.edge_ratio)
            key = h.reason or "usable"
            verdicts[key] = verdicts.get(key, 0) + 1
        out[name] = {"edge_ratio_min": round(min(ratios), 4), "edge_ratio_max": round(max(ratios), 4),
                     "verdicts": verdicts}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=100, help="perception frames along the transit (default 100)")
    ap.add_argument("--repeat", type=int, default=300, help="runs of each track check (default 300)")
    ap.add_argument("--skip-quality", action="store_true", help="timings only (no gating audit, no frame health)")
    args = ap.parse_args(argv)
    if args.frames < 2 or args.repeat < 1:
        print("bench_bev.py: --frames must be >= 2 and --repeat >= 1", file=sys.stderr)
        return 2
    import cv2

    cv2.setNumThreads(1)
    frame = bench_frame(args.frames)
    state = frame.pop("_state")
    result = {"machine": platform.machine(), "python": platform.python_version(), "frame": frame,
              "track_check": bench_track(state, args.repeat)}
    if not args.skip_quality:
        result["gating"] = bench_gating()
        result["frame_health"] = bench_frame_health()
    print(json.dumps(result, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
