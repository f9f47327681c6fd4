"""Helpers of the campaign tests: campaign files on the real dp_hold scenario, and a runner that raises."""
from __future__ import annotations

from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
DP_HOLD = ROOT / "scenarios" / "dp_hold.yaml"
METRICS = ["dp_position_error_rms_m", "dp_heading_error_rms_deg", "thrust_limit_violations"]


def write_campaign(path: Path, **over) -> Path:
    """A short dp_hold campaign file (6 cases of 6 s by default); ``over`` replaces top-level keys."""
    data = {"name": "dp_short", "base": str(DP_HOLD), "runner": "simulate", "sampling": "grid",
            "set": {"duration_s": 6.0},
            "vary": {"current.speed_m_s": [0.0, 0.15, 0.3], "seed": {"values": [1, 2]}},
            "metrics": METRICS}
    data.update(over)
    data = {k: v for k, v in data.items() if v is not None}
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def run_flaky(scenario, case_dir, keep_logs):
    """The simulate runner, except that seed 2 raises: a case that fails for real."""
    if scenario.get("seed") == 2:
        raise RuntimeError("thruster 3 driver fault (injected for seed 2)\nsecond line")
    from hil.studies.campaign.runners import run_simulate
    return run_simulate(scenario, case_dir, keep_logs)


def check_flaky(scenario, source):
    from hil.studies.campaign.runners import check_simulate
    check_simulate(scenario, source)


def run_crashing(scenario, case_dir, keep_logs):
    """The simulate runner, except that seed 2 kills its worker process while the file named by
    ``$LOOKOUT_TEST_CRASH_MARKER`` exists: a lost worker, not an exception."""
    import os
    marker = os.environ.get("LOOKOUT_TEST_CRASH_MARKER")
    if scenario.get("seed") == 2 and marker and Path(marker).exists():
        os._exit(3)
    from hil.studies.campaign.runners import run_simulate
    return run_simulate(scenario, case_dir, keep_logs)
