"""The campaign's simulate runner on the compiled loop (options: {engine: native}): the Python loop's metrics."""
from __future__ import annotations

from pathlib import Path

import pytest

from hil.studies.campaign import CampaignSpec, run_campaign
from vessel_model.config import ConfigError

ROOT = Path(__file__).resolve().parents[2]
METRICS = ["dp_position_error_rms_m", "dp_heading_error_rms_deg", "thrust_limit_violations"]


def _spec(engine, **over):
    kw = dict(name=f"dp_{engine}", base=ROOT / "scenarios" / "dp_hold.yaml", runner="simulate",
              vary={"current.from_deg": [0.0, 135.0]}, set={"duration_s": 20.0}, metrics=METRICS,
              options={"engine": engine})
    kw.update(over)
    return CampaignSpec.build(**kw)


def test_simulate_runner_native_engine_gives_the_python_metrics(tmp_path):
    nat = run_campaign(_spec("native"), tmp_path / "n", workers=1, progress=False, report=False)
    py = run_campaign(_spec("python"), tmp_path / "p", workers=1, progress=False, report=False)
    assert nat.counts["ok"] == py.counts["ok"] == 2
    for a, b in zip(nat.rows, py.rows):
        for m in METRICS:
            assert a[m] == pytest.approx(b[m], rel=1e-7, abs=1e-9), m
    assert nat.rows[0]["dp_position_error_rms_m"] != nat.rows[1]["dp_position_error_rms_m"]


def test_simulate_runner_refuses_an_unknown_engine_by_name(tmp_path):
    with pytest.raises(ConfigError) as e:
        run_campaign(_spec("fortran"), tmp_path / "f", workers=1, progress=False, report=False)
    assert e.value.key == "options.engine" and "native" in str(e.value)
    assert not (tmp_path / "f").exists()
