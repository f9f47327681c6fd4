"""Bounded inputs (hardening round 3), through the real command line (``python -m hil`` in a subprocess).

One row per bad-input class: huge worker counts, case counts, ranges and grids; scheduler addresses that are
empty, not addresses or not Dask; override-timing case files out of the command line's ranges; scenario wind
out of its bounds; anomaly caches and captions that are not; garbage evaluation caches and scene files; a
campaign validator that raises; capability options named as the user typed them; examples --copy clashes.
Each must exit 2 (or the status given) at once with one stderr line naming what was wrong, leave no output,
and not take long (the limits are checked before any work).
"""
from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pytest
import yaml

from evaluation_fixtures import write_scene

REPO = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class Case:
    name: str
    argv: tuple
    rc: int = 2
    err: tuple = ()
    out: str | None = "out"
    env: dict = field(default_factory=dict)
    max_s: float = 30.0


def _campaign(d: Path, name: str, **over) -> str:
    data = {"name": "bounded", "base": str(REPO / "scenarios" / "dp_hold.yaml"), "runner": "simulate",
            "vary": {"seed": [1, 2]}}
    data.update(over)
    (d / name).write_text(yaml.safe_dump(data, sort_keys=False))
    return name


class _BannerServer:
    """A live TCP port that is not Dask: it greets like an SSH server and then keeps the connection open."""

    def __init__(self):
        self.sock = socket.socket()
        self.sock.bind(("127.0.0.1", 0))
        self.sock.listen(8)
        self.port = self.sock.getsockname()[1]
        self.conns = []
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self):
        while True:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            c.sendall(b"SSH-2.0-OpenSSH_9.2\r\n")
            self.conns.append(c)


def _closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def build_inputs(d: Path) -> Path:
    """Write every bad input of the table into ``d``."""
    _campaign(d, "n_million.yaml", sampling="random", n=1000000, vary={"current.speed_m_s": {"uniform": [0, 0.3]}})
    _campaign(d, "n_1e9.yaml", sampling="random", n=1.0e9, vary={"current.speed_m_s": {"uniform": [0, 0.3]}})
    _campaign(d, "range_1e8.yaml", vary={"current.from_deg": {"range": [0, 100000000, 1]}})
    _campaign(d, "grid_1000_cubed.yaml", vary={"current.from_deg": {"range": [0, 1000, 1]},
                                               "current.speed_m_s": {"range": [0, 1000, 1]},
                                               "seed": {"range": [0, 1000, 1]}})
    _campaign(d, "ok.yaml")
    (d / "raising_validator.py").write_text(
        "def run_case(scenario, case_dir, keep_logs):\n    return {'x': 1.0}\n\n"
        "def check_run_case(scenario, source):\n    raise RuntimeError('validator bug: ' + str(1 / 1))\n")
    _campaign(d, "raising.yaml", runner="raising_validator:run_case")
    (d / "rate.yaml").write_text("rate_hz: 1000000\n")
    (d / "delay.yaml").write_text("operator: {reaction_delay_s: 1000000}\n")
    (d / "timing_empty.yaml").write_text("")
    wind = yaml.safe_load((REPO / "scenarios" / "dp_hold_wind.yaml").read_text())
    ramp = json.loads(json.dumps(wind))
    ramp["wind"]["ramp_s"] = 1.0e9
    (d / "wind_ramp.yaml").write_text(yaml.safe_dump(ramp))
    far = json.loads(json.dumps(wind))
    far["wind"]["from_deg"] = 1.0e300
    (d / "wind_from.yaml").write_text(yaml.safe_dump(far))
    (d / "huge_line.txt").write_text("a calm harbour " * 100000 + "\n")
    (d / "empty.npz").write_bytes(b"")
    np.savez(d / "hollow.npz")
    (d / "garbage.npz").write_bytes(np.random.default_rng(3).integers(0, 256, 2048, dtype=np.uint8).tobytes())
    (d / "garbage.jsonl").write_bytes(np.random.default_rng(4).integers(0, 256, 2048, dtype=np.uint8).tobytes())
    (d / "text.jsonl").write_text("this is my shopping list\nmilk\n")
    write_scene(d / "dataset", "s1")
    (d / "scenes_garbage").mkdir()
    (d / "scenes_garbage" / "fire.yaml").write_bytes(b"\xff\xfe" + bytes(range(256)) * 4)
    (d / "clash").mkdir()
    (d / "clash" / "scenes").write_text("a file where the examples need a folder\n")
    return d


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    return build_inputs(tmp_path_factory.mktemp("bounded_inputs"))


