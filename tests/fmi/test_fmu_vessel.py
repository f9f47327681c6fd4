"""The plant FMUs: model description, native binary, step-for-step agreement with Plant."""
from __future__ import annotations

import os
import subprocess
import textwrap
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from cosim_fixtures import fmu_dir, fresh_venv  # noqa: F401 - session fixtures
from hil.cli.commands.fmu import undefined_python_symbols
from vessel_model import Plant, Vessel, milliampere, wrap_angle
from vessel_model.dynamics import HULL_PARAM_NAMES

pytestmark = pytest.mark.integration

FMUS = {"native": ("Vessel.fmu", "Vessel"), "python": ("VesselPython.fmu", "VesselPython")}


def _slave(path, ident, name="v"):
    md = read_model_description(str(path))
    d = extract(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=d, modelIdentifier=ident, instanceName=name)
    s.instantiate()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, md


@pytest.mark.parametrize("kind", list(FMUS))
def test_validates_clean_with_units_and_initial_unknowns(fmu_dir, kind):
    path = fmu_dir / FMUS[kind][0]
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    names = {v.name: v for v in md.modelVariables}
    for i in range(1, 5):
        assert names[f"thrust[{i}]"].causality == "input" and names[f"thrust[{i}]"].unit == "N"
        assert names[f"azimuth[{i}]"].causality == "input" and names[f"azimuth[{i}]"].unit == "rad"
        assert names[f"thrust_actual[{i}]"].causality == "output"
    for i in range(1, 4):
        assert names[f"eta[{i}]"].causality == "output"
        assert names[f"nu[{i}]"].causality == "output"
    assert names["eta[1]"].unit == "m" and names["nu[3]"].unit == "rad/s"
    for k in HULL_PARAM_NAMES:
        assert names[k].causality == "parameter"
    assert names["m11"].unit == "kg"
    assert float(names["m11"].start) == pytest.approx(milliampere().hull.m11)
    assert {u.name for u in md.unitDefinitions} >= {"N", "rad", "m", "m/s", "rad/s", "kg"}
    assert {u.variable.name for u in md.outputs} >= {"eta[1]", "nu[3]", "thrust_actual[4]"}
    assert {u.variable.name for u in md.initialUnknowns} >= {"eta[1]", "nu[3]"}
    # plant outputs are states: no direct feedthrough from any input
    assert all(u.dependencies == [] for u in md.outputs)


def test_native_binary_has_no_python(fmu_dir, tmp_path):
    with zipfile.ZipFile(fmu_dir / "Vessel.fmu") as zf:
        zf.extract("binaries/linux64/Vessel.so", tmp_path)
        root = ElementTree.fromstring(zf.read("modelDescription.xml"))
        assert any(n.startswith("sources/") and n.endswith(".c") for n in zf.namelist())
    so = tmp_path / "binaries/linux64/Vessel.so"
    assert undefined_python_symbols(so) == []
    needed = subprocess.run(["objdump", "-p", str(so)], capture_output=True, text=True).stdout
    assert "python" not in needed.lower()
    assert root.find("CoSimulation").get("needsExecutionTool") == "false"


