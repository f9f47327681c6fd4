"""What a host may and may not do to our FMUs, and the ranges they declare.

- a process that ends before the first step exits cleanly with libcosim and every pythonfmu FMU;
- writes to outputs and to fixed parameters after initialisation are refused (logged, not taken,
  the next fmi2DoStep is fmi2Error) on both plant builds; tunable parameters stay settable;
- VesselPython's ``n_sub`` is bounded (no compiler inside fmi2ExitInitializationMode), the native
  Vessel declares the one count it was built with; the heading after init is in its declared range;
- every hull coefficient at either end of its declared range steps without error (fmpy).
"""
from __future__ import annotations

import math
import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

from cosim_fixtures import built_fmus
from hil.fmi.cosim.osp import libcosim_unavailable_reason
from hil.fmi.fmu.variables import N_SUB_MAX, hull_range
from vessel_model.dynamics import HULL_PARAM_NAMES, hull_vector
from vessel_model.params import milliampere

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
PLANTS = {"native": "Vessel", "python": "VesselPython"}
_EXTRACTED: dict = {}


def _open(path: Path, ident: str, name: str = "x"):
    key = str(path)
    if key not in _EXTRACTED:
        _EXTRACTED[key] = (read_model_description(key), extract(key))
    md, d = _EXTRACTED[key]
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=ident, instanceName=name)
    s.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, md


def _init(s, params=None, ints=None):
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in (params or {}).items():
        s.setReal([k], [v])
    for k, v in (ints or {}).items():
        s.setInteger([k], [v])
    s.exitInitializationMode()


def _step_ok(s, t, h=0.05) -> bool:
    try:
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        return True
    except FMICallException:
        return False


# ------------------------------------------------------------------ libcosim, exit before the first step
_EXIT_SCRIPT = textwrap.dedent("""
    import sys
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave
    ex = CosimExecution.from_step_size(step_size=int(0.05e9))
    ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=sys.argv[1], instance_name="unit"))
    if sys.argv[2] == "step":
        ex.simulate_until(target_time=int(0.1e9))
    print("done", flush=True)
""")


@pytest.mark.skipif(libcosim_unavailable_reason() is not None, reason=str(libcosim_unavailable_reason()))
@pytest.mark.parametrize("fmu", ["VesselPython", "MotionControlPython", "Supervisor"])
@pytest.mark.parametrize("mode", ["no-step", "step"])
def test_libcosim_process_ends_cleanly(fmu, mode, tmp_path_factory, tmp_path):
    fmus = built_fmus(tmp_path_factory, ("python", "control-python", "supervisor"))
    script = tmp_path / "host.py"
    script.write_text(_EXIT_SCRIPT)
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    proc = subprocess.run([sys.executable, str(script), str(fmus / f"{fmu}.fmu"), mode], capture_output=True,
                          text=True, env=env, cwd=tmp_path, timeout=180)
    assert proc.returncode == 0, (proc.returncode, proc.stderr[-1500:])
    assert "done" in proc.stdout.splitlines()


# ------------------------------------------------------------------ writes after initialisation
@pytest.mark.parametrize("kind", list(PLANTS))
def test_output_and_fixed_parameter_writes_refused_after_init(kind, tmp_path_factory):
    fmus = built_fmus(tmp_path_factory, ("native", "python"))
    s, vr, _ = _open(fmus / f"{PLANTS[kind]}.fmu", PLANTS[kind])
    _init(s, {vr["eta0[1]"]: 5.0})
    assert s.getReal([vr["eta[1]"]]) == [5.0]
    assert _step_ok(s, 0.0)
    # an output
    before = s.getReal([vr["eta[1]"]])[0]
    try:
        s.setReal([vr["eta[1]"]], [1000.0])
    except FMICallException:
        pass                                  # the native FMU answers fmi2Error at once
    assert s.getReal([vr["eta[1]"]])[0] == before
    if kind == "python":
        assert not _step_ok(s, 0.05)          # pythonfmu reports the refusal at the next step
    # a fixed parameter
    try:
        s.setReal([vr["eta0[2]"]], [7.0])
    except FMICallException:
        pass
    assert s.getReal([vr["eta0[2]"]])[0] == 0.0
    if kind == "python":
        assert not _step_ok(s, 0.05)
    # a tunable parameter still is
    s.setReal([vr["current[1]"]], [0.3])
    assert s.getReal([vr["current[1]"]])[0] == 0.3
    assert _step_ok(s, 0.05)
    s.terminate()
    s.freeInstance()


def test_supervisor_order_output_cannot_be_overwritten(tmp_path_factory):
    fmus = built_fmus(tmp_path_factory, ("supervisor",))
    s, vr, md = _open(fmus / "Supervisor.fmu", "Supervisor")
    _init(s)
    order0 = s.getInteger([vr["order"]])[0]
    s.setInteger([vr["order"]], [order0 + 1])
    assert s.getInteger([vr["order"]])[0] == order0
    dt = float(md.defaultExperiment.stepSize)
    assert not _step_ok(s, 0.0, dt)
    assert _step_ok(s, 0.0, dt)               # one refusal, one failed step; then it runs on
    s.terminate()
    s.freeInstance()


