"""The tuning runner: one condition of a study as a campaign case (``runner: tuning``).

The case's scenario is an ordinary closed-loop scenario plus the optional
``tuning`` section of :mod:`hil.studies.simulate` (a lost thruster, allocator
weights); the runner returns the summary of ``simulate`` plus
:func:`hil.studies.simulate.extra_metrics` (p95 errors, power, azimuth
travel). Option ``engine``: ``python`` (default) or ``native`` (the compiled
loop of :mod:`hil.fmi.native_loop`).
"""
from __future__ import annotations

from pathlib import Path

from hil.loop.closed_loop import ClosedLoop, reconfigured_loop
from hil.loop.log import SUMMARY_KEYS
from hil.loop.scenario import Scenario
from hil.studies.simulate import ENGINES, EXTRA_METRICS, Setup, check_setup, simulate, split_setup
from vessel_model.config import ConfigError

__all__ = ["run_case", "check_run_case", "build_loop", "run_scenario", "METRICS", "RUNNER"]

RUNNER = "tuning"
#: Every metric the runner returns (numbers; DP-only ones are None on path scenarios and the reverse).
METRICS = tuple(dict.fromkeys(
    [k for k in SUMMARY_KEYS if k not in ("scenario", "complete", "real_time_factor")]
    + ["dp_position_error_max_m", "path_deviation_rms_m", "path_deviation_max_m", "cross_track_max_m",
       "path_finished_at_s", "allocation_infeasible_steps", "allocation_infeasible_transit_steps",
       "allocation_infeasible_dp_steps", "allocation_infeasible_at_limit_steps", "allocation_shortfall_max",
       "allocation_failures", *EXTRA_METRICS]))


def _load(scenario: dict, source: str, engine: str, check_engine: bool = True):
    if engine not in ENGINES:
        raise ConfigError(source, "options.engine", f"expected one of {list(ENGINES)}, got {engine!r}")
    data, setup = split_setup(scenario, source)
    sc = Scenario.from_dict(data, source=source)
    check_setup(setup, sc, source)
    if engine == "native" and check_engine:
        # deferred: the native loop's checks import its C build helpers
        from hil.fmi.native_loop import check_native

        check_native(sc, setup, source)
    return sc, setup


def build_loop(scenario, setup: Setup | None = None) -> ClosedLoop:
    """The Python closed loop of ``scenario`` with the setup's allocator (weights, lost thruster)."""
    setup = setup or Setup()
    return reconfigured_loop(scenario, setup.thruster_lost, setup.allocation)


def run_scenario(sc, setup: Setup, out=None, *, engine: str = "python", plots: bool = False,
                 progress: bool = False, extra: bool = True) -> dict:
    """``simulate`` of ``sc`` with the setup (lost thruster, weights) on ``engine``."""
    loop = None if engine == "native" else build_loop(sc, setup)
    return simulate(sc, out, plots=plots, progress=progress, engine=engine, setup=setup, extra=extra, loop=loop)


def check_run_case(scenario: dict, source: str, engine: str = "python") -> None:
    """Validator: the scenario loader, the ``tuning`` section, and the engine's own limits."""
    _load(scenario, source, engine)


def run_case(scenario: dict, case_dir: Path | None, keep_logs: bool, engine: str = "python") -> dict:
    """``simulate`` of one condition with the extra metrics (``log.csv`` with ``keep_logs``)."""
    # the campaign validated the case with check_run_case before it was queued; the native engine's own
    # refusals (NativeLoop) still hold, without building the loop's parts twice
    sc, setup = _load(scenario, "scenario.yaml", engine, check_engine=False)
    return run_scenario(sc, setup, case_dir if keep_logs else None, engine=engine)


run_case.campaign_options = ("engine",)
run_case.campaign_metrics = METRICS
