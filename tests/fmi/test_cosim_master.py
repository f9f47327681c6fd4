"""The fixed-step master: FMUs vs plain cores, libcosim vs fmpy, and the bad inputs."""
from __future__ import annotations

import json
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest

from cosim_fixtures import fmu_dir  # noqa: F401 - session fixture
from hil.fmi.cosim.blocks import CosimError
from hil.fmi.cosim.master import CsvObserver, Master, MemoryObserver
from hil.fmi.cosim.osp import OSP_NAMESPACE, export_osp, libcosim_available, run_libcosim
from hil.fmi.cosim.system import load_system, system_from_mapping
from vessel_model import ConfigError, Plant, Vessel

pytestmark = pytest.mark.integration

OBS = ["vessel.eta[1]", "vessel.eta[2]", "vessel.eta[3]", "vessel.nu[1]", "vessel.nu[2]", "vessel.nu[3]"]


def plant_system(base, fmu="Vessel.fmu", stop=60.0, start=None, **extra):
    st = {f"thrust[{i}]": 100.0 for i in range(1, 5)}
    st.update({"azimuth[1]": 0.3, "azimuth[2]": 0.3, "current[1]": 0.1})
    st.update(start or {})
    d = {"name": "plant_alone", "step_size": 0.05, "stop_time": stop,
         "components": [{"name": "vessel", "fmu": fmu, "core": "plant", "start": st}], "observe": OBS}
    d.update(extra)
    return system_from_mapping(d, "test", base)


def reference_plant(n, dt=0.05):
    plant = Plant(current=[0.1, 0.0])
    inputs = {"f_cmd": np.full(4, 100.0), "alpha_cmd": np.array([0.3, 0.3, 0.0, 0.0]),
              "current": np.array([0.1, 0.0])}
    xs = [plant.outputs()["x"]]
    for k in range(n):
        xs.append(plant.step(k * dt, dt, inputs)["x"])
    return np.array(xs)


@pytest.mark.parametrize("fmu", ["Vessel.fmu", "VesselPython.fmu"])
def test_fmu_and_core_runs_match_plant_step_for_step(fmu_dir, fmu):
    system = plant_system(fmu_dir, fmu)
    runs = {}
    for kind in ("fmu", "core"):
        obs = MemoryObserver()
        res = Master(system.with_kind(kind)).run([obs])
        assert res.steps == 1200 and obs.complete
        runs[kind] = obs.array
    ref = reference_plant(1200)
    np.testing.assert_allclose(runs["fmu"][:, 0], np.arange(1201) * 0.05, atol=1e-12)
    for kind, a in runs.items():
        np.testing.assert_allclose(a[:, 1:], ref, atol=1e-9, err_msg=kind)


def test_csv_observer_writes_complete_log(fmu_dir, tmp_path):
    obs = CsvObserver(tmp_path / "observer.csv")
    Master(plant_system(fmu_dir, stop=1.0)).run([obs])
    lines = (tmp_path / "observer.csv").read_text().splitlines()
    assert lines[0] == "time," + ",".join(OBS)
    assert len(lines) == 1 + 21
    assert not (tmp_path / "observer.csv.part").exists()


@pytest.mark.skipif(not libcosim_available(), reason="libcosimpy does not load here")
@pytest.mark.parametrize("fmu", ["Vessel.fmu", "VesselPython.fmu"])
def test_libcosim_runs_the_exported_folder_like_fmpy(fmu_dir, tmp_path, fmu):
    system = plant_system(fmu_dir, fmu, stop=20.0)
    fm = MemoryObserver()
    Master(system).run([fm])
    lc = MemoryObserver()
    out = run_libcosim(system, tmp_path / "osp", [lc])
    assert out["steps"] == 400 and lc.complete
    # libcosim rows start after the first step
    np.testing.assert_allclose(lc.array[:, 0], fm.array[1:, 0], atol=1e-9)
    np.testing.assert_allclose(lc.array[:, 1:], fm.array[1:, 1:], atol=1e-8)
    xml = ElementTree.parse(tmp_path / "osp" / "OspSystemStructure.xml").getroot()
    ns = {"o": OSP_NAMESPACE}
    assert xml.find("o:Algorithm", ns).text == "fixedStep"
    assert (tmp_path / "osp" / fmu).is_file()


def test_steady_surge_through_master(fmu_dir):
    system = system_from_mapping({
        "name": "surge", "step_size": 0.05, "stop_time": 300.0,
        "components": [{"name": "vessel", "fmu": "Vessel.fmu",
                        "start": {f"thrust[{i}]": 100.0 for i in range(1, 5)}}],
        "observe": ["vessel.nu[1]"]}, "test", fmu_dir)
    obs = MemoryObserver()
    Master(system).run([obs])
    assert obs.array[-1, 1] == pytest.approx(Vessel().steady_surge_speed(400.0), rel=0.01)


