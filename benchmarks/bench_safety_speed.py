"""Cost of the safety layer on the demo: real-time factor with and without the BEV, the shield's check, the fusion.

Runs the demo core (``scenarios/demo_harbour.yaml``, the loop only: no plots,
no frames) in five configurations, each ``--repeat`` times interleaved, and
keeps the best real-time factor (simulated time / the loop's wall time) of
each, so a busy shared machine hurts every configuration alike:

``today``          camera mode, shield off, no contact measurement (the loop before issue 22)
``contacts``       the same with the contact watch (the hull against every object every step)
``camera_shield``  camera mode with the shield (the BEV fused for it)
``bev``            perception.mode bev with the shield, the BEV's default sensors (LiDAR 0.4 deg, 10 Hz)
``bev_shipped``    bev with the sensors of the shipped scenarios (LiDAR 1 deg at 5 Hz, the radar's defaults)

Also the shield's check per call and per control step (from the supervisor's
own counters) and the BEV fusion per 10 Hz frame (LiDAR scan + radar sweep
when due + grid update, on the demo scene at the alert pose). Prints one JSON
object with the figures and the targets (bev real-time factor >= 50 % of
today's; shield <= 0.2 ms per step; fusion <= 5 ms per frame), each by the wall
clock and by the CPU time (the process's, or the thread's for the shield and
the fusion): on a shared machine the wall clock holds the queue for the CPU.
``demo_command``: the whole demo as ``semantic-lookout demo`` runs it (ROC
frames, GIF, plots, files) in camera mode without the shield against bev mode
with the shipped sensors.

    python benchmarks/bench_safety_speed.py [--repeat 2]
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SHIPPED_SENSORS = {"lidar": {"resolution_deg": 1.0, "rate_hz": 5.0}}


def _run(name: str) -> dict:
    from hil.hmi import Arbiter
    from hil.loop import HmiClosedLoop, load_demo, make_alert, make_operator, make_selector
    from hil.supervisor import Supervisor
    from hil.supervisor.bev_mode import perception_config

    setup = load_demo(ROOT / "scenarios" / "demo_harbour.yaml")
    mode = "bev" if name.startswith("bev") else "camera"
    sensors = SHIPPED_SENSORS if name == "bev_shipped" else None
    setup.perception = perception_config({"mode": mode, **({"sensors": sensors} if sensors else {})}, "bench")
    setup.supervisor = dataclasses.replace(setup.supervisor, shield=name not in ("today", "contacts"))
    params = setup.scenario.params()
    arbiter = Arbiter(setup.blend, params)
    sup = Supervisor(setup.scene, setup.scenario.path, selector=make_selector(setup.selector),
                     selector_name=setup.selector.name, config=setup.supervisor, params=params,
                     candidate_params=setup.candidates, perception=setup.perception, seed=setup.scenario.seed)
    loop = HmiClosedLoop(setup.scenario, arbiter, operator=make_operator(setup.operator, arbiter.full_scale),
                         supervisor=sup, alert=make_alert(setup), params=params,
                         contacts=None if name == "today" else "auto")
    c0 = time.process_time()
    loop.run(progress=False)
    cpu = time.process_time() - c0
    out = {"real_time_factor": setup.scenario.duration_s / loop.wall_time_s, "wall_time_s": loop.wall_time_s,
           "cpu_s": cpu, "real_time_factor_cpu": setup.scenario.duration_s / cpu, "steps": len(loop.log)}
    if sup.shield is not None and sup.shield.checks:
        out["shield_checks"] = sup.shield.checks
        out["shield_ms_per_check"] = 1e3 * sup.shield.check_wall_s / sup.shield.checks
        out["shield_ms_per_step"] = 1e3 * sup.shield.check_wall_s / len(loop.log)
        out["shield_cpu_ms_per_check"] = 1e3 * sup.shield.check_cpu_s / sup.shield.checks
        out["shield_cpu_ms_per_step"] = 1e3 * sup.shield.check_cpu_s / len(loop.log)
    s = loop.summary()
    out["contacts"] = s.get("contacts")
    out["choice_id"] = None if sup.perception is None else int(sup.perception.decision.choice_id)
    return out


def _demo_command(name: str) -> dict:
    """The whole ``semantic-lookout demo`` (ROC frames, GIF, plots, every output file) on demo_harbour.yaml:
    ``today`` camera mode without the shield, ``bev_shipped`` bev mode with the shipped scenarios' sensors."""
    import tempfile

    from hil.loop import load_demo
    from hil.studies.demo import run_demo
    from hil.supervisor.bev_mode import perception_config

    setup = load_demo(ROOT / "scenarios" / "demo_harbour.yaml")
    if name == "bev_shipped":
        setup.perception = perception_config({"mode": "bev", "sensors": SHIPPED_SENSORS}, "bench")
    setup.supervisor = dataclasses.replace(setup.supervisor, shield=name != "today")
    with tempfile.TemporaryDirectory() as tmp:
        t0, c0 = time.perf_counter(), time.process_time()
        s = run_demo(setup, Path(tmp) / "demo", progress=False)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    d = setup.scenario.duration_s
    return {"wall_s": wall, "cpu_s": cpu, "real_time_factor": d / wall, "real_time_factor_cpu": d / cpu,
            "contacts": s.get("contacts"), "complete": s.get("complete")}


