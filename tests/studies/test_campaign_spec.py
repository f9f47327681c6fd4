"""Campaign files, sampling and bad input (no cluster: fast)."""
from __future__ import annotations

import itertools
import json

import numpy as np
import pytest

from campaign_fixtures import DP_HOLD, METRICS, write_campaign
from hil.studies.campaign import CampaignSpec, load_campaign, prepare_cases, run_campaign
from hil.cli import main
from vessel_model.config import ConfigError


def _spec(sampling, n=None, seed=0, vary=None):
    vary = vary or {"current.speed_m_s": {"uniform": [0.0, 0.4]}, "current.from_deg": {"normal": [90.0, 20.0]},
                    "seed": {"choice": [1, 2, 3]}, "initial.north_m": {"integers": [-5, 5]}}
    return CampaignSpec.build(name="s", base=DP_HOLD, runner="simulate", sampling=sampling, n=n, seed=seed,
                              vary=vary)


def test_grid_cardinality_order_and_ranges():
    spec = CampaignSpec.build(name="g", base=DP_HOLD, runner="simulate",
                              vary={"current.speed_m_s": [0.0, 0.1, 0.2, 0.3],
                                    "current.from_deg": {"range": [0, 360, 45]}, "seed": {"values": [1, 2, 3]}})
    params = spec.sample()
    assert len(params) == 4 * 8 * 3
    expect = list(itertools.product([0.0, 0.1, 0.2, 0.3], list(range(0, 360, 45)), [1, 2, 3]))
    assert [tuple(p.values()) for p in params] == expect
    cases = spec.cases()
    assert len({c.case_id for c in cases}) == len(cases)
    assert cases[5].scenario["current"] == {"speed_m_s": 0.0, "from_deg": 45}
    f = CampaignSpec.build(name="f", base=DP_HOLD, runner="simulate", vary={"current.speed_m_s": {"range": [0, 0.3, 0.1]}})
    assert [p["current.speed_m_s"] for p in f.sample()] == [0.0, 0.1, 0.2]


@pytest.mark.parametrize("sampling", ["random", "sobol", "lhs"])
def test_sampling_reproducible_from_seed_and_in_bounds(sampling):
    a = _spec(sampling, n=32, seed=4).sample()
    b = _spec(sampling, n=32, seed=4).sample()
    c = _spec(sampling, n=32, seed=5).sample()
    assert a == b
    assert a != c
    assert len(a) == 32
    sp = np.array([p["current.speed_m_s"] for p in a])
    assert sp.min() >= 0.0 and sp.max() < 0.4
    assert {p["seed"] for p in a} <= {1, 2, 3} and len({p["seed"] for p in a}) == 3
    north = [p["initial.north_m"] for p in a]
    assert all(isinstance(v, int) and -5 <= v < 5 for v in north)
    fr = np.array([p["current.from_deg"] for p in a])
    assert abs(np.mean(fr) - 90.0) < 12.0 and 8.0 < np.std(fr) < 35.0
    # the case ids follow the values: the same file gives the same cases
    assert [c.case_id for c in _spec(sampling, n=32, seed=4).cases()] == [c.case_id for c in _spec(sampling, n=32, seed=4).cases()]


def test_lhs_and_sobol_stratify():
    n = 16
    for sampling in ("lhs", "sobol"):
        p = _spec(sampling, n=n, seed=1, vary={"current.speed_m_s": {"uniform": [0.0, 1.0]}}).sample()
        u = np.array([q["current.speed_m_s"] for q in p])
        # one point in each of the n equal strata (LHS by construction; Sobol' for n a power of 2)
        assert sorted(np.floor(u * n).astype(int).tolist()) == list(range(n))


