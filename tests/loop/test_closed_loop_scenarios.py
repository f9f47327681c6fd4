"""End-to-end closed loop on the shipped scenarios through the real CLI, and the log format.

Real parts throughout: vessel_model.Plant, the CasADi QP allocator, the
filterpy Kalman filter on noisy (seeded) sensors, the motion controller.
"""
import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest

from hil.cli import main
from hil.loop.closed_loop import ClosedLoop, ClosedLoopError
from hil.loop.log import SUMMARY_KEYS, write_results
from hil.loop.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
SCEN = ROOT / "scenarios"


@pytest.fixture(scope="session")
def runs(tmp_path_factory):
    out = {}
    for name in ("dp_hold", "los_transit"):
        d = tmp_path_factory.mktemp(name)
        status = main(["simulate", str(SCEN / f"{name}.yaml"), "--out", str(d), "--quiet"])
        out[name] = (status, d)
    return out


def read(d):
    summary = json.loads((d / "summary.json").read_text())
    with open(d / "log.csv", newline="") as fh:
        rows = list(csv.reader(fh))
    return summary, rows[0], rows[1:]


@pytest.mark.parametrize("name", ["dp_hold", "los_transit"])
def test_result_files_and_columns(runs, name):
    status, d = runs[name]
    assert status == 0
    summary, header, rows = read(d)
    for col in ["t", "north", "east", "psi", "u", "v", "r", "tau_x", "tau_y", "tau_n",
                "f1", "f2", "f3", "f4", "a1", "a2", "a3", "a4", "north_hat", "east_hat", "psi_hat",
                "u_hat", "v_hat", "r_hat", "tau_d_x", "tau_d_y", "tau_d_n", "mode"]:
        assert col in header
    scen = Scenario.from_yaml(SCEN / f"{name}.yaml")
    assert len(rows) == scen.n_steps
    t = np.array([float(r[0]) for r in rows])
    np.testing.assert_allclose(np.diff(t), scen.dt_s, atol=1e-9)
    for key in SUMMARY_KEYS:
        assert key in summary
    assert summary["complete"] is True and summary["scenario"] == name
    assert summary["duration_s"] == pytest.approx(scen.duration_s)
    assert summary["real_time_factor"] > 0
    for png in ("track.png", "speeds.png", "thrusters.png", "wrench.png"):
        assert (d / png).stat().st_size > 1000
    assert not list(d.glob(".*tmp")) and not list(d.glob(".*.png"))


@pytest.mark.parametrize("name", ["dp_hold", "los_transit"])
def test_no_limit_violations(runs, name):
    summary, header, rows = read(runs[name][1])
    assert summary["thrust_limit_violations"] == 0
    assert summary["azimuth_rate_violations"] == 0
    assert summary["allocation_residual_max"] < 1e-2
    # Independent check on the CSV itself.
    H = {c: i for i, c in enumerate(header)}
    a = np.array([[float(r[H[f"a{i}"]]) for i in range(1, 5)] for r in rows])
    f = np.array([[float(r[H[f"f{i}"]]) for i in range(1, 5)] for r in rows])
    da = np.abs(np.angle(np.exp(1j * np.diff(a, axis=0))))
    assert da.max() <= 0.5 * 0.05 * (1 + 1e-6)
    assert np.abs(f).max() <= 300.0 + 1e-6


def test_dp_hold_meets_targets(runs):
    s, _, _ = read(runs["dp_hold"][1])
    assert s["dp_position_error_rms_m"] < 0.5
    assert s["dp_heading_error_rms_deg"] < 2.0
    assert s["waypoints_reached"] is None and s["cross_track_rms_m"] is None


def test_los_transit_meets_targets(runs):
    s, header, rows = read(runs["los_transit"][1])
    assert s["waypoints_total"] == 4
    assert s["waypoints_reached"] == s["waypoints_total"]
    assert s["cross_track_rms_m"] < 1.5
    assert s["dp_position_error_rms_m"] is None
    # The controller used the estimate, not the truth: the two differ (noisy sensors).
    H = {c: i for i, c in enumerate(header)}
    dn = np.array([float(r[H["north"]]) - float(r[H["north_hat"]]) for r in rows])
    assert 0.0 < np.sqrt(np.mean(dn ** 2)) < 0.1
    # After the last waypoint the vessel holds station there (mode 1 = station keeping).
    assert rows[-1][H["mode"]] == "1"


def test_scenario_paths_are_not_modified():
    scen = Scenario.from_yaml(SCEN / "los_transit.yaml")
    before = scen.path.waypoints.copy()
    loop = ClosedLoop(scen)
    for _ in range(200):
        loop.step()
    np.testing.assert_array_equal(scen.path.waypoints, before)
    assert loop.motion.path is scen.path


