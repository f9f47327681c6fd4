"""DP capability timing: Level 1 (36 directions x 5 conditions) and, optionally, Level 3 (36 directions intact).

Prints one JSON object. Run: ``.venv/bin/python benchmarks/bench_capability.py``
(``--level3`` adds the time-domain run: minutes; ``--workers N``, ``--repeat N``).
Targets (issue 13): Level 1 for 36 directions and 5 conditions <= 5 s;
Level 3 for 36 directions intact <= 10 min on 2 cores. Level 1 is timed
from a fresh solver (build included), best of ``--repeat``; the machine is
shared, so also look at the load average printed with the result.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--level3", action="store_true", help="also time Level 3, 36 directions intact")
    ap.add_argument("--workers", type=int, default=None)
    ap.add_argument("--current-m-s", type=float, default=0.25)
    args = ap.parse_args()

    from hil.studies.capability.level1 import directions_deg, level1_rows
    from vessel_model import milliampere

    params = milliampere()
    dirs = directions_deg(36)
    times = []
    rows = None
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        rows = level1_rows(params, dirs, args.current_m_s, "each")
        times.append(time.perf_counter() - t0)
    out = {"benchmark": "capability", "python": platform.python_version(), "cpus": os.cpu_count(),
           "load_average_1min": os.getloadavg()[0],
           "level1": {"directions": 36, "conditions": 5, "solves": len(rows), "wall_s_best": min(times),
                      "wall_s_all": times, "target_s": 5.0, "per_solve_ms": 1e3 * min(times) / len(rows),
                      "lowest_intact_m_s": min(r["max_wind_m_s"] for r in rows if r["condition"] == "intact")}}
    if args.level3:
        from hil.studies.capability.level3 import Level3Settings, level3_rows
        s3 = Level3Settings(current_m_s=args.current_m_s)
        t0 = time.perf_counter()
        r3 = level3_rows(params, dirs, "none", s3, workers=args.workers,
                         level1_rows=[r for r in rows if r["condition"] == "intact"], progress=False)
        wall = time.perf_counter() - t0
        ratio = [r["max_wind_m_s"] / l["max_wind_m_s"] for r, l in zip(r3, rows) if l["max_wind_m_s"] > 0]
        out["level3"] = {"directions": 36, "wall_s": wall, "target_s": 600.0, "engine": r3.engine,
                         "runs": r3.runs, "settings": s3.as_dict(), "cases_cpu_s": r3.cpu_s,
                         "idle_2_core_estimate_s": r3.cpu_s / 2.0,
                         "lowest_intact_m_s": min(r["max_wind_m_s"] for r in r3),
                         "ratio_level3_over_level1": {"min": min(ratio), "max": max(ratio),
                                                      "mean": sum(ratio) / len(ratio)}}
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