def test_case_id_stable_and_independent_of_checkout_location(tmp_path):
    f = write_campaign(tmp_path / "c.yaml")
    ids = [c.case_id for c in load_campaign(f).cases()]
    assert ids == [c.case_id for c in load_campaign(f).cases()]
    # the same base copied elsewhere (relative file references as written) gives the same ids
    (tmp_path / "copy").mkdir()
    (tmp_path / "copy" / "dp_hold.yaml").write_text(DP_HOLD.read_text())
    g = write_campaign(tmp_path / "copy" / "c.yaml", base="dp_hold.yaml")
    assert [c.case_id for c in load_campaign(g).cases()] == ids


def _exit(argv, capsys):
    code = main(argv)
    err = capsys.readouterr().err
    return code, err


@pytest.mark.parametrize("over, expect", [
    ({"vary": {"current.sped_m_s": [0.1, 0.2]}}, ["vary.current.sped_m_s", "speed_m_s", "from_deg"]),
    ({"vary": {"curent.speed_m_s": [0.1]}}, ["vary.curent.speed_m_s", "'curent'", "current"]),
    ({"vary": {"initial.north_m.x": [1]}}, ["vary.initial.north_m.x", "is a value"]),
    ({"vary": {"current.speed_m_s": [0.1, -0.2]}}, ["case 1", "current.speed_m_s=-0.2", "current.speed_m_s",
                                                    ">= 0"]),
    ({"vary": {"current.speed_m_s": []}}, ["vary.current.speed_m_s", "empty"]),
    ({"vary": {"current.from_deg": {"range": [0, -10, 5]}}}, ["vary.current.from_deg", "empty"]),
    ({"sampling": "sobol", "n": 2.5}, ["'n'", "integer"]),
    ({"sampling": "sobol"}, ["'n'", "integer"]),
    ({"sampling": "halton", "n": 4}, ["'sampling'", "unknown sampler", "sobol"]),
    ({"sampling": "random", "n": 4, "vary": {"current.speed_m_s": {"weibull": [1, 2]}}},
     ["vary.current.speed_m_s", "unknown distribution", "uniform"]),
    ({"vary": {"current.speed_m_s": {"uniform": [0, 1]}}}, ["vary.current.speed_m_s", "random, sobol or lhs"]),
    ({"runner": "simulat"}, ["'runner'", "unknown runner", "simulate"]),
    ({"vary": {"seed": [1, 1]}}, ["same scenario"]),
])
def test_bad_input_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys, over, expect):
    f = write_campaign(tmp_path / "bad.yaml", **over)
    out = tmp_path / "out"
    code, err = _exit(["campaign", str(f), "--out", str(out), "--workers", "1", "--quiet"], capsys)
    assert code == 2, err
    line = err.strip()
    assert "\n" not in line and str(f) in line
    for e in expect:
        assert e in line, (e, line)
    assert not out.exists()


def test_unreachable_scheduler_exits_2_naming_the_address(tmp_path, capsys, monkeypatch):
    import socket
    import time

    from hil.studies.campaign import execute
    monkeypatch.setattr(execute, "CONNECT_TIMEOUT_S", 2.0)
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    f = write_campaign(tmp_path / "c.yaml")
    out = tmp_path / "out"
    t0 = time.monotonic()
    code, err = _exit(["campaign", str(f), "--out", str(out), "--scheduler", f"tcp://127.0.0.1:{port}"], capsys)
    assert code == 2
    assert f"tcp://127.0.0.1:{port}" in err and "cannot connect" in err and err.strip().count("\n") == 0
    assert time.monotonic() - t0 < 10.0
    assert not out.exists()


def test_out_dir_that_is_not_a_campaign_is_refused(tmp_path, capsys):
    f = write_campaign(tmp_path / "c.yaml")
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("x")
    code, err = _exit(["campaign", str(f), "--out", str(out), "--workers", "1", "--fresh"], capsys)
    assert code == 2 and "no campaign.json" in err
    assert (out / "thesis.tex").exists() and not (out / "cases").exists()


