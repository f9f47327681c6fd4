"""dp_hold and los_transit as co-simulations vs the plain closed loop (simulate)."""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from cosim_fixtures import built_fmus
from hil.loop.closed_loop import ClosedLoop
from hil.fmi.fmu import build_fmus
from hil.fmi.cosim.blocks import CosimError
from hil.fmi.cosim.master import Master
from hil.fmi.cosim.osp import libcosim_available
from hil.fmi.cosim.scenario import build_scenario_fmus, run_scenario, scenario_system
from hil.fmi.cosim.system import Connection
from hil.loop.scenario import Scenario

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
POS_TOL_M = 0.05
HEADING_TOL_DEG = 0.5
_CACHE: dict = {}


def _scenario(name, tmp_path_factory, duration=None):
    key = (name, duration)
    if key not in _CACHE:
        src = ROOT / "scenarios" / f"{name}.yaml"
        if duration is not None:
            data = yaml.safe_load(src.read_text())
            data["duration_s"] = float(duration)
            d = tmp_path_factory.mktemp(f"{name}_{int(duration)}s")
            src = d / f"{name}.yaml"
            src.write_text(yaml.safe_dump(data))
        sc = Scenario.from_yaml(src)
        fmus = tmp_path_factory.mktemp(f"fmus_{name}_{duration}")
        # the plant FMU does not depend on the scenario: build it once per session
        shutil.copy2(built_fmus(tmp_path_factory, ("native",)) / "Vessel.fmu", fmus / "Vessel.fmu")
        build_fmus(fmus, ["control", "supervisor"], scenario_file=src)
        ref = ClosedLoop(sc).run(progress=False)
        _CACHE[key] = (sc, src, fmus, ref)
    return _CACHE[key]


def _differences(log, ref):
    dpos = np.hypot(log["north"] - ref["north"], log["east"] - ref["east"])
    dpsi = np.degrees(np.abs(np.angle(np.exp(1j * (log["psi"] - ref["psi"])))))
    return float(dpos.max()), float(dpsi.max())


@pytest.mark.parametrize("name", ["dp_hold", "los_transit"])
def test_fmpy_cosim_matches_plain_loop_at_every_step(name, tmp_path_factory):
    sc, src, fmus, ref = _scenario(name, tmp_path_factory)
    log, info = run_scenario(sc, scenario_system(sc, fmus, "native", "gauss-seidel", src), "fmpy")
    assert info["complete"], info["error"]
    assert len(log) == len(ref) == sc.n_steps
    np.testing.assert_allclose(log["t"], ref["t"], atol=1e-9)
    dpos, dpsi = _differences(log, ref)
    assert dpos <= POS_TOL_M and dpsi <= HEADING_TOL_DEG
    # the estimate comes through the FMU boundary too (the thrust split is not
    # unique in DP, so individual thrusts may differ while the motion agrees)
    assert np.max(np.hypot(log["north_hat"] - ref["north_hat"], log["east_hat"] - ref["east_hat"])) <= POS_TOL_M
    if name == "los_transit":
        assert log["waypoints_reached"][-1] == ref["waypoints_reached"][-1]


def test_plain_cores_through_the_master_reproduce_the_loop_exactly(tmp_path_factory):
    sc, src, fmus, ref = _scenario("dp_hold", tmp_path_factory, duration=20.0)
    system = scenario_system(sc, fmus, "native", "gauss-seidel", src).with_kind("core")
    log, info = run_scenario(sc, system, "fmpy")
    assert info["complete"]
    np.testing.assert_allclose(log.table, ref.table, rtol=0, atol=1e-12, equal_nan=True)


@pytest.mark.skipif(not libcosim_available(), reason="libcosimpy does not load here")
@pytest.mark.parametrize("name", ["dp_hold", "los_transit"])
def test_libcosim_agrees_with_fmpy_on_the_same_coupling(name, tmp_path_factory, tmp_path):
    """libcosim couples as Jacobi (one macro step of command delay); our master with
    algorithm=jacobi is the same system, and the plain cores with the same coupling are
    the plain loop with that delay accounted for."""
    sc, src, fmus, ref = _scenario(name, tmp_path_factory, duration=20.0)
    system = scenario_system(sc, fmus, "native", "jacobi", src)
    lc, info = run_scenario(sc, system, "libcosim", osp_dir=tmp_path / "osp")
    assert info["complete"], info["error"]
    fm, _ = run_scenario(sc, system, "fmpy")
    cores, _ = run_scenario(sc, system.with_kind("core"), "fmpy")
    for other in (fm, cores):
        dpos, dpsi = _differences(lc, other)
        assert dpos <= POS_TOL_M and dpsi <= HEADING_TOL_DEG
    assert (tmp_path / "osp" / "OspSystemStructure.xml").is_file()
    # the delay is real: the Jacobi run is not the zero-delay loop step for step
    assert np.max(np.abs(lc["f_cmd1"] - ref["f_cmd1"])) > 1e-6


