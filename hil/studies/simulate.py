"""One closed-loop scenario run and its outputs: the core of ``semantic-lookout simulate`` and of campaign cases.

Besides the scenario format of :mod:`hil.loop.scenario`, a scenario mapping
given to :func:`split_setup` may carry a ``tuning`` section (what the tuning
studies vary that the scenario format does not hold)::

    tuning:
      thruster_lost: 2          # 1-based thruster whose thrust is 0 from the start (0 or null: intact)
      allocation:               # allocation.AzimuthAllocator weights (keys left out keep their defaults)
        thrust_weight: 1.0
        dp_thrust_weight: 4.0
        azimuth_weight: 0.5
        pull_weight: 0.3
        slack_l2: 100.0

Two engines run a scenario: ``python`` (:class:`hil.loop.closed_loop.ClosedLoop`)
and ``native`` (:mod:`hil.fmi.native_loop`: the native MotionControl and
Vessel C code in one compiled library, one call per run, for scenarios
without a lost thruster; wind with the DP feed-forward needs a native
MotionControl with wind inputs).
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hil.loop.closed_loop import ClosedLoop, ClosedLoopError
from hil.loop.log import dp_window_errors, write_results
from hil.views.plots import write_plots
from vessel_model.angles import wrap_angle
from vessel_model.config import ConfigError, reject_unknown

__all__ = ["simulate", "Setup", "split_setup", "ENGINES", "ALLOCATION_WEIGHTS", "extra_metrics",
           "EXTRA_METRICS", "deep_merge", "PROPELLER_DIAMETER_M"]

ENGINES = ("python", "native")
#: The allocator weights a ``tuning.allocation`` section may set (keyword arguments of AzimuthAllocator).
ALLOCATION_WEIGHTS = ("thrust_weight", "dp_thrust_weight", "azimuth_weight", "pull_weight", "slack_l1",
                      "slack_l2")
SETUP_KEYS = ("thruster_lost", "allocation")
#: The metrics :func:`extra_metrics` adds to a summary.
EXTRA_METRICS = ("dp_position_error_p95_m", "dp_heading_error_p95_deg", "dp_heading_error_max_deg",
                 "power_mean_w", "power_max_w", "thrust_mean_n", "azimuth_travel_deg")
#: Propeller diameter of the ideal actuator-disc power estimate [m] (milliAmpere1's pods; an assumption).
PROPELLER_DIAMETER_M = 0.3
WATER_DENSITY = 1025.0


@dataclass(frozen=True)
class Setup:
    """The ``tuning`` section of a scenario mapping: a lost thruster (0-based, or None) and allocator weights."""

    thruster_lost: int | None = None
    allocation: dict = field(default_factory=dict)

    @property
    def default(self) -> bool:
        return self.thruster_lost is None and not self.allocation


def split_setup(data: dict, source: str = "scenario.yaml") -> tuple:
    """``(scenario mapping without 'tuning', Setup)``; ConfigError names the file and key."""
    sc = copy.deepcopy(dict(data))
    sec = sc.pop("tuning", None)
    if sec is None:
        return sc, Setup()
    if not isinstance(sec, dict):
        raise ConfigError(source, "tuning", f"expected a mapping with {list(SETUP_KEYS)}, got {sec!r}")
    reject_unknown(sec, SETUP_KEYS, source, "tuning.")
    lost = sec.get("thruster_lost")
    if lost is not None and (isinstance(lost, bool) or not isinstance(lost, int) or lost < 0):
        raise ConfigError(source, "tuning.thruster_lost", f"expected a thruster number 1..n (0 or null: intact), "
                                                          f"got {lost!r}")
    alloc = sec.get("allocation") or {}
    if not isinstance(alloc, dict):
        raise ConfigError(source, "tuning.allocation", f"expected a mapping of {list(ALLOCATION_WEIGHTS)}, "
                                                       f"got {alloc!r}")
    reject_unknown(alloc, ALLOCATION_WEIGHTS, source, "tuning.allocation.")
    weights = {}
    for k, v in alloc.items():
        if v is None and k == "dp_thrust_weight":
            weights[k] = None
            continue
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise ConfigError(source, f"tuning.allocation.{k}", f"expected a finite number >= 0, got {v!r}")
        weights[k] = float(v)
    return sc, Setup(thruster_lost=None if not lost else int(lost) - 1, allocation=weights)


def check_setup(setup: Setup, scenario, source: str = "scenario.yaml") -> None:
    """The setup against the scenario's vessel (thruster number in range)."""
    n = scenario.params().thrusters.n
    if setup.thruster_lost is not None and not 0 <= setup.thruster_lost < n:
        raise ConfigError(source, "tuning.thruster_lost", f"expected 1..{n} (0 or null: intact), "
                                                          f"got {setup.thruster_lost + 1}")


