"""Campaign throughput, scaling and overhead on the demo fallback case (no ROC frames). Prints one JSON object.

Run: ``nice .venv/bin/python benchmarks/bench_campaign.py [--batch K] [--rounds R]``.

The cases: the 240 s demo (``scenarios/demo_harbour.yaml``) over decision latency and offline selector,
every one a fallback case (alert, decision, fallback path, override), on the lean path of the campaign
(no plots, no frames, no files).

The machine is shared, and its load drifts over minutes, so the three ways of running the same K cases
are interleaved in R rounds and their times summed:

- ``plain``: the runner called in a loop in a child process of its own (no Dask, no campaign machinery;
  not in this process, which hosts the clusters' schedulers: their event-loop threads would take the GIL
  and CPU from the loop, 1.0 s instead of 0.75 s of CPU and 1.8 s instead of 0.75 s of wall per case);
- ``dask_1``: the campaign's Dask executor on a LocalCluster with 1 worker process;
- ``dask_2``: the same on a LocalCluster with 2 worker processes.

Both clusters are started (and warmed up: imports, CasADi, then one case on every worker, as in the plain
child) before the rounds; their start-up time is reported apart. Then one whole :func:`hil.campaign.run_campaign` with 2 workers over the 2K cases
(validation, cluster start, files, report: ``end_to_end``).

Figures:

- ``cases_per_cpu_s``: cases per CPU-second of the plain loop (the per-core throughput; CPU time is less
  sensitive to other users than wall time), and ``cases_per_s_wall``;
- ``scaling_2_vs_1``: throughput of ``dask_2`` over ``dask_1``;
- ``overhead_per_case``: ``dask_1`` time over ``plain`` time, minus 1 (what running a case through the
  campaign on a worker costs over calling the runner directly);
- ``overhead_per_case_cpu``: the same with CPU time: every process of the 1-worker campaign (the worker
  process with its event loop, this process with the scheduler, nannies and client) over the plain loop's
  CPU, minus 1 (what the campaign costs the machine; CPU time is less moved by other users than wall time);
  ``campaign_cases_per_cpu_s``: cases per CPU-second of all the campaign's processes;
- ``machinery_share_per_case``: the ``dask_1`` time over the sum of the cases' own wall times measured
  inside the worker around the runner, minus 1 (submitting, transferring, collecting only);
- ``per_round_median``: the same three figures from each round alone, median over the rounds (the three
  ways of one round run within a minute; the shared machine's speed drifts by tens of percent between
  minutes, which moves the sums);
- ``load_1min_*``: load average before and after (the machine has ``cpus`` cores).

Targets (issue 10): >= 2 cases per CPU-second, scaling >= 1.8, per-case overhead <= 10 %.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def _spec(n: int):
    from hil.campaign import CampaignSpec

    lat = [2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0]
    sel = ["oracle", "keep-station", "clearance"]
    k = max(1, -(-n // len(sel)))
    return CampaignSpec.build(name="bench_demo_fallback", base=ROOT / "scenarios" / "demo_harbour.yaml",
                              runner="demo", vary={"supervisor.latency_s": lat[:k], "selector.name": sel},
                              metrics=["choice_id", "min_hazard_distance_m", "event_order_ok"])


def _plain_child(batch: int) -> None:
    """The ``plain`` way, run as ``bench_campaign.py --plain-child K``: JSON lines on stdout, one per round.

    Reads rounds from stdin (one line each: ``go``), so the parent can interleave it with the clusters; the
    child is warm (imports, CasADi, one case) before the first round.
    """
    from hil.campaign import prepare_cases
    from hil.campaign.execute import jsonable
    from hil.campaign.runners import run_demo_case, warm_demo

    _, cases = prepare_cases(_spec(2 * batch))
    cases = cases[:batch]
    warm_demo()
    run_demo_case(cases[0].scenario, None, False)
    print(json.dumps({"ready": True}), flush=True)
    for line in sys.stdin:
        if line.strip() != "go":
            break
        s, c = time.perf_counter(), time.process_time()
        res = [_strip(jsonable(run_demo_case(cs.scenario, None, False))) for cs in cases]
        print(json.dumps({"wall_s": time.perf_counter() - s, "cpu_s": time.process_time() - c, "results": res}),
              flush=True)


def _warm_case(scenario: dict) -> None:
    from hil.campaign.runners import run_demo_case
    run_demo_case(scenario, None, False)


def _process_cpu() -> float:
    return time.process_time()


def _worker_cpu(ex) -> dict:
    """CPU seconds used so far by each worker process of ``ex`` (all its threads)."""
    return ex.client.run(_process_cpu)


def _strip(summary: dict) -> dict:
    from hil.campaign.execute import VOLATILE_KEYS
    return {k: v for k, v in summary.items() if k not in VOLATILE_KEYS}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=4, help="cases per round and way (default 4)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (default 3)")
    ap.add_argument("--plain-child", type=int, metavar="K", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.plain_child:
        _plain_child(args.plain_child)
        return

    from hil.campaign import prepare_cases, run_campaign
    from hil.campaign.execute import _Dask
    from hil.campaign.runners import warm_demo

    ref = "hil.campaign.runners:run_demo_case"
    spec = _spec(2 * args.batch)
    _, cases = prepare_cases(spec)
    batch = cases[: args.batch]
    load0 = os.getloadavg()[0]

    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    child = subprocess.Popen([sys.executable, __file__, "--plain-child", str(args.batch)], stdin=subprocess.PIPE,
                             stdout=subprocess.PIPE, text=True, env=env, cwd=str(ROOT))
    assert json.loads(child.stdout.readline()).get("ready"), "the plain-loop child did not start"
    warm_demo()
    t = time.perf_counter()
    ex1 = _Dask(1, None, "hil.campaign.runners:warm_demo")
    t1 = time.perf_counter()
    ex2 = _Dask(2, None, "hil.campaign.runners:warm_demo")
    t2 = time.perf_counter()
    # every worker runs one case before the rounds, as the plain child does (the first case in a process
    # builds the scene's renderer and loads the compiled steps: about 0.4 s more than the next ones)
    for ex in (ex1, ex2):
        ex.client.run(_warm_case, batch[0].scenario)
    wall = {"plain": 0.0, "dask_1": 0.0, "dask_2": 0.0}
    inner = {"dask_1": 0.0, "dask_2": 0.0}
    plain_cpu = 0.0
    per_round = {"plain": [], "plain_cpu": [], "dask_1": [], "dask_1_cpu": [], "dask_2": [], "dask_2_cpu": [],
                 "dask_2_split": []}
    cpu = {name: {"workers": 0.0, "this_process": 0.0} for name in ("dask_1", "dask_2")}
    results = {k: [] for k in wall}
    try:
        for _ in range(args.rounds):
            child.stdin.write("go\n")
            child.stdin.flush()
            r = json.loads(child.stdout.readline())
            wall["plain"] += r["wall_s"]
            plain_cpu += r["cpu_s"]
            per_round["plain"].append(r["wall_s"])
            per_round["plain_cpu"].append(r["cpu_s"])
            results["plain"] += r["results"]
            for name, ex in (("dask_1", ex1), ("dask_2", ex2)):
                w0, p0 = _worker_cpu(ex), time.process_time()
                s = time.perf_counter()
                got = {case.case_id: res for case, res in ex.run(ref, batch, False, {})}
                wall[name] += time.perf_counter() - s
                per_round[name].append(time.perf_counter() - s)
                p1, w1 = time.process_time(), _worker_cpu(ex)
                cpu[name]["workers"] += sum(w1[k] - w0[k] for k in w1)
                cpu[name]["this_process"] += p1 - p0
                per_round[name + "_cpu"].append(sum(w1[k] - w0[k] for k in w1) + p1 - p0)
                inner[name] += sum(r["wall_s"] for r in got.values())
                results[name] += [_strip(got[cs.case_id]["summary"]) for cs in batch]
                if name == "dask_2":        # cases per worker in this round (an uneven split caps the scaling)
                    split = {}
                    for r in got.values():
                        split[r.get("worker")] = split.get(r.get("worker"), 0) + 1
                    per_round["dask_2_split"].append(sorted(split.values(), reverse=True))
    finally:
        ex1.close()
        ex2.close()
        child.stdin.close()
        child.wait(timeout=60)
    n = args.batch * args.rounds
    scratch = Path(tempfile.mkdtemp(prefix="bench_campaign_"))
    s = time.perf_counter()
    e2e = run_campaign(spec, scratch / "out", workers=2, progress=False, fresh=True)
    e2e_wall = time.perf_counter() - s
    shutil.rmtree(scratch, ignore_errors=True)
    load1 = os.getloadavg()[0]
    # the same case gives the same summary on every way of running it
    same = results["plain"] == results["dask_1"] == results["dask_2"]
    differ = sorted({k for name in ("dask_1", "dask_2") for a, b in zip(results["plain"], results[name])
                     for k in set(a) | set(b) if a.get(k) != b.get(k)})
    out = {
        "benchmark": "campaign",
        "case": "demo_harbour 240 s fallback case, lean (no plots, frames or files), offline selectors",
        "cases_per_way": n,
        "cpus": os.cpu_count(),
        "load_1min_before": round(load0, 2),
        "load_1min_after": round(load1, 2),
        "cluster_start_s": {"dask_1": t1 - t, "dask_2": t2 - t1},
        "wall_s": wall,
        "plain_cpu_s": plain_cpu,
        "cases_per_cpu_s": n / plain_cpu,
        "cases_per_s_wall": {k: n / v for k, v in wall.items()},
        "scaling_2_vs_1": wall["dask_1"] / wall["dask_2"],
        "overhead_per_case": wall["dask_1"] / wall["plain"] - 1.0,
        # CPU of every process of the campaign (the worker processes and this one: scheduler, nannies,
        # client) over the plain loop's CPU: what the campaign costs the machine, less moved by other users
        "cpu_s": cpu,
        "overhead_per_case_cpu": sum(cpu["dask_1"].values()) / plain_cpu - 1.0,
        "campaign_cases_per_cpu_s": {k: n / sum(v.values()) for k, v in cpu.items()},
        # the same ratios per round (the ways of one round ran within a minute of each other), median over
        # the rounds: less moved by the machine's speed drifting between rounds than the sums above
        "per_round_median": {
            "cases_per_cpu_s": float(np.median([args.batch / c for c in per_round["plain_cpu"]])),
            "scaling_2_vs_1": float(np.median([a / b for a, b in zip(per_round["dask_1"], per_round["dask_2"])])),
            "overhead_per_case": float(np.median([a / b - 1.0 for a, b in zip(per_round["dask_1"],
                                                                               per_round["plain"])])),
            "overhead_per_case_cpu": float(np.median([a / b - 1.0 for a, b in zip(per_round["dask_1_cpu"],
                                                                                   per_round["plain_cpu"])])),
        },
        "per_round_s": per_round,
        "machinery_share_per_case": {"dask_1": wall["dask_1"] / inner["dask_1"] - 1.0,
                                     "dask_2": 2 * wall["dask_2"] / inner["dask_2"] - 1.0},
        "end_to_end": {"cases": len(cases), "workers": 2, "wall_s": e2e_wall, "phases_s": e2e.info["timing_s"],
                       "counts": e2e.counts},
        "same_summaries_every_way": bool(same),
        "summary_keys_that_differ": differ,
        "targets": {"cases_per_cpu_s": 2.0, "scaling_2_vs_1": 1.8, "overhead_per_case": 0.10},
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
