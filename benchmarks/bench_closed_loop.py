"""Closed-loop real-time factor of the shipped scenarios, with a per-stage breakdown.

Prints one JSON object. Run: ``.venv/bin/python benchmarks/bench_closed_loop.py``
(options: ``--scenario PATH`` (repeatable), ``--repeat N``). The target of
issue 2 is a real-time factor >= 200 on ``los_transit``; compare stages as
shares within one run (the machine is shared and noisy).
"""
from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


class TimedLoop:
    """Wraps a ClosedLoop's stage methods with wall-clock accumulators (benchmark only)."""

    STAGES = ("sense", "control", "actuate", "advance", "_log_row")

    def __init__(self, loop):
        self.loop = loop
        self.totals = {s: 0.0 for s in self.STAGES}
        for name in self.STAGES:
            fn = getattr(loop, name)
            setattr(loop, name, self._wrap(name, fn))

    def _wrap(self, name, fn):
        def timed(*a, **k):
            t0 = time.perf_counter()
            out = fn(*a, **k)
            self.totals[name] += time.perf_counter() - t0
            return out
        return timed


def bench(path: Path, repeat: int) -> dict:
    from hil.loop.closed_loop import ClosedLoop
    from hil.loop.scenario import Scenario
    scen = Scenario.from_yaml(path)
    rtf, walls = [], []
    for _ in range(repeat):
        loop = ClosedLoop(scen)
        t0 = time.perf_counter()
        loop.run(progress=False)
        wall = time.perf_counter() - t0
        walls.append(wall)
        rtf.append(scen.duration_s / wall)
    # Stage breakdown on one extra run (the timers add a little overhead).
    loop = ClosedLoop(scen)
    timed = TimedLoop(loop)
    t0 = time.perf_counter()
    loop.run(progress=False)
    wall = time.perf_counter() - t0
    n = scen.n_steps
    stages = {k.lstrip("_"): round(v / n * 1e6, 1) for k, v in timed.totals.items()}
    stages["other"] = round((wall - sum(timed.totals.values())) / n * 1e6, 1)
    s = loop.summary()
    return {"scenario": scen.name, "steps": n, "dt_s": scen.dt_s,
            "real_time_factor_median": float(np.median(rtf)), "real_time_factor_max": float(np.max(rtf)),
            "wall_s_median": float(np.median(walls)), "us_per_step_median": float(np.median(walls)) / n * 1e6,
            "stage_us_per_step": stages,
            "target_real_time_factor": 200.0,
            "meets_target": bool(np.median(rtf) >= 200.0),
            "cross_track_rms_m": s.get("cross_track_rms_m"),
            "dp_position_error_rms_m": s.get("dp_position_error_rms_m")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", action="append", type=Path, default=None)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    paths = args.scenario or [ROOT / "scenarios" / "los_transit.yaml", ROOT / "scenarios" / "dp_hold.yaml"]
    results = [bench(p, args.repeat) for p in paths]
    print(json.dumps({"benchmark": "closed_loop", "python": platform.python_version(),
                      "machine": platform.machine(), "results": results}, indent=2))


if __name__ == "__main__":
    main()
