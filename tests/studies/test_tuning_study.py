"""Tuning studies (hil.studies.tuning): optimum of a toy runner, resume, failed trials, bad input, best.yaml."""
from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import pytest
import yaml

import tuning_fixtures as tf
from hil.cli import main
from hil.studies.campaign.spec import set_path
from hil.studies.tuning import load_study, run_study
from vessel_model.config import ConfigError

ROOT = Path(__file__).resolve().parents[2]


def _spec(tmp_path, **over):
    return load_study(data=tf.toy_study(**over), base_dir=tmp_path)


def test_toy_study_finds_the_known_optimum(tmp_path):
    cons = [{"metric": "cost", "aggregate": "mean", "max": 10.0, "relative": True}]
    res = run_study(_spec(tmp_path, constraints=cons), tmp_path / "out", trials=40, progress=False,
                    log=lambda m: None)
    best = res.best.params
    assert abs(best["x"] - tf.OPTIMUM["x"]) < 0.1
    assert abs(math.log10(best["y"]) - math.log10(tf.OPTIMUM["y"])) < 0.15
    rows = list(csv.DictReader((tmp_path / "out" / "trials.csv").open()))
    assert len(rows) == 40
    # the best trial's objective is the mean of its per-case losses
    row = next(r for r in rows if int(r["trial"]) == res.best.number)
    cases = [float(v) for k, v in row.items() if k.endswith(".loss")]
    assert len(cases) == 3 and math.isclose(float(row["mean(loss)"]), sum(cases) / 3, rel_tol=1e-12)
    over = yaml.safe_load((tmp_path / "out" / "best.yaml").read_text())
    assert over == {"x": best["x"], "y": best["y"]}
    # held-out: other conditions (other c values), best better than the shipped x = 0, y = 1
    ho = res.held_out
    assert ho["best"].ok and ho["shipped"].ok and ho["shipped"].violations == [pytest.approx(-9.0 * ho[
        "shipped"].constraints[0])]
    assert ho["best"].objectives[0] < ho["shipped"].objectives[0]
    assert {c["conditions"]["c"] for c in ho["best"].cases}.isdisjoint(
        {c["conditions"]["c"] for c in res.shipped.cases})
    report = (tmp_path / "out" / "report.md").read_text()
    assert "Held-out conditions" in report and (tmp_path / "out" / "convergence.png").stat().st_size > 1000


def test_resume_continues_the_same_study_without_repeating_trials(tmp_path):
    spec = _spec(tmp_path)
    out = tmp_path / "out"
    first = run_study(spec, out, trials=8, progress=False, log=lambda m: None, held_out=False)
    params = [t.params for t in first.study.get_trials()]
    with pytest.raises(ValueError, match="--resume to continue"):
        run_study(spec, out, trials=12, progress=False, log=lambda m: None)
    tf.CALLS["n"] = 0
    second = run_study(spec, out, trials=12, resume=True, progress=False, log=lambda m: None, held_out=False)
    trials = second.study.get_trials()
    assert len(trials) == 12 and second.ran == 4
    assert [t.params for t in trials[:8]] == params          # the first 8 are the stored ones, not rerun
    assert tf.CALLS["n"] == 4 * 3                            # 4 new trials x 3 conditions, nothing else
    tf.CALLS["n"] = 0
    again = run_study(spec, out, trials=12, resume=True, progress=False, log=lambda m: None, held_out=False)
    assert again.ran == 0 and tf.CALLS["n"] == 0
    fresh = run_study(spec, out, trials=3, fresh=True, progress=False, log=lambda m: None, held_out=False)
    assert len(fresh.study.get_trials()) == 3


def test_a_failing_case_is_a_failed_trial_not_a_crash(tmp_path):
    spec = _spec(tmp_path, parameters={"x": {"low": 0.85, "high": 1.0}, "y": {"low": 1.0, "high": 3.0}})
    res = run_study(spec, tmp_path / "out", trials=10, progress=False, log=lambda m: None)
    rows = list(csv.DictReader((tmp_path / "out" / "trials.csv").open()))
    failed = [r for r in rows if r["state"] == "failed"]
    assert failed and all("toy plant diverged" in r["error"] for r in failed)
    assert res.counts["failed"] == len(failed) and res.counts["complete"] == 10 - len(failed)


