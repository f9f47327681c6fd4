"""The fmu command: build every FMU, validate them; bad arguments exit 2."""
from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import pytest

from cosim_fixtures import fmu_dir  # noqa: F401 - session fixture
from hil.fmi.cosim.master import Master, MemoryObserver
from hil.fmi.cosim.system import system_from_mapping

pytestmark = pytest.mark.integration
ROOT = Path(__file__).resolve().parents[2]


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


def _surge_description(folder, fmu_dir, observe='["vessel.nu[1]", "vessel.eta[1]"]'):
    import shutil
    shutil.copy2(fmu_dir / "Vessel.fmu", folder / "Vessel.fmu")
    p = folder / "surge.yaml"
    p.write_text("name: surge\nstep_size: 0.05\nstop_time: 5.0\ncomponents:\n"
                 "  - name: vessel\n    fmu: Vessel.fmu\n"
                 '    start: {"thrust[1]": 100.0, "thrust[2]": 100.0, "thrust[3]": 100.0, "thrust[4]": 100.0}\n'
                 f"observe: {observe}\n")
    return p


@pytest.mark.parametrize("engine", ["fmpy", "libcosim"])
def test_cosim_runs_a_system_description(fmu_dir, tmp_path, engine):
    from hil.fmi.cosim.osp import libcosim_available
    if engine == "libcosim" and not libcosim_available():
        pytest.skip("libcosimpy does not load here")
    desc = _surge_description(tmp_path, fmu_dir)
    proc = _cli("cosim", str(desc), "--out", str(tmp_path / "out"), "--engine", engine)
    assert proc.returncode == 0, proc.stderr
    lines = (tmp_path / "out" / "observer.csv").read_text().splitlines()
    assert lines[0] == "time,vessel.nu[1],vessel.eta[1]"
    t, u, n = map(float, lines[-1].split(","))
    assert t == pytest.approx(5.0) and 0.0 < u < 1.64 and n > 0.0
    assert json.loads((tmp_path / "out" / "status.json").read_text())["complete"] is True


def test_cosim_system_description_with_unknown_variable_exits_2(fmu_dir, tmp_path):
    desc = _surge_description(tmp_path, fmu_dir, observe='["vessel.nu[7]"]')
    proc = _cli("cosim", str(desc), "--out", str(tmp_path / "out"))
    assert proc.returncode == 2
    assert "vessel" in proc.stderr and "nu[7]" in proc.stderr and "no variable named" in proc.stderr
