"""Campaigns under faults: workers killed mid-run (LocalCluster and a real `dask scheduler`), a file hidden from
the workers, hanging cases, edited scene files on resume, Ctrl-C on a 2-worker cluster."""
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

from campaign_fixtures import ROOT, write_plain_campaign
from hil.studies.campaign import load_campaign, run_campaign

pytestmark = pytest.mark.integration


def _env(**extra):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(ROOT), str(ROOT / "tests"), env.get("PYTHONPATH", "")])
    env.update(extra)
    return env


def _rows(path: Path) -> list:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _default_sigint():
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_local_cluster_worker_killed_mid_run_recomputes_nothing_collected(tmp_path, monkeypatch):
    """A worker dies in case 6 of 10 after several of its results were collected: those are not computed
    again (their futures were released), the lost case is rerun once, and campaign.json counts it."""
    marker = tmp_path / "crash-once"
    marker.write_text("")
    monkeypatch.setenv("LOOKOUT_TEST_CRASH_MARKER", str(marker))
    monkeypatch.setenv("PYTHONPATH", _env()["PYTHONPATH"])
    f = write_plain_campaign(tmp_path / "c.yaml", n=10, sleep_s=0.3, crash_seed=6)
    res = run_campaign(load_campaign(f), tmp_path / "out", workers=2, progress=False, report=False)
    assert not marker.exists(), "the case killed its worker"
    assert res.status == "complete" and res.counts["ok"] == 10
    info = json.loads((tmp_path / "out" / "campaign.json").read_text())
    assert info["recomputed"] == 0
    assert info["executions"] == 11 and info["reruns"] == 1, info
    assert info["running"] is False and info["partial"] is False