def test_system_description_round_trip(fmu_dir, tmp_path):
    system = plant_system(fmu_dir)
    path = system.write(tmp_path / "system.yaml")
    again = load_system(path)
    assert again.components[0].start == system.components[0].start
    assert again.observe == system.observe and again.step_size == 0.05


# --- bad input ----------------------------------------------------------------

def test_unknown_variable_names_component_and_variable(fmu_dir):
    system = plant_system(fmu_dir, observe=["vessel.eta[9]"])
    with pytest.raises(CosimError) as e:
        Master(system)
    assert e.value.component == "vessel" and e.value.variable == "eta[9]"
    assert "eta[9]" in str(e.value) and "no variable named" in str(e.value)
    with pytest.raises(CosimError, match=r"thrust\[7\]"):
        Master(plant_system(fmu_dir, start={"thrust[7]": 1.0}))


def test_type_mismatch_in_connection_and_start_value(fmu_dir):
    d = {"name": "two", "step_size": 0.05, "stop_time": 1.0,
         "components": [{"name": "a", "fmu": "Vessel.fmu"}, {"name": "b", "fmu": "Vessel.fmu"}],
         "connections": [{"from": "a.eta[1]", "to": "b.n_sub"}]}
    with pytest.raises(CosimError, match="type mismatch") as e:
        Master(system_from_mapping(d, "test", fmu_dir))
    assert e.value.component == "b" and e.value.variable == "n_sub"
    with pytest.raises(CosimError, match="type mismatch"):
        Master(plant_system(fmu_dir, start={"n_sub": 1.5})).run()
    d["connections"] = [{"from": "a.thrust[1]", "to": "b.thrust[1]"}]
    with pytest.raises(CosimError, match="must start at an output"):
        Master(system_from_mapping(d, "test", fmu_dir))


def test_fmu_that_fails_to_instantiate(fmu_dir, tmp_path):
    bad = tmp_path / "Vessel.fmu"
    with zipfile.ZipFile(fmu_dir / "Vessel.fmu") as zin, zipfile.ZipFile(bad, "w") as zout:
        for item in zin.infolist():
            data = zin.read(item)
            if item.filename == "modelDescription.xml":
                root = ElementTree.fromstring(data)
                data = data.replace(root.get("guid").encode(), b"{00000000-0000-0000-0000-000000000000}")
            zout.writestr(item, data)
    obs = CsvObserver(tmp_path / "out" / "observer.csv")
    with pytest.raises(CosimError) as e:
        Master(plant_system(tmp_path)).run([obs])
    assert e.value.call == "fmi2Instantiate" and e.value.component == "vessel"
    assert "GUID" in str(e.value)
    status = json.loads((tmp_path / "out" / "observer.status.json").read_text())
    assert status["complete"] is False and "fmi2Instantiate" in status["error"]


def test_error_status_mid_run_keeps_partial_log_marked_incomplete(fmu_dir, tmp_path):
    # m11 = 1 kg (in range) makes the surge dynamics too fast for the integration step:
    # the step that would leave the valid state range returns fmi2Error
    system = plant_system(fmu_dir, stop=10.0)
    master = Master(system)
    master.initialize()
    for k in range(10):
        master.step()
    master.blocks["vessel"].set("Real", [master.blocks["vessel"].ports["m11"].vr], [1.0])
    obs = CsvObserver(tmp_path / "observer.csv")
    with pytest.raises(CosimError) as e:
        master.run([obs])
    assert e.value.call == "fmi2DoStep" and "valid range" in str(e.value)
    assert not (tmp_path / "observer.csv").exists()
    partial = (tmp_path / "observer.incomplete.csv").read_text().splitlines()
    assert len(partial) >= 2  # header + the row after initialisation (+ the steps before it diverged)
    status = json.loads((tmp_path / "observer.status.json").read_text())
    assert status["complete"] is False and "fmi2DoStep" in status["error"]


def test_fixed_n_sub_rejected_with_the_fmi_call(fmu_dir):
    with pytest.raises(CosimError) as e:
        Master(plant_system(fmu_dir, start={"n_sub": 3})).run()
    assert e.value.call == "fmi2SetInteger" and e.value.variable == "n_sub"
    assert "fixed at build time" in str(e.value)


def test_bad_system_description_files(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text("name: x\ncomponents: [{name: a, fmu: A.fmu}]\nconnections: [{from: a.y, to: b.u}]\n")
    with pytest.raises(ConfigError, match=r"connections\[0\]\.to"):
        load_system(p)
    p.write_text("name: x\ncomponents: [{name: a, fmu: A.fmu}]\nalgorithm: magic\n")
    with pytest.raises(ConfigError, match="algorithm"):
        load_system(p)
    p.write_text("name: x\ncomponents: [{name: a, fmu: A.fmu, colour: red}]\n")
    with pytest.raises(ConfigError, match="colour"):
        load_system(p)


def test_missing_fmu_file(tmp_path):
    system = plant_system(tmp_path)
    with pytest.raises(CosimError, match="not found"):
        Master(system)
    with pytest.raises(CosimError, match="not found"):
        export_osp(system, tmp_path / "osp")