SERVER = _BannerServer()
CLOSED = _closed_port()

CASES = [
    # --- campaign: bounded sizes, refused at once --------------------------------------------
    Case("campaign-workers-1000", ("campaign", "{ok.yaml}", "--out", "out", "--workers", "1000"),
         err=("--workers 1000", "at most")),      # before any process starts: the wall is the imports
    Case("campaign-n-million", ("campaign", "{n_million.yaml}", "--out", "out"), err=("key 'n'", "at most 10000")),
    Case("campaign-n-1e9", ("campaign", "{n_1e9.yaml}", "--out", "out"), err=("key 'n'",)),
    Case("campaign-range-1e8", ("campaign", "{range_1e8.yaml}", "--out", "out"),
         err=("vary.current.from_deg", "at most 10000")),
    Case("campaign-grid-1000-cubed", ("campaign", "{grid_1000_cubed.yaml}", "--out", "out"),
         err=("the grid has 1000000000 cases", "at most 10000")),
    Case("campaign-case-timeout-negative", ("campaign", "{ok.yaml}", "--out", "out", "--case-timeout", "-1"),
         err=("--case-timeout",)),
    Case("campaign-max-failed-share-2", ("campaign", "{ok.yaml}", "--out", "out", "--max-failed-share", "2"),
         err=("--max-failed-share",)),
    # --- scheduler addresses --------------------------------------------------------------------
    Case("campaign-scheduler-empty", ("campaign", "{ok.yaml}", "--out", "out", "--scheduler", ""),
         err=("--scheduler", "empty")),
    Case("campaign-scheduler-not-an-address", ("campaign", "{ok.yaml}", "--out", "out", "--scheduler",
                                               "not an address"), err=("not an address", "tcp://HOST:PORT")),
    Case("campaign-scheduler-not-dask", ("campaign", "{ok.yaml}", "--out", "out", "--scheduler",
                                         f"tcp://127.0.0.1:{SERVER.port}"), err=("not as a Dask scheduler",)),
    Case("campaign-scheduler-closed", ("campaign", "{ok.yaml}", "--out", "out", "--scheduler",
                                       f"tcp://127.0.0.1:{CLOSED}"), err=("cannot connect",)),
    Case("campaign-validator-raises", ("campaign", "{raising.yaml}", "--out", "out"),
         err=("validator of runner", "RuntimeError", "validator bug"), env={"PYTHONPATH": "{REPO}:{INPUTS}"}),
    # --- override-timing case files: the command line's ranges ---------------------------------
    Case("override-timing-scenario-rate-1e6", ("override-timing", "--scenario", "{rate.yaml}", "--out", "out"),
         err=("rate_hz", "[1, 200] Hz")),
    Case("override-timing-scenario-delay-1e6", ("override-timing", "--scenario", "{delay.yaml}", "--out", "out"),
         err=("operator.reaction_delay_s", "[0, 5] s")),
    Case("override-timing-scenario-empty", ("override-timing", "--scenario", "{timing_empty.yaml}", "--out", "out"),
         err=("empty",)),
    # --- scenario wind ----------------------------------------------------------------------------
    Case("simulate-wind-ramp-1e9", ("simulate", "{wind_ramp.yaml}", "--out", "out", "--quiet"),
         err=("wind.ramp_s", "duration_s")),
    Case("simulate-wind-from-1e300", ("simulate", "{wind_from.yaml}", "--out", "out", "--quiet"),
         err=("wind.from_deg", "360")),
    # --- anomaly ------------------------------------------------------------------------------------
    Case("anomaly-calibrate-huge-line", ("anomaly", "calibrate", "{huge_line.txt}", "--out", "c.npz",
                                         "--embedder", "hashing"), out="c.npz", err=("line 1", "one caption a line")),
    Case("anomaly-score-empty-npz", ("anomaly", "score", "{empty.npz}", "--caption", "a boat"), out=None,
         err=("not a nominal cache", "empty file")),
    Case("anomaly-score-hollow-npz", ("anomaly", "score", "{hollow.npz}", "--caption", "a boat"), out=None,
         err=("not a nominal cache",)),
    Case("anomaly-score-garbage-npz", ("anomaly", "score", "{garbage.npz}", "--caption", "a boat"), out=None,
         err=("not a nominal cache",)),
    # --- evaluate / make-dataset ------------------------------------------------------------------
    Case("evaluate-garbage-cache", ("evaluate", "{dataset}", "--methods", "keep-station", "--cache",
                                    "{garbage.jsonl}", "--out", "out", "--no-plots"),
         err=("garbage.jsonl", "not a response cache")),
    Case("evaluate-text-cache", ("evaluate", "{dataset}", "--methods", "keep-station", "--cache",
                                 "{text.jsonl}", "--out", "out", "--no-plots"),
         err=("text.jsonl", "not a response cache")),
    Case("make-dataset-garbage-scenes", ("make-dataset", "--scenes", "{scenes_garbage}", "--out", "out",
                                         "--per-category", "1"), err=("fire.yaml", "not UTF-8")),
    # --- capability -----------------------------------------------------------------------------
    Case("capability-duration-tiny", ("capability", "--level", "3", "--duration-s", "0.001", "--out", "out"),
         err=("--duration-s",)),
    Case("capability-scheduler-closed", ("capability", "--level", "3", "--directions", "4", "--scheduler",
                                         f"tcp://127.0.0.1:{CLOSED}", "--out", "out"), err=("cannot connect",),
         max_s=60),
    Case("capability-scheduler-not-an-address", ("capability", "--level", "3", "--scheduler", "nowhere",
                                                 "--out", "out"), err=("not an address",)),
    # --- examples --copy --------------------------------------------------------------------------
    Case("examples-copy-empty", ("examples", "--copy", ""), out=None, err=("--copy", "empty")),
    Case("examples-copy-file-folder-clash", ("examples", "--copy", "{clash}"), out=None,
         err=("is a file", "nothing was written")),
    Case("examples-copy-file-folder-clash-force", ("examples", "--copy", "{clash}", "--force"), out=None,
         err=("is a file", "nothing was written")),
]