@pytest.mark.parametrize("kind", list(FMUS))
def test_step_for_step_equal_to_plant(fmu_dir, kind, rng):
    s, vr, _ = _slave(fmu_dir / FMUS[kind][0], FMUS[kind][1])
    x0 = [3.0, -2.0, 0.4, 0.2, 0.0, 0.01]
    names0 = ["eta0[1]", "eta0[2]", "eta0[3]", "nu0[1]", "nu0[2]", "nu0[3]"]
    s.setupExperiment(startTime=0.0)
    s.setReal([vr[n] for n in names0], x0)
    s.setReal([vr["current[1]"], vr["current[2]"]], [0.1, -0.2])
    s.enterInitializationMode()
    s.exitInitializationMode()
    plant = Plant(x0=x0, current=[0.1, -0.2])
    inp = [vr[f"thrust[{i}]"] for i in range(1, 5)] + [vr[f"azimuth[{i}]"] for i in range(1, 5)]
    out = [vr[f"eta[{i}]"] for i in range(1, 4)] + [vr[f"nu[{i}]"] for i in range(1, 4)]
    act = [vr[f"thrust_actual[{i}]"] for i in range(1, 5)] + [vr[f"tau[{i}]"] for i in range(1, 4)]
    assert np.allclose(s.getReal(out), x0)
    dt, t = 0.05, 0.0
    for k in range(400):
        f = rng.uniform(-50, 350, 4)
        a = rng.uniform(-np.pi, np.pi, 4)
        s.setReal(inp, list(f) + list(a))
        s.doStep(t, dt)
        t += dt
        ref = plant.step(t, dt, {"f_cmd": f, "alpha_cmd": a, "current": np.array([0.1, -0.2])})
        y = np.array(s.getReal(out))
        err = y - ref["x"]
        err[2] = wrap_angle(err[2])
        np.testing.assert_allclose(err, 0.0, atol=1e-9)
        np.testing.assert_allclose(s.getReal(act), np.concatenate([ref["f"], ref["tau"]]), rtol=1e-9, atol=1e-6)
    s.terminate()
    s.freeInstance()


def test_tunable_hull_parameter_changes_the_dynamics_in_both_builds(fmu_dir):
    finals = {}
    for kind, (fname, ident) in FMUS.items():
        s, vr, _ = _slave(fmu_dir / fname, ident)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        s.setReal([vr["m11"]], [2.0 * milliampere().hull.m11])
        s.setReal([vr[f"thrust[{i}]"] for i in range(1, 5)], [100.0] * 4)
        for k in range(100):
            s.doStep(k * 0.05, 0.05)
        finals[kind] = s.getReal([vr["nu[1]"]])[0]
        s.terminate()
        s.freeInstance()
    import dataclasses
    heavy = dataclasses.replace(milliampere(), hull=dataclasses.replace(milliampere().hull,
                                                                        m11=2.0 * milliampere().hull.m11))
    plant = Plant(heavy)
    for k in range(100):
        out = plant.step(k * 0.05, 0.05, {"f_cmd": np.full(4, 100.0), "alpha_cmd": np.zeros(4)})
    assert finals["native"] == pytest.approx(out["x"][3], abs=1e-10)
    assert finals["python"] == pytest.approx(out["x"][3], abs=1e-10)


def test_native_fmu_in_fresh_venv_reaches_steady_surge_speed(fmu_dir, fresh_venv, tmp_path):
    """fmpy alone (no project) runs Vessel.fmu: 4 x 100 N ahead for 300 s -> u solving 400 = d11(u) u."""
    script = tmp_path / "surge.py"
    script.write_text(textwrap.dedent(f"""
        import json, fmpy
        start = {{f"thrust[{{i}}]": 100.0 for i in range(1, 5)}}
        start.update({{f"azimuth[{{i}}]": 0.0 for i in range(1, 5)}})
        r = fmpy.simulate_fmu({str(fmu_dir / "Vessel.fmu")!r}, stop_time=300.0, step_size=0.05,
                              output_interval=0.05, start_values=start, output=["nu[1]", "nu[2]", "eta[3]"])
        print(json.dumps({{"u": float(r["nu[1]"][-1]), "v": float(r["nu[2]"][-1]),
                           "psi": float(r["eta[3]"][-1]), "t": float(r["time"][-1])}}))
    """))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    proc = subprocess.run([str(fresh_venv), str(script)], capture_output=True, text=True, env=env,
                          cwd=tmp_path, timeout=300)
    assert proc.returncode == 0, proc.stderr
    check = subprocess.run([str(fresh_venv), "-c", "import vessel_model"], capture_output=True, env=env,
                           cwd=tmp_path)
    assert check.returncode != 0, "the fresh venv must not see this project"
    import json
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    assert res["t"] == pytest.approx(300.0)
    u_ss = Vessel().steady_surge_speed(400.0)
    assert res["u"] == pytest.approx(u_ss, rel=0.01)
    assert abs(res["v"]) < 1e-9 and abs(res["psi"]) < 1e-9