def deep_merge(base: dict, override: dict) -> dict:
    """A copy of ``base`` with ``override`` merged in (mappings recursively, everything else replaced)."""
    out = copy.deepcopy(dict(base))
    for k, v in override.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def extra_metrics(log, scenario, params) -> dict:
    """Figures a DP engineer tunes against, beyond :func:`hil.loop.log.summarize`.

    - ``dp_position_error_p95_m``, ``dp_heading_error_p95_deg``, ``dp_heading_error_max_deg`` (DP scenarios;
      else None): 95th percentile of the true position distance and |heading error| to the set-point, and
      the largest |heading error|, over the last 60 s (the window of ``dp_position_error_rms_m``);
    - ``power_mean_w``, ``power_max_w``: ideal actuator-disc power of the actual thrusts,
      sum |f_i|^1.5 / sqrt(2 rho A) with A the disc of a :data:`PROPELLER_DIAMETER_M` propeller, mean over the
      run and its largest step value (a consistent power figure for comparing tunings, not a motor rating);
    - ``thrust_mean_n``: mean of sum |f_i| over the run;
    - ``azimuth_travel_deg``: total azimuth angle turned by all thrusters (actual), a wear figure.
    """
    n = params.thrusters.n
    rows = len(log)
    out = {k: None for k in EXTRA_METRICS}
    if not rows:
        return out
    f = np.column_stack([log[f"f{i}"] for i in range(1, n + 1)])
    a = np.column_stack([log[f"a{i}"] for i in range(1, n + 1)])
    disc = math.pi * PROPELLER_DIAMETER_M ** 2 / 4.0
    power = (np.abs(f) ** 1.5).sum(axis=1) / math.sqrt(2.0 * WATER_DENSITY * disc)
    out["power_mean_w"] = float(power.mean())
    out["power_max_w"] = float(power.max())
    out["thrust_mean_n"] = float(np.abs(f).sum(axis=1).mean())
    out["azimuth_travel_deg"] = float(np.degrees(np.abs(wrap_angle(np.diff(a, axis=0))).sum())) if rows > 1 else 0.0
    window = dp_window_errors(log, scenario) if scenario.is_dp else None
    if window is not None:
        dist, dpsi = window[0], np.abs(window[1])
        out["dp_position_error_p95_m"] = float(np.percentile(dist, 95))
        out["dp_heading_error_p95_deg"] = float(np.percentile(dpsi, 95))
        out["dp_heading_error_max_deg"] = float(dpsi.max())
    return out


def simulate(scenario, out=None, *, plots: bool = True, progress: bool = True, engine: str = "python",
             setup: Setup | None = None, extra: bool = False, loop: ClosedLoop | None = None) -> dict:
    """Run ``scenario`` in the closed loop; the core of this command (and of campaign cases).

    Parameters
    ----------
    scenario : hil.loop.scenario.Scenario
    out : path, optional
        Output directory for ``log.csv``, ``summary.json`` and (``plots``) the PNGs; None writes nothing.
    plots : bool
        Write the PNG plots (complete runs only).
    progress : bool
        tqdm bar over the steps (python engine).
    engine : str
        ``python`` or ``native`` (see the module docstring; ConfigError when the native engine cannot run
        the scenario).
    setup : Setup, optional
        Allocator weights (the ``tuning`` section) for the native engine; the python engine takes them (and a
        lost thruster) in ``loop`` (:func:`hil.studies.tuning.runner.build_loop`).
    extra : bool
        Add :func:`extra_metrics` to the summary.
    loop : ClosedLoop, optional
        The Python loop to run (default: ``ClosedLoop(scenario)``).

    Returns
    -------
    dict
        :func:`hil.loop.log.summarize` of the run; ``complete`` is False (with ``error``) when a step failed.
    """
    setup = setup or Setup()
    if engine not in ENGINES:
        raise ConfigError(scenario.source, "engine", f"expected one of {list(ENGINES)}, got {engine!r}")
    if engine == "native":
        # deferred: the native loop compiles C on first use (gcc, cffi)
        from hil.fmi.native_loop import run_native

        log, summary, params = run_native(scenario, setup)
    else:
        if loop is None:
            if not setup.default:
                raise ValueError("simulate: a non-default setup needs its loop (hil.studies.tuning.runner.build_loop)")
            loop = ClosedLoop(scenario)
        params = loop.params
        try:
            loop.run(progress=progress)
        except ClosedLoopError as exc:
            summary = loop.summary(complete=False, error=str(exc))
            if extra:
                summary.update(extra_metrics(loop.log, scenario, params))
            if out is not None:
                write_results(out, loop.log, summary)
            return summary
        log, summary = loop.log, loop.summary(complete=True)
    if extra:
        summary.update(extra_metrics(log, scenario, params))
    if out is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
        if plots and summary.get("complete", True):
            write_plots(out, log, scenario, params)
        write_results(out, log, summary)
    return summary

