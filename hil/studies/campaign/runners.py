"""Campaign runners: one resolved scenario in, a dict of metrics out.

A runner is a function ``fn(scenario: dict, case_dir: Path | None, keep_logs: bool, **options) -> dict``:

- ``scenario``: the resolved scenario mapping of one case (file references
  absolute); the runner validates it with the scenario's own loader;
- ``case_dir``: a scratch directory for files the case keeps (``log.csv``
  and the like; they are copied into ``cases/<case_id>/``), or None when
  ``keep_logs`` is False: the lean path writes nothing;
- the returned dict is the run's summary: every scalar in it can be a
  metric. ``complete: False`` (with ``error`` or ``incomplete_reason``)
  marks a run that did not finish (the case is ``failed`` but keeps its
  metrics); an exception marks the case ``failed`` with its one-line error.

A runner may have a validator ``check(scenario: dict, source: str, **options)``
that raises :class:`~vessel_model.config.ConfigError` for a scenario its
loader rejects: the campaign calls it for every case before any case runs.

Runners are named in :data:`BUILTIN_RUNNERS` by ``module:function`` strings
(imported where the case runs, so Dask workers find them), and more can be
added with :func:`register_runner`; a campaign file may also name any
importable ``module:function`` directly as its ``runner``.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from allocation import AzimuthAllocator
from hil.fmi.cosim.run import check_options, cosim_scenario
from hil.fmi.cosim.scenario import load_cosim_scenario
from hil.hmi import BlendConfig, DockingOperator
from hil.loop import load_demo
from hil.loop.scenario import Scenario
from hil.studies import timing
from hil.studies.demo import run_demo
from hil.studies.simulate import simulate
from vessel_model import limits, milliampere
from vessel_model.config import ConfigError, UsageError, as_int, reject_unknown

__all__ = ["Runner", "register_runner", "get_runner", "runner_names", "BUILTIN_RUNNERS", "resolve_ref"]


@dataclass(frozen=True)
class Runner:
    """A named runner: its function, its optional validator and the options it accepts.

    ``fn``, ``check`` and ``warm`` are callables or ``"module:function"`` strings; ``warm()`` (optional)
    runs once per worker process before its first case (imports, compiled solvers), so the cases do
    not pay it. ``timeout_s``: the default wall-time limit of one case (None: none), for runners that
    call out (a VLM selector waiting on a URL); ``--case-timeout`` replaces it.
    """

    name: str
    fn: object
    check: object = None
    options: tuple = ()
    description: str = ""
    warm: object = None
    timeout_s: float | None = None

    def function(self) -> Callable:
        return resolve_ref(self.fn)

    def validate(self, scenario: dict, source: str, options: dict) -> None:
        """Raise ConfigError when the runner's loader rejects ``scenario``."""
        if self.check is not None:
            resolve_ref(self.check)(scenario, source, **options)

    def check_options(self, options: dict, src: str) -> None:
        for k in options:
            if k not in self.options:
                raise ConfigError(src, f"options.{k}", f"unknown option of runner {self.name!r}; expected one of "
                                                       f"{sorted(self.options)}")


def resolve_ref(ref) -> Callable:
    """A callable from a callable or a ``module:function`` string."""
    if callable(ref):
        return ref
    mod, _, attr = str(ref).partition(":")
    obj = importlib.import_module(mod)
    for part in attr.split("."):
        obj = getattr(obj, part)
    return obj


def callable_ref(obj):
    """``module:qualname`` for an importable function (what a Dask worker imports), else the object."""
    if isinstance(obj, str) or obj is None:
        return obj
    mod = getattr(obj, "__module__", None)
    qual = getattr(obj, "__qualname__", "")
    if mod and mod != "__main__" and "<" not in qual:
        return f"{mod}:{qual}"
    return obj  # pickled by value (cloudpickle) for the workers


# --------------------------------------------------------------------------- simulate

# The warm_* functions import inside on purpose: warming a worker process is importing its stack once.

def warm_closed_loop() -> None:
    """Imports and one allocator build (CasADi) of the closed loop, once per worker process."""
    from hil.loop.closed_loop import ClosedLoop  # noqa: F401

    AzimuthAllocator(milliampere(), 0.05)


def warm_demo() -> None:
    """:func:`warm_closed_loop` plus the demo's perception and selector modules."""
    warm_closed_loop()
    import hil.studies.demo  # noqa: F401
    import lookout.candidates  # noqa: F401
    import lookout.scenes  # noqa: F401
    import lookout.selector  # noqa: F401


def warm_timing() -> None:
    import control  # noqa: F401

    import hil.studies.timing  # noqa: F401


