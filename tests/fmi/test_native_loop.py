"""The compiled loop (hil.fmi.native_loop): the same log and summary as the Python loop, one C call per run."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hil.cli import main
from hil.fmi.native_loop import NativeLoop, check_native
from hil.loop.closed_loop import ClosedLoop, reconfigured_loop
from hil.loop.scenario import Scenario
from hil.studies.simulate import Setup, simulate
from hil.studies.tuning.runner import run_scenario
from vessel_model.config import ConfigError, load_yaml

ROOT = Path(__file__).resolve().parents[2]
#: What "the same results" means: positions to 1e-9 m with the same noise (the runs agree to ~1e-11 m; the
#: thrust split to ~1e-8 N, round-off of the filter's and QP's matrix products in another order).
POS_TOL_M = 1e-9


def _scenario(name, duration=None, **over):
    data = load_yaml(ROOT / "scenarios" / f"{name}.yaml")
    if duration is not None:
        data["duration_s"] = duration
    data.update(over)
    return Scenario.from_dict(data, source=str(ROOT / "scenarios" / f"{name}.yaml"))


def _wind_case(duration, feedforward=False):
    """dp_hold_wind (10 m/s NORSOK gusts from 060, current), the feed-forward as asked."""
    data = load_yaml(ROOT / "scenarios" / "dp_hold_wind.yaml")
    data["duration_s"] = duration
    data["control"] = {**data["control"], "wind_feedforward": feedforward}
    return Scenario.from_dict(data, source=str(ROOT / "scenarios" / "dp_hold_wind.yaml"))


def _native_has_wind_inputs(sc) -> bool:
    from hil.fmi.fmu.control import control_table
    return any(v.name == "wind_speed" for v in control_table(sc, sc.params().thrusters.n).variables)


def _assert_same_log(sc):
    log, wall, err = NativeLoop(sc).run()
    assert err is None and len(log) == sc.n_steps
    ref = ClosedLoop(sc)
    ref.run(progress=False)
    a, b = log.table, ref.log.table
    assert log.columns == ref.log.columns
    assert np.array_equal(np.isnan(a), np.isnan(b))
    pos = np.hypot(a[:, 1] - b[:, 1], a[:, 2] - b[:, 2])
    assert pos.max() <= POS_TOL_M
    assert np.nanmax(np.abs(a[:, 3] - b[:, 3])) <= 1e-9            # heading [rad]
    est = np.hypot(a[:, 7] - b[:, 7], a[:, 8] - b[:, 8])
    assert np.nanmax(est) <= POS_TOL_M                               # the filter saw the same noise
    i = log.columns.index("gnss_north")
    assert np.nanmax(np.abs(a[:, i] - b[:, i])) <= POS_TOL_M
    for c in ("feasible", "alloc_ok", "mode", "alloc_mode", "wp_index", "waypoints_reached"):
        assert np.array_equal(log[c], ref.log[c]), c
    return log, ref.log


@pytest.mark.parametrize("name, duration", [("dp_hold", 60.0), ("los_transit", 60.0)])
def test_compiled_loop_equals_the_python_loop(name, duration):
    _assert_same_log(_scenario(name, duration))


def test_warm_started_qp_is_reset_per_run_and_the_generated_conic_is_rewritten():
    from hil.fmi.native_loop import warm_start_conic
    from hil.fmi.fmu.native import BuildError

    nl = NativeLoop(_scenario("dp_hold", 30.0))
    first, _, err1 = nl.run()
    second, _, err2 = nl.run()                       # starts from the first run's last QP unless reset
    assert err1 is None and err2 is None
    assert np.array_equal(first.table, second.table, equal_nan=True)
    with pytest.raises(BuildError, match="_WARM_EDITS"):
        warm_start_conic("/* no DAQP call here */")


def test_compiled_loop_equals_the_python_loop_in_gusting_wind():
    sc = _wind_case(60.0)
    log, ref = _assert_same_log(sc)
    # the wind reached the plant: the same gusting speed logged, and it pushes the vessel (no feed-forward)
    assert np.nanmax(np.abs(log["wind_speed"] - ref["wind_speed"])) <= 1e-9
    assert np.ptp(log["wind_speed"]) > 1.0
    calm = NativeLoop(_scenario("dp_hold", 60.0)).run()[0]
    assert np.max(np.abs(log["north"] - calm["north"])) > 0.05


def test_wind_feedforward_runs_natively_or_is_refused_by_name():
    sc = _wind_case(30.0, feedforward=True)
    if _native_has_wind_inputs(sc):           # a native MotionControl with wind inputs: the same log
        _assert_same_log(sc)
        return
    with pytest.raises(ConfigError, match="no wind inputs") as e:
        check_native(sc)
    assert e.value.key == "control.wind_feedforward"


def test_native_summary_is_the_python_summary():
    sc = _scenario("dp_hold", 90.0)
    py = simulate(sc, None, plots=False, progress=False, extra=True)
    nat = simulate(sc, None, plots=False, progress=False, engine="native", extra=True)
    assert set(py) == set(nat)
    volatile = {"wall_time_s", "real_time_factor"}
    for k, v in py.items():
        if k in volatile:
            continue
        if isinstance(v, float):
            assert nat[k] == pytest.approx(v, rel=1e-7, abs=1e-9), k
        else:
            assert nat[k] == v, k


def test_tuned_gains_and_allocator_weights_reach_the_compiled_loop():
    sc = _scenario("dp_hold", 30.0, control={**load_yaml(ROOT / "scenarios" / "dp_hold.yaml")["control"],
                                              "dp_design": {"surge": {"bandwidth_rad_s": 0.25}}})
    setup = Setup(allocation={"azimuth_weight": 3.0})
    nat = run_scenario(sc, setup, engine="native")
    py = run_scenario(sc, setup)
    shipped = simulate(_scenario("dp_hold", 30.0), None, plots=False, progress=False, engine="native")
    assert nat["dp_position_error_rms_m"] == pytest.approx(py["dp_position_error_rms_m"], abs=1e-9)
    assert abs(nat["dp_position_error_rms_m"] - shipped["dp_position_error_rms_m"]) > 1e-4


#: A lost thruster: the allocation on three thrusters is less well conditioned; its QPs agree with DAQP's to
#: ~1e-11 (scaled), the runs to ~2e-9 m over 120 s.
LOST_POS_TOL_M = 1e-8


@pytest.mark.parametrize("name, lost", [("dp_hold", 1), ("dp_hold_wind", 2)])
def test_compiled_loop_equals_the_python_loop_with_a_thruster_lost(name, lost):
    sc = _wind_case(120.0) if name == "dp_hold_wind" else _scenario(name, 120.0)
    nl = NativeLoop(sc, Setup(thruster_lost=lost))
    log, _, err = nl.run()
    ref = reconfigured_loop(sc, lost, None)
    ref.run(progress=False)
    assert err is None
    a, b = log.table, ref.log.table
    assert log.columns == ref.log.columns
    assert np.array_equal(np.isnan(a), np.isnan(b))
    assert np.hypot(a[:, 1] - b[:, 1], a[:, 2] - b[:, 2]).max() <= LOST_POS_TOL_M
    assert np.nanmax(np.abs(a[:, 3] - b[:, 3])) <= LOST_POS_TOL_M                          # heading [rad]
    assert np.nanmax(np.hypot(a[:, 7] - b[:, 7], a[:, 8] - b[:, 8])) <= LOST_POS_TOL_M     # the estimate
    assert np.all(log[f"f{lost + 1}"] == 0.0) and np.all(log[f"f_cmd{lost + 1}"] == 0.0)   # the lost one
    assert np.all(log[f"a_cmd{lost + 1}"] == log[f"a_cmd{lost + 1}"][0])                   # keeps its azimuth,
    assert np.array_equal(log[f"a_cmd{lost + 1}"], ref.log[f"a_cmd{lost + 1}"])            # the Python loop's
    for i in range(1, sc.params().thrusters.n + 1):                 # every azimuth command, as an angle
        d = np.angle(np.exp(1j * (log[f"a_cmd{i}"] - ref.log[f"a_cmd{i}"])))
        assert np.nanmax(np.abs(d)) <= 1e-6, i
    for c in ("feasible", "alloc_ok", "mode", "alloc_mode"):
        assert np.array_equal(log[c], ref.log[c]), c
    if name == "dp_hold":       # the DP of three thrusters still holds station in the calm
        assert np.hypot(a[-1, 1], a[-1, 2]) < 0.5


def test_simulate_engine_native_cli(tmp_path, capsys):
    f = tmp_path / "dp.yaml"
    data = load_yaml(ROOT / "scenarios" / "dp_hold.yaml")
    data["duration_s"] = 20.0
    import yaml
    f.write_text(yaml.safe_dump(data))
    assert main(["simulate", str(f), "--engine", "native", "--out", str(tmp_path / "o"), "--no-plots",
                 "--quiet"]) == 0
    s = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert s["complete"] and s["duration_s"] == 20.0 and (tmp_path / "o" / "log.csv").is_file()
    data["tuning"] = {"thruster_lost": 2}                 # a lost thruster runs natively too
    f.write_text(yaml.safe_dump(data))
    assert main(["simulate", str(f), "--engine", "native", "--out", str(tmp_path / "l"), "--no-plots",
                 "--quiet"]) == 0
    assert json.loads((tmp_path / "l" / "summary.json").read_text())["complete"]
    data["tuning"] = {"thruster_lost": 9}                 # no such thruster: one line, nothing written
    f.write_text(yaml.safe_dump(data))
    assert main(["simulate", str(f), "--engine", "native", "--out", str(tmp_path / "w"), "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "tuning.thruster_lost" in err[0] and not (tmp_path / "w").exists()
