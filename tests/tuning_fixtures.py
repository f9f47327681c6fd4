"""Helpers of the tuning tests: a toy runner with a known optimum, and study mappings."""
from __future__ import annotations

import math

from vessel_model.config import ConfigError, reject_unknown

#: Calls of toy_runner in this process (resume tests count them).
CALLS = {"n": 0}
OPTIMUM = {"x": 0.3, "y": 2.0}


def toy_runner(scenario, case_dir, keep_logs):
    """loss = (x - 0.3)^2 + (log10 y - log10 2)^2 + 0.1 c (c: the condition); x > 0.9 raises (a failing case)."""
    CALLS["n"] += 1
    x, y, c = float(scenario["x"]), float(scenario["y"]), float(scenario["c"])
    if x > 0.9:
        raise RuntimeError(f"toy plant diverged at x = {x}")
    loss = (x - OPTIMUM["x"]) ** 2 + (math.log10(y) - math.log10(OPTIMUM["y"])) ** 2 + 0.1 * c
    return {"complete": True, "loss": loss, "cost": x * x + y, "c_seen": c}


def check_toy_runner(scenario, source):
    reject_unknown(scenario, ("name", "x", "y", "c"), source)
    if not isinstance(scenario.get("c"), (int, float)):
        raise ConfigError(source, "c", f"expected a number, got {scenario.get('c')!r}")


toy_runner.campaign_metrics = ("loss", "cost", "c_seen")


def toy_study(**over) -> dict:
    data = {"name": "toy", "runner": "tuning_fixtures:toy_runner", "sampler": "tpe", "seed": 3, "trials": 30,
            "parameters": {"x": {"low": -1.0, "high": 1.0}, "y": {"low": 0.1, "high": 10.0, "log": True}},
            "conditions": {"base": {"name": "toy", "x": 0.0, "y": 1.0, "c": 0.0}, "sampling": "random", "n": 3,
                           "seed": 1, "vary": {"c": {"uniform": [0.0, 1.0]}}},
            "objectives": [{"metric": "loss", "aggregate": "mean", "direction": "minimize"}]}
    data.update(over)
    return data
