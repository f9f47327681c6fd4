"""Study files: tuned parameters, the condition set, objectives and constraints.

The format (``STUDY.yaml``; relative files are relative to it)::

    name: dp_gusts
    description: free text (optional)
    runner: tuning                 # a campaign runner (default: tuning, hil.studies.tuning.runner)
    options: {engine: python}      # runner options
    sampler: auto                  # auto (tpe for one objective, nsga2 for several) | tpe | cmaes | nsga2 | random
    seed: 0                        # the sampler's seed
    trials: 60                     # default of --trials: the study's total number of trials
    parameters:                    # dotted keys of the scenario (or its tuning section)
      control.dp_design.surge.bandwidth_rad_s: {low: 0.05, high: 0.3, log: true}
      control.dp_design.surge.damping: {low: 0.6, high: 1.4}
      tuning.allocation.azimuth_weight: {low: 0.01, high: 10.0, log: true}
      some.integer.key: {low: 1, high: 8, int: true}
      some.other.key: {choices: [a, b, c]}
    conditions:                    # the campaign format's base, set, sampling, n, seed, vary
      bases: [../dp_hold.yaml]     # or base: one file; the set is bases x sampled conditions
      set: {duration_s: 300.0}
      sampling: lhs
      n: 8
      seed: 1
      vary:
        wind.speed_m_s: {uniform: [5, 12]}
        tuning.thruster_lost: {choice: [0, 2]}
    held_out:                      # optional: what differs for the held-out set (default: seed + 1000)
      seed: 2
      n: 8
    within_capability: true        # optional: drop (and list) cases whose mean wind exceeds the Level 1 limit
                                   # for their direction, current and failure; a sampled set is refilled to n
                                   # ({utilisation: 0.8, refill: true}; hil.studies.tuning.screen)
    objectives:
      - {metric: dp_position_error_p95_m, aggregate: p95, direction: minimize}
    constraints:
      - {metric: thrust_limit_violations, aggregate: max, max: 0}
      - {metric: power_mean_w, aggregate: mean, max: 1.10, relative: true}   # <= 1.10 x the shipped value

``aggregate``: ``mean``, ``max``, ``min``, ``median`` or ``pNN`` (the NN-th
percentile over the condition set). A ``relative`` bound is a factor on the
aggregate of the shipped defaults (the base scenarios without the tuned
keys) over the same condition set.

Keys that describe the condition rather than the controller (``duration_s``,
``dt_s``, ``seed``, ``initial``, ``current``, ``wind``, ``sensors``,
``vessel``, ``control.mode``, ``control.setpoint``, ``control.waypoints``,
``tuning.thruster_lost``) cannot be parameters, nor can keys the condition
set fixes or varies. Errors are :class:`~vessel_model.config.ConfigError`
naming the study file and the key (the CLI exits 2).
"""
from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np
import optuna

from allocation.qp import AllocatorOptions
from guidance.controllers import DPDesign
from guidance.path import DEFAULT_LOOKAHEAD_M
from hil.studies.campaign import CampaignSpec, Case, get_runner, prepare_cases
from hil.studies.campaign.spec import get_path
from hil.studies.tuning.screen import MAX_ROUNDS, REFILL_SEED_STEP, CapabilityScreen, parse_screen
from vessel_model.config import ConfigError, as_int, load_yaml, reject_unknown

__all__ = ["Parameter", "Objective", "Constraint", "StudySpec", "load_study", "SAMPLERS", "FIXED_KEYS",
           "aggregate", "nested", "screen_for"]

TOP_KEYS = ("name", "description", "runner", "options", "sampler", "seed", "trials", "parameters", "conditions",
            "held_out", "objectives", "constraints", "within_capability")
CONDITION_KEYS = ("base", "bases", "set", "sampling", "n", "seed", "vary")
SAMPLERS = ("auto", "tpe", "cmaes", "nsga2", "random")
DIRECTIONS = ("minimize", "maximize")
#: Keys (and their sub-keys) that describe a condition, not a tunable setting.
FIXED_KEYS = ("name", "description", "duration_s", "dt_s", "plant_substeps", "seed", "initial", "current", "wind",
              "sensors", "vessel", "control.mode", "control.setpoint", "control.waypoints", "control.speed_kn",
              "tuning.thruster_lost")