@pytest.mark.parametrize("change, key, words", [
    ({"parameters": {"z": {"low": 0, "high": 1}}}, "parameters.z", "unknown key"),
    ({"parameters": {"c": {"low": 0, "high": 1}}}, "parameters.c", "fixed by the condition set"),
    ({"parameters": {"duration_s": {"low": 1, "high": 2}}}, "parameters.duration_s", "describes the condition"),
    ({"parameters": {"x": {"low": 1.0, "high": 1.0}}}, "parameters.x", "empty range"),
    ({"parameters": {"x": {"low": 0.0, "high": float("inf")}}}, "parameters.x.high", "finite"),
    ({"parameters": {"y": {"low": 0.0, "high": 1.0, "log": True}}}, "parameters.y.low", "log scale"),
    ({"parameters": {"x": {"choices": []}}}, "parameters.x.choices", "non-empty"),
    ({"objectives": [{"metric": "los", "aggregate": "mean"}]}, "objectives.0.metric", "does not produce 'los'"),
    ({"objectives": [{"metric": "loss", "aggregate": "p101"}]}, "objectives.0.aggregate", "percentile"),
    ({"constraints": [{"metric": "cost", "max": 1, "min": 0}]}, "constraints.0", "exactly one bound"),
])
def test_bad_study_files_name_file_and_key(tmp_path, change, key, words):
    with pytest.raises(ConfigError) as e:
        _spec(tmp_path, **change)
    assert e.value.key == key and words in str(e.value)


def test_cli_bad_input_exits_2_with_one_line_before_anything_runs(tmp_path, capsys):
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(tf.toy_study(parameters={"z": {"low": 0, "high": 1}})))
    tf.CALLS["n"] = 0
    assert main(["tune", "study", str(f), "--out", str(tmp_path / "o"), "--workers", "1", "--quiet"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "parameters.z" in err[0] and str(f) in err[0]
    assert tf.CALLS["n"] == 0 and not (tmp_path / "o").exists()


def test_impossible_constraint_is_reported_with_the_closest_trial(tmp_path, capsys):
    f = tmp_path / "s.yaml"
    f.write_text(yaml.safe_dump(tf.toy_study(constraints=[{"metric": "cost", "aggregate": "max", "max": 0.05}],
                                             trials=6)))
    assert main(["tune", "study", str(f), "--out", str(tmp_path / "o"), "--workers", "1", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "no trial meets the constraints; closest: trial" in err and "max(cost) <= 0.05" in err
    assert not (tmp_path / "o" / "best.yaml").exists()
    assert "No trial meets the constraints" in (tmp_path / "o" / "report.md").read_text()


def test_best_yaml_applied_to_simulate_reproduces_the_trial(tmp_path):
    study = {"name": "dp_short", "runner": "tuning", "sampler": "random", "seed": 0, "trials": 2,
             "parameters": {"control.dp_design.surge.bandwidth_rad_s": {"low": 0.08, "high": 0.3, "log": True},
                            "control.dp_design.yaw.damping": {"low": 0.7, "high": 1.3}},
             "conditions": {"base": str(ROOT / "scenarios" / "dp_hold.yaml"), "set": {"duration_s": 15.0},
                            "sampling": "random", "n": 1, "seed": 4,
                            "vary": {"current.from_deg": {"uniform": [0.0, 360.0]}}},
             "objectives": [{"metric": "dp_position_error_p95_m", "aggregate": "mean"}],
             "constraints": [{"metric": "power_mean_w", "aggregate": "mean", "max": 2.0, "relative": True}]}
    spec = load_study(data=study, base_dir=tmp_path)
    res = run_study(spec, tmp_path / "out", progress=False, log=lambda m: None, held_out=False)
    best = res.best
    case = best.user_attrs["cases"][0]
    # the condition's scenario as written, without the tuned keys, then simulate with --override best.yaml
    (label, c0), = spec.cases({})
    scen = c0.scenario
    for k, v in c0.params.items():
        set_path(scen, k, v)
    (tmp_path / "cond.yaml").write_text(yaml.safe_dump(scen))
    assert main(["simulate", str(tmp_path / "cond.yaml"), "--override", str(tmp_path / "out" / "best.yaml"),
                 "--out", str(tmp_path / "sim"), "--no-plots", "--quiet", "--tuning-metrics"]) == 0
    summary = json.loads((tmp_path / "sim" / "summary.json").read_text())
    for m, v in case["metrics"].items():
        assert summary[m] == v, m
