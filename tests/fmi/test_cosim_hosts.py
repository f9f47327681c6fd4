"""Every FMU in hosts nobody on this project wrote: fmpy, libcosim (OSP) and Ecos (ecospy).

Given the same coupling (Jacobi: libcosim's and Ecos's fixed-step
algorithms; our master with ``algorithm: jacobi``), the three engines must
give the same closed-loop log of ``los_transit`` to 1e-9 m / 1e-9 rad at
every step, with the native FMUs (Vessel, MotionControl) and with the
Python ones (VesselPython, MotionControlPython), Supervisor in both. Our
Gauss-Seidel master with the native pair is the plain loop (``simulate``).
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from cosim_fixtures import built_fmus
from hil.loop.closed_loop import ClosedLoop
from hil.fmi.cosim.ecos import ecos_available
from hil.fmi.cosim.osp import libcosim_available
from hil.fmi.cosim.scenario import run_scenario, scenario_system
from hil.loop.scenario import Scenario

pytestmark = pytest.mark.integration

#: The foreign engines that load here (libcosimpy is the optional extra 'osp'; ecospy is in 'test').
ENGINES = [e for e, ok in (("libcosim", libcosim_available()), ("ecos", ecos_available())) if ok]

ROOT = Path(__file__).resolve().parents[2]
SRC = ROOT / "scenarios" / "los_transit.yaml"
TOL = 1e-9


def _diff(a, b):
    dpos = np.hypot(a["north"] - b["north"], a["east"] - b["east"])
    dpsi = np.abs(np.angle(np.exp(1j * (a["psi"] - b["psi"]))))
    return float(np.max(dpos)), float(np.max(dpsi))


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    fmus = built_fmus(tmp_path_factory, ("native", "python", "control", "control-python", "supervisor"))
    return Scenario.from_yaml(SRC), fmus


@pytest.mark.skipif(not ENGINES, reason="neither libcosimpy nor ecospy loads here")
@pytest.mark.parametrize("kind,duration", [("native", None), ("python", 60.0)])
def test_three_engines_give_the_same_log_with_the_same_coupling(setup, kind, duration, tmp_path):
    sc, fmus = setup
    if duration is not None:
        sc = dataclasses.replace(sc, duration_s=duration)
    system = scenario_system(sc, fmus, kind, "jacobi", SRC)
    if duration is not None:
        system = dataclasses.replace(system, stop_time=duration)
    logs = {}
    for engine in ["fmpy"] + ENGINES:
        log, info = run_scenario(sc, system, engine, osp_dir=tmp_path / "osp")
        assert info["complete"], (engine, info["error"])
        assert len(log) == sc.n_steps
        logs[engine] = log
    for engine in ENGINES:
        dpos, dpsi = _diff(logs[engine], logs["fmpy"])
        assert dpos <= TOL and dpsi <= TOL, (engine, dpos, dpsi)
        np.testing.assert_allclose(logs[engine]["f_cmd1"], logs["fmpy"]["f_cmd1"], rtol=0, atol=1e-6)
    if kind == "native":
        assert logs["fmpy"]["waypoints_reached"][-1] == 4


def test_gauss_seidel_native_pair_is_the_plain_loop(setup):
    sc, fmus = setup
    ref = ClosedLoop(sc).run(progress=False)
    log, info = run_scenario(sc, scenario_system(sc, fmus, "native", "gauss-seidel", SRC), "fmpy")
    assert info["complete"], info["error"]
    dpos, dpsi = _diff(log, ref)
    assert dpos <= TOL and dpsi <= TOL, (dpos, dpsi)
    # the validity flags give back the NaNs of the plain log exactly where it has them
    for col in ("gnss_north", "compass_psi", "station_north", "cross_track_m"):
        assert np.array_equal(np.isnan(log[col]), np.isnan(ref[col])), col
