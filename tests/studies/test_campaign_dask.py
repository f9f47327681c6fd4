"""Campaigns on real Dask: a LocalCluster of 2 processes, a `dask scheduler` + `dask worker` pair, resume."""
from __future__ import annotations

import csv
import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

from campaign_fixtures import METRICS, ROOT, write_campaign
from hil.studies.campaign import load_campaign, run_campaign
from hil.studies.campaign.execute import LOCAL_CLUSTER_CONFIG, VOLATILE_KEYS, _Dask
from hil.cli import main
from hil.studies.simulate import simulate
from hil.loop.scenario import Scenario

pytestmark = pytest.mark.integration


def _rows(path: Path) -> list:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _strip(rows, drop=("wall_s", "worker")):
    return [{k: v for k, v in r.items() if k not in drop} for r in rows]


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), str(ROOT / "tests"), env.get("PYTHONPATH", "")])
    return env


@pytest.fixture(scope="module")
def local_run(tmp_path_factory):
    """The 6-case dp_hold campaign on a LocalCluster with 2 worker processes (run once for the module)."""
    d = tmp_path_factory.mktemp("local")
    f = write_campaign(d / "dp_short.yaml")
    res = run_campaign(load_campaign(f), d / "out", workers=2, progress=False, keep_logs=True)
    return f, d / "out", res


def test_local_cluster_rows_equal_simulate_runs(local_run):
    f, out, res = local_run
    assert res.status == "complete" and res.counts == {"ok": 6, "failed": 0, "incomplete": 0}
    info = json.loads((out / "campaign.json").read_text())
    assert info["scheduler"] == "local" and info["workers"] == 2 and info["status"] == "complete"
    assert info["sampler"] == {"sampling": "grid", "n": None, "seed": 0} and info["versions"]["distributed"]
    rows = _rows(out / "cases.csv")
    assert [r["case_id"] for r in rows] == [r["case_id"] for r in res.rows]
    assert list(rows[0]) == ["case_id", "current.speed_m_s", "seed", "status", "error", "wall_s", "worker", *METRICS]
    assert len({r["worker"] for r in rows}) == 2, "both worker processes ran cases"
    for row, rec in zip(rows, res.rows):
        case = out / "cases" / row["case_id"]
        sc = Scenario.from_yaml(case / "scenario.yaml")
        alone = simulate(sc, None, plots=False, progress=False)
        for m in METRICS:
            assert float(row[m]) == alone[m] == rec[m]          # bit for bit (repr round-trip of the float)
        stored = json.loads((case / "summary.json").read_text())
        assert {k: v for k, v in stored["summary"].items() if k not in VOLATILE_KEYS} == \
               {k: v for k, v in alone.items() if k not in VOLATILE_KEYS}
        assert (case / "log.csv").is_file()
        assert float(row["current.speed_m_s"]) == sc.current.speed_m_s and int(row["seed"]) == sc.seed
    # the current moves the vessel: a stronger current gives a different error at the same seed
    errs = {(r["current.speed_m_s"], r["seed"]): float(r["dp_position_error_rms_m"]) for r in rows}
    assert errs[("0.0", "1")] != errs[("0.3", "1")]
    report = (out / "report.md").read_text()
    assert "## Sensitivity" in report and (out / "plots" / "sensitivity.png").stat().st_size > 1000
    assert (out / "plots" / "metric_dp_position_error_rms_m.png").is_file()


def test_cli_rerun_of_one_case_gives_the_same_summary(local_run, tmp_path, capsys):
    _, out, res = local_run
    cid = res.rows[-1]["case_id"]
    assert main(["simulate", str(out / "cases" / cid / "scenario.yaml"), "--out", str(tmp_path / "one"),
                 "--no-plots", "--quiet"]) == 0
    alone = json.loads((tmp_path / "one" / "summary.json").read_text())
    stored = json.loads((out / "cases" / cid / "summary.json").read_text())["summary"]
    assert {k: v for k, v in alone.items() if k not in VOLATILE_KEYS} == \
           {k: v for k, v in stored.items() if k not in VOLATILE_KEYS}
    # the kept log is the same run, row for row
    assert (tmp_path / "one" / "log.csv").read_text() == (out / "cases" / cid / "log.csv").read_text()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_scheduler_and_worker_subprocesses_give_the_same_rows(local_run, tmp_path):
    f, local_out, _ = local_run
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    env = _env()
    procs = [subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port",
                               str(port), "--no-dashboard"], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        procs.append(subprocess.Popen([sys.executable, "-m", "dask", "worker", addr, "--nthreads", "1",
                                       "--nworkers", "1", "--no-dashboard", "--name", "remote-0"], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=tmp_path))
        out = tmp_path / "out"
        code = subprocess.run([sys.executable, "-m", "hil", "campaign", str(f), "--out", str(out), "--scheduler",
                               addr, "--quiet"], env=env, capture_output=True, text=True, timeout=120)
        assert code.returncode == 0, code.stderr
        rows = _rows(out / "cases.csv")
        assert _strip(rows) == _strip(_rows(local_out / "cases.csv"))
        assert {r["worker"] for r in rows} == {"remote-0"}
        info = json.loads((out / "campaign.json").read_text())
        assert info["scheduler"] == addr and info["counts"]["ok"] == 6
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()