def _fusion_ms(sensors, frames: int = 100) -> dict:
    from lookout.bev import BevPerception, bev_config
    from lookout.geometry import hull_shape, obstacles_from_scene
    from lookout.scenes import load_scene
    from vessel_model.params import milliampere

    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    hull = hull_shape(milliampere())
    pose = np.array([148.1, 32.0, 0.03])
    bev = BevPerception(bev_config(None, sensors, "bench"), hull, pose[:2], obstacles_from_scene(scene), seed=1)
    ts, cs = [], []
    for k in range(frames):
        p = pose + np.array([0.05 * k, 0.0, 0.0])
        t0, c0 = time.perf_counter(), time.thread_time()
        bev.step(0.1 * k, 0.1, {"pose": p})
        ts.append(time.perf_counter() - t0)
        cs.append(time.thread_time() - c0)
    ts, cs = np.array(ts[1:]) * 1e3, np.array(cs[1:]) * 1e3
    # wall clock on a shared machine includes the queue; the CPU time of this thread is the work itself
    return {"mean_ms": float(ts.mean()), "median_ms": float(np.median(ts)), "p95_ms": float(np.percentile(ts, 95)),
            "max_ms": float(ts.max()), "cpu_mean_ms": float(cs.mean()), "cpu_median_ms": float(np.median(cs))}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=2)
    a = ap.parse_args(argv)
    names = ("today", "contacts", "camera_shield", "bev", "bev_shipped")
    best: dict = {}
    _run("today")                          # warm-up: imports, compiled steps, the renderer's caches
    for _ in range(a.repeat):
        for n in names:
            r = _run(n)
            if n not in best or r["real_time_factor"] > best[n]["real_time_factor"]:
                best[n] = r
    today = best["today"]["real_time_factor"]
    for n in names:
        best[n]["rtf_share_of_today"] = best[n]["real_time_factor"] / today
        best[n]["cpu_rtf_share_of_today"] = best[n]["real_time_factor_cpu"] / best["today"]["real_time_factor_cpu"]
    cmd: dict = {}
    for _ in range(a.repeat):
        for n in ("today", "bev_shipped"):
            r = _demo_command(n)
            if n not in cmd or r["real_time_factor_cpu"] > cmd[n]["real_time_factor_cpu"]:
                cmd[n] = r
    for n in cmd:
        cmd[n]["rtf_share_of_today"] = cmd[n]["real_time_factor"] / cmd["today"]["real_time_factor"]
        cmd[n]["cpu_rtf_share_of_today"] = cmd[n]["real_time_factor_cpu"] / cmd["today"]["real_time_factor_cpu"]
    fusion = {"default_sensors": _fusion_ms(None), "shipped_sensors": _fusion_ms(SHIPPED_SENSORS)}
    out = {"command": "python benchmarks/bench_safety_speed.py", "repeat": a.repeat, "runs": best,
           "demo_command": cmd, "fusion": fusion,
           # the targets: the demo's real-time factor (the `demo` command), the shield, the fusion
           "targets": {"demo_command_bev_ge_50pct_of_today": cmd["bev_shipped"]["rtf_share_of_today"] >= 0.5,
                       "demo_command_cpu_bev_ge_50pct_of_today": cmd["bev_shipped"]["cpu_rtf_share_of_today"] >= 0.5,
                       "shield_le_0.2ms_per_step": all(best[n].get("shield_ms_per_step", 0.0) <= 0.2
                                                       for n in ("camera_shield", "bev", "bev_shipped")),
                       "shield_cpu_le_0.2ms_per_step": all(best[n].get("shield_cpu_ms_per_step", 0.0) <= 0.2
                                                           for n in ("camera_shield", "bev", "bev_shipped")),
                       "fusion_le_5ms_per_frame": fusion["default_sensors"]["mean_ms"] <= 5.0,
                       "fusion_cpu_le_5ms_per_frame": fusion["default_sensors"]["cpu_mean_ms"] <= 5.0},
           # the closed loop alone (no frames, no outputs), where the fusion's share shows most: reported beside
           # the targets (docs/safety.md, "Cost")
           "loop_only": {"bev_rtf_ge_50pct_of_today": best["bev"]["rtf_share_of_today"] >= 0.5,
                         "bev_shipped_rtf_ge_50pct_of_today": best["bev_shipped"]["rtf_share_of_today"] >= 0.5,
                         "bev_shipped_cpu_rtf_ge_50pct_of_today":
                             best["bev_shipped"]["cpu_rtf_share_of_today"] >= 0.5}}
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