def test_python_plant_fmu_in_the_loop(tmp_path_factory, tmp_path):
    sc, src, fmus, ref = _scenario("dp_hold", tmp_path_factory, duration=20.0)
    build_scenario_fmus(sc, src, tmp_path, "python")
    log, info = run_scenario(sc, scenario_system(sc, tmp_path, "python", "gauss-seidel", src), "fmpy")
    assert info["complete"]
    dpos, dpsi = _differences(log, ref)
    assert dpos <= 1e-6 and dpsi <= 1e-5


def test_controllers_in_a_ring_are_no_algebraic_loop(tmp_path_factory):
    """No output of our FMUs depends on an input within a step (dependencies=""), so two
    MotionControls feeding each other are ordered as listed, with no loop to solve."""
    sc, src, fmus, _ = _scenario("dp_hold", tmp_path_factory, duration=20.0)
    system = scenario_system(sc, fmus, "native", "gauss-seidel", src)
    import dataclasses
    ctl = system.component("control")
    comps = (ctl, dataclasses.replace(ctl, name="control2"))
    ring = (Connection(("control", "eta_hat[1]"), ("control2", "eta[1]")),
            Connection(("control2", "eta_hat[1]"), ("control", "eta[1]")))
    ring_system = dataclasses.replace(system, components=comps, connections=ring, observe=(),
                                      stop_time=0.5)
    master = Master(ring_system)
    assert master.order == ["control", "control2"]
    assert not any(b.feedthrough for b in master.blocks.values())
    master.run()


def test_cosim_command_writes_log_summary_and_system(tmp_path_factory, tmp_path):
    sc, src, _, ref = _scenario("dp_hold", tmp_path_factory, duration=20.0)
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "hil", "cosim", str(src), "--out", str(out)],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is True and summary["cosim"]["engine"] == "fmpy"
    assert summary["cosim"]["command_delay_steps"] == 0
    header = (out / "log.csv").read_text().splitlines()[0].split(",")
    assert header == list(ref.columns)
    data = np.genfromtxt(out / "log.csv", delimiter=",", names=True)
    assert len(data) == len(ref)
    assert np.max(np.hypot(data["north"] - ref["north"], data["east"] - ref["east"])) <= POS_TOL_M
    assert (out / "system.yaml").is_file() and (out / "fmus" / "Vessel.fmu").is_file()


