"""Capability screen of a condition set: is each condition's mean wind inside the Level 1 envelope?

A tuning condition should be one the vessel can hold at all: a mean wind
above the static (DNV-ST-0111 Level 1 style) limit of
:class:`allocation.capability.StaticCapability` for its direction, current
and thruster failure drifts off with any gains, and one such case decides a
mean over the set. The study key ``within_capability`` screens both sets::

    within_capability: true                     # utilisation 0.8, refill
    within_capability: {utilisation: 0.8, refill: true}

For each case, at the DP set-point heading: the wind wrench at 1 m/s from the
wind's direction relative to the bow, the current wrench of the case's own
current (its own direction, not co-linear with the wind as in the capability
plot), the usable thrust with ``tuning.thruster_lost`` at zero. The case is
inside when ``wind.speed_m_s <= V_max``. Dropped cases are kept with their
limit (the study's report lists them); with ``refill`` a sampled set draws
further samples (seed + 7919 k) until it has ``n`` cases inside again.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import numpy as np

from allocation.capability import (DEFAULT_UTILISATION, StaticCapability, current_wrench_at_rest,
                                   environment_terms, failure_radii)
from vessel_model.config import ConfigError, reject_unknown

__all__ = ["CapabilityScreen", "ScreenedCase", "parse_screen", "SCREEN_KEYS", "REFILL_SEED_STEP", "MAX_ROUNDS"]

SCREEN_KEYS = ("utilisation", "refill")
#: Seed offset between refill draws.
REFILL_SEED_STEP = 7919
#: Draws of a sampled set before a screen gives up (ConfigError).
MAX_ROUNDS = 20


def parse_screen(value, src: str) -> dict | None:
    """``within_capability``: false/absent -> None; true or a mapping -> ``{utilisation, refill}``."""
    if value is None or value is False:
        return None
    if value is True:
        value = {}
    if not isinstance(value, Mapping):
        raise ConfigError(src, "within_capability", f"expected true, false or a mapping with {list(SCREEN_KEYS)}, "
                                                    f"got {value!r}")
    reject_unknown(value, SCREEN_KEYS, src, "within_capability.")
    u = value.get("utilisation", DEFAULT_UTILISATION)
    if isinstance(u, bool) or not isinstance(u, (int, float)) or not (0.0 < float(u) <= 1.0):
        raise ConfigError(src, "within_capability.utilisation", f"expected a share in (0, 1], got {u!r}")
    refill = value.get("refill", True)
    if not isinstance(refill, bool):
        raise ConfigError(src, "within_capability.refill", f"expected true or false, got {refill!r}")
    return {"utilisation": float(u), "refill": refill}


@dataclass(frozen=True)
class ScreenedCase:
    """The screen's verdict on one case: mean wind, its Level 1 limit [m/s], the failure, inside or not."""

    label: str
    conditions: dict
    wind_m_s: float
    limit_m_s: float
    wind_rel_deg: float
    condition: str
    inside: bool

    def as_dict(self) -> dict:
        return {"label": self.label, "conditions": self.conditions, "wind_m_s": self.wind_m_s,
                "limit_m_s": self.limit_m_s, "wind_relative_deg": self.wind_rel_deg,
                "failure": self.condition, "inside": self.inside}


class CapabilityScreen:
    """Level 1 limit of resolved scenario mappings (one solver per vessel file, verdicts cached)."""

    def __init__(self, utilisation: float = DEFAULT_UTILISATION):
        self.utilisation = float(utilisation)
        self._solvers: dict = {}
        self._cache: dict = {}

    def _solver(self, scenario):
        key = scenario.vessel_file
        if key not in self._solvers:
            self._solvers[key] = StaticCapability(scenario.params(), utilisation=self.utilisation)
        return self._solvers[key]

    def judge(self, label: str, case) -> ScreenedCase:
        """The verdict on a campaign :class:`~hil.studies.campaign.Case` (its resolved scenario)."""
        from hil.loop.scenario import Scenario
        from hil.studies.simulate import split_setup

        data, setup = split_setup(case.scenario, "scenario.yaml")
        sc = Scenario.from_dict(data, source="scenario.yaml")
        heading = sc.control.setpoint[2] if sc.control.setpoint is not None else math.radians(sc.initial.heading_deg)
        wind = sc.wind
        v = float(wind.speed_m_s) if wind is not None else 0.0
        w_dir = math.radians(wind.from_deg) if wind is not None else 0.0
        rel = math.remainder(w_dir - heading, 2.0 * math.pi)
        cur = sc.current
        c_rel = math.remainder(math.radians(cur.from_deg) - heading, 2.0 * math.pi)
        lost = setup.thruster_lost
        cond = "intact" if lost is None else f"thruster_{lost + 1}_lost"
        key = (sc.vessel_file, round(rel, 9), round(c_rel, 9), float(cur.speed_m_s), cond)
        if key not in self._cache:
            solver = self._solver(sc)
            params = solver.params
            a, _ = environment_terms(params, np.array([rel]), 0.0)
            c = current_wrench_at_rest(params, c_rel, float(cur.speed_m_s))
            r = failure_radii(params, cond, self.utilisation)
            self._cache[key] = solver.solve(rel, a[0], c, r).max_wind_m_s
        limit = float(self._cache[key])
        return ScreenedCase(label=label, conditions=dict(case.params), wind_m_s=v, limit_m_s=limit,
                            wind_rel_deg=math.degrees(rel), condition=cond, inside=v <= limit)