# ------------------------------------------------------------------ n_sub and the heading
def test_n_sub_bounded_and_no_compile_at_init(tmp_path_factory, monkeypatch):
    fmus = built_fmus(tmp_path_factory, ("native", "python"))
    import subprocess as sp

    compiles = []          # pythonfmu runs the slave in this interpreter: a compiler it starts passes here
    real_run = sp.run

    def watched(cmd, *a, **kw):
        if isinstance(cmd, (list, tuple)) and cmd and Path(str(cmd[0])).name in ("gcc", "cc", "clang"):
            compiles.append(cmd)
        return real_run(cmd, *a, **kw)
    nat = {v.name: v for v in read_model_description(str(fmus / "Vessel.fmu")).modelVariables}
    assert (nat["n_sub"].min, nat["n_sub"].max) == ("1", "1")     # the count it was built with
    py = {v.name: v for v in read_model_description(str(fmus / "VesselPython.fmu")).modelVariables}
    assert (py["n_sub"].min, py["n_sub"].max) == ("1", str(N_SUB_MAX))
    s, vr, _ = _open(fmus / "VesselPython.fmu", "VesselPython")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr["n_sub"]], [N_SUB_MAX + 1])    # refused (range), so the step after init fails once
    assert s.getInteger([vr["n_sub"]]) == [1]
    s.setInteger([vr["n_sub"]], [N_SUB_MAX])
    monkeypatch.setattr(sp, "run", watched)
    t0 = time.perf_counter()
    s.exitInitializationMode()
    monkeypatch.setattr(sp, "run", real_run)
    assert compiles == []                            # no gcc run (a compile at this count takes minutes)
    assert time.perf_counter() - t0 < 60.0          # (1.6 s on a quiet machine, 6 s at load 20)
    assert not _step_ok(s, 0.0)
    assert _step_ok(s, 0.0)
    s.terminate()
    s.freeInstance()
    # the watch sees a compile when there is one: a small count with an empty cache of compiled steps
    monkeypatch.setenv("SEMANTIC_LOOKOUT_CACHE", str(tmp_path_factory.mktemp("empty_cache")))
    s, vr, _ = _open(fmus / "VesselPython.fmu", "VesselPython", name="y")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setInteger([vr["n_sub"]], [2])
    monkeypatch.setattr(sp, "run", watched)
    s.exitInitializationMode()
    monkeypatch.setattr(sp, "run", real_run)
    assert len(compiles) == 1
    assert _step_ok(s, 0.0)
    s.terminate()
    s.freeInstance()


@pytest.mark.parametrize("kind", list(PLANTS))
@pytest.mark.parametrize("psi0", [7.0, -10.0, 3.5])
def test_heading_after_init_in_declared_range(kind, psi0, tmp_path_factory):
    fmus = built_fmus(tmp_path_factory, ("native", "python"))
    s, vr, md = _open(fmus / f"{PLANTS[kind]}.fmu", PLANTS[kind])
    _init(s, {vr["eta0[3]"]: psi0})
    psi = s.getReal([vr["eta[3]"]])[0]
    v = {x.name: x for x in md.modelVariables}["eta[3]"]
    assert float(v.min) <= psi <= float(v.max)
    assert math.isclose(math.cos(psi), math.cos(psi0), abs_tol=1e-12)
    assert math.isclose(math.sin(psi), math.sin(psi0), abs_tol=1e-12)
    s.terminate()
    s.freeInstance()


# ------------------------------------------------------------------ the declared ranges work
def _corners():
    nominal = dict(zip(HULL_PARAM_NAMES, (float(x) for x in hull_vector(milliampere().hull))))
    out = []
    for name in HULL_PARAM_NAMES:
        lo, hi = hull_range(name)
        assert lo <= nominal[name] <= hi, name
        out += [(name, lo), (name, hi)]
    return out


def _run_hard(s, vr, n_steps=200):
    """Full thrust ahead with the thrusters turned (a hard turn) for n_steps of 0.05 s."""
    for i in range(1, 5):
        s.setReal([vr[f"thrust[{i}]"]], [400.0])
        s.setReal([vr[f"azimuth[{i}]"]], [0.6])
    for k in range(n_steps):
        if not _step_ok(s, k * 0.05):
            return k
    return n_steps


@pytest.mark.parametrize("kind", list(PLANTS))
def test_every_hull_coefficient_at_its_range_ends_steps(kind, tmp_path_factory):
    fmus = built_fmus(tmp_path_factory, ("native", "python"))
    failed = []
    for name, value in _corners():
        s, vr, _ = _open(fmus / f"{PLANTS[kind]}.fmu", PLANTS[kind], name=f"{name}_{value}")
        params = {vr[name]: value}
        if name in ("m23", "m32"):             # the other one follows so that M stays symmetric
            params[vr["m32" if name == "m23" else "m23"]] = value
        _init(s, params)
        done = _run_hard(s, vr, n_steps=120 if kind == "python" else 400)
        if done < (120 if kind == "python" else 400):
            failed.append((name, value, done))
        s.terminate()
        s.freeInstance()
    assert failed == []


@pytest.mark.parametrize("start", [{"eta0[1]": 1e6, "eta0[2]": -1e6}, {"nu0[1]": 10.0, "nu0[2]": -10.0, "nu0[3]": 2.5},
                                   {"nu0[1]": -10.0, "nu0[2]": 10.0, "nu0[3]": -2.5}])
def test_initial_state_at_its_range_ends_steps(start, tmp_path_factory):
    fmus = built_fmus(tmp_path_factory, ("native",))
    s, vr, _ = _open(fmus / "Vessel.fmu", "Vessel")
    _init(s, {vr[k]: v for k, v in start.items()})
    assert _run_hard(s, vr, 400) == 400
    s.terminate()
    s.freeInstance()
