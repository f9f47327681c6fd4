"""Relief kept by the safety layer: the receding horizon in bev mode against camera mode, two geometries.

1. ``demo_harbour_replan`` (scenarios/demo_harbour_replan.yaml, alert 48 s, operator 128 s): the
   shipped scenario (perception.mode bev, shield on) and the same scenario in camera mode with the
   shield on (the figures of docs/fallback.md before issue 22, +12.0 m at 60 s); the closed-loop
   relief at 10 / 30 / 60 s, the choice, the contacts and the shield's stops. Target: bev >= +3 m
   at 60 s.
2. A fire on the starboard beam at 12 m (bearing +90 deg, outside the +-35 deg camera fan; the fire
   study's open basin with a burning boat, hil.fallback.study, 2 kn, 8 s latency): the receding
   horizon in camera mode (turn-to-look primitives, ``replan``) and in bev mode (candidates all
   around the vessel, ``replan_bev``). Target: bev gains at 60 s at least what camera mode gains.

Prints one JSON object with the runs and the targets.

    python benchmarks/bench_safety_relief.py
"""
from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _demo(mode: str | None) -> dict:
    from hil.loop import load_demo
    from hil.studies.demo import run_demo
    from hil.supervisor.bev_mode import perception_config

    setup = load_demo(ROOT / "scenarios" / "demo_harbour_replan.yaml")
    if mode is not None:
        setup.perception = perception_config({"mode": mode}, "bench")
    s = run_demo(setup, None, progress=False, frames=False, plots=False)
    keys = ("perception_mode", "shield", "choice_id", "relief_closed_loop_m", "contacts", "groundings",
            "min_clearance_m", "min_clearance_object", "shield_stops", "complete")
    return {k: s.get(k) for k in keys}


def _beam(bearing_deg: float = 90.0, distance_m: float = 12.0) -> dict:
    from hil.fallback.study import run_case
    case = {"name": "starboard_beam", "hazard_bearing_deg": bearing_deg, "hazard_distance_m": distance_m,
            "initial_speed_kn": 2.0, "latency_s": 8.0, "methods": ["replan", "replan_bev"]}
    r = run_case(case)
    out = {}
    for m in ("replan", "replan_bev"):
        out[m] = {k: r.get(f"{k}_{m}") for k in ("relief_10", "relief_30", "relief_60", "choice", "replaced",
                                                 "min_clearance", "min_clearance_object", "contacts",
                                                 "groundings")}
    out["geometry"] = {k: case[k] for k in ("hazard_bearing_deg", "hazard_distance_m", "initial_speed_kn",
                                             "latency_s")}
    return out


def main() -> None:
    demo = {"bev_shipped": _demo(None), "camera": _demo("camera")}
    beam = _beam()
    rel_bev = demo["bev_shipped"]["relief_closed_loop_m"]["60"]
    out = {"benchmark": "safety_relief", "demo_harbour_replan": demo, "starboard_beam_12_m": beam,
           "targets": {"demo_replan_bev_60_ge_3_m": rel_bev >= 3.0,
                       "beam_bev_60_ge_camera_60": beam["replan_bev"]["relief_60"] >= beam["replan"]["relief_60"],
                       "no_contact": all((r["contacts"] or 0) == 0 and (r["groundings"] or 0) == 0
                                         for r in (*demo.values(), beam["replan"], beam["replan_bev"]))}}
    print(json.dumps(out, default=float))


if __name__ == "__main__":
    main()
