"""Summaries of a fixed set of runs, to check that a speed change leaves every output bit for bit.

Run from a checkout (its own code runs)::

    .venv/bin/python benchmarks/check_identical.py OUT.json          # before the change, then after
    .venv/bin/python benchmarks/check_identical.py --diff A.json B.json

The set: the 9 demo fallback cases of ``bench_campaign.py`` (decision latency x offline selector) and
``dp_hold``, ``dp_hold_wind``, ``los_transit`` at two seeds, through the campaign runners, their summaries
without the wall-time fields. The first form writes them and prints one JSON line (runs, SHA-1); the
second prints the runs and keys that differ (exit 1) or ``identical`` (exit 0).
"""
from __future__ import annotations

import argparse
import hashlib
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _collect() -> dict:
    sys.path[:0] = [str(ROOT), str(ROOT / "benchmarks")]
    import bench_campaign
    from hil.studies.campaign import CampaignSpec, prepare_cases
    from hil.studies.campaign.execute import VOLATILE_KEYS, jsonable
    from hil.studies.campaign.runners import run_demo_case, run_simulate

    def strip(summary):
        return {k: v for k, v in jsonable(summary).items() if k not in VOLATILE_KEYS}

    out = {}
    _, cases = prepare_cases(bench_campaign._spec(9))
    for c in cases:
        out[f"demo-{c.case_id}"] = strip(run_demo_case(c.scenario, None, False))
    for name in ("dp_hold", "dp_hold_wind", "los_transit"):
        spec = CampaignSpec.build(name="identical", base=ROOT / "scenarios" / f"{name}.yaml", runner="simulate",
                                  vary={"seed": [1, 2]}, metrics=[])
        for c in prepare_cases(spec)[1]:
            out[f"{name}-{c.case_id}"] = strip(run_simulate(c.scenario, None, False))
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", type=Path, help="where to write the summaries (JSON)")
    ap.add_argument("--diff", nargs=2, type=Path, metavar=("A", "B"), help="compare two such files")
    args = ap.parse_args()
    if args.diff:
        a, b = (json.loads(p.read_text()) for p in args.diff)
        bad = {k: sorted(x for x in set(a.get(k) or {}) | set(b.get(k) or {})
                         if (a.get(k) or {}).get(x) != (b.get(k) or {}).get(x))
               for k in sorted(set(a) | set(b)) if a.get(k) != b.get(k)}
        print(json.dumps({"identical": not bad, "runs_that_differ": bad}, indent=1))
        return 1 if bad else 0
    if args.out is None:
        ap.error("give OUT.json (or --diff A B)")
    out = _collect()
    args.out.write_text(json.dumps(out, indent=1, sort_keys=True))
    print(json.dumps({"runs": len(out), "sha1": hashlib.sha1(json.dumps(out, sort_keys=True).encode()).hexdigest()}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