def check_simulate(scenario: dict, source: str, engine: str = "python") -> None:
    from hil.studies.simulate import ENGINES

    sc = Scenario.from_dict(scenario, source=source)
    if engine not in ENGINES:
        raise ConfigError(source, "options.engine", f"expected one of {list(ENGINES)}, got {engine!r}")
    if engine == "native":
        from hil.fmi.native_loop import check_native   # deferred: the compiled loop's build helpers

        check_native(sc, None, source)


def run_simulate(scenario: dict, case_dir: Path | None, keep_logs: bool, engine: str = "python") -> dict:
    """``semantic-lookout simulate [--engine native]`` of one case (no plots; ``log.csv`` with ``keep_logs``)."""
    sc = Scenario.from_dict(scenario, source="scenario.yaml")
    return simulate(sc, case_dir if keep_logs else None, plots=False, progress=False, engine=engine)


# --------------------------------------------------------------------------- demo

def check_demo(scenario: dict, source: str) -> None:
    load_demo(source, scenario)


def run_demo_case(scenario: dict, case_dir: Path | None, keep_logs: bool) -> dict:
    """``semantic-lookout demo --no-plots`` of one case, lean: no plots, no frames, files only with ``keep_logs``.

    The selector, latency and operator come from the scenario's own sections (``selector.name``,
    ``supervisor.latency_s``, ``operator.*``): vary those keys.
    """
    setup = load_demo("scenario.yaml", scenario)
    out = case_dir if keep_logs else None
    return run_demo(setup, out, progress=False, frames=False, plots=False)


# --------------------------------------------------------------------------- cosim

COSIM_OPTIONS = ("engine", "fmu_kind", "algorithm", "supervisor")


def check_cosim(scenario: dict, source: str, engine: str = "fmpy", fmu_kind: str = "native", algorithm=None,
                supervisor: bool = True) -> None:
    try:
        check_options(engine, fmu_kind, algorithm, None)
    except UsageError as exc:
        raise ConfigError(source, "options", str(exc)) from None
    if not isinstance(supervisor, bool):
        raise ConfigError(source, "options.supervisor", f"expected true or false, got {supervisor!r}")
    (check_demo if "scene" in scenario else check_simulate)(scenario, source)


def run_cosim_case(scenario: dict, case_dir: Path | None, keep_logs: bool, engine: str = "fmpy",
                   fmu_kind: str = "native", algorithm=None, supervisor: bool = True) -> dict:
    """``semantic-lookout cosim`` of one case: FMUs built for the case's scenario in a scratch folder.

    Options (the campaign's ``options:``): ``engine`` fmpy | libcosim, ``fmu_kind`` native | python | core,
    ``algorithm`` gauss-seidel | jacobi, ``supervisor`` (three blocks with Supervisor.fmu, default true).
    With ``keep_logs`` the case keeps ``log.csv``, ``system.yaml`` and the FMUs it names (``fmus/``: the
    co-simulation can be run again from the case folder); without, everything is built in a scratch folder
    that is removed.
    """
    import shutil
    import tempfile

    import yaml

    tmp = Path(tempfile.mkdtemp(prefix="cosim-case-"))
    try:
        f = tmp / "scenario.yaml"  # the FMUs bundle the scenario file
        f.write_text(yaml.safe_dump(scenario, sort_keys=False), encoding="utf-8")
        sc = load_cosim_scenario(f)
        keep = keep_logs and case_dir is not None
        out = Path(case_dir) if keep else tmp / "out"
        return cosim_scenario(sc, f, out, engine=engine, fmu_kind=fmu_kind, algorithm=algorithm,
                              supervisor=supervisor, progress=False, fmu_dir=out / "fmus" if keep else tmp / "fmus")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


# --------------------------------------------------------------------------- override timing

TIMING_KEYS = ("name", "description", "rate_hz", "seed", "blend", "operator")
TIMING_OPERATOR_KEYS = ("reaction_delay_s", "steerer")
STEERERS = ("proportional", "damped")


