"""Wind inputs of the plant FMUs: a host drives wind_speed / wind_from, both builds follow the Python Plant."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from cosim_fixtures import fmu_dir  # noqa: F401 - session fixture
from vessel_model import Plant, wrap_angle

ROOT = Path(__file__).resolve().parents[2]

pytestmark = pytest.mark.integration

FMUS = {"native": ("Vessel.fmu", "Vessel"), "python": ("VesselPython.fmu", "VesselPython")}


@pytest.mark.parametrize("kind", list(FMUS))
def test_host_driven_gusty_wind_matches_the_plant(fmu_dir, kind):
    path, ident = FMUS[kind]
    md = read_model_description(str(fmu_dir / path))
    names = {v.name: v for v in md.modelVariables}
    assert names["wind_speed"].causality == "input" and names["wind_speed"].unit == "m/s"
    assert names["wind_from"].causality == "input" and names["wind_from"].unit == "rad"
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu_dir / path)), modelIdentifier=ident,
                  instanceName="v")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    plant = Plant()
    calm = Plant()
    inp = [vr[f"thrust[{i}]"] for i in range(1, 5)] + [vr[f"azimuth[{i}]"] for i in range(1, 5)]
    wind = [vr["wind_speed"], vr["wind_from"]]
    out = [vr[f"eta[{i}]"] for i in range(1, 4)] + [vr[f"nu[{i}]"] for i in range(1, 4)]
    f, a = np.full(4, 60.0), np.array([0.3, -0.3, 2.8, -2.8])
    dt, t = 0.05, 0.0
    for k in range(300):
        w = np.array([12.0 + 3.0 * np.sin(0.2 * t), 0.8 + 0.1 * np.cos(0.1 * t)])  # a host's gust
        s.setReal(inp, list(f) + list(a))
        s.setReal(wind, list(w))
        s.doStep(t, dt)
        ref = plant.step(t, dt, {"f_cmd": f, "alpha_cmd": a, "wind": w})
        no_wind = calm.step(t, dt, {"f_cmd": f, "alpha_cmd": a})
        t += dt
        err = np.array(s.getReal(out)) - ref["x"]
        err[2] = wrap_angle(err[2])
        np.testing.assert_allclose(err, 0.0, atol=1e-9)
    assert np.linalg.norm(ref["x"][:2] - no_wind["x"][:2]) > 1.0     # the wind did move it
    # the range comes from the plant table: wind_speed in [0, 60] m/s in the model description; a
    # negative speed is refused and the old value kept: the native build answers fmi2SetReal with
    # fmi2Error, the Python build (pythonfmu's setters cannot) the next step
    assert float(names["wind_speed"].min) == 0.0 and float(names["wind_speed"].max) == 60.0
    if kind == "native":
        with pytest.raises(Exception, match="status 3"):
            s.setReal([vr["wind_speed"]], [-1.0])
    else:
        s.setReal([vr["wind_speed"]], [-1.0])
        with pytest.raises(Exception, match="fmi2DoStep failed"):
            s.doStep(t, dt)
    assert s.getReal([vr["wind_speed"]])[0] == pytest.approx(w[0])
    s.terminate()
    s.freeInstance()


WIND_DP = """
name: dp_wind_const
duration_s: 20.0
initial: {north_m: 1.0, east_m: -1.0, heading_deg: 10.0}
wind: {speed_m_s: 11.0, from_deg: 70.0}
control: {mode: dp, setpoint: {north_m: 0.0, east_m: 0.0, heading_deg: 0.0}}
"""


def test_cosim_cores_with_a_constant_wind_reproduce_the_plain_loop(tmp_path):
    from hil.loop.closed_loop import ClosedLoop
    from hil.fmi.cosim.scenario import run_scenario, scenario_system
    from hil.loop.scenario import Scenario
    from vessel_model.config import ConfigError

    src = tmp_path / "w.yaml"
    src.write_text(WIND_DP)
    sc = Scenario.from_yaml(src)
    ref = ClosedLoop(sc).run(progress=False)
    system = scenario_system(sc, tmp_path, "native", "gauss-seidel", src).with_kind("core")
    log, info = run_scenario(sc, system, "fmpy")
    assert info["complete"], info["error"]
    for col in ("north", "east", "psi", "u", "v", "r"):
        np.testing.assert_allclose(log[col], ref.data[col], rtol=0, atol=1e-12)
    # what the co-simulation system cannot drive yet is refused by name
    src.write_text(WIND_DP.replace("from_deg: 70.0}", "from_deg: 70.0, gust: {spectrum: norsok, seed: 1}}"))
    with pytest.raises(ConfigError) as exc:
        scenario_system(Scenario.from_yaml(src), tmp_path, "native", "gauss-seidel", src)
    assert exc.value.key == "wind.gust"


@pytest.mark.integration
@pytest.mark.parametrize("kind", ["native", "core"])
def test_cosim_with_the_wind_feed_forward_reproduces_the_plain_loop(tmp_path, kind):
    """A constant wind with the DP wind feed-forward: MotionControl (native C, or the Python cores) gets the
    measured wind through its wind_speed / wind_from inputs and the run is the plain loop's."""
    from hil.fmi.cosim.run import cosim_scenario
    from hil.loop.closed_loop import ClosedLoop
    from hil.loop.scenario import Scenario

    src = tmp_path / "w.yaml"
    src.write_text(WIND_DP.replace("heading_deg: 0.0}}", "heading_deg: 0.0}, wind_feedforward: true}"))
    sc = Scenario.from_yaml(src)
    assert sc.control.wind_feedforward
    ref = ClosedLoop(sc).run(progress=False)
    summary = cosim_scenario(sc, src, tmp_path / "out", fmu_kind=kind, supervisor=False, progress=False)
    assert summary["complete"], summary.get("error")
    log = np.genfromtxt(tmp_path / "out" / "log.csv", delimiter=",", names=True)
    for col in ("north", "east", "psi", "u", "v", "r"):
        np.testing.assert_allclose(log[col], ref.data[col], rtol=0, atol=1e-9)
    # the feed-forward acts: the same run without it is another trajectory
    src.write_text(WIND_DP)
    off = ClosedLoop(Scenario.from_yaml(src)).run(progress=False)
    assert np.hypot(off.data["north"] - log["north"], off.data["east"] - log["east"]).max() > 0.05


def test_cosim_refuses_a_gusting_wind_before_writing_anything(tmp_path, capsys):
    """cosim scenarios/dp_hold_wind.yaml (NORSOK gusts): one error line naming the file and wind.gust, exit 2,
    and no output folder, no FMU written."""
    from hil.cli import main

    out = tmp_path / "run"
    assert main(["cosim", str(ROOT / "scenarios" / "dp_hold_wind.yaml"), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "dp_hold_wind.yaml" in err and "wind.gust" in err and "Traceback" not in err
    assert not out.exists()
