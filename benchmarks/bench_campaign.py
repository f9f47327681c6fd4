"""Campaign throughput, scaling and overhead on the demo fallback case (no ROC frames). Prints one JSON object.

Run: ``nice .venv/bin/python benchmarks/bench_campaign.py [--batch K] [--rounds R]``.

The cases: the 240 s demo (``scenarios/demo_harbour.yaml``) over decision latency and offline selector,
every one a fallback case (alert, decision, fallback path, override), on the lean path of the campaign
(no plots, no frames, no files).

The machine is shared, and its speed drifts by tens of percent over minutes (and from one second to the
next), so the ways of running the same K cases are interleaved in R rounds, the ways that are compared run
next to each other, and the figures are given both as sums over the rounds and as medians of the rounds'
own ratios (``per_round_median``). Every round:

1. per case, in turns (``paired``, a diagnostic): the case in a plain loop, then the same case submitted
   alone to the campaign's Dask executor on a 1-worker LocalCluster;
2. the K cases as one batch: ``plain`` (the plain loop) then ``dask_1`` (the executor, 1 worker: all K
   submitted at once, as a campaign does); then ``plain_2`` (the batch split over two plain loops at once:
   what the machine gives two processes, the ceiling of the scaling) then ``dask_2`` (2 workers).

Every way runs in a child process of its own, started and warmed up (imports, CasADi, then one case in
every process that runs cases) before the rounds: the plain loop (no Dask, no campaign machinery), a
second plain loop for ``plain_2``, and the campaign's executor with a LocalCluster of 1 and of 2 workers,
each cluster hosted alone in its process as ``semantic-lookout campaign`` hosts it. (Two LocalClusters in
one process share its event loop: the completion of a case on one then reached the client 50-230 ms late
instead of 8-10 ms, and a plain loop beside the schedulers' threads lost CPU and the GIL to them.) Their
start-up and warm-up times are reported apart. Then one whole :func:`hil.studies.campaign.run_campaign` with 2
workers over the 2K cases (validation, cluster start, files, report: ``end_to_end``).

Figures:

- ``cases_per_cpu_s``: cases per CPU-second of the plain loop (the per-core throughput; CPU time is less
  sensitive to other users than wall time); ``paired_cases_per_cpu_s``: the same from the paired cases;
- ``overhead_per_case``: ``dask_1`` wall time over ``plain`` wall time, minus 1 (what running the cases
  through the campaign costs over calling the runner directly); ``overhead_per_case_cpu``: the same with
  the CPU time of every process of the campaign (the worker process with its event loop, the hosting
  process with the scheduler, nanny and client) over the plain loop's;
- ``scaling_2_vs_1``: throughput of ``dask_2`` over ``dask_1``; ``scaling_plain_2_vs_1``: ``plain_2`` over
  ``plain`` in the same rounds;
- ``machinery_share_per_case``: the ``dask_1`` batch time over the sum of the cases' own wall times
  measured inside the worker around the runner, minus 1 (submitting, transferring, collecting only);
- ``paired_case_on_worker``: median over the pairs of the runner's wall time on the worker (measured there)
  over the plain loop's, minus 1 (the case itself, slower or not on a worker);
  ``paired_single_submission`` (and ``_cpu``): the same for the whole submission of one case alone (with
  the scheduler's round trip per case, 10-40 ms here, which a campaign's queue hides);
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

REF = "hil.studies.campaign.runners:run_demo_case"


def _spec(n: int):
    from hil.studies.campaign import CampaignSpec

    lat = [2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0]
    sel = ["oracle", "keep-station", "clearance"]
    k = max(1, -(-n // len(sel)))
    return CampaignSpec.build(name="bench_demo_fallback", base=ROOT / "scenarios" / "demo_harbour.yaml",
                              runner="demo", vary={"supervisor.latency_s": lat[:k], "selector.name": sel},
                              metrics=["choice_id", "min_hazard_distance_m", "event_order_ok"])


def _child(batch: int, workers: int) -> None:
    """One way of running the cases, run as ``bench_campaign.py --child K --workers W`` (the first K cases of
    the benchmark): W = 0 the plain loop, W >= 1 the campaign's Dask executor on a LocalCluster of W worker
    processes, hosted here as ``semantic-lookout campaign`` hosts it (one cluster in the process).

    Reads commands from stdin, one per line, and answers each with one JSON line: ``case I`` runs case I
    (submitted alone), ``go A B`` runs cases A..B-1 (submitted at once). The answer holds the wall time,
    the CPU time of this process and of its worker processes, the cases' own wall times inside the workers
    (``inner_s``), the cases per worker, and the summaries. The child is warm (imports, CasADi, one case in
    every process that runs cases) before it says it is ready.
    """
    from hil.studies.campaign import prepare_cases
    from hil.studies.campaign.execute import jsonable
    from hil.studies.campaign.runners import run_demo_case, warm_demo

    _, cases = prepare_cases(_spec(2 * batch))
    cases = cases[:batch]
    procs, ex = [], None
    if workers:
        import psutil

        from hil.studies.campaign.execute import _Dask
        ex = _Dask(workers, None, "hil.studies.campaign.runners:warm_demo")
        ex.client.run(_warm_case, cases[0].scenario)
        # their CPU is read from here, without a message that would itself keep the cluster busy
        procs = [psutil.Process(pid) for pid in ex.client.run(os.getpid).values()]
    else:
        from hil.studies.campaign.execute import single_threaded_worker
        single_threaded_worker()          # as in a campaign's worker (and OMP_NUM_THREADS=1 from the parent)
        warm_demo()
        run_demo_case(cases[0].scenario, None, False)

    def cpu() -> float:
        return time.process_time() + sum(t.user + t.system for t in (p.cpu_times() for p in procs))

    print(json.dumps({"ready": True}), flush=True)
    try:
        for line in sys.stdin:
            cmd, *arg = line.split()
            if cmd == "case":
                todo = [cases[int(arg[0])]]
            elif cmd == "go":
                todo = cases[int(arg[0]):int(arg[1])]
            else:
                break
            c, s = cpu(), time.perf_counter()
            if ex is None:
                res = [jsonable(run_demo_case(cs.scenario, None, False)) for cs in todo]
                wall = time.perf_counter() - s
                inner, split = wall, [len(todo)]
            else:
                got = {case.case_id: r for case, r in ex.run(REF, todo, False, {})}
                wall = time.perf_counter() - s
                res = [got[cs.case_id]["summary"] for cs in todo]
                inner = sum(r["wall_s"] for r in got.values())
                per = {}
                for r in got.values():
                    per[r.get("worker")] = per.get(r.get("worker"), 0) + 1
                split = sorted(per.values(), reverse=True)
            print(json.dumps({"wall_s": wall, "cpu_s": cpu() - c, "inner_s": inner, "split": split,
                              "results": [_strip(r) for r in res]}), flush=True)
    finally:
        if ex is not None:
            ex.close()


def _warm_case(scenario: dict) -> None:
    from hil.studies.campaign.runners import run_demo_case
    run_demo_case(scenario, None, False)


def _strip(summary: dict) -> dict:
    from hil.studies.campaign.execute import VOLATILE_KEYS
    return {k: v for k, v in summary.items() if k not in VOLATILE_KEYS}


class _Child:
    """A child process running one way (see :func:`_child`)."""

    def __init__(self, batch: int, workers: int, env: dict):
        self.p = subprocess.Popen([sys.executable, __file__, "--child", str(batch), "--workers", str(workers)],
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env, cwd=str(ROOT))
        self.t0 = time.perf_counter()

    def ready(self) -> float:
        """Wait until it is warm; returns the seconds since it was started."""
        assert json.loads(self.p.stdout.readline()).get("ready"), "a benchmark child did not start"
        return time.perf_counter() - self.t0

    def send(self, cmd: str):
        self.p.stdin.write(cmd + "\n")
        self.p.stdin.flush()

    def answer(self) -> dict:
        return json.loads(self.p.stdout.readline())

    def run(self, cmd: str) -> dict:
        self.send(cmd)
        return self.answer()

    def close(self):
        self.p.stdin.close()
        self.p.wait(timeout=120)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--batch", type=int, default=4, help="cases per round (default 4; at least 2)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds (default 3)")
    ap.add_argument("--child", type=int, metavar="K", help=argparse.SUPPRESS)
    ap.add_argument("--workers", type=int, default=0, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child:
        _child(args.child, args.workers)
        return
    if args.batch < 2:
        ap.error("--batch: expected at least 2 (the 2-worker and 2-process ways split the batch)")

    from hil.studies.campaign import prepare_cases, run_campaign

    spec = _spec(2 * args.batch)
    _, cases = prepare_cases(spec)
    k = args.batch
    load0 = os.getloadavg()[0]

    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    ways = {"plain": 0, "other": 0, "dask_1": 1, "dask_2": 2}    # "other": the second plain loop of plain_2
    kids = {}
    try:
        for name, w in ways.items():                # one at a time: a start is not timed beside another
            kids[name] = _Child(k, w, env)
            kids[name].start_s = kids[name].ready()
        pairs, rounds = [], []
        results = {"plain": [], "dask_1_alone": [], "plain_batch": [], "plain_2": [], "dask_1": [], "dask_2": []}
        for _ in range(args.rounds):
            rnd = {"pairs": []}
            for i in range(k):
                a, b = kids["plain"].run(f"case {i}"), kids["dask_1"].run(f"case {i}")
                pairs.append((a, b))
                rnd["pairs"].append((a, b))
                results["plain"] += a["results"]
                results["dask_1_alone"] += b["results"]
            rnd["plain"] = kids["plain"].run(f"go 0 {k}")
            rnd["dask_1"] = kids["dask_1"].run(f"go 0 {k}")
            s = time.perf_counter()
            kids["plain"].send(f"go 0 {k // 2}")
            kids["other"].send(f"go {k // 2} {k}")
            a, b = kids["plain"].answer(), kids["other"].answer()
            rnd["plain_2"] = {"wall_s": time.perf_counter() - s, "results": a["results"] + b["results"]}
            rnd["dask_2"] = kids["dask_2"].run(f"go 0 {k}")
            for name in ("plain", "plain_2", "dask_1", "dask_2"):
                results["plain_batch" if name == "plain" else name] += rnd[name]["results"]
            rounds.append(rnd)
    finally:
        for kid in kids.values():
            kid.close()
    starts = {name: kid.start_s for name, kid in kids.items()}
    n = len(pairs)
    scratch = Path(tempfile.mkdtemp(prefix="bench_campaign_"))
    s = time.perf_counter()
    e2e = run_campaign(spec, scratch / "out", workers=2, progress=False, fresh=True)
    e2e_wall = time.perf_counter() - s
    shutil.rmtree(scratch, ignore_errors=True)
    load1 = os.getloadavg()[0]

    def wall(rs, name):
        return sum(r[name]["wall_s"] for r in rs)

    def figures(rs):
        return {"cases_per_cpu_s": k * len(rs) / sum(r["plain"]["cpu_s"] for r in rs),
                "overhead_per_case": wall(rs, "dask_1") / wall(rs, "plain") - 1.0,
                "overhead_per_case_cpu": sum(r["dask_1"]["cpu_s"] for r in rs) / sum(r["plain"]["cpu_s"] for r in rs)
                                         - 1.0,
                "scaling_2_vs_1": wall(rs, "dask_1") / wall(rs, "dask_2"),
                "scaling_plain_2_vs_1": wall(rs, "plain") / wall(rs, "plain_2")}

    per_round = [figures([r]) for r in rounds]
    # the same case gives the same summary on every way of running it
    same = all(v == results["plain"] for v in results.values())
    differ = sorted({key for name in results for x, y in zip(results["plain"], results[name])
                     for key in set(x) | set(y) if x.get(key) != y.get(key)})
    out = {
        "benchmark": "campaign",
        "case": "demo_harbour 240 s fallback case, lean (no plots, frames or files), offline selectors",
        "cases_per_round": k,
        "rounds": args.rounds,
        "cpus": os.cpu_count(),
        "load_1min_before": round(load0, 2),
        "load_1min_after": round(load1, 2),
        "start_and_warm_up_s": starts,
        **figures(rounds),
        "per_round_median": {key: statistics.median(r[key] for r in per_round) for key in per_round[0]},
        # the same case alone, in turns: the runner's own wall time on a worker (measured there, around the
        # runner) over the plain loop's, and the whole submission's (with the scheduler's round trip per
        # case, which a campaign's queue hides), median over the pairs, minus 1
        "paired_case_on_worker": statistics.median(b["inner_s"] / a["wall_s"] for a, b in pairs) - 1.0,
        "paired_single_submission": statistics.median(b["wall_s"] / a["wall_s"] for a, b in pairs) - 1.0,
        "paired_single_submission_cpu": statistics.median(b["cpu_s"] / a["cpu_s"] for a, b in pairs) - 1.0,
        "paired_cases_per_cpu_s": n / sum(a["cpu_s"] for a, _ in pairs),
        "machinery_share_per_case": {
            "dask_1": wall(rounds, "dask_1") / sum(r["dask_1"]["inner_s"] for r in rounds) - 1.0,
            "dask_2": 2 * wall(rounds, "dask_2") / sum(r["dask_2"]["inner_s"] for r in rounds) - 1.0},
        "campaign_cases_per_cpu_s": {name: k * len(rounds) / sum(r[name]["cpu_s"] for r in rounds)
                                     for name in ("dask_1", "dask_2")},
        "per_round": [{"paired_wall_s": [[round(a["wall_s"], 3), round(b["wall_s"], 3)] for a, b in r["pairs"]],
                       "paired_cpu_s": [[round(a["cpu_s"], 3), round(b["cpu_s"], 3)] for a, b in r["pairs"]],
                       **{f"{name}_s": round(r[name]["wall_s"], 3) for name in ("plain", "dask_1", "plain_2",
                                                                                 "dask_2")},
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