def test_dask_scheduler_worker_killed_mid_run_is_counted_and_unimportable_runner_refused(tmp_path):
    port = _free_port()
    addr = f"tcp://127.0.0.1:{port}"
    marker = tmp_path / "crash-once"
    marker.write_text("")
    env = _env(LOOKOUT_TEST_CRASH_MARKER=str(marker))
    procs = [subprocess.Popen([sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port",
                               str(port), "--no-dashboard"], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        for i in range(2):        # one process each (no nanny): the killed one is gone, the other finishes
            procs.append(subprocess.Popen([sys.executable, "-m", "dask", "worker", addr, "--nthreads", "1",
                                           "--no-nanny", "--no-dashboard", "--name", f"w{i}"], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=tmp_path))
        f = write_plain_campaign(tmp_path / "c.yaml", n=8, sleep_s=0.3, crash_seed=5)
        out = tmp_path / "out"
        run = subprocess.run([sys.executable, "-m", "hil", "campaign", str(f), "--out", str(out), "--scheduler",
                              addr, "--quiet", "--no-report"], env=env, capture_output=True, text=True, timeout=120)
        assert run.returncode == 0, run.stderr
        assert not marker.exists()
        info = json.loads((out / "campaign.json").read_text())
        assert info["counts"]["ok"] == 8 and info["recomputed"] == 0 and info["executions"] == 9
        assert "9 executions, 1 reruns after lost workers, 0 recomputed" in run.stderr.splitlines()[-1]
        # a runner the workers cannot import: refused before the first case, naming the worker and runner
        (tmp_path / "here_only").mkdir()
        (tmp_path / "here_only" / "local_runner.py").write_text(
            "def run_case(scenario, case_dir, keep_logs):\n    return {'value': 1.0}\n")
        g = write_plain_campaign(tmp_path / "g.yaml", n=2, runner="local_runner:run_case")
        env2 = dict(env, PYTHONPATH=os.pathsep.join([str(tmp_path / "here_only"), env["PYTHONPATH"]]))
        bad = subprocess.run([sys.executable, "-m", "hil", "campaign", str(g), "--out", str(tmp_path / "out2"),
                              "--scheduler", addr, "--quiet"], env=env2, capture_output=True, text=True, timeout=60)
        assert bad.returncode == 2, bad.stderr
        assert "cannot import the runner local_runner:run_case" in bad.stderr and len(bad.stderr.splitlines()) == 1
        assert not (tmp_path / "out2").exists()
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()


def test_file_hidden_from_the_workers_is_an_environment_failure_and_retry_finishes(tmp_path, monkeypatch, capsys):
    """The scene file disappears after the pre-flight: every case is an environment failure (not a case
    failure), the campaign is incomplete and the command exits 1; once the file is back, a rerun finishes."""
    monkeypatch.setenv("PYTHONPATH", _env()["PYTHONPATH"])
    scene = tmp_path / "scene.yaml"
    scene.write_text("objects: []\n")
    f = write_plain_campaign(tmp_path / "c.yaml", n=3, sleep_s=0.05, scene=str(scene))
    out = tmp_path / "out"
    hidden = tmp_path / "scene.hidden"
    res = run_campaign(load_campaign(f), out, workers=2, progress=False, report=False,
                       on_start=lambda _: scene.rename(hidden))
    assert res.counts["environment"] == 3 and res.status == "incomplete"
    assert all("cannot be read" in e and str(scene) in e for e in res.column("error"))
    assert {r["status"] for r in _rows(out / "cases.csv")} == {"environment"}
    # the command line: exit 1 and says so (pre-flight refuses while the file is missing everywhere)
    from hil.cli import main
    assert main(["campaign", str(f), "--out", str(out), "--workers", "1", "--quiet"]) == 2
    assert "cannot read" in capsys.readouterr().err
    hidden.rename(scene)
    again = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False, retry_failed=True)
    assert again.ran == 3 and again.status == "complete" and again.counts["ok"] == 3
    assert again.column("scene_bytes") == [len(scene.read_bytes())] * 3


def test_env_failures_exit_1_on_the_command_line(tmp_path, capsys, monkeypatch):
    import hil.studies.campaign.executors as ex

    scene = tmp_path / "scene.yaml"
    scene.write_text("x: 1\n")
    f = write_plain_campaign(tmp_path / "c.yaml", n=2, sleep_s=0.0, scene=str(scene))
    real = ex.unreadable
    calls = {"n": 0}

    def unreadable_after_preflight(paths):   # the pre-flight sees the file, the cases do not
        calls["n"] += 1
        return real(paths) if calls["n"] == 1 else list(paths)

    monkeypatch.setattr(ex, "unreadable", unreadable_after_preflight)
    from hil.cli import main
    assert main(["campaign", str(f), "--out", str(tmp_path / "out"), "--workers", "1", "--quiet"]) == 1
    err = capsys.readouterr().err
    assert "2 environment" in err and "environment failure" in err


def test_all_failed_exits_1_and_retry_failed_reruns(tmp_path, capsys):
    from hil.cli import main

    f = write_plain_campaign(tmp_path / "c.yaml", n=3, sleep_s=0.0, hang=[1, 2, 3])
    out = tmp_path / "out"
    t0 = time.monotonic()
    assert main(["campaign", str(f), "--out", str(out), "--workers", "1", "--quiet", "--case-timeout", "0.3"]) == 1
    assert time.monotonic() - t0 < 15
    err = capsys.readouterr().err
    assert "3 timeout" in err and "100% of the cases failed or timed out" in err
    rows = _rows(out / "cases.csv")
    assert [r["status"] for r in rows] == ["timeout"] * 3
    assert all("over the case time limit of 0.3 s" in r["error"] for r in rows)
    # resume keeps them (deterministic); --retry-failed runs them again
    assert main(["campaign", str(f), "--out", str(out), "--workers", "1", "--quiet", "--case-timeout", "0.3"]) == 1
    assert "3 from before" in capsys.readouterr().err
    assert main(["campaign", str(f), "--out", str(out), "--workers", "1", "--quiet", "--case-timeout", "0.3",
                 "--retry-failed"]) == 1
    assert "3 failed or timed-out cases run again" in capsys.readouterr().err


def test_hanging_cases_time_out_on_a_local_cluster_and_a_blocked_worker_is_restarted(tmp_path, monkeypatch):
    """One case hangs in Python, one blocks in a socket read: both are ``timeout`` after the limit, the
    blocked worker is restarted (its thread cannot be stopped), and the other cases finish ok."""
    monkeypatch.setenv("PYTHONPATH", _env()["PYTHONPATH"])
    f = write_plain_campaign(tmp_path / "c.yaml", n=5, sleep_s=0.1, hang=[2], block=[4])
    t0 = time.monotonic()
    res = run_campaign(load_campaign(f), tmp_path / "out", workers=2, progress=False, report=False,
                       case_timeout=1.0)
    assert time.monotonic() - t0 < 40
    st = dict(zip(res.column("seed"), res.column("status")))
    assert st == {1: "ok", 2: "timeout", 3: "ok", 4: "timeout", 5: "ok"}
    err = dict(zip(res.column("seed"), res.column("error")))
    assert "blocked outside Python" in err[4] and "blocked" not in err[2]
    assert res.status == "complete" and res.info["case_timeout_s"] == 1.0


def test_edited_scene_file_is_detected_on_resume(tmp_path):
    scene = tmp_path / "scene.yaml"
    scene.write_text("objects: []\n")
    f = write_plain_campaign(tmp_path / "c.yaml", n=3, sleep_s=0.0, scene=str(scene))
    out = tmp_path / "out"
    first = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False)
    assert first.ran == 3
    same = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False)
    assert same.ran == 0
    scene.write_text("objects: [{kind: buoy, x: 10, y: 0}]\n")
    notes = []
    again = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False, log=notes.append)
    assert again.ran == 3 and again.column("scene_bytes") == [len(scene.read_bytes())] * 3
    assert any("3 finished cases stale, run again: scene.yaml changed (3 cases)" in n for n in notes), notes
    rec = json.loads((out / "cases" / again.rows[0]["case_id"] / "summary.json").read_text())
    assert rec["provenance"]["inputs"] == {str(scene): __import__("hashlib").sha1(scene.read_bytes()).hexdigest()}
    assert len(rec["provenance"]["code"]) == 12