def _timing_setup(scenario: dict, source: str):
    if not isinstance(scenario, dict):
        raise ConfigError(source, None, f"expected a mapping, got {type(scenario).__name__}")
    if not scenario:
        raise ConfigError(source, None, "empty: expected an override-timing case (keys "
                                        f"{list(TIMING_KEYS)}, e.g. the shipped override_timing.yaml)")
    reject_unknown(scenario, TIMING_KEYS, source)
    # the command line's ranges (vessel_model.limits), for a case file as for --rate and the other options
    rate = limits.check_range(scenario.get("rate_hz", 20.0), "rate_hz", *limits.RATE_RANGE_HZ, source, unit="Hz")
    seed = scenario.get("seed", 0)
    as_int(seed, "seed", source)
    blend = scenario.get("blend") or {}
    if not isinstance(blend, dict):
        raise ConfigError(source, "blend", f"expected a mapping, got {blend!r}")
    if "transition_time_s" in blend:
        limits.check_range(blend["transition_time_s"], "blend.transition_time_s", *limits.TRANSITION_TIME_RANGE_S,
                           source, unit="s")
    if "joystick_timeout_s" in blend:
        limits.check_range(blend["joystick_timeout_s"], "blend.joystick_timeout_s", *limits.JOYSTICK_TIMEOUT_RANGE_S,
                           source, unit="s")
    try:
        cfg = BlendConfig.from_dict(blend, source, "blend.")
    except ConfigError:
        raise
    except ValueError as exc:
        raise ConfigError(source, "blend", str(exc)) from None
    if rate * cfg.transition_time_s < 2.0:
        raise ConfigError(source, "rate_hz", f"{rate:g} Hz is too slow for T = {cfg.transition_time_s:g} s: "
                                             "expected at least two control periods per transition")
    op = scenario.get("operator") or {}
    if not isinstance(op, dict):
        raise ConfigError(source, "operator", f"expected a mapping, got {op!r}")
    reject_unknown(op, TIMING_OPERATOR_KEYS, source, "operator.")
    delay = limits.check_range(op.get("reaction_delay_s", 0.4), "operator.reaction_delay_s",
                               *limits.REACTION_DELAY_RANGE_S, source, unit="s")
    steerer = op.get("steerer", "proportional")
    if steerer not in STEERERS:
        raise ConfigError(source, "operator.steerer", f"expected one of {list(STEERERS)}, got {steerer!r}")
    return cfg, rate, seed, delay, steerer


def check_timing(scenario: dict, source: str) -> None:
    _timing_setup(scenario, source)


def run_timing_case(scenario: dict, case_dir: Path | None, keep_logs: bool) -> dict:
    """The ``override-timing`` checks for one blend / rate / operator: the requirements as pass/fail metrics
    (``semantic-lookout override-timing --scenario cases/<id>/scenario.yaml`` reruns one case alone).

    Scenario keys: ``rate_hz`` (control rate), ``seed`` (flicker profile), ``blend`` (the
    :class:`hil.hmi.BlendConfig` keys: ``transition_time_s``, ``threshold``, ``joystick_timeout_s``, ...),
    ``operator.reaction_delay_s`` and ``operator.steerer`` (``proportional``: the pure proportional steerer;
    ``damped``: with the docking operator's yaw-rate damping) of the shared heading loop analysis.
    Metrics: ``req_<requirement>`` (true = pass) and its ``<requirement>`` value for each requirement of
    :func:`hil.studies.timing.timing_report`, ``all_pass``, and over alpha in [0, 1] ``shared_loop_stable``,
    ``shared_loop_min_phase_margin_deg``, ``shared_loop_min_gain_margin_db``, ``shared_loop_slowest_pole``.
    With ``keep_logs`` the case keeps ``timing.json``.
    """
    return timing_case(scenario, "scenario.yaml", case_dir if keep_logs else None)


def timing_case(scenario: dict, source, out_dir: Path | None = None) -> dict:
    """The summary of :func:`run_timing_case` for the mapping ``scenario`` (errors name ``source``);
    writes ``timing.json`` (the report with the linear analysis) into ``out_dir`` when one is given."""
    import json

    cfg, rate, seed, delay, steerer = _timing_setup(scenario, source)
    runs = timing.run_profiles(cfg, rate, seed=seed)
    report = timing.timing_report(runs, cfg, rate)
    fs = cfg.full_scale()
    kw = {"human_rate_gain": DockingOperator.yaw_rate_gain * float(fs[2])} if steerer == "damped" else {}
    lin = timing.shared_heading_analysis(reaction_delay_s=delay, full_scale=fs, **kw)
    out = {"scenario": scenario.get("name", "override_timing"), "complete": True, "all_pass": report["all_pass"]}
    for name, r in report["requirements"].items():
        out[f"req_{name}"] = bool(r["pass"])
        v = r["value"]
        out[name] = bool(v) if isinstance(v, (bool,)) else v
    rows = lin["rows"]
    pms = [r["phase_margin_deg"] for r in rows if r["phase_margin_deg"] is not None]
    gms = [r["gain_margin_db"] for r in rows if r["gain_margin_db"] is not None]
    out.update(shared_loop_stable=all(r["stable"] for r in rows),
               shared_loop_min_phase_margin_deg=min(pms) if pms else None,
               shared_loop_min_gain_margin_db=min(gms) if gms else None,
               shared_loop_slowest_pole=max(r["slowest_pole_real"] for r in rows))
    if out_dir is not None:
        report["linear_analysis"] = lin
        timing.write_json_atomic(Path(out_dir) / "timing.json", report)
    return json.loads(json.dumps(out, default=float))


