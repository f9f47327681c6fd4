"""FMI 2.0 conformance of every FMU: XSD, fmutool, ModelStructure, step sizes, bad values, instances.

What a host that nobody on this project wrote relies on: the model
description passes the FMI 2.0 XSD and ``fmutool -check``; no output claims
direct feedthrough or an unspecified initial dependency; any communication
step up to the documented maximum is taken (the plant sub-steps inside);
a value outside a variable's ``min``/``max`` is refused with a logged
message and the instance goes on; two instances in one process are
independent.
"""
from __future__ import annotations

import math
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from cosim_fixtures import built_fmus
from hil.fmi.cosim.blocks import CosimError, FmuBlock

pytestmark = pytest.mark.integration

ALL = ("Vessel", "VesselPython", "MotionControl", "MotionControlPython", "Supervisor")
KINDS = ("native", "python", "control", "control-python", "supervisor")


@pytest.fixture(scope="module")
def fmus(tmp_path_factory) -> Path:
    return built_fmus(tmp_path_factory, KINDS)


def _block(fmus, model, name="x", start=None):
    b = FmuBlock(name, fmus / f"{model}.fmu")
    b.initialize(0.0, start or {})
    return b


def _get(b, name):
    p = b.ports[name]
    return b.get(p.type, [p.vr])[0]


def _set(b, name, value):
    p = b.ports[name]
    b.set(p.type, [p.vr], [value], names=[name])


@pytest.mark.parametrize("model", ALL)
def test_model_description_passes_the_fmi2_xsd_and_fmutool(fmus, model):
    from lxml import etree
    import fmpy

    xsd = Path(fmpy.__file__).parent / "schema" / "fmi2" / "fmi2ModelDescription.xsd"
    schema = etree.XMLSchema(etree.parse(str(xsd)))
    with zipfile.ZipFile(fmus / f"{model}.fmu") as zf:
        doc = etree.fromstring(zf.read("modelDescription.xml"))
    assert schema.validate(doc), schema.error_log
    tool = Path(sys.executable).with_name("fmutool")
    proc = subprocess.run([str(tool), "-input", str(fmus / f"{model}.fmu"), "-check"],
                          capture_output=True, text=True, timeout=120)
    text = proc.stdout + proc.stderr
    assert proc.returncode == 0, text
    assert "compliant with FMI-2.0" in text and "No semantic error" in text, text
    # ModelStructure: no direct feedthrough, and every initial unknown says what it depends on
    ms = doc.find("ModelStructure")
    outs = ms.find("Outputs").findall("Unknown")
    assert outs and all(u.get("dependencies") == "" for u in outs)
    init = ms.find("InitialUnknowns")
    if init is not None:
        assert all(u.get("dependencies") is not None for u in init.findall("Unknown"))
    # every Real or Integer input and parameter declares its valid range
    for sv in doc.find("ModelVariables"):
        if sv.get("causality") in ("input", "parameter"):
            t = sv[0]
            if t.tag in ("Real", "Integer") and sv.get("name") not in ("order_id",):
                assert t.get("min") is not None and t.get("max") is not None, sv.get("name")


@pytest.mark.parametrize("model", ["MotionControl", "MotionControlPython"])
def test_motion_control_takes_variable_and_sliver_steps(fmus, model):
    b = _block(fmus, model)
    outs = [p for p in b.ports.values() if p.causality == "output" and p.type == "Real"]
    t = 0.0
    for h in (0.05, 0.025, 1e-14, 0.05, 0.1, 0.05 - 1e-14):
        b.step(t, h)
        t += h
        vals = b.get("Real", [p.vr for p in outs])
        # no NaN by design: values that do not exist this step are 0 with a flag
        assert all(math.isfinite(v) for v in vals), [p.name for p, v in zip(outs, vals) if not math.isfinite(v)]
    assert _get(b, "gnss_valid") in (0.0, 1.0)
    with pytest.raises(CosimError, match="maximum step"):
        b.step(t, 5.0)
    b.step(t, 0.05)  # still usable
    b.terminate()


@pytest.mark.parametrize("model", ["Vessel", "VesselPython"])
def test_vessel_long_steps_are_sub_stepped_or_refused(fmus, model):
    start = {f"thrust[{i}]": 100.0 for i in range(1, 5)}
    one, many = _block(fmus, model, "one", start), _block(fmus, model, "many", start)
    one.step(0.0, 20.0)
    for k in range(400):
        many.step(k * 0.05, 0.05)
    names = ["eta[1]", "eta[2]", "eta[3]", "nu[1]", "nu[2]", "nu[3]"]
    a = np.array([_get(one, n) for n in names])
    b = np.array([_get(many, n) for n in names])
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)
    assert 1.5 < a[3] < 1.65  # accelerating towards the 1.634 m/s of 400 N
    one.step(20.0, 120.0)
    from vessel_model import Vessel, milliampere
    assert _get(one, "nu[1]") == pytest.approx(Vessel(milliampere()).steady_surge_speed(400.0), rel=1e-3)
    before = _get(one, "eta[1]")
    for h, why in ((601.0, "maximum step"), (0.0, "> 0"), (-0.05, "> 0"), (math.nan, "> 0")):
        with pytest.raises(CosimError, match=why):
            one.step(140.0, h)
        assert _get(one, "eta[1]") == before
    one.step(140.0, 0.05)
    assert _get(one, "eta[1]") > before
    one.terminate()
    many.terminate()


