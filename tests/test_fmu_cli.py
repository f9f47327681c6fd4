"""The fmu command: build every FMU, validate them; bad arguments exit 2."""
from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cosim_fixtures import fmu_dir  # noqa: F401 - session fixture
from hil.cosim.master import Master, MemoryObserver
from hil.cosim.system import system_from_mapping

pytestmark = pytest.mark.integration
ROOT = Path(__file__).resolve().parents[1]


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "hil", *args], capture_output=True, text=True, cwd=ROOT)


def test_build_all_four_and_validate(tmp_path):
    out = tmp_path / "fmus"
    proc = _cli("fmu", "build", "--out", str(out), "--only", "native,control,supervisor",
                "--scenario", str(ROOT / "scenarios" / "dp_hold.yaml"))
    assert proc.returncode == 0, proc.stderr
    for name in ("Vessel.fmu", "MotionControl.fmu", "Supervisor.fmu"):
        assert (out / name).is_file()
    proc = _cli("fmu", "validate", *[str(p) for p in sorted(out.glob("*.fmu"))])
    assert proc.returncode == 0, proc.stdout + proc.stderr
    reports = [json.loads(line) for line in proc.stdout.splitlines()]
    assert len(reports) == 3 and all(r["problems"] == [] for r in reports)
    native = [r for r in reports if r["fmu"].endswith("Vessel.fmu")][0]
    assert native["undefined_python_symbols"] == []


def test_bad_arguments_exit_2(tmp_path):
    proc = _cli("fmu", "build", "--out", str(tmp_path), "--only", "vessel")
    assert proc.returncode == 2 and "--only" in proc.stderr
    proc = _cli("fmu", "build", "--out", str(tmp_path), "--n-sub", "0")
    assert proc.returncode == 2 and "--n-sub" in proc.stderr
    proc = _cli("fmu", "validate", str(tmp_path / "missing.fmu"))
    assert proc.returncode == 2 and "missing.fmu" in proc.stderr


def test_realtime_pacing_holds_the_run_back(fmu_dir):
    system = system_from_mapping({"name": "paced", "step_size": 0.05, "stop_time": 1.0,
                                  "components": [{"name": "vessel", "fmu": "Vessel.fmu"}]}, "test", fmu_dir)
    obs = MemoryObserver()
    t0 = time.perf_counter()
    res = Master(system, realtime_factor=4.0).run([obs])
    # 1 s simulated at 4x real time takes at least 0.25 s of wall time
    assert time.perf_counter() - t0 >= 0.24
    assert res.steps == 20 and obs.complete
