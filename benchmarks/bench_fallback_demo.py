"""The late-operator demo targets: closed-loop relief of the fallback at 10 / 30 / 60 s.

Runs the demo core (no plots, no frames) on the late-operator scenarios
(alert at 48 s, operator at 128 s): station keeping (selector
keep-station) and the oracle on the paper's straight candidates
(scenarios/demo_harbour_late_operator.yaml), the oracle on dynamics-aware
candidates (demo_harbour_dynamics.yaml, one decision) and with the
receding-horizon re-decision (demo_harbour_replan.yaml). Prints one JSON
object with each run's relief_closed_loop_m / relief_kinematic_m and the
targets: dynamics-aware single shot never worse than station keeping at
30 s; receding horizon at 60 s >= +3 m and >= the single shot + 2 m.

    python benchmarks/bench_fallback_demo.py
"""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(scenario: str, selector: str | None = None) -> dict:
    from hil.loop import load_demo
    from hil.studies.demo import run_demo
    setup = load_demo(ROOT / "scenarios" / scenario)
    if selector is not None:
        setup.selector = dataclasses.replace(setup.selector, name=selector)
    s = run_demo(setup, None, progress=False, frames=False, plots=False)
    return {"choice_id": s["choice_id"], "relief_closed_loop_m": s["relief_closed_loop_m"],
            "relief_kinematic_m": s["relief_kinematic_m"], "complete": s["complete"]}


def main() -> None:
    runs = {"station_keeping": _run("demo_harbour_late_operator.yaml", "keep-station"),
            "straight_single_shot": _run("demo_harbour_late_operator.yaml"),
            "dynamics_single_shot": _run("demo_harbour_dynamics.yaml"),
            "receding_horizon": _run("demo_harbour_replan.yaml")}
    cl = {k: v["relief_closed_loop_m"] for k, v in runs.items()}
    out = {"benchmark": "fallback_demo", "runs": runs, "targets": {
        "dynamics_30_not_worse_than_station_keeping":
            cl["dynamics_single_shot"]["30"] >= cl["station_keeping"]["30"] - 1e-9,
        "receding_horizon_60_ge_3_m": cl["receding_horizon"]["60"] >= 3.0,
        "receding_horizon_60_ge_single_shot_plus_2_m":
            cl["receding_horizon"]["60"] >= cl["dynamics_single_shot"]["60"] + 2.0}}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