# --------------------------------------------------------------------------- registry

#: Default case time limits of the runners that call out: the demo's selector may wait on a VLM URL (a
#: demo case takes seconds); a co-simulation case also builds its FMUs (a minute or two on a busy machine).
DEMO_TIMEOUT_S = 600.0
COSIM_TIMEOUT_S = 1800.0

BUILTIN_RUNNERS = {
    "simulate": Runner("simulate", "hil.studies.campaign.runners:run_simulate", "hil.studies.campaign.runners:check_simulate",
                       options=("engine",),
                       description="closed-loop scenario (hil.cli.commands.simulate.simulate)",
                       warm="hil.studies.campaign.runners:warm_closed_loop"),
    "demo": Runner("demo", "hil.studies.campaign.runners:run_demo_case", "hil.studies.campaign.runners:check_demo",
                   description="alert -> fallback -> override demo, no frames (hil.studies.demo.run_demo)",
                   warm="hil.studies.campaign.runners:warm_demo", timeout_s=DEMO_TIMEOUT_S),
    "cosim": Runner("cosim", "hil.studies.campaign.runners:run_cosim_case", "hil.studies.campaign.runners:check_cosim",
                    options=COSIM_OPTIONS, description="FMU co-simulation (hil.cli.commands.cosim.cosim_scenario)",
                    warm="hil.studies.campaign.runners:warm_closed_loop", timeout_s=COSIM_TIMEOUT_S),
    "override-timing": Runner("override-timing", "hil.studies.campaign.runners:run_timing_case",
                              "hil.studies.campaign.runners:check_timing",
                              description="override blend timing requirements and shared-loop margins "
                                          "(hil.studies.timing)", warm="hil.studies.campaign.runners:warm_timing"),
}
_REGISTRY: dict = {}


def register_runner(name: str, fn, check=None, options=(), description: str = "", replace: bool = False,
                    warm=None, timeout_s: float | None = None) -> Runner:
    """Add a runner under ``name`` (``fn``/``check``/``warm``: callables or ``module:function`` strings).

    ``timeout_s``: its default case time limit in seconds (None: none; see :class:`Runner`).

    Register from an importable module (not ``__main__``) so workers started elsewhere import it by name;
    a function defined in a script is shipped to the workers by value.
    """
    if not isinstance(name, str) or not name or ":" in name:
        raise ValueError(f"runner name: expected a non-empty name without ':', got {name!r}")
    if not replace and (name in BUILTIN_RUNNERS or name in _REGISTRY):
        raise ValueError(f"runner {name!r} is already registered (replace=True to override)")
    if timeout_s is not None and (isinstance(timeout_s, bool) or not isinstance(timeout_s, (int, float))
                                  or not timeout_s > 0 or timeout_s == float("inf")):
        raise ValueError(f"timeout_s: expected seconds > 0 or None, got {timeout_s!r}")
    r = Runner(name, callable_ref(fn), callable_ref(check), tuple(options), description, callable_ref(warm),
               None if timeout_s is None else float(timeout_s))
    _REGISTRY[name] = r
    return r


def runner_names() -> list:
    return sorted(set(BUILTIN_RUNNERS) | set(_REGISTRY))


def get_runner(name: str, source: str = "<campaign>") -> Runner:
    """The runner called ``name``, or the function ``module:function`` (ConfigError if neither)."""
    if name in _REGISTRY:
        return _REGISTRY[name]
    if name in BUILTIN_RUNNERS:
        return BUILTIN_RUNNERS[name]
    if ":" in name:
        try:
            fn = resolve_ref(name)
        except (ImportError, AttributeError) as exc:
            raise ConfigError(source, "runner", f"cannot import {name!r}: {exc}") from None
        if not callable(fn):
            raise ConfigError(source, "runner", f"{name!r} is not callable")
        mod, _, attr = name.partition(":")
        module = importlib.import_module(mod)
        check = getattr(module, f"check_{attr}", None)
        warm = getattr(module, f"warm_{attr}", None)
        return Runner(name, name, callable_ref(check) if check else None, tuple(getattr(fn, "campaign_options", ())),
                      warm=callable_ref(warm) if warm else None, timeout_s=getattr(fn, "campaign_timeout_s", None))
    raise ConfigError(source, "runner", f"unknown runner {name!r}; expected one of {runner_names()} or "
                                        "module:function")