def test_failure_is_isolated_in_process(tmp_path):
    spec = CampaignSpec.build(name="flaky", base=DP_HOLD, runner="campaign_fixtures:run_flaky",
                              vary={"seed": [1, 2, 3]}, set={"duration_s": 4.0}, metrics=METRICS)
    res = run_campaign(spec, tmp_path / "out", workers=1, progress=False)
    status = dict(zip(res.column("seed"), res.column("status")))
    assert status == {1: "ok", 2: "failed", 3: "ok"}
    err = res.rows[1]["error"]
    assert err.startswith("RuntimeError: thruster 3 driver fault") and "\n" not in err
    assert res.status == "complete" and res.counts == {"ok": 2, "failed": 1, "incomplete": 0}
    rec = json.loads((tmp_path / "out" / "cases" / res.rows[1]["case_id"] / "summary.json").read_text())
    assert rec["status"] == "failed" and rec["error"] == err
    assert all(isinstance(r["dp_position_error_rms_m"], float) for r in res.rows if r["status"] == "ok")
    # the failed case is finished: a rerun (resume) runs nothing
    again = run_campaign(spec, tmp_path / "out", workers=1, progress=False, report=False)
    assert again.ran == 0 and again.counts == res.counts


def test_example_campaigns_load_and_validate():
    from pathlib import Path
    files = sorted((Path(__file__).resolve().parents[2] / "scenarios" / "campaigns").glob("*.yaml"))
    assert len(files) >= 4
    for f in files:
        spec = load_campaign(f)
        _, cases = prepare_cases(spec)
        assert len(cases) >= 2, f


def test_dp_design_varies_the_closed_loop_and_bad_gains_are_named(tmp_path, capsys):
    spec = CampaignSpec.build(name="gains", base=DP_HOLD, runner="simulate", set={"duration_s": 30.0},
                              vary={"control.dp_design.surge.bandwidth_rad_s": [0.08, 0.3]}, metrics=METRICS)
    res = run_campaign(spec, tmp_path / "out", workers=1, progress=False, report=False)
    e = res.column("dp_position_error_rms_m")
    assert res.counts["ok"] == 2 and e[0] != e[1]
    f = write_campaign(tmp_path / "bad.yaml", vary={"control.dp_design.surge.bandwith_rad_s": [0.1]})
    code, err = _exit(["campaign", str(f), "--out", str(tmp_path / "o2"), "--workers", "1"], capsys)
    assert code == 2 and "vary.control.dp_design.surge.bandwith_rad_s" in err and "bandwidth_rad_s" in err


def test_override_timing_runner_gives_pass_fail_per_requirement(tmp_path):
    from pathlib import Path
    base = Path(__file__).resolve().parents[2] / "scenarios" / "override_timing.yaml"
    spec = CampaignSpec.build(name="ot", base=base, runner="override-timing",
                              vary={"operator.reaction_delay_s": [0.2, 1.6], "blend.transition_time_s": [3.0]})
    res = run_campaign(spec, tmp_path / "out", workers=1, progress=False)
    assert res.counts["ok"] == 2
    row = res.rows[0]
    reqs = [c for c in res.columns if c.startswith("req_")]
    assert len(reqs) == 8 and all(isinstance(row[c], bool) for c in reqs)
    assert row["req_time_to_full_override_s"] and row["time_to_full_override_s"] == pytest.approx(3.0, abs=0.05)
    # a longer reaction delay costs phase margin in the shared heading loop
    pm = res.column("shared_loop_min_phase_margin_deg")
    assert pm[1] < pm[0]
    report = (tmp_path / "out" / "report.md").read_text()
    assert "## Pass/fail metrics" in report and "## Failure maps" in report
    # one case rerun alone with the command gives the campaign's summary, bit for bit
    case = tmp_path / "out" / "cases" / row["case_id"]
    status = main(["override-timing", "--scenario", str(case / "scenario.yaml"), "--out", str(tmp_path / "one")])
    assert status == (0 if row["all_pass"] else 1)
    alone = json.loads((tmp_path / "one" / "summary.json").read_text())
    assert alone == json.loads((case / "summary.json").read_text())["summary"]
    assert (tmp_path / "one" / "timing.json").is_file()