class Failing(ClosedLoop):
    extra_columns = ("dist_to_origin",)

    def extra_values(self, ctx):
        return (math.hypot(ctx["plant"]["x"][0], ctx["plant"]["x"][1]),)

    def control(self, t, nav):
        if self.k == 40:
            raise RuntimeError("sensor bus lost")
        return super().control(t, nav)


def test_failed_run_keeps_partial_log_marked_incomplete(tmp_path):
    scen = Scenario.from_yaml(SCEN / "dp_hold.yaml")
    loop = Failing(scen)
    with pytest.raises(ClosedLoopError) as err:
        loop.run(progress=False)
    assert len(err.value.log) == 40 and "sensor bus lost" in str(err.value)
    write_results(tmp_path, loop.log, loop.summary(complete=False, error=str(err.value)))
    summary, header, rows = read(tmp_path)
    assert summary["complete"] is False and "sensor bus lost" in summary["error"]
    assert len(rows) == 40 and header[-1] == "dist_to_origin"
    assert float(rows[0][-1]) == pytest.approx(math.hypot(5.0, 5.0))


def test_arbitration_hook_changes_the_wrench():
    scen = Scenario.from_yaml(SCEN / "dp_hold.yaml")
    seen = []

    def halve(t, tau_m, ctx):
        seen.append(tau_m.copy())
        return 0.5 * tau_m

    loop = ClosedLoop(scen, arbitrate=halve)
    for _ in range(20):
        loop.step()
    np.testing.assert_allclose(loop.log["tau_d_x"], 0.5 * loop.log["tau_m_x"])
    assert len(seen) == 20


def test_log_is_a_structured_array():
    scen = Scenario.from_yaml(SCEN / "dp_hold.yaml")
    loop = ClosedLoop(scen)
    for _ in range(10):
        loop.step()
    data = loop.log.data
    assert data.dtype.names[:4] == ("t", "north", "east", "psi")
    np.testing.assert_allclose(data["t"], np.arange(10) * scen.dt_s)
    assert data["north"][0] == pytest.approx(5.0)


def test_step_order_replays_through_the_plant():
    """Row k holds the plant state at t_k and the commands computed from it; stepping a fresh
    Plant from row k with row k's commands gives row k+1 (what a co-simulation must reproduce)."""
    from vessel_model import Plant
    scen = Scenario.from_yaml(SCEN / "los_transit.yaml")
    loop = ClosedLoop(scen)
    for _ in range(300):
        loop.step()
    L = loop.log
    n = loop.n_thr
    for k in range(0, 299, 37):
        x = np.array([L[c][k] for c in ("north", "east", "psi", "u", "v", "r")])
        plant = Plant(loop.params, x0=x, current=scen.current.velocity_n,
                      alpha0=np.array([L[f"a{i}"][k] for i in range(1, n + 1)]))
        plant.state.f = np.array([L[f"f{i}"][k] for i in range(1, n + 1)])
        out = plant.step(L["t"][k], scen.dt_s, {
            "f_cmd": np.array([L[f"f_cmd{i}"][k] for i in range(1, n + 1)]),
            "alpha_cmd": np.array([L[f"a_cmd{i}"][k] for i in range(1, n + 1)]),
            "current": scen.current.velocity_n})
        x_next = np.array([L[c][k + 1] for c in ("north", "east", "psi", "u", "v", "r")])
        np.testing.assert_allclose(out["x"], x_next, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(out["f"], [L[f"f{i}"][k + 1] for i in range(1, n + 1)], atol=1e-12)
        np.testing.assert_allclose(out["tau"], [L[f"tau_{a}"][k + 1] for a in "xyn"], atol=1e-9)


def test_log_rows_are_the_numbers_given_whatever_their_type():
    """Log.append packs a list of numbers into the row's bytes; what struct cannot take goes through numpy
    (None -> NaN, numpy scalars, bools); a wrong length, a non-number or a full log is refused and the
    refused row does not count (the next row takes its place)."""
    import numpy as np

    from hil.loop.log import Log

    log = Log(["a", "b", "c"], 4)
    log.append([1.0, 2, True])
    log.append([np.float64(0.1), None, np.int64(3)])
    log.append(np.array([7.0, 8.0, 9.0]))
    with pytest.raises(ValueError):
        log.append([1.0, 2.0])                    # wrong length: refused, the row left unwritten
    assert len(log) == 3
    with pytest.raises(ValueError):
        log.append([1.0, "x", 3.0])               # not a number
    assert len(log) == 3
    ref = np.array([[1.0, 2.0, 1.0], [0.1, np.nan, 3.0], [7.0, 8.0, 9.0]])
    np.testing.assert_array_equal(log.table, ref)
    assert log.table.tobytes() == ref.tobytes()
    log.append([0.0, -0.0, float("inf")])
    assert np.signbit(log.table[3, 1]) and log.table[3, 2] == np.inf
    with pytest.raises(IndexError, match="log full"):
        log.append([0.0, 0.0, 0.0])
