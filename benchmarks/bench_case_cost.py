"""CPU cost of one lean demo fallback case in this process (the case of bench_campaign.py). Prints one JSON object.

Run: ``.venv/bin/python benchmarks/bench_case_cost.py [--cases N] [--rounds R]`` (OpenCV on one thread, as in a
campaign worker).

After one warm-up case (imports, CasADi, the scene), runs N cases of the campaign benchmark's spec
(demo_harbour, latency x offline selector) R times and reports the CPU seconds per case (min and median
over the rounds) and the cases per CPU-second. To compare two trees at the same moment (the shared
machine's speed drifts by tens of percent over minutes), run it on both, alternating (``--tree`` runs
another checkout's code with this script)::

    git worktree add /tmp/old <commit>
    for i in 1 2 3; do
      python benchmarks/bench_case_cost.py --tree /tmp/old
      python benchmarks/bench_case_cost.py
    done
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cases", type=int, default=6, help="cases per round (default 6)")
    ap.add_argument("--rounds", type=int, default=2, help="rounds (default 2)")
    ap.add_argument("--tree", type=Path, default=ROOT, help="checkout whose code runs (default: this one)")
    args = ap.parse_args()
    tree = args.tree.resolve()
    sys.path[:0] = [str(tree), str(tree / "benchmarks")]

    import bench_campaign
    from hil.studies.campaign import prepare_cases
    from hil.studies.campaign.runners import run_demo_case, warm_demo

    try:
        from hil.studies.campaign.execute import single_threaded_worker
    except ImportError:                   # an older tree: the same setting by hand
        def single_threaded_worker():
            import cv2
            cv2.setNumThreads(1)
    single_threaded_worker()              # as in a campaign's worker
    _, cases = prepare_cases(bench_campaign._spec(max(args.cases, 2)))
    cases = cases[:args.cases]
    warm_demo()
    run_demo_case(cases[0].scenario, None, False)
    per_case = []
    for _ in range(args.rounds):
        for c in cases:
            t = time.process_time()
            run_demo_case(c.scenario, None, False)
            per_case.append(time.process_time() - t)
    print(json.dumps({
        "benchmark": "case_cost",
        "case": "demo_harbour 240 s fallback case, lean (no plots, frames or files), offline selectors",
        "tree": str(tree),
        "cases": len(per_case),
        "load_1min": round(os.getloadavg()[0], 2),
        "cpu_s_per_case_min": min(per_case),
        "cpu_s_per_case_median": statistics.median(per_case),
        "cases_per_cpu_s_median": 1.0 / statistics.median(per_case),
    }, indent=2))


if __name__ == "__main__":
    main()
