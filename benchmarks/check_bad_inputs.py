"""The bounded-input table of hardening round 3, run through the real command line, with its totals
(prints one JSON object).

    PYTHONPATH=. .venv/bin/python benchmarks/check_bad_inputs.py
    PYTHONPATH=. .venv/bin/python benchmarks/check_bad_inputs.py --code /tmp/old_tree   # another checkout

The rows are those of ``tests/cli/test_bounded_inputs.py`` (the same inputs, the same verdict): each
bad input is run as ``python -m hil ...`` in a folder of its own and judged on a traceback, an
"unexpected error", more than one stderr line, another exit status than the expected one, a line that
does not name the input, a run over its time limit (a hang is a run killed after ``--kill-after-s``),
and anything written. ``totals`` counts the rows with each problem.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path[:0] = [str(ROOT / "tests" / "cli"), str(ROOT / "tests")]

import test_bounded_inputs as table  # noqa: E402  (the table of the tests)


def _run(case, inputs: Path, root: Path, code: Path, kill_after_s: float):
    case_dir = root / case.name
    case_dir.mkdir()
    argv = [table._expand(a, inputs) for a in case.argv]
    env = dict(os.environ, PYTHONPATH=str(code), MPLBACKEND="Agg")
    env.update({k: table._expand(v, inputs).replace(str(table.REPO), str(code)) for k, v in case.env.items()})
    t0 = time.monotonic()
    try:
        proc = subprocess.run([sys.executable, "-m", "hil", *argv], cwd=case_dir, env=env, capture_output=True,
                              text=True, timeout=kill_after_s)
    except subprocess.TimeoutExpired as exc:
        proc = subprocess.CompletedProcess(exc.cmd, returncode=None,
                                           stdout=(exc.stdout or b"").decode(errors="replace"),
                                           stderr=(exc.stderr or b"").decode(errors="replace"))
    return case_dir, proc, time.monotonic() - t0


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--code", default=str(ROOT), help="checkout whose hil is run")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--kill-after-s", type=float, default=120.0)
    args = ap.parse_args()
    code = Path(args.code).resolve()
    work = Path(tempfile.mkdtemp(prefix="bad-inputs-"))
    (work / "inputs").mkdir()
    inputs = table.build_inputs(work / "inputs")
    root = work / "runs"
    root.mkdir()
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        done = list(pool.map(lambda c: (c, *_run(c, inputs, root, code, args.kill_after_s)), table.CASES))
    rows, totals = [], {}
    for case, case_dir, proc, wall in done:
        found = table.problems(case, case_dir, proc, wall, inputs)
        if proc.returncode is None:
            found.append("hang")
        for p in found:
            key = p.split(":")[0]
            totals[key] = totals.get(key, 0) + 1
        last = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        rows.append({"class": case.name, "exit": proc.returncode, "wall_s": round(wall, 2), "problems": found,
                     "line": (last[-1] if last else "")[:160]})
    print(json.dumps({"code": str(code), "rows": len(rows), "rows_without_problem": sum(not r["problems"] for r in rows),
                      "totals": totals, "max_wall_s": max(r["wall_s"] for r in rows), "table": rows}, indent=1))


if __name__ == "__main__":
    main()