def _default_sigint():
    # a child of a background job inherits SIGINT ignored; Python installs KeyboardInterrupt only if it is not
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_a_lost_worker_leaves_its_case_incomplete_and_a_rerun_finishes_it(tmp_path, monkeypatch):
    """A worker process that dies in a case (KilledWorker): that case is ``incomplete`` with the reason, the
    others finish on the restarted workers, and rerunning the campaign runs only that case."""
    import dask
    import distributed  # noqa: F401  (loads the distributed.* configuration)

    marker = tmp_path / "crash-while-this-exists"
    marker.write_text("")
    monkeypatch.setenv("LOOKOUT_TEST_CRASH_MARKER", str(marker))      # the worker processes inherit it
    f = write_campaign(tmp_path / "c.yaml", runner="campaign_fixtures:run_crashing", set={"duration_s": 4.0},
                       vary={"seed": [1, 2, 3]})
    out = tmp_path / "out"
    monkeypatch.setenv("PYTHONPATH", _env()["PYTHONPATH"])
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):   # the scheduler runs in this process
        res = run_campaign(load_campaign(f), out, workers=2, progress=False, report=False)
    status = dict(zip(res.column("seed"), res.column("status")))
    assert status == {1: "ok", 2: "incomplete", 3: "ok"}
    lost = res.rows[1]
    assert lost["error"].startswith("KilledWorker") and "\n" not in lost["error"]
    assert res.status == "incomplete" and res.counts == {"ok": 2, "failed": 0, "incomplete": 1}
    info = json.loads((out / "campaign.json").read_text())
    assert info["status"] == "incomplete" and info["counts"]["incomplete"] == 1
    assert not (out / "cases" / lost["case_id"] / "summary.json").exists()
    row = {r["seed"]: r for r in _rows(out / "cases.csv")}["2"]
    assert row["status"] == "incomplete" and row["error"].startswith("KilledWorker")
    # the fault is gone: the rerun (resume) runs the lost case only
    marker.unlink()
    again = run_campaign(load_campaign(f), out, workers=2, progress=False, report=False)
    assert again.ran == 1 and again.status == "complete" and again.counts["ok"] == 3


def test_local_cluster_prints_its_dashboard_and_serves_it(tmp_path):
    """With bokeh installed (the [dashboard] extra) and ``dashboard=True`` (``--dashboard``) the scheduler serves
    Dask's dashboard; the campaign prints its address and records it in campaign.json."""
    pytest.importorskip("bokeh")
    import urllib.request

    f = write_campaign(tmp_path / "c.yaml", set={"duration_s": 2.0}, vary={"seed": [1, 2]})
    notes, seen = [], {}

    def log(msg):
        notes.append(msg)
        if "Dask dashboard at " in msg:
            url = msg.split("Dask dashboard at ", 1)[1].strip()
            with urllib.request.urlopen(url, timeout=20) as resp:
                seen["http"] = (url, resp.status, len(resp.read()))

    res = run_campaign(load_campaign(f), tmp_path / "out", workers=2, progress=False, report=False, log=log,
                       dashboard=True)
    assert res.status == "complete"
    url, code, size = seen["http"]
    assert url.startswith("http://127.0.0.1:") and code == 200 and size > 1000
    info = json.loads((tmp_path / "out" / "campaign.json").read_text())
    assert info["dashboard"] == url
    # off by default: no dashboard server, nothing printed
    notes.clear()
    again = run_campaign(load_campaign(f), tmp_path / "out2", workers=2, progress=False, report=False, log=log)
    assert again.status == "complete" and not any("dashboard" in n for n in notes)
    assert json.loads((tmp_path / "out2" / "campaign.json").read_text())["dashboard"] is None


def _worker_settings():
    import cv2
    import dask
    return {k: dask.config.get(k) for k in LOCAL_CLUSTER_CONFIG}, cv2.getNumThreads()


def test_local_cluster_workers_run_with_the_quiet_settings():
    """The LocalCluster's worker processes get LOCAL_CLUSTER_CONFIG (spawned processes: through the nanny)
    and one OpenCV thread, and this process's own settings are left as they were."""
    import dask
    import distributed  # noqa: F401  (its defaults into dask.config)

    import cv2

    before = {k: dask.config.get(k) for k in LOCAL_CLUSTER_CONFIG}
    threads_before = cv2.getNumThreads()
    ex = _Dask(1, None)
    try:
        got = ex.client.run(_worker_settings)
    finally:
        ex.close()
    assert len(got) == 1 and all(v == (LOCAL_CLUSTER_CONFIG, 1) for v in got.values())
    assert {k: dask.config.get(k) for k in LOCAL_CLUSTER_CONFIG} == before
    assert cv2.getNumThreads() == threads_before


def test_resume_after_interrupt_runs_only_the_rest(tmp_path):
    f = write_campaign(tmp_path / "c.yaml", set={"duration_s": 30.0},
                       vary={"current.speed_m_s": [0.0, 0.1, 0.2, 0.3, 0.4]})
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "hil", "campaign", str(f), "--out", str(out), "--workers", "1",
                          "--quiet", "--no-report"], env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         preexec_fn=_default_sigint)
    t0 = time.monotonic()
    while len(list(out.glob("cases/*/summary.json"))) < 2:
        assert p.poll() is None, p.communicate()
        assert time.monotonic() - t0 < 90
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    info = json.loads((out / "campaign.json").read_text())
    assert info["status"] == "incomplete" and "interrupted" in info
    first = {s.parent.name: s.stat().st_mtime_ns for s in out.glob("cases/*/summary.json")}
    assert 2 <= len(first) < 5
    rows = _rows(out / "cases.csv")
    assert sum(r["status"] == "ok" for r in rows) == len(first)
    assert sum(r["status"] == "incomplete" for r in rows) == 5 - len(first)
    res = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False)
    assert res.ran == 5 - len(first) and res.status == "complete" and res.counts["ok"] == 5
    assert {cid: (out / "cases" / cid / "summary.json").stat().st_mtime_ns for cid in first} == first
    # --fresh runs everything again
    again = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False, fresh=True)
    assert again.ran == 5 and _strip(again.rows) == _strip(res.rows)