def _expand(arg: str, inputs: Path) -> str:
    out = arg.replace("{REPO}", str(REPO)).replace("{INPUTS}", str(inputs))
    for p in inputs.iterdir():
        out = out.replace("{" + p.name + "}", str(p))
    assert "{" not in out, f"unknown placeholder in {arg}"
    return out


def _run(case: Case, inputs: Path, root: Path):
    case_dir = root / case.name
    case_dir.mkdir()
    argv = [_expand(a, inputs) for a in case.argv]
    env = dict(os.environ, PYTHONPATH=str(REPO), MPLBACKEND="Agg")
    env.update({k: _expand(v, inputs) for k, v in case.env.items()})
    t0 = time.monotonic()
    proc = subprocess.run([sys.executable, "-m", "hil", *argv], cwd=case_dir, env=env, capture_output=True,
                          text=True, timeout=120)
    return case_dir, proc, time.monotonic() - t0


@pytest.fixture(scope="module")
def results(inputs, tmp_path_factory):
    root = tmp_path_factory.mktemp("bounded_runs")
    with ThreadPoolExecutor(max_workers=3) as pool:
        done = list(pool.map(lambda c: (c, *_run(c, inputs, root)), CASES))
    return {c.name: (c, case_dir, proc, wall) for c, case_dir, proc, wall in done}


def problems(case: Case, case_dir: Path, proc, wall: float, inputs: Path) -> list:
    """What is wrong with one run of the table (empty: exit status, one line naming the input, nothing written,
    in time): ``traceback``, ``unexpected error``, ``lines``, ``exit``, ``message``, ``slow``, ``written``."""
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    out = []
    if "Traceback" in proc.stderr:
        out.append("traceback")
    if "unexpected error" in proc.stderr:
        out.append("unexpected error")
    if len(lines) != 1:
        out.append(f"lines: {len(lines)}")
    if proc.returncode != case.rc:
        out.append(f"exit: {proc.returncode}")
    if lines and not all(s in lines[0] for s in case.err):
        out.append("message")
    if wall >= case.max_s:
        out.append(f"slow: {wall:.1f} s")
    clash = inputs / "clash"
    touched = "{clash}" in case.argv and (sorted(p.name for p in clash.iterdir()) != ["scenes"]
                                          or list(clash.rglob("*.part")))
    if (case.out is not None and (case_dir / case.out).exists()) or list(case_dir.iterdir()) or touched:
        out.append("written")
    return out


