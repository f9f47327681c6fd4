"""Campaign throughput, scaling and overhead on the demo fallback case (no ROC frames). Prints one JSON object.

Run: ``nice .venv/bin/python benchmarks/bench_campaign.py [--batch K] [--rounds R]``.

The cases: the 240 s demo (``scenarios/demo_harbour.yaml``) over decision latency and offline selector,
every one a fallback case (alert, decision, fallback path, override), on the lean path of the campaign
(no plots, no frames, no files).

The machine is shared, and its speed drifts by tens of percent over minutes, so the ways of running the
same K cases are interleaved in R rounds. Every round:

1. per case, in turns (``paired``): the case in a plain loop, then the same case on the campaign's Dask
   executor with a 1-worker LocalCluster. The plain loop runs in a child process of its own (no Dask, no
   campaign machinery; not in this process, which hosts the clusters' schedulers: their event-loop
   threads would take the GIL and CPU from it). A pair runs within about a second, so both see the same
   machine: this gives the per-case overhead and the per-core throughput.
2. the K cases as one batch, four ways (``batches``): ``plain`` (the child), ``plain_2`` (split over two
   such children at once: what the machine gives two processes, the ceiling of the next figure),
   ``dask_1`` and ``dask_2`` (the executor on LocalClusters of 1 and 2 worker processes): this gives the
   scaling.

Both clusters are started (and warmed up: imports, CasADi, then one case on every worker, as in the plain
children) before the rounds; their start-up time is reported apart. Then one whole
:func:`hil.campaign.run_campaign` with 2 workers over the 2K cases (validation, cluster start, files,
report: ``end_to_end``).

Figures:

- ``cases_per_cpu_s``: cases per CPU-second of the plain loop (the per-core throughput; CPU time is less
  sensitive to other users than wall time), from the paired cases;
- ``overhead_per_case``: over the paired cases, the 1-worker campaign's wall time over the plain loop's,
  minus 1 (what running a case through the campaign costs over calling the runner directly; each case is
  submitted alone, so the worker waits for the scheduler between cases, which a campaign's queue hides);
  ``overhead_per_case_cpu``: the same with the CPU of every process of the campaign (the worker process
  with its event loop, this process with the scheduler, nannies and client); ``paired_ratio_median``: the
  median over the pairs of the same two ratios;
- ``scaling_2_vs_1``: throughput of ``dask_2`` over ``dask_1`` (batches); ``scaling_plain_2_vs_1``:
  ``plain_2`` over ``plain`` in the same rounds;
- ``machinery_share_per_case``: the ``dask_1`` batch time over the sum of the cases' own wall times
  measured inside the worker around the runner, minus 1 (submitting, transferring, collecting only);
- ``per_round_median``: the figures of each round alone, median over the rounds;
- ``load_1min_*``: load average before and after (the machine has ``cpus`` cores).

Targets (issue 10): >= 2 cases per CPU-second, scaling >= 1.8, per-case overhead <= 10 %.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

REF = "hil.campaign.runners:run_demo_case"


def _spec(n: int):
    from hil.campaign import CampaignSpec

    lat = [2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0]
    sel = ["oracle", "keep-station", "clearance"]
    k = max(1, -(-n // len(sel)))
    return CampaignSpec.build(name="bench_demo_fallback", base=ROOT / "scenarios" / "demo_harbour.yaml",
                              runner="demo", vary={"supervisor.latency_s": lat[:k], "selector.name": sel},
                              metrics=["choice_id", "min_hazard_distance_m", "event_order_ok"])


def _plain_child(batch: int) -> None:
    """A plain loop, run as ``bench_campaign.py --plain-child K`` (the first K cases of the benchmark).

    Reads commands from stdin, one per line, and answers each with one JSON line: ``case I`` runs case I,
    ``go A B`` runs cases A..B-1 in a loop. The child is warm (imports, CasADi, one case) before it says
    it is ready.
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
        cmd, *arg = line.split()
        if cmd == "case":
            todo = [cases[int(arg[0])]]
        elif cmd == "go":
            todo = cases[int(arg[0]):int(arg[1])]
        else:
            break
        s, c = time.perf_counter(), time.process_time()
        res = [_strip(jsonable(run_demo_case(cs.scenario, None, False))) for cs in todo]
        print(json.dumps({"wall_s": time.perf_counter() - s, "cpu_s": time.process_time() - c, "results": res}),
              flush=True)