def _bad_values(port_min, port_max):
    span = max(abs(port_min), abs(port_max), 1.0)
    return [math.nan, math.inf, -math.inf, port_max + span, port_min - span]


def _ranges(fmus, model):
    from fmpy import read_model_description

    md = read_model_description(str(fmus / f"{model}.fmu"))
    return {v.name: (float(v.min), float(v.max)) for v in md.modelVariables
            if v.causality in ("input", "parameter") and v.type == "Real" and v.variability != "fixed"}


@pytest.mark.parametrize("model", ["Vessel", "MotionControl"])
def test_native_fmus_refuse_every_bad_input_and_go_on(fmus, model):
    b = _block(fmus, model)
    ranges = _ranges(fmus, model)
    expect = {"thrust[1]", "azimuth[4]", "current[2]", "m11", "Nrrr"} if model == "Vessel" else \
        {"eta[1]", "nu[3]", "path_north[8]", "path_speed[7]", "station[3]"}
    assert expect <= set(ranges)
    t = 0.0
    for name, (lo, hi) in ranges.items():
        old = _get(b, name)
        for bad in _bad_values(lo, hi):
            if lo <= bad <= hi:
                continue
            with pytest.raises(CosimError) as e:
                _set(b, name, bad)
            assert e.value.call == "fmi2SetReal" and name in str(e.value)
            assert _get(b, name) == old  # the old value is kept
        b.step(t, 0.05)  # the instance is still usable
        t += 0.05
    if model == "Vessel":
        # a mass matrix that is not positive definite, through individually valid masses
        with pytest.raises(CosimError, match="positive definite"):
            _set(b, "m23", 5.0e6)
        b.step(t, 0.05)
        assert all(math.isfinite(_get(b, n)) for n in ("eta[1]", "nu[1]"))
    else:
        # Integer inputs: an order outside 0..1 and a path order with too few waypoints
        with pytest.raises(CosimError, match="order"):
            _set(b, "order", 7)
        _set(b, "path_n", 1)
        _set(b, "order", 0)
        _set(b, "order_id", 5)
        with pytest.raises(CosimError, match="path_n"):
            b.step(t, 0.05)
        _set(b, "path_n", 4)
        b.step(t, 0.05)  # the order is taken now
        assert math.isfinite(_get(b, "thrust_cmd[1]"))
    b.terminate()


@pytest.mark.parametrize("model", ["VesselPython", "MotionControlPython", "Supervisor"])
def test_python_units_refuse_bad_inputs_at_the_next_step(fmus, model):
    """pythonfmu cannot answer fmi2SetReal with fmi2Error: the value is refused and logged
    at once, and the next fmi2DoStep is not taken (fmi2Discard); the one after goes on."""
    b = _block(fmus, model)
    ranges = _ranges(fmus, model)
    inputs = [n for n in ranges if b.ports[n].causality == "input"]
    assert inputs
    t = 0.0
    for name in inputs:
        lo, hi = ranges[name]
        old = _get(b, name)
        _set(b, name, hi + max(abs(hi), 1.0))
        assert _get(b, name) == old
        with pytest.raises(CosimError) as e:
            b.step(t, 0.05)
        assert e.value.call == "fmi2DoStep" and name in str(e.value)
        b.step(t, 0.05)
        t += 0.05
    b.terminate()


@pytest.mark.parametrize("model", ["Vessel", "MotionControl", "MotionControlPython"])
def test_two_instances_in_one_process_are_independent(fmus, model):
    if model.startswith("Vessel"):
        start_a = {f"thrust[{i}]": 100.0 for i in range(1, 5)}
        start_b = {f"thrust[{i}]": 50.0 for i in range(1, 5)}
        probe = "nu[1]"
    else:
        start_a, start_b = {"eta[3]": 0.3}, {"eta[3]": -0.3}
        probe = "tau_m[3]"
    a, b = _block(fmus, model, "a", start_a), _block(fmus, model, "b", start_b)
    solo = _block(fmus, model, "solo", start_a)
    for k in range(40):
        for blk in (a, b, solo):
            blk.step(k * 0.05, 0.05)
    assert _get(a, probe) == _get(solo, probe)
    assert _get(a, probe) != _get(b, probe)
    for blk in (a, b, solo):
        blk.terminate()


def test_a_freed_block_leaves_fmpys_logger_usable(fmus, tmp_path):
    """fmpy keeps one varargs logger per process; a block freed earlier must not leave it dangling.

    Run in a child process: the defect this guards against is a segmentation fault, the
    next time any FMU logs through fmpy's default callbacks after a block was collected.
    """
    script = tmp_path / "freed_block.py"
    script.write_text(f"""
import gc
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from hil.fmi.cosim.blocks import FmuBlock

path = {str(fmus / "Vessel.fmu")!r}
for k in range(3):
    b = FmuBlock(f"b{{k}}", path)
    b.initialize(0.0, {{}})
    b.terminate()
    del b
    gc.collect()
md = read_model_description(path)
vr = {{v.name: v.valueReference for v in md.modelVariables}}
s = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier="Vessel", instanceName="plain")
s.instantiate()
s.setupExperiment(startTime=0.0)
s.enterInitializationMode()
s.exitInitializationMode()
try:
    s.setReal([vr["thrust[1]"]], [float("nan")])
except Exception as exc:
    print("refused:", exc)
s.terminate()
s.freeInstance()
print("alive")
""")
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "refused:" in proc.stdout and "alive" in proc.stdout
    assert "thrust[1]" in proc.stdout     # the FMU's message reached a live logger