def test_changed_code_makes_finished_cases_stale_and_says_so(tmp_path, monkeypatch):
    """A finished case recorded with another code fingerprint runs again, and the command says why."""
    import hil.studies.campaign.execute as ex

    f = write_plain_campaign(tmp_path / "c.yaml", n=2, sleep_s=0.0)
    out = tmp_path / "out"
    first = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False)
    code = first.info["code"]
    assert first.ran == 2 and len(code) == 12
    monkeypatch.setattr(ex, "code_fingerprint", lambda extra=None: "0123456789ab")
    notes = []
    again = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False, log=notes.append)
    assert again.ran == 2 and again.info["code"] == "0123456789ab"
    assert any(f"2 finished cases stale, run again: code changed ({code} -> 0123456789ab) (2 cases)" in n
               for n in notes), notes
    monkeypatch.undo()
    # a record from before provenance existed is stale too, with its own reason
    rec_path = out / "cases" / again.rows[0]["case_id"] / "summary.json"
    rec = json.loads(rec_path.read_text())
    del rec["provenance"]
    rec_path.write_text(json.dumps(rec))
    notes.clear()
    third = run_campaign(load_campaign(f), out, workers=1, progress=False, report=False, log=notes.append)
    assert third.ran == 2
    assert any("recorded without provenance (an older campaign) (1 case)" in n for n in notes), notes


def test_ctrl_c_on_two_workers_is_one_line_and_leaves_consistent_files(tmp_path):
    """Ctrl-C (twice) while a 2-worker LocalCluster runs: one line on stderr, no Dask traceback, exit 130,
    campaign.json says running: false and partial, cases.csv lists every case."""
    f = write_plain_campaign(tmp_path / "c.yaml", n=16, sleep_s=0.5)
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "hil", "campaign", str(f), "--out", str(out), "--workers", "2",
                          "--quiet", "--no-report"], env=_env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, preexec_fn=_default_sigint, start_new_session=True)
    t0 = time.monotonic()

    def progress():   # campaign.json and cases.csv are rewritten while the cases finish
        try:
            info = json.loads((out / "campaign.json").read_text())
        except (OSError, ValueError):
            return 0
        return info["counts"].get("ok", 0) if info.get("running") else 0

    while progress() < 2:
        assert p.poll() is None, p.communicate()
        assert time.monotonic() - t0 < 60
        time.sleep(0.05)
    assert sum(r["status"] == "ok" for r in _rows(out / "cases.csv")) >= 2
    os.killpg(p.pid, signal.SIGINT)          # as a terminal does: to every process of the group, workers too
    time.sleep(0.1)
    os.killpg(p.pid, signal.SIGINT)
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert "Traceback" not in err and len(lines) <= 2, err
    assert lines[-1].startswith("semantic-lookout campaign: interrupted")
    info = json.loads((out / "campaign.json").read_text())
    assert info["running"] is False and info["partial"] is True and info["status"] == "incomplete"
    rows = _rows(out / "cases.csv")
    assert len(rows) == 16 and {r["status"] for r in rows} <= {"ok", "incomplete"}
    assert sum(r["status"] == "ok" for r in rows) == len(list(out.glob("cases/*/summary.json"))) < 16


def test_no_port_8787_message_without_dashboard():
    """Without --dashboard the scheduler's HTTP server takes a free port: no "Port 8787 is already in use"."""
    import warnings

    from hil.studies.campaign.executors import DaskExecutor

    holder = socket.socket()
    try:
        holder.bind(("", 8787))        # taken here (or already by another cluster on this machine)
        holder.listen(1)
    except OSError:
        pass
    try:
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            ex = DaskExecutor(1, None)
            ex.close()
        assert not [w for w in seen if "8787" in str(w.message)], [str(w.message) for w in seen]
    finally:
        holder.close()


def test_recomputation_counts_from_the_event_log():
    """The counts come from the case starts Dask logged: a second start is a rerun, a start after the
    case's result was collected is a recomputation (what held futures made Dask do after a lost worker)."""
    from hil.studies.campaign.executors import DaskExecutor

    class Client:
        status = "running"

        def get_events(self, topic):
            assert topic == "campaign-t0"
            return [(1.0, {"case_id": "a", "t": 1.0}), (2.0, {"case_id": "b", "t": 2.0}),
                    (3.0, {"case_id": "b", "t": 3.0}),            # b's worker lost before b finished
                    (9.0, {"case_id": "a", "t": 9.0}),            # a again, after it was collected at 5
                    (9.5, "not a case start")]

    ex = object.__new__(DaskExecutor)
    ex.client, ex.tag, ex.collected_at = Client(), "t0", {"a": 5.0, "b": 8.0}
    assert ex.stats() == {"executions": 4, "reruns": 2, "recomputed": 1}
    ex.client.status = "closed"
    assert ex.stats() == {"executions": None, "reruns": None, "recomputed": None}
