"""Tuning benchmark: the compiled loop against the Python loop, a 200-trial DP study's time, held-out gain.

Run: ``nice .venv/bin/python benchmarks/bench_tuning.py [--trials 200] [--reduced N] [--workers 2]
[--dp-gusts DIR]``. Prints one JSON object.

1. ``loop``: dp_hold (180 s) on the Python loop (:class:`hil.loop.closed_loop.ClosedLoop`, the loop of
   ``simulate``) and on the compiled loop (:mod:`hil.fmi.native_loop`, ``simulate --engine native``),
   best of ``--repeats`` runs each, interleaved: ``real_time_factor`` of the loop alone (what
   summary.json reports; ``_cpu``: in CPU time, which a loaded machine distorts less) and ``per_run_s`` of a whole run (set-up from a cached build, the loop, the
   summary); the largest position difference between the two logs (the same noise);
   ``real_time_factor_at_python_1200x``: the compiled loop's factor at the machine speed the target was
   set at (the Python loop at about 1,200x: this run's ratio times 1,200), a figure the shared
   machine's minute-to-minute speed changes (up to 1.5x, both loops alike) leave alone.
2. ``study``: a DP study over 8 conditions of 300 s (dp_hold in 0-0.3 m/s current from any direction,
   8 sensor-noise seeds; the 9 DP loop specs; TPE; engine native) on a local cluster of ``--workers``;
   ``--reduced N`` runs N trials instead of ``--trials`` and extrapolates the time per trial after the
   first (cluster start and the shipped-defaults evaluation are reported apart); ``cpu_s`` is the CPU time
   of every process of the study (the driver and the reaped worker processes), and
   ``estimated_wall_s_for_target_a_core_per_worker`` that CPU per trial x the target trials / workers (the
   study's wall time on a machine with a free core per worker; the machine's load hides it).
3. ``held_out`` (with ``--dp-gusts DIR``, a finished ``tune study dp_gusts`` folder): best against
   shipped on the held-out conditions: the change of the mean p95 position error and of the mean power.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

STUDY = {
    "name": "bench_dp", "runner": "tuning", "options": {"engine": "native"}, "sampler": "tpe", "seed": 0,
    "parameters": {f"control.dp_design.{ax}.{k}": spec for ax in ("surge", "sway", "yaw") for k, spec in (
        ("bandwidth_rad_s", {"low": 0.05, "high": 0.33, "log": True}), ("damping", {"low": 0.6, "high": 1.5}),
        ("integral_ratio", {"low": 0.02, "high": 0.5, "log": True}))},
    "conditions": {"base": str(ROOT / "scenarios" / "dp_hold.yaml"), "set": {"duration_s": 300.0},
                   "sampling": "lhs", "n": 8, "seed": 1,
                   "vary": {"current.speed_m_s": {"uniform": [0.0, 0.3]},
                            "current.from_deg": {"uniform": [0.0, 360.0]}, "seed": {"integers": [1, 10000]}}},
    "objectives": [{"metric": "dp_position_error_p95_m", "aggregate": "mean"}],
    "constraints": [{"metric": "power_mean_w", "aggregate": "mean", "max": 1.1, "relative": True}],
}


def bench_loop(repeats: int) -> dict:
    from hil.fmi.native_loop import NativeLoop, run_native
    from hil.loop.closed_loop import ClosedLoop
    from hil.loop.scenario import Scenario

    sc = Scenario.from_yaml(ROOT / "scenarios" / "dp_hold.yaml")
    t0 = time.perf_counter()
    nl = NativeLoop(sc)                                  # build or load from the cache
    build = time.perf_counter() - t0
    py_loop, py_run, nat_loop, nat_run, py_cpu, nat_cpu = [], [], [], [], [], []
    ref = log = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        cl = ClosedLoop(sc)
        c0 = time.process_time()
        cl.run(progress=False)
        py_cpu.append(time.process_time() - c0)
        cl.summary()
        py_run.append(time.perf_counter() - t0)
        py_loop.append(cl.wall_time_s)
        ref = cl.log
        t0 = time.perf_counter()
        log, summary, _ = run_native(sc)
        nat_run.append(time.perf_counter() - t0)
        nat_loop.append(summary["wall_time_s"])
        c0 = time.process_time()
        for _ in range(5):                              # the C call alone, in CPU time (5 runs: the clock's tick)
            nl.run()
        nat_cpu.append((time.process_time() - c0) / 5)
    a, b = log.table, ref.table
    dpos = float(np.max(np.hypot(a[:, 1] - b[:, 1], a[:, 2] - b[:, 2])))
    return {"scenario": "dp_hold", "duration_s": sc.duration_s, "steps": sc.n_steps, "repeats": repeats,
            "python": {"real_time_factor": sc.duration_s / min(py_loop), "per_run_s": min(py_run),
                       "real_time_factor_cpu": sc.duration_s / min(py_cpu)},
            "native": {"real_time_factor": sc.duration_s / min(nat_loop), "per_run_s": min(nat_run),
                       "real_time_factor_cpu": sc.duration_s / min(nat_cpu),
                       "first_build_or_cache_load_s": build},
            "speedup_loop": min(py_loop) / min(nat_loop), "speedup_run": min(py_run) / min(nat_run),
            "speedup_loop_cpu": min(py_cpu) / min(nat_cpu),
            "max_position_difference_m": dpos, "target_real_time_factor": 20000.0,
            "target_met": sc.duration_s / min(nat_loop) >= 20000.0,
            "target_met_cpu": sc.duration_s / min(nat_cpu) >= 20000.0,
            # the target was set when the Python loop ran about 1,200x: the compiled loop at that machine speed
            # (this run's ratio times 1,200), which the machine's speed changes from minute to minute leave alone
            "real_time_factor_at_python_1200x": 1200.0 * min(py_loop) / min(nat_loop),
            "target_met_at_python_1200x": 1200.0 * min(py_loop) / min(nat_loop) >= 20000.0}


def bench_study(trials: int, reduced: int | None, workers: int) -> dict:
    from hil.studies.tuning import load_study, run_study

    n = reduced or trials
    spec = load_study(data=STUDY, base_dir=ROOT)
    with tempfile.TemporaryDirectory(prefix="bench-tuning-") as tmp:
        c0 = os.times()
        t0 = time.perf_counter()
        marks = []
        res = run_study(spec, Path(tmp) / "out", trials=n, workers=workers, progress=False, held_out=False,
                        log=lambda m: marks.append((time.perf_counter() - t0, m)))
        total = time.perf_counter() - t0
        c1 = os.times()         # the cluster is closed: its worker processes are reaped, their CPU counted
        trials_t = [t for t in res.study.get_trials()]
    starts = sorted(t.datetime_start.timestamp() for t in trials_t)
    ends = sorted(t.datetime_complete.timestamp() for t in trials_t if t.datetime_complete)
    span = ends[-1] - starts[0] if starts and ends else float("nan")
    per_trial = span / len(trials_t) if trials_t else float("nan")
    setup = total - span
    est = setup + per_trial * trials
    cpu = (c1.user - c0.user) + (c1.system - c0.system) + (c1.children_user - c0.children_user) + \
        (c1.children_system - c0.children_system)
    # CPU of every process of the study (driver, workers), per trial, spread over the workers: the wall
    # time a machine with a core per worker would need (what the load of a shared machine hides)
    est_cpu = cpu / n * trials / workers
    return {"trials_run": n, "trials_target": trials, "conditions": 8, "case_duration_s": 300.0,
            "workers": workers, "engine": "native", "wall_s": total, "trials_wall_s": span,
            "setup_s": setup, "per_trial_s": per_trial, "runs_per_s": 8 / per_trial,
            "estimated_wall_s_for_target": est, "extrapolated": reduced is not None and reduced < trials,
            "cpu_s": cpu, "cpu_per_trial_s": cpu / n,
            "estimated_wall_s_for_target_a_core_per_worker": est_cpu,
            "target_s": 600.0, "target_met": est <= 600.0, "target_met_a_core_per_worker": est_cpu <= 600.0,
            "counts": res.counts,
            "best_objective": None if res.best is None else res.best.values[0],
            "shipped_objective": res.shipped.objectives[0] if res.shipped and res.shipped.objectives else None}


def held_out(folder: Path) -> dict:
    d = json.loads((folder / "held_out.json").read_text())
    b, s = d["best"], d["shipped"]

    def mean(ev, m):
        return float(np.mean([c["metrics"][m] for c in ev["cases"]]))

    p95_b, p95_s = mean(b, "dp_position_error_p95_m"), mean(s, "dp_position_error_p95_m")
    pw_b, pw_s = mean(b, "power_mean_w"), mean(s, "power_mean_w")
    imp = 1.0 - p95_b / p95_s
    dpow = pw_b / pw_s - 1.0
    return {"study": str(folder), "best_trial": d["best_trial"], "cases": len(b["cases"]),
            "p95_position_error_m": {"shipped": p95_s, "tuned": p95_b, "improvement": imp},
            "mean_power_w": {"shipped": pw_s, "tuned": pw_b, "change": dpow},
            "target": "improvement >= 0.20 at power change <= +0.10", "target_met": imp >= 0.2 and dpow <= 0.1}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--trials", type=int, default=200)
    ap.add_argument("--reduced", type=int, default=None, metavar="N", help="run N trials and extrapolate")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--skip-study", action="store_true")
    ap.add_argument("--dp-gusts", type=Path, default=None, metavar="DIR")
    a = ap.parse_args()
    out = {"machine": {"cpus": os.cpu_count(), "load_avg_1m": os.getloadavg()[0]}}
    out["loop"] = bench_loop(a.repeats)
    if not a.skip_study:
        out["study"] = bench_study(a.trials, a.reduced, a.workers)
    if a.dp_gusts is not None:
        out["held_out"] = held_out(a.dp_gusts)
    out["machine"]["load_avg_1m_end"] = os.getloadavg()[0]
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