_PCT = re.compile(r"^p(\d{1,2}(\.\d+)?)$")


def aggregate(values, how: str) -> float:
    """``how`` (mean | max | min | median | pNN) of ``values`` (finite numbers)."""
    v = np.asarray(values, dtype=float)
    if how == "mean":
        return float(v.mean())
    if how == "max":
        return float(v.max())
    if how == "min":
        return float(v.min())
    if how == "median":
        return float(np.median(v))
    return float(np.percentile(v, float(_PCT.match(how).group(1))))


def _check_aggregate(how, src, where):
    if how in ("mean", "max", "min", "median"):
        return how
    if isinstance(how, str) and _PCT.match(how) and 0 < float(_PCT.match(how).group(1)) < 100:
        return how
    raise ConfigError(src, where, f"expected mean, max, min, median or pNN (a percentile, e.g. p95), got {how!r}")


def _finite(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


@dataclass(frozen=True)
class Parameter:
    """One tuned key: a float or integer range (optionally log scale) or a choice list."""

    key: str
    low: float | None = None
    high: float | None = None
    log: bool = False
    integer: bool = False
    choices: tuple = ()

    def distribution(self):
        if self.choices:
            return optuna.distributions.CategoricalDistribution(list(self.choices))
        if self.integer:
            return optuna.distributions.IntDistribution(int(self.low), int(self.high), log=self.log)
        return optuna.distributions.FloatDistribution(float(self.low), float(self.high), log=self.log)

    def describe(self) -> str:
        if self.choices:
            return f"one of {list(self.choices)}"
        return f"[{self.low:g}, {self.high:g}]" + (" log" if self.log else "") + (" integer" if self.integer else "")

    @classmethod
    def parse(cls, key, spec, src) -> "Parameter":
        where = f"parameters.{key}"
        if not isinstance(key, str) or not key or any(not s for s in key.split(".")):
            raise ConfigError(src, "parameters", f"expected dotted keys like 'control.lookahead_m', got {key!r}")
        for fixed in FIXED_KEYS:
            if key == fixed or key.startswith(fixed + "."):
                raise ConfigError(src, where, f"'{fixed}' describes the condition, not a tunable setting; vary it in "
                                              "conditions (tunable: control.dp_design.*, control.lookahead_m, "
                                              "tuning.allocation.*, ...)")
        if not isinstance(spec, Mapping):
            raise ConfigError(src, where, f"expected {{low: .., high: ..}} (optional log, int) or {{choices: [..]}}, "
                                          f"got {spec!r}")
        if "choices" in spec:
            reject_unknown(spec, ("choices",), src, where + ".")
            ch = spec["choices"]
            if not isinstance(ch, (list, tuple)) or not ch:
                raise ConfigError(src, where + ".choices", f"expected a non-empty list, got {ch!r}")
            for c in ch:
                if isinstance(c, float) and not math.isfinite(c):
                    raise ConfigError(src, where + ".choices", f"expected finite values, got {c!r}")
                if not (c is None or isinstance(c, (bool, int, float, str))):
                    raise ConfigError(src, where + ".choices", f"expected numbers, strings or booleans, got {c!r}")
            if len(set(map(repr, ch))) != len(ch):
                raise ConfigError(src, where + ".choices", f"duplicate values in {list(ch)!r}")
            return cls(key, choices=tuple(ch))
        reject_unknown(spec, ("low", "high", "log", "int"), src, where + ".")
        lo, hi = spec.get("low"), spec.get("high")
        for name, v in (("low", lo), ("high", hi)):
            if not _finite(v):
                raise ConfigError(src, f"{where}.{name}", f"expected a finite number, got {v!r}")
        if not hi > lo:
            raise ConfigError(src, where, f"empty range: expected low < high, got low {lo!r}, high {hi!r}")
        log = spec.get("log", False)
        integer = spec.get("int", False)
        for name, v in (("log", log), ("int", integer)):
            if not isinstance(v, bool):
                raise ConfigError(src, f"{where}.{name}", f"expected true or false, got {v!r}")
        if log and not lo > 0:
            raise ConfigError(src, f"{where}.low", f"log scale: expected low > 0, got {lo!r}")
        if integer and not (float(lo).is_integer() and float(hi).is_integer()):
            raise ConfigError(src, where, f"int: expected integer bounds, got low {lo!r}, high {hi!r}")
        return cls(key, float(lo), float(hi), log, integer)


@dataclass(frozen=True)
class Objective:
    metric: str
    aggregate: str = "mean"
    direction: str = "minimize"

    @property
    def label(self) -> str:
        return f"{self.aggregate}({self.metric})"


@dataclass(frozen=True)
class Constraint:
    """``aggregate(metric) <= max`` or ``>= min`` (``relative``: the bound times the shipped defaults' value)."""

    metric: str
    aggregate: str = "max"
    max: float | None = None
    min: float | None = None
    relative: bool = False

    @property
    def label(self) -> str:
        rel = " x shipped" if self.relative else ""
        return (f"{self.aggregate}({self.metric}) <= {self.max:g}{rel}" if self.max is not None
                else f"{self.aggregate}({self.metric}) >= {self.min:g}{rel}")

    def violation(self, value: float, shipped: float | None = None) -> float:
        """How far ``value`` is outside the bound (0 when met; Optuna's convention: > 0 violated)."""
        bound = self.max if self.max is not None else self.min
        if self.relative:
            bound = bound * shipped
        return value - bound if self.max is not None else bound - value


def _parse_objectives(data, src, metrics):
    objs = data.get("objectives")
    if isinstance(objs, Mapping):
        objs = [objs]
    if not isinstance(objs, (list, tuple)) or not objs:
        raise ConfigError(src, "objectives", "expected a non-empty list of {metric, aggregate, direction}")
    out = []
    for i, o in enumerate(objs):
        where = f"objectives.{i}"
        if not isinstance(o, Mapping):
            raise ConfigError(src, where, f"expected {{metric, aggregate, direction}}, got {o!r}")
        reject_unknown(o, ("metric", "aggregate", "direction"), src, where + ".")
        m = o.get("metric")
        _check_metric(m, src, where + ".metric", metrics)
        d = o.get("direction", "minimize")
        if d not in DIRECTIONS:
            raise ConfigError(src, where + ".direction", f"expected one of {list(DIRECTIONS)}, got {d!r}")
        out.append(Objective(m, _check_aggregate(o.get("aggregate", "mean"), src, where + ".aggregate"), d))
    if len({o.label for o in out}) != len(out):
        raise ConfigError(src, "objectives", "the same objective twice")
    return tuple(out)


def _check_metric(m, src, where, metrics):
    if not isinstance(m, str) or not m:
        raise ConfigError(src, where, f"expected a metric name, got {m!r}")
    if metrics is not None and m not in metrics:
        raise ConfigError(src, where, f"the runner does not produce {m!r}; its metrics: {sorted(metrics)}")


def _parse_constraints(data, src, metrics):
    cons = data.get("constraints") or []
    if not isinstance(cons, (list, tuple)):
        raise ConfigError(src, "constraints", f"expected a list of {{metric, aggregate, max|min}}, got {cons!r}")
    out = []
    for i, c in enumerate(cons):
        where = f"constraints.{i}"
        if not isinstance(c, Mapping):
            raise ConfigError(src, where, f"expected {{metric, aggregate, max|min, relative}}, got {c!r}")
        reject_unknown(c, ("metric", "aggregate", "max", "min", "relative"), src, where + ".")
        _check_metric(c.get("metric"), src, where + ".metric", metrics)
        if ("max" in c) == ("min" in c):
            raise ConfigError(src, where, "expected exactly one bound, max or min")
        bound = c.get("max", c.get("min"))
        if not _finite(bound):
            raise ConfigError(src, f"{where}.{'max' if 'max' in c else 'min'}", f"expected a finite number, "
                                                                                 f"got {bound!r}")
        rel = c.get("relative", False)
        if not isinstance(rel, bool):
            raise ConfigError(src, where + ".relative", f"expected true or false, got {rel!r}")
        if rel and not bound > 0:
            raise ConfigError(src, where, f"relative: expected a positive factor, got {bound!r}")
        out.append(Constraint(c["metric"], _check_aggregate(c.get("aggregate", "max"), src, where + ".aggregate"),
                              float(c["max"]) if "max" in c else None, float(c["min"]) if "min" in c else None, rel))
    return tuple(out)


def nested(flat: Mapping) -> dict:
    """``{"a.b": 1}`` -> ``{"a": {"b": 1}}`` (the override-file form of dotted keys)."""
    out: dict = {}
    for k, v in flat.items():
        node = out
        segs = k.split(".")
        for s in segs[:-1]:
            node = node.setdefault(s, {})
        node[segs[-1]] = v
    return out


@dataclass(frozen=True)
class StudySpec:
    """A checked study (see the module docstring)."""

    name: str
    runner: str
    parameters: tuple
    objectives: tuple
    constraints: tuple
    conditions: dict
    held_out: dict
    bases: tuple
    base_dir: str
    options: dict = field(default_factory=dict)
    sampler: str = "auto"
    seed: int = 0
    trials: int = 50
    description: str = ""
    source: str = "<memory>"
    raw: dict = field(default_factory=dict)
    screen: dict | None = None      # within_capability: {utilisation, refill} (hil.studies.tuning.screen)

    @property
    def keys(self) -> tuple:
        return tuple(p.key for p in self.parameters)

    @property
    def sampler_name(self) -> str:
        if self.sampler != "auto":
            return self.sampler
        return "tpe" if len(self.objectives) == 1 else "nsga2"

    def fingerprint(self) -> str:
        """Hash of everything that makes trials comparable (all but ``trials`` and ``description``)."""
        blob = {k: v for k, v in self.raw.items() if k not in ("trials", "description")}
        return hashlib.sha1(json.dumps(blob, sort_keys=True, default=str).encode()).hexdigest()[:12]

    # --- condition cases -------------------------------------------------------
    def campaign(self, base: str, values: Mapping, held_out: bool = False, seed_offset: int = 0) -> CampaignSpec:
        """The campaign of one base scenario with the tuned ``values`` fixed (dotted key -> value)."""
        c = copy.deepcopy(self.held_out if held_out else self.conditions)
        data = {"name": f"{self.name}-{'held-out' if held_out else 'conditions'}", "base": base,
                "runner": self.runner, "options": dict(self.options), "sampling": c.get("sampling", "grid"),
                "seed": c.get("seed", 0) + seed_offset, "set": {**(c.get("set") or {}), **dict(values)}, "vary": c.get("vary")}
        if c.get("n") is not None:
            data["n"] = c["n"]
        return CampaignSpec.from_dict(data, source=self.source, base_dir=self.base_dir)

    def cases(self, values: Mapping, held_out: bool = False) -> list:
        """``[(label, Case)]``: every base x condition with ``values`` applied, validated by the runner.

        With ``within_capability`` only the cases inside the Level 1 envelope (:meth:`screened` has the rest).
        Raises ConfigError (a parameter value the scenario loader rejects names ``parameters.<key>``).
        """
        return self.screened(values, held_out)[0]

    def screened(self, values: Mapping, held_out: bool = False) -> tuple:
        """``(kept, dropped)``: kept ``[(label, Case)]`` and the dropped
        :class:`~hil.studies.tuning.screen.ScreenedCase` verdicts (empty without ``within_capability``)."""
        kept, dropped = [], []
        c = self.held_out if held_out else self.conditions
        sampled = c.get("sampling", "grid") != "grid"
        for b, base in enumerate(self.bases):
            stem = Path(base).stem if isinstance(base, str) else f"base{b}"
            want, n_base = None, 0
            for r in range(MAX_ROUNDS if (self.screen and self.screen["refill"] and sampled) else 1):
                spec = self.campaign(base, values, held_out, seed_offset=r * REFILL_SEED_STEP)
                try:
                    _, cases = prepare_cases(spec)
                except ConfigError as exc:
                    raise _as_parameter_error(exc, self, values) from None
                want = len(cases) if want is None else want
                for case in cases:
                    label = f"{stem}#{case.index}" if r == 0 else f"{stem}#r{r}.{case.index}"
                    if self.screen is None:
                        kept.append((label, case))
                        continue
                    if r > 0 and n_base >= want:
                        break
                    verdict = screen_for(self.screen["utilisation"]).judge(label, case)
                    if verdict.inside:
                        kept.append((label, case))
                        n_base += 1
                    else:
                        dropped.append(verdict)
                if n_base >= want or self.screen is None:
                    break
            else:
                if self.screen and self.screen["refill"] and sampled:
                    where = "held_out" if held_out else "conditions"
                    raise ConfigError(self.source, "within_capability",
                                      f"{where}: fewer than {want} cases of {stem} inside the capability envelope "
                                      f"after {MAX_ROUNDS} draws")
        return kept, dropped

    def defaults(self) -> dict:
        """The shipped value of each parameter: the first base's, else the loader's default (None if unknown)."""
        base = self.campaign(self.bases[0], {}).base
        out = {}
        for p in self.parameters:
            try:
                out[p.key] = get_path(base, p.key, self.source)
                continue
            except ConfigError:
                pass
            segs = p.key.split(".")
            v = None
            if segs[:2] == ["control", "dp_design"] and len(segs) == 4:
                v = getattr(getattr(DPDesign(), segs[2], None), segs[3], None)
            elif segs[:2] == ["tuning", "allocation"] and len(segs) == 3:
                v = getattr(AllocatorOptions(), segs[2], None)
            elif p.key == "control.lookahead_m":
                v = DEFAULT_LOOKAHEAD_M
            out[p.key] = v
        return out

    def to_json(self) -> dict:
        return {"name": self.name, "description": self.description, "source": self.source, "runner": self.runner,
                "options": self.options, "sampler": self.sampler_name, "seed": self.seed,
                "parameters": {p.key: p.describe() for p in self.parameters},
                "objectives": [o.label + f" ({o.direction})" for o in self.objectives],
                "constraints": [c.label for c in self.constraints], "bases": list(self.bases),
                "fingerprint": self.fingerprint(), "file": self.raw}


_SCREENS: dict = {}


def screen_for(utilisation: float) -> CapabilityScreen:
    """One :class:`CapabilityScreen` per utilisation in this process (its solvers and verdicts are cached)."""
    if utilisation not in _SCREENS:
        _SCREENS[utilisation] = CapabilityScreen(utilisation)
    return _SCREENS[utilisation]


def _as_parameter_error(exc: ConfigError, spec: StudySpec, values: Mapping) -> ConfigError:
    key = exc.key or ""
    for k in spec.keys:
        if key in (f"set.{k}",) or key.startswith(f"set.{k}.") or (key == "vary" and f"{k!r}" in exc.detail):
            return ConfigError(spec.source, f"parameters.{k}", exc.detail)
        if key == "vary" and k in exc.detail:
            return ConfigError(spec.source, f"parameters.{k}", f"value {values.get(k)!r}: {exc.detail}")
    return exc


def _parse_conditions(d, src, where):
    if not isinstance(d, Mapping):
        raise ConfigError(src, where, f"expected a mapping with {list(CONDITION_KEYS)}, got {d!r}")
    reject_unknown(d, CONDITION_KEYS, src, where + ".")
    return copy.deepcopy(dict(d))


def load_study(path=None, data: Mapping | None = None, base_dir=None) -> StudySpec:
    """Load and check a study (a file, or a mapping with ``base_dir`` for its relative files).

    Checks everything that can be checked before a case runs: the keys and bounds, that every parameter is a
    key the runner's scenario knows (one validation of every condition with the parameters at mid-range),
    objective and constraint metrics against what the runner declares (``campaign_metrics``).
    """
    src = str(path) if path is not None else "<memory>"
    if data is None:
        data = load_yaml(Path(path))
        base_dir = Path(path).resolve().parent
    here = Path(base_dir) if base_dir is not None else Path.cwd()
    if not isinstance(data, Mapping):
        raise ConfigError(src, None, f"expected a mapping at the top level, got {type(data).__name__}")
    reject_unknown(data, TOP_KEYS, src)
    name = data.get("name")
    if not isinstance(name, str) or not name.strip() or any(c in name for c in "/\\"):
        raise ConfigError(src, "name", f"expected a non-empty name without path separators, got {name!r}")
    runner_name = data.get("runner", "tuning")
    runner = get_runner(runner_name, src)
    options = data.get("options") or {}
    if not isinstance(options, Mapping):
        raise ConfigError(src, "options", f"expected a mapping of runner options, got {options!r}")
    runner.check_options(options, src)
    fn = runner.function()
    metrics = getattr(fn, "campaign_metrics", None)
    sampler = data.get("sampler", "auto")
    if sampler not in SAMPLERS:
        raise ConfigError(src, "sampler", f"expected one of {list(SAMPLERS)}, got {sampler!r}")
    seed = data.get("seed", 0)
    as_int(seed, "seed", src)
    trials = data.get("trials", 50)
    as_int(trials, "trials", src, min_value=1)
    params = data.get("parameters")
    if not isinstance(params, Mapping) or not params:
        raise ConfigError(src, "parameters", "expected a non-empty mapping of dotted keys to {low, high} or "
                                             "{choices}")
    parameters = tuple(Parameter.parse(k, v, src) for k, v in params.items())
    objectives = _parse_objectives(data, src, metrics)
    constraints = _parse_constraints(data, src, metrics)
    if sampler == "cmaes" and (len(objectives) > 1 or any(p.choices for p in parameters)):
        raise ConfigError(src, "sampler", "cmaes: one objective and numeric parameters only (nsga2 for several "
                                          "objectives, tpe for choices)")
    cond = _parse_conditions(data.get("conditions"), src, "conditions")
    if ("base" in cond) == ("bases" in cond):
        raise ConfigError(src, "conditions", "expected exactly one of base (a scenario) or bases (a list)")
    bases = cond.pop("bases", None)
    bases = [cond.pop("base")] if bases is None else bases
    if not isinstance(bases, list) or not bases:
        raise ConfigError(src, "conditions.bases", f"expected a non-empty list of scenario files, got {bases!r}")
    fixed = set(cond.get("set") or {}) | set(cond.get("vary") or {})
    for p in parameters:
        for k in fixed:
            if p.key == k or p.key.startswith(k + ".") or k.startswith(p.key + "."):
                raise ConfigError(src, f"parameters.{p.key}", f"fixed by the condition set (conditions "
                                                              f"{'vary' if k in (cond.get('vary') or {}) else 'set'}"
                                                              f".{k}); a key is either tuned or a condition")
    held = data.get("held_out")
    held = _parse_conditions(held, src, "held_out") if held is not None else {}
    if "base" in held or "bases" in held:
        hb = held.pop("bases", None) or [held.pop("base")]
        if hb != bases:
            raise ConfigError(src, "held_out", "expected the bases of the condition set (vary the conditions, "
                                               "not the scenarios)")
    held_cond = {**copy.deepcopy(cond), **held}
    if "seed" not in held:
        held_cond["seed"] = int(cond.get("seed", 0)) + 1000
    if held_cond.get("sampling", "grid") == "grid" and held_cond.get("vary") == cond.get("vary"):
        raise ConfigError(src, "held_out", "a grid condition set has no other sample; give held_out its own vary "
                                           "or use sampling random, sobol or lhs")
    screen = parse_screen(data.get("within_capability"), src)
    raw = copy.deepcopy(dict(data))
    spec = StudySpec(screen=screen, name=name.strip(), runner=runner_name, parameters=parameters, objectives=objectives,
                     constraints=constraints, conditions=cond, held_out=held_cond, bases=tuple(bases),
                     base_dir=str(here.resolve()), options=dict(options), sampler=sampler, seed=seed, trials=trials,
                     description=str(data.get("description", "")), source=src, raw=raw)
    # every condition, with each parameter mid-range: unknown keys and rejected values fail here
    mid = {}
    for p in parameters:
        if p.choices:
            mid[p.key] = p.choices[0]
        elif p.log:
            mid[p.key] = math.sqrt(p.low * p.high)
        else:
            mid[p.key] = 0.5 * (p.low + p.high)
        if p.integer:
            mid[p.key] = int(round(mid[p.key]))
    for held_out in (False, True):
        try:
            spec.cases(mid, held_out)
        except ConfigError as exc:
            if exc.source == src:
                raise
            raise ConfigError(src, "held_out" if held_out else "conditions", str(exc)) from None
    return spec


def case_label_params(case: Case) -> str:
    return ", ".join(f"{k}={v}" for k, v in case.params.items())