def test_cosim_command_bad_scenario_exits_2(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nduration_s: -1\n")
    proc = subprocess.run([sys.executable, "-m", "hil", "cosim", str(bad), "--out", str(tmp_path / "o")],
                          capture_output=True, text=True, cwd=ROOT)
    assert proc.returncode == 2
    assert "bad.yaml" in proc.stderr and "duration_s" in proc.stderr


def test_supervisor_fmu_alert_latency_and_order_in_the_three_block_system(tmp_path):
    """demo_harbour cut at 60 s: the alert at 48 s holds station, the decision becomes
    active at t_alert + 8 s and reaches MotionControl as a new order."""
    import dataclasses

    from fmpy.validation import validate_fmu

    from hil.fmi.cosim.master import MemoryObserver
    from hil.fmi.cosim.scenario import load_cosim_scenario

    data = yaml.safe_load((ROOT / "scenarios" / "demo_harbour.yaml").read_text())
    data["duration_s"] = 60.0
    data["scene"] = str((ROOT / "scenarios" / data["scene"]).resolve())
    src = tmp_path / "demo60.yaml"
    src.write_text(yaml.safe_dump(data))
    sc = load_cosim_scenario(src)
    fmus = tmp_path / "fmus"
    build_scenario_fmus(sc, src, fmus, "native")
    assert validate_fmu(str(fmus / "Supervisor.fmu")) == []
    system = scenario_system(sc, fmus, "native", "gauss-seidel", src)
    watch = ("order", "order_id", "supervisor_order", "choice_id", "t_decision", "mode")
    system = dataclasses.replace(system, observe=tuple(("supervisor", v) for v in watch)
                                 + (("control", "U_d"), ("control", "motion_mode")))
    obs = MemoryObserver()
    master = Master(system)
    assert master.order == ["supervisor", "control", "vessel"]
    master.run([obs])
    col = {c.split(".", 1)[1]: obs.column(c) for c in obs.columns}
    t = obs.array[:, 0]
    before, hold, after = t < 48.0 - 1e-9, (t > 48.0 + 1e-9) & (t < 56.0 - 1e-9), t > 56.0 + 1e-9
    assert np.all(col["order_id"][before] == 0) and np.all(col["mode"][before] == 0)
    assert np.all(col["order"][hold] == 1) and np.all(col["supervisor_order"][hold] == 1)
    assert np.all(col["t_decision"][hold] == pytest.approx(56.0))
    assert np.all(col["choice_id"][hold] == -1) and np.all(col["choice_id"][after] >= 0)
    assert np.all(col["order_id"][after] == 2) and np.all(col["mode"][after] == 1)
    assert np.all(col["motion_mode"][1:][hold[:-1]] == 1)  # MotionControl holds station meanwhile


@pytest.mark.skipif(not libcosim_available(), reason="libcosimpy does not load here")
def test_cosim_command_libcosim_and_core_with_the_same_delay(tmp_path_factory, tmp_path):
    sc, src, _, ref = _scenario("dp_hold", tmp_path_factory, duration=20.0)
    runs = {}
    for tag, extra in (("libcosim", ["--engine", "libcosim"]),
                       ("core", ["--fmu-kind", "core", "--algorithm", "jacobi"])):
        out = tmp_path / tag
        proc = subprocess.run([sys.executable, "-m", "hil", "cosim", str(src), "--out", str(out), *extra],
                              capture_output=True, text=True, cwd=ROOT)
        assert proc.returncode == 0, proc.stderr
        summary = json.loads((out / "summary.json").read_text())
        assert summary["complete"] and summary["cosim"]["command_delay_steps"] == 1
        runs[tag] = np.genfromtxt(out / "log.csv", delimiter=",", names=True)
    assert (tmp_path / "libcosim" / "osp" / "OspSystemStructure.xml").is_file()
    a, b = runs["libcosim"], runs["core"]
    assert np.max(np.hypot(a["north"] - b["north"], a["east"] - b["east"])) <= POS_TOL_M
    bad = subprocess.run([sys.executable, "-m", "hil", "cosim", str(src), "--out", str(tmp_path / "x"),
                          "--engine", "libcosim", "--algorithm", "gauss-seidel"],
                         capture_output=True, text=True, cwd=ROOT)
    assert bad.returncode == 2 and "jacobi" in bad.stderr


def test_fmu_error_mid_run_keeps_the_partial_log_marked_incomplete(tmp_path_factory, tmp_path):
    import dataclasses

    from hil.loop.log import summarize, write_results

    sc, src, fmus, ref = _scenario("dp_hold", tmp_path_factory, duration=20.0)
    system = scenario_system(sc, fmus, "native", "gauss-seidel", src)
    # a surge mass of 1 kg makes the RK4 step unstable: the state blows up after a few steps
    comps = tuple(dataclasses.replace(c, start=dict(c.start, m11=1.0)) if c.name == "vessel" else c
                  for c in system.components)
    log, info = run_scenario(sc, dataclasses.replace(system, components=comps), "fmpy")
    assert info["complete"] is False
    assert "component 'vessel'" in info["error"] and "fmi2DoStep" in info["error"] and "t = " in info["error"]
    assert 0 < len(log) < sc.n_steps
    np.testing.assert_allclose(log["north"][:1], ref["north"][:1])
    summary = summarize(log, sc, sc.params(), wall_time_s=info["wall_time_s"], complete=False,
                        error=info["error"], n_thrusters=4)
    paths = write_results(tmp_path, log, summary)
    written = json.loads(paths["summary"].read_text())
    assert written["complete"] is False and "fmi2DoStep" in written["error"]
    assert len(paths["log"].read_text().splitlines()) == 1 + len(log)
