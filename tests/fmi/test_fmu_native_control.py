"""The native MotionControl.fmu: no Python inside, and the Python cores' commands at every step."""
from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest

from cosim_fixtures import built_fmus
from guidance.path import Path as GPath
from hil.cli.commands.fmu import undefined_python_symbols
from hil.fmi.cosim.crosscheck import lockstep
from hil.loop.scenario import Scenario

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
TOL_M = 1e-6
TOL_RAD = 1e-6
_CACHE: dict = {}


def _native(name, tmp_path_factory):
    if name not in _CACHE:
        from hil.fmi.fmu.native.motion import build_native_control

        src = ROOT / "scenarios" / f"{name}.yaml"
        _CACHE[name] = (Scenario.from_yaml(src), build_native_control(tmp_path_factory.mktemp(f"mc_{name}"), src))
    return _CACHE[name]


def test_native_motion_control_has_no_python(tmp_path_factory, tmp_path):
    fmus = built_fmus(tmp_path_factory, ("control",))
    with zipfile.ZipFile(fmus / "MotionControl.fmu") as zf:
        zf.extract("binaries/linux64/MotionControl.so", tmp_path)
        xml = zf.read("modelDescription.xml").decode()
        names = zf.namelist()
    so = tmp_path / "binaries/linux64/MotionControl.so"
    assert undefined_python_symbols(so) == []
    needed = subprocess.run(["objdump", "-p", str(so)], capture_output=True, text=True).stdout
    libs = [line.split()[-1] for line in needed.splitlines() if "NEEDED" in line]
    assert libs and all(lib.startswith(("libc.", "libm.", "libpthread.", "ld-linux")) for lib in libs), libs
    assert 'needsExecutionTool="false"' in xml
    # the allocation step is CasADi-generated, with its sources in the FMU
    assert {"sources/mc_alloc.c", "sources/motion_fmu2.c", "sources/mc_params.h"} <= set(names)


@pytest.mark.parametrize("name", ["dp_hold", "los_transit"])
def test_native_equals_python_cores_at_every_step(name, tmp_path_factory):
    sc, fmu = _native(name, tmp_path_factory)
    r = lockstep(sc, fmu)
    assert r["x_py"].shape[0] == sc.n_steps + 1
    assert r["max_dpos"] <= TOL_M and r["max_dpsi"] <= TOL_RAD, (r["max_dpos"], r["max_dpsi"])
    # the commands too (the same QP solver, DAQP, with the same settings on both sides)
    assert np.max(np.abs(r["cmd_py"] - r["cmd_c"])) <= 1e-5
    if name == "los_transit":
        assert np.hypot(*(r["x_c"][-1, :2] - [84.0, 117.0])) < 3.0  # reached the last waypoint


def test_native_equals_python_cores_through_a_fallback(tmp_path_factory):
    """A hold at the alert pose, then a fallback leg at the anomaly speed (DP hand-over),
    its end (switch to station keeping), all given as orders mid-run."""
    sc, fmu = _native("los_transit", tmp_path_factory)
    leg = GPath([[35.0, 0.0], [60.0, 25.0], [62.0, 50.0]], 0.5144)
    orders = {600: {"station": (35.0, 0.0, 0.0)}, 900: {"path": leg}}
    r = lockstep(sc, fmu, n_steps=4200, orders=orders)
    assert r["max_dpos"] <= TOL_M and r["max_dpsi"] <= TOL_RAD, (r["max_dpos"], r["max_dpsi"])
    assert np.hypot(*(r["x_c"][-1, :2] - [62.0, 50.0])) < 4.0  # followed the leg to its end


def test_native_equals_python_cores_in_gusting_wind_with_the_feed_forward(tmp_path_factory):
    """dp_hold_wind (10 m/s NORSOK gusts from 060, the DP wind feed-forward on): the same measured wind into
    both controllers at every step, the same trajectory to 1e-9 m."""
    sc, fmu = _native("dp_hold_wind", tmp_path_factory)
    assert sc.control.wind_feedforward and sc.wind.gust is not None
    with zipfile.ZipFile(fmu) as zf:
        xml = zf.read("modelDescription.xml").decode()
    assert 'name="wind_speed"' in xml and 'name="wind_from"' in xml
    r = lockstep(sc, fmu)
    assert r["x_py"].shape[0] == sc.n_steps + 1
    assert r["max_dpos"] <= 1e-9 and r["max_dpsi"] <= 1e-9, (r["max_dpos"], r["max_dpsi"])
    assert np.max(np.abs(r["cmd_py"] - r["cmd_c"])) <= 1e-6
    # the feed-forward is what holds the station: the last 60 s within 0.2 m of the set-point
    late = r["x_c"][-1200:, :2]
    assert np.hypot(late[:, 0], late[:, 1]).max() < 0.2
