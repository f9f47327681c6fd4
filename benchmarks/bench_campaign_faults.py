"""A campaign on a real ``dask scheduler`` whose worker is killed mid-run: are collected cases computed again,
and does the campaign say so? (prints one JSON object)

    PYTHONPATH=. .venv/bin/python benchmarks/bench_campaign_faults.py --cases 24 --kill-after 8
    PYTHONPATH=. .venv/bin/python benchmarks/bench_campaign_faults.py --code /tmp/old_tree   # another checkout

It starts ``dask scheduler`` and ``--workers`` ``dask worker`` processes (with their nannies, as ``dask worker``
runs by default), submits ``--cases`` cases of ``--sleep`` seconds with ``semantic-lookout campaign
--scheduler``, and once ``--kill-after`` cases are written (``cases/*/summary.json``) kills one worker
process with SIGKILL (its nanny starts a new one). The runner of this file appends one line to a log at
every start of a case, so the executions are counted outside the campaign's own bookkeeping:

- ``executions``: starts in the log; ``recomputed``: starts of a case after its ``summary.json`` was written;
- ``campaign_json``: what the campaign itself reported (``executions``, ``reruns``, ``recomputed``);
- ``lost``: cases without a finished ``summary.json``; ``exit``: the command's status.

``--code DIR`` runs the command and the workers from another checkout (``git archive COMMIT | tar -x -C
DIR``), for a before/after comparison; the runner module is this file's folder in both.
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


def run_logged(scenario, case_dir, keep_logs):
    """A case of ``sleep_s`` seconds that appends ``seed pid time`` to ``$LOOKOUT_BENCH_STARTS`` first."""
    with open(os.environ["LOOKOUT_BENCH_STARTS"], "a") as fh:
        fh.write(f"{scenario['seed']} {os.getpid()} {time.time():.6f}\n")
    time.sleep(float(scenario["sleep_s"]))
    return {"value": float(scenario["seed"]) * 2.0, "complete": True}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_port(port: int, timeout: float = 60.0) -> None:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1).close()
            return
        except OSError:
            time.sleep(0.2)
    raise SystemExit(f"dask scheduler did not listen on {port} within {timeout:g} s")


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cases", type=int, default=24)
    ap.add_argument("--sleep", type=float, default=0.5)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--kill-after", type=int, default=8)
    ap.add_argument("--code", default=str(ROOT), help="checkout whose hil runs the command and the workers")
    args = ap.parse_args()

    import psutil

    work = Path(tempfile.mkdtemp(prefix="bench-faults-"))
    starts = work / "starts.log"
    starts.write_text("")
    env = dict(os.environ, LOOKOUT_BENCH_STARTS=str(starts), MPLBACKEND="Agg",
               PYTHONPATH=os.pathsep.join([str(Path(args.code).resolve()), str(HERE)]))
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                               "--port", str(port), "--no-dashboard"], env=env, cwd=work,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    result = {"code": str(Path(args.code).resolve()), "cases": args.cases, "workers": args.workers,
              "sleep_s": args.sleep, "kill_after": args.kill_after}
    try:
        _wait_port(port)
        nannies = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", addr, "--nthreads", "1",
                                     "--no-dashboard", "--name", f"w{i}"], env=env, cwd=work,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                   for i in range(args.workers)]
        procs += nannies
        (work / "base.yaml").write_text(yaml.safe_dump({"seed": 0, "sleep_s": args.sleep}))
        spec = {"name": "faults", "base": "base.yaml", "runner": "bench_campaign_faults:run_logged",
                "vary": {"seed": list(range(1, args.cases + 1))}}
        (work / "c.yaml").write_text(yaml.safe_dump(spec, sort_keys=False))
        out = work / "out"
        t0 = time.monotonic()
        cmd = subprocess.Popen([sys.executable, "-m", "hil", "campaign", str(work / "c.yaml"), "--out", str(out),
                                "--scheduler", addr, "--quiet", "--no-report"], env=env, cwd=work,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        written = {}
        killed = None
        while cmd.poll() is None:
            for p in out.glob("cases/*/summary.json"):
                written.setdefault(p.parent.name, True)
            if killed is None and len(written) >= args.kill_after:
                # the worker process of the first nanny (the nanny restarts it)
                kids = psutil.Process(nannies[0].pid).children(recursive=True)
                victims = [k for k in kids if "python" in k.name().lower()]
                if victims:
                    victims[-1].send_signal(signal.SIGKILL)
                    killed = {"pid": victims[-1].pid, "after_written": len(written),
                              "t_s": round(time.monotonic() - t0, 2)}
            time.sleep(0.02)
        _, err = cmd.communicate()
        written = {p.parent.name: p.stat().st_mtime for p in out.glob("cases/*/summary.json")}
        seed_of = {}
        for p in out.glob("cases/*/summary.json"):
            rec = json.loads(p.read_text())
            seed_of[rec["params"]["seed"]] = (rec["case_id"], rec["status"])
        lines = [ln.split() for ln in starts.read_text().splitlines() if ln.strip()]
        recomputed = sum(1 for seed, _, t in lines
                         if int(seed) in seed_of and float(t) > written[seed_of[int(seed)][0]])
        info = json.loads((out / "campaign.json").read_text())
        result.update(
            killed=killed, exit=cmd.returncode, wall_s=round(time.monotonic() - t0, 2),
            executions=len(lines), distinct_cases_started=len({s for s, _, _ in lines}), recomputed=recomputed,
            lost=args.cases - sum(1 for _, st in seed_of.values() if st == "ok"),
            campaign_json={k: info.get(k) for k in ("executions", "reruns", "recomputed", "counts", "status")},
            summary_line=(err.strip().splitlines() or [""])[-1], stderr_lines=len(err.strip().splitlines()))
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