def _warm_case(scenario: dict) -> None:
    from hil.campaign.runners import run_demo_case
    run_demo_case(scenario, None, False)


def _process_cpu() -> float:
    return time.process_time()


def _strip(summary: dict) -> dict:
    from hil.campaign.execute import VOLATILE_KEYS
    return {k: v for k, v in summary.items() if k not in VOLATILE_KEYS}


class _Child:
    """A plain-loop child process."""

    def __init__(self, batch: int, env: dict):
        self.p = subprocess.Popen([sys.executable, __file__, "--plain-child", str(batch)], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, text=True, env=env, cwd=str(ROOT))

    def ready(self):
        assert json.loads(self.p.stdout.readline()).get("ready"), "a plain-loop child did not start"

    def send(self, cmd: str):
        self.p.stdin.write(cmd + "\n")
        self.p.stdin.flush()

    def answer(self) -> dict:
        return json.loads(self.p.stdout.readline())

    def close(self):
        self.p.stdin.close()
        self.p.wait(timeout=60)


def _timed_run(ex, cases) -> dict:
    """The cases on the executor ``ex``: wall, CPU of its workers and of this process, the records."""
    w0, p0, s = ex.client.run(_process_cpu), time.process_time(), time.perf_counter()
    got = {case.case_id: res for case, res in ex.run(REF, cases, False, {})}
    wall, p1, w1 = time.perf_counter() - s, time.process_time(), ex.client.run(_process_cpu)
    split = {}
    for r in got.values():
        split[r.get("worker")] = split.get(r.get("worker"), 0) + 1
    return {"wall_s": wall, "cpu_s": sum(w1[k] - w0[k] for k in w1) + p1 - p0,
            "inner_s": sum(r["wall_s"] for r in got.values()), "split": sorted(split.values(), reverse=True),
            "results": [_strip(got[cs.case_id]["summary"]) for cs in cases]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=4, help="cases per round (default 4; at least 2)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (default 3)")
    ap.add_argument("--plain-child", type=int, metavar="K", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.plain_child:
        _plain_child(args.plain_child)
        return
    if args.batch < 2:
        ap.error("--batch: expected at least 2 (the 2-worker and 2-process ways split the batch)")

    from hil.campaign import prepare_cases, run_campaign
    from hil.campaign.execute import _Dask

    spec = _spec(2 * args.batch)
    _, cases = prepare_cases(spec)
    k = args.batch
    batch = cases[:k]
    load0 = os.getloadavg()[0]

    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    plain, other = _Child(k, env), _Child(k, env)         # the plain loop, and a second one for plain_2
    plain.ready()
    other.ready()
    t = time.perf_counter()
    ex1 = _Dask(1, None, "hil.campaign.runners:warm_demo")
    t1 = time.perf_counter()
    ex2 = _Dask(2, None, "hil.campaign.runners:warm_demo")
    t2 = time.perf_counter()
    # every worker runs one case before the rounds, as the plain children do (the first case in a process
    # builds the scene's renderer and loads the compiled steps: about 0.4 s more than the next ones)
    for ex in (ex1, ex2):
        ex.client.run(_warm_case, batch[0].scenario)

    pairs = []                                             # (plain, dask_1) per case
    rounds = []
    results = {"plain": [], "dask_1_alone": [], "plain_batch": [], "plain_2": [], "dask_1": [], "dask_2": []}
    try:
        for _ in range(args.rounds):
            rnd = {"pairs": []}
            for i, cs in enumerate(batch):
                plain.send(f"case {i}")
                a = plain.answer()
                b = _timed_run(ex1, [cs])
                pairs.append((a, b))
                rnd["pairs"].append((a, b))
                results["plain"] += a["results"]
                results["dask_1_alone"] += b["results"]
            plain.send(f"go 0 {k}")
            a = plain.answer()
            rnd["plain"] = a["wall_s"]
            results["plain_batch"] += a["results"]
            s = time.perf_counter()
            plain.send(f"go 0 {k // 2}")
            other.send(f"go {k // 2} {k}")
            a, b = plain.answer(), other.answer()
            rnd["plain_2"] = time.perf_counter() - s
            results["plain_2"] += a["results"] + b["results"]
            for name, ex in (("dask_1", ex1), ("dask_2", ex2)):
                r = _timed_run(ex, batch)
                rnd[name] = r
                results[name] += r["results"]
            rounds.append(rnd)
    finally:
        ex1.close()
        ex2.close()
        plain.close()
        other.close()
    n = len(pairs)
    scratch = Path(tempfile.mkdtemp(prefix="bench_campaign_"))
    s = time.perf_counter()
    e2e = run_campaign(spec, scratch / "out", workers=2, progress=False, fresh=True)
    e2e_wall = time.perf_counter() - s
    shutil.rmtree(scratch, ignore_errors=True)
    load1 = os.getloadavg()[0]

    def sums(prs):
        pw, pc = sum(a["wall_s"] for a, _ in prs), sum(a["cpu_s"] for a, _ in prs)
        dw, dc = sum(b["wall_s"] for _, b in prs), sum(b["cpu_s"] for _, b in prs)
        return {"cases_per_cpu_s": len(prs) / pc, "overhead_per_case": dw / pw - 1.0,
                "overhead_per_case_cpu": dc / pc - 1.0}

    def batches(rs):
        return {"scaling_2_vs_1": sum(r["dask_1"]["wall_s"] for r in rs) / sum(r["dask_2"]["wall_s"] for r in rs),
                "scaling_plain_2_vs_1": sum(r["plain"] for r in rs) / sum(r["plain_2"] for r in rs)}

    per_round = [{**sums(r["pairs"]), **batches([r])} for r in rounds]
    # the same case gives the same summary on every way of running it
    same = all(v == results["plain"] for v in results.values())
    differ = sorted({key for name in results for x, y in zip(results["plain"], results[name])
                     for key in set(x) | set(y) if x.get(key) != y.get(key)})
    d1 = [r["dask_1"] for r in rounds]
    out = {
        "benchmark": "campaign",
        "case": "demo_harbour 240 s fallback case, lean (no plots, frames or files), offline selectors",
        "cases_per_round": k,
        "rounds": args.rounds,
        "cpus": os.cpu_count(),
        "load_1min_before": round(load0, 2),
        "load_1min_after": round(load1, 2),
        "cluster_start_s": {"dask_1": t1 - t, "dask_2": t2 - t1},
        **sums(pairs),
        **batches(rounds),
        "paired_ratio_median": {
            "wall": statistics.median(b["wall_s"] / a["wall_s"] for a, b in pairs),
            "cpu": statistics.median(b["cpu_s"] / a["cpu_s"] for a, b in pairs)},
        "per_round_median": {key: statistics.median(r[key] for r in per_round) for key in per_round[0]},
        "machinery_share_per_case": {
            "dask_1": sum(r["wall_s"] for r in d1) / sum(r["inner_s"] for r in d1) - 1.0,
            "dask_2": 2 * sum(r["dask_2"]["wall_s"] for r in rounds) / sum(r["dask_2"]["inner_s"] for r in rounds)
                      - 1.0},
        "campaign_cases_per_cpu_s": {name: k * len(rounds) / sum(r[name]["cpu_s"] for r in rounds)
                                     for name in ("dask_1", "dask_2")},
        "per_round": [{"paired_wall_s": [[round(a["wall_s"], 3), round(b["wall_s"], 3)] for a, b in r["pairs"]],
                       "paired_cpu_s": [[round(a["cpu_s"], 3), round(b["cpu_s"], 3)] for a, b in r["pairs"]],
                       "plain_s": round(r["plain"], 3), "plain_2_s": round(r["plain_2"], 3),
                       "dask_1_s": round(r["dask_1"]["wall_s"], 3), "dask_2_s": round(r["dask_2"]["wall_s"], 3),
                       "dask_2_split": r["dask_2"]["split"]} for r in rounds],
        "end_to_end": {"cases": len(cases), "workers": 2, "wall_s": e2e_wall, "phases_s": e2e.info["timing_s"],
                       "counts": e2e.counts},
        "same_summaries_every_way": bool(same) and not differ,
        "summary_keys_that_differ": differ,
        "targets": {"cases_per_cpu_s": 2.0, "scaling_2_vs_1": 1.8, "overhead_per_case": 0.10},
    }
    print(json.dumps(out, indent=2))


if __name__ == "__main__":
    main()