@pytest.mark.parametrize("name", [c.name for c in CASES])
def test_bounded_input(results, inputs, name):
    case, case_dir, proc, wall = results[name]
    assert problems(case, case_dir, proc, wall, inputs) == [], proc.stderr


def test_anomaly_calibrate_drops_duplicates_with_a_warning(tmp_path):
    f = tmp_path / "dups.txt"
    f.write_text("a ferry at the quay\n" * 5 + "a kayak near the pier\n" + "a ferry at the quay\n"
                 + "a sailboat in the fairway\n")
    env = dict(os.environ, PYTHONPATH=str(REPO))
    run = subprocess.run([sys.executable, "-m", "hil", "anomaly", "calibrate", str(f), "--out",
                          str(tmp_path / "c.npz"), "--embedder", "hashing"], env=env, capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 0, run.stderr
    assert "5 duplicate caption line(s) dropped" in run.stderr and "calibrating on 3 captions" in run.stderr
    out = json.loads(run.stdout)
    assert out["captions"] == 3 and out["threshold"] > 0.0
    only = tmp_path / "same.txt"
    only.write_text("a ferry at the quay\n" * 4)
    run = subprocess.run([sys.executable, "-m", "hil", "anomaly", "calibrate", str(only), "--out",
                          str(tmp_path / "d.npz"), "--embedder", "hashing"], env=env, capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 2 and "at least 2 different captions" in run.stderr
    assert not (tmp_path / "d.npz").exists()


def test_override_timing_scenario_takes_a_shipped_name(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(REPO), MPLBACKEND="Agg")
    run = subprocess.run([sys.executable, "-m", "hil", "override-timing", "--scenario", "override_timing", "--out",
                          str(tmp_path / "o")], env=env, capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert run.returncode in (0, 1), run.stderr
    assert json.loads((tmp_path / "o" / "summary.json").read_text())["all_pass"] in (True, False)


def test_silent_port_times_out_naming_the_address(monkeypatch):
    """A port that accepts and says nothing (an HTTP server waits for the request): the scheduler check gives
    up after the connect timeout with one clear error, instead of Dask's handshake waiting for ever."""
    import hil.studies.campaign.executors as ex

    srv = socket.socket()
    srv.bind(("127.0.0.1", 0))
    srv.listen(1)
    port = srv.getsockname()[1]
    monkeypatch.setattr(ex, "CONNECT_TIMEOUT_S", 0.5)
    t0 = time.monotonic()
    with pytest.raises(ex.CampaignError, match="sent no Dask handshake within 0.5 s"):
        ex.DaskExecutor(None, f"tcp://127.0.0.1:{port}")
    assert time.monotonic() - t0 < 5
    srv.close()


def test_examples_copy_with_force_leaves_no_part_file_on_a_folder_clash(tmp_path):
    from hil.examples import copy_examples, examples_root, list_examples

    first = list_examples()[0].path.relative_to(examples_root())
    (tmp_path / first).mkdir(parents=True)          # a folder where a file goes
    with pytest.raises(FileExistsError, match="is a folder"):
        copy_examples(tmp_path, force=True)
    assert not list(tmp_path.rglob("*.part")) and [p for p in tmp_path.rglob("*") if p.is_file()] == []


def test_examples_copy_cut_short_leaves_nothing(tmp_path, monkeypatch):
    """A write that fails half-way (a full disk): the copied .part files and the new folders are removed."""
    import shutil as sh

    from hil import examples

    real, calls = sh.copyfile, {"n": 0}

    def failing_copy(src, dst):
        calls["n"] += 1
        if calls["n"] == 10:
            raise OSError(28, "No space left on device", str(dst))
        return real(src, dst)

    monkeypatch.setattr(examples.shutil, "copyfile", failing_copy)
    with pytest.raises(OSError, match="No space left"):
        examples.copy_examples(tmp_path / "dest")
    assert not (tmp_path / "dest").exists()