def test_override_timing_case_rerun_refuses_tuning_flags_and_names_bad_keys(tmp_path, capsys):
    case = tmp_path / "scenario.yaml"
    case.write_text("rate_hz: 20.0\nseed: 0\noperator: {reaction_delay_s: 0.4}\n")
    assert main(["override-timing", "--scenario", str(case), "--rate", "10", "--out", str(tmp_path / "a")]) == 2
    assert "drop --rate" in capsys.readouterr().err and not (tmp_path / "a").exists()
    case.write_text("rate_hz: 20.0\noperator: {reaction_delay: 0.4}\n")
    assert main(["override-timing", "--scenario", str(case), "--out", str(tmp_path / "b")]) == 2
    err = capsys.readouterr().err
    assert "scenario.yaml" in err and "operator.reaction_delay" in err and not (tmp_path / "b").exists()


def test_demo_runner_lean_case_keeps_only_logs(tmp_path):
    from pathlib import Path
    base = Path(__file__).resolve().parents[2] / "scenarios" / "demo_harbour.yaml"
    spec = CampaignSpec.build(name="demo1", base=base, runner="demo", vary={"selector.name": ["oracle"]},
                              metrics=["choice_id", "event_order_ok", "min_hazard_distance_m"])
    res = run_campaign(spec, tmp_path / "out", workers=1, progress=False, keep_logs=True, report=False)
    row = res.rows[0]
    assert row["status"] == "ok" and row["event_order_ok"] is True
    assert row["choice_id"] == 2                      # the oracle turns away from the fire (docs/hil.md)
    case = tmp_path / "out" / "cases" / row["case_id"]
    assert sorted(p.name for p in case.iterdir()) == ["events.json", "log.csv", "scenario.yaml", "summary.json"]
    rec = json.loads((case / "summary.json").read_text())
    assert rec["summary"]["outputs"] == {} and rec["summary"]["selector"] == "oracle"


def test_cosim_runner_case_reruns_from_its_own_folder(tmp_path):
    """The cosim runner (native FMUs on fmpy): with --keep-logs a case keeps the FMUs its system.yaml names,
    and the co-simulation of that system, run again from the case folder, gives the case's track."""
    import csv
    from pathlib import Path

    from hil.fmi.cosim.scenario import load_cosim_scenario, run_scenario
    from hil.fmi.cosim.system import load_system
    spec = CampaignSpec.build(name="cs", base=DP_HOLD, runner="cosim", set={"duration_s": 3.0},
                              vary={"seed": [1, 2]}, metrics=METRICS, options={"supervisor": False})
    res = run_campaign(spec, tmp_path / "out", workers=1, progress=False, keep_logs=True, report=False)
    assert res.counts == {"ok": 2, "failed": 0, "incomplete": 0}
    for row in res.rows:
        case = tmp_path / "out" / "cases" / row["case_id"]
        system = load_system(case / "system.yaml")
        fmus = [system.fmu_path(c) for c in system.components]
        assert len(fmus) == 2 and all(f.is_file() and f.parent == case / "fmus" for f in fmus)
        log, info = run_scenario(load_cosim_scenario(case / "scenario.yaml"), system, "fmpy", progress=False)
        assert info["complete"]
        with open(case / "log.csv", newline="") as fh:
            kept = list(csv.DictReader(fh))
        assert len(kept) == len(log)
        for name in ("north", "east", "psi"):
            assert [float(r[name]) for r in kept] == pytest.approx(list(log[name]), abs=1e-9), name
    assert res.rows[0]["dp_position_error_rms_m"] != res.rows[1]["dp_position_error_rms_m"]   # seeds differ
