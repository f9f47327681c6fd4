"""Campaign files, varied keys, sampling and the resolved cases.

A campaign turns one base scenario into many cases. The file format
(``CAMPAIGN.yaml``)::

    name: dp_current_sweep
    description: free text (optional)
    base: ../dp_hold.yaml          # relative to this file
    runner: simulate               # simulate | demo | cosim | override-timing | module:function
    options: {}                    # runner options (cosim: engine, fmu_kind, algorithm, supervisor)
    sampling: grid                 # grid | random | sobol | lhs
    n: 64                          # random/sobol/lhs: number of cases (an integer >= 1)
    seed: 0                        # random/sobol/lhs: seed of the sampler (an integer >= 0)
    set:                           # optional: fixed overrides applied to every case
      duration_s: 120.0
    vary:                          # dotted paths into the base scenario
      current.speed_m_s: [0.0, 0.1, 0.2]          # a list = {values: [...]}
      current.from_deg: {range: [0, 360, 45]}     # start, stop (exclusive), step
      seed: {values: [1, 2, 3]}
      # random/sobol/lhs also: {uniform: [lo, hi]}, {normal: [mean, std]},
      # {choice: [...]}, {integers: [lo, hi]} (hi exclusive)
    metrics: [dp_position_error_rms_m, thrust_limit_violations]   # optional: default every scalar

Dotted paths walk mappings by key and lists by index
(``control.waypoints.1.0``). A key missing from the base is added; the
runner's scenario validation then decides whether the format knows it.

Sampling: ``grid`` is the Cartesian product of the discrete axes (first key
slowest). ``random`` (numpy ``default_rng(seed)``), ``sobol`` (scrambled
Sobol', :class:`scipy.stats.qmc.Sobol`) and ``lhs``
(:class:`scipy.stats.qmc.LatinHypercube`) draw ``n`` points ``u`` in
[0, 1)^d, one coordinate per varied key, and map each through the axis:
``uniform`` lo + u (hi - lo); ``normal`` the inverse normal CDF; ``choice``,
``values`` and ``range`` pick element floor(u len); ``integers`` lo + floor(u
(hi - lo)). The same file and seed give the same cases on any machine.

Every case is a :class:`Case`: its varied values, its resolved scenario (the
base with ``set`` and the case's values applied, file references made
absolute) and its ``case_id``, a SHA-1 of the runner, its options and the
resolved scenario (with file references as written, so the id does not
depend on where the checkout lives).

Errors are :class:`vessel_model.config.ConfigError` naming the campaign file
and the key (the CLI exits 2).
"""
from __future__ import annotations

import copy
import hashlib
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np

from hil.examples import UnknownExample, resolve
from vessel_model.config import ConfigError, as_int, load_yaml, reject_unknown

__all__ = ["Axis", "CampaignSpec", "Case", "load_campaign", "SAMPLERS", "DISTRIBUTIONS", "get_path", "set_path",
           "PATH_KEYS", "case_hash", "MAX_CASES"]

SAMPLERS = ("grid", "random", "sobol", "lhs")
#: Axis kinds: the discrete ones work with every sampler, the rest only with random/sobol/lhs.
DISCRETE = ("values", "range")
DISTRIBUTIONS = ("uniform", "normal", "choice", "integers")
TOP_KEYS = ("name", "description", "base", "runner", "options", "sampling", "n", "seed", "set", "vary", "metrics")
#: Scenario keys that name files, relative to the scenario file (made absolute in the resolved case).
PATH_KEYS = ("vessel", "scene")
#: The most cases a campaign has (``n``, a grid's product, one axis's values): refused above, at once.
#: Validating a case takes about a millisecond and running one seconds to minutes; split a larger study
#: into several campaigns.
MAX_CASES = 10_000


def _plain(v):
    """numpy scalars -> Python scalars (for YAML, JSON and hashing)."""
    if isinstance(v, np.generic):
        return v.item()
    return v


@dataclass(frozen=True)
class Axis:
    """One varied key.

    Attributes
    ----------
    key : str
        Dotted path into the scenario.
    kind : str
        ``values`` | ``range`` (discrete) or ``uniform`` | ``normal`` | ``choice`` | ``integers``.
    values : tuple
        The values (``values``, ``range``, ``choice``).
    a, b : float
        ``uniform`` lo, hi; ``normal`` mean, std; ``integers`` lo, hi (exclusive).
    """

    key: str
    kind: str
    values: tuple = ()
    a: float = 0.0
    b: float = 0.0

    @property
    def discrete(self) -> bool:
        return self.kind in DISCRETE

    @property
    def categorical(self) -> bool:
        """True when the values are not all numbers (box plots, not scatter)."""
        if self.kind in ("uniform", "normal", "integers"):
            return False
        return not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.values)

    def from_unit(self, u: np.ndarray) -> list:
        """Map points ``u`` in [0, 1) to values of this axis (see the module docstring)."""
        u = np.clip(np.asarray(u, dtype=float), 0.0, np.nextafter(1.0, 0.0))
        if self.kind == "uniform":
            return [float(x) for x in self.a + u * (self.b - self.a)]
        if self.kind == "normal":
            from scipy.stats import norm
            return [float(x) for x in norm.ppf(u, loc=self.a, scale=self.b)]
        if self.kind == "integers":
            lo, hi = int(self.a), int(self.b)
            return [int(lo + min(int(x * (hi - lo)), hi - lo - 1)) for x in u]
        n = len(self.values)
        return [self.values[min(int(x * n), n - 1)] for x in u]

    @classmethod
    def parse(cls, key: str, spec, src: str, sampling: str) -> "Axis":
        """An axis from its campaign entry (a list, or a one-key mapping)."""
        where = f"vary.{key}"
        if isinstance(spec, (list, tuple)):
            spec = {"values": list(spec)}
        if not isinstance(spec, Mapping) or len(spec) != 1:
            raise ConfigError(src, where, "expected a list of values or a one-key mapping "
                                          f"{{kind: ...}} with kind one of {list(DISCRETE + DISTRIBUTIONS)}, "
                                          f"got {spec!r}")
        (kind, arg), = spec.items()
        if kind not in DISCRETE + DISTRIBUTIONS:
            raise ConfigError(src, where, f"unknown distribution {kind!r}; expected one of "
                                          f"{list(DISCRETE + DISTRIBUTIONS)}")
        if sampling == "grid" and kind not in DISCRETE:
            raise ConfigError(src, where, f"'{kind}' needs sampling random, sobol or lhs; a grid takes a list, "
                                          "{values: [...]} or {range: [start, stop, step]}")
        if kind in ("values", "choice"):
            if not isinstance(arg, (list, tuple)):
                raise ConfigError(src, where, f"{kind}: expected a list, got {arg!r}")
            if not arg:
                raise ConfigError(src, where, f"{kind}: empty list (the campaign would have no case)")
            if len(arg) > MAX_CASES:
                raise ConfigError(src, where, f"{kind}: {len(arg)} values; at most {MAX_CASES} (the case limit)")
            for v in arg:
                if isinstance(v, float) and not math.isfinite(v):
                    raise ConfigError(src, where, f"{kind}: expected finite values, got {v!r}")
            return cls(key, kind, tuple(_plain(v) for v in arg))
        nums = _numbers(arg, 3 if kind == "range" else 2, src, where, kind)
        if kind == "range":
            start, stop, step = nums
            if step == 0 or (stop - start) / step <= 0:
                raise ConfigError(src, where, f"range: [start, stop, step] gives no value: {arg!r} "
                                              "(the product would be empty)")
            span = (stop - start) / step
            if not math.isfinite(span) or span > MAX_CASES + 1:
                raise ConfigError(src, where, f"range: {arg!r} gives about {span:.3g} values; at most {MAX_CASES} "
                                              "(the case limit): use a larger step")
            count = int(math.ceil(span - 1e-9))
            ints = all(float(x).is_integer() and not isinstance(x, float) for x in arg)
            vals = tuple(int(start + i * step) if ints else float(f"{start + i * step:.12g}") for i in range(count))
            return cls(key, "range", vals)
        a, b = nums
        if kind == "uniform" and not b > a:
            raise ConfigError(src, where, f"uniform: expected [lo, hi] with hi > lo, got {arg!r}")
        if kind == "normal" and not b > 0:
            raise ConfigError(src, where, f"normal: expected [mean, std] with std > 0, got {arg!r}")
        if kind == "integers":
            if not (float(a).is_integer() and float(b).is_integer()) or not b > a:
                raise ConfigError(src, where, f"integers: expected integers [lo, hi] with hi > lo (hi exclusive), "
                                              f"got {arg!r}")
        return cls(key, kind, (), float(a), float(b))


def _numbers(arg, n, src, where, kind):
    if not isinstance(arg, (list, tuple)) or len(arg) != n:
        raise ConfigError(src, where, f"{kind}: expected a list of {n} numbers, got {arg!r}")
    out = []
    for v in arg:
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise ConfigError(src, where, f"{kind}: expected finite numbers, got {arg!r}")
        out.append(v)
    return out


# --------------------------------------------------------------------------- dotted paths

def _walk_error(src, dotted, seg, node, level):
    if isinstance(node, Mapping):
        valid = sorted(map(str, node))
        return ConfigError(src, f"vary.{dotted}", f"unknown key {seg!r} at {level or 'the top level'}; "
                                                   f"keys there: {valid}")
    if isinstance(node, list):
        return ConfigError(src, f"vary.{dotted}", f"index {seg!r} at {level}: expected 0..{len(node) - 1}")
    return ConfigError(src, f"vary.{dotted}", f"{level} is a value ({node!r}), not a mapping or a list")


def get_path(data, dotted: str, src: str = "<campaign>"):
    """The value at ``dotted`` in ``data`` (raises ConfigError naming the keys valid at the failing level)."""
    node = data
    done = []
    for seg in dotted.split("."):
        level = ".".join(done)
        if isinstance(node, Mapping) and seg in node:
            node = node[seg]
        elif isinstance(node, list) and seg.isdigit() and int(seg) < len(node):
            node = node[int(seg)]
        else:
            raise _walk_error(src, dotted, seg, node, level)
        done.append(seg)
    return node


def set_path(data: dict, dotted: str, value, src: str = "<campaign>") -> bool:
    """Set ``dotted`` in ``data`` in place; returns True when a missing key was added.

    Missing mapping keys are created (the scenario validation then decides);
    list indices must exist; a value in the way is an error.
    """
    node = data
    segs = dotted.split(".")
    added = False
    for i, seg in enumerate(segs):
        last = i == len(segs) - 1
        level = ".".join(segs[:i])
        if isinstance(node, dict):
            if last:
                added = seg not in node
                node[seg] = copy.deepcopy(value)
                return added
            if node.get(seg) is None:
                node[seg] = {}
                added = True
            node = node[seg]
        elif isinstance(node, list):
            if not (seg.isdigit() and int(seg) < len(node)):
                raise _walk_error(src, dotted, seg, node, level)
            if last:
                node[int(seg)] = copy.deepcopy(value)
                return False
            node = node[int(seg)]
        else:
            raise _walk_error(src, dotted, seg, node, level)
    return added


# --------------------------------------------------------------------------- the spec

@dataclass(frozen=True)
class Case:
    """One case of a campaign.

    Attributes
    ----------
    index : int
        Position in the campaign's case list (the row order of ``cases.csv``).
    case_id : str
        Stable hash of the runner, its options and the resolved scenario (12 hex digits).
    params : dict
        The varied values, by dotted key.
    scenario : dict
        The resolved scenario (file references absolute): what the runner gets.
    """

    index: int
    case_id: str
    params: dict
    scenario: dict


def case_hash(runner: str, options: Mapping, scenario: Mapping) -> str:
    """The case id: SHA-1 (12 hex digits) of the canonical JSON of runner, options and scenario."""
    blob = json.dumps({"runner": runner, "options": dict(options), "scenario": scenario},
                      sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha1(blob.encode()).hexdigest()[:12]


@dataclass(frozen=True)
class CampaignSpec:
    """A campaign: base scenario, runner, sampling, varied keys, metrics.

    Build one from a file with :func:`load_campaign`, or in code with
    :meth:`build` (a base file name or a mapping)::

        spec = CampaignSpec.build(name="dp_current", base="scenarios/dp_hold.yaml", runner="simulate",
                                  vary={"current.speed_m_s": [0.0, 0.2], "seed": {"values": [1, 2]}},
                                  set={"duration_s": 60.0}, metrics=["dp_position_error_rms_m"])

    Attributes
    ----------
    name, description : str
    base : dict
        The base scenario mapping (as read).
    base_dir : str or None
        Directory that relative file references of the base are relative to.
    base_file : str or None
        The base scenario file, when it came from one.
    runner : str
        Runner name (:func:`hil.studies.campaign.get_runner`) or ``module:function``.
    options : dict
        Runner options (checked by the runner).
    sampling : str
        One of :data:`SAMPLERS`.
    n : int or None
        Number of cases (random/sobol/lhs).
    seed : int
        Sampler seed.
    overrides : dict
        ``set:``: dotted key -> value applied to every case.
    axes : tuple of Axis
    metrics : tuple of str
        Metrics for ``cases.csv`` and the report (empty: every scalar the runner returns).
    source : str
        The campaign file (or ``<memory>``).
    raw : dict
        The campaign mapping as given (written to ``campaign.json``).
    """

    name: str
    base: dict
    runner: str
    axes: tuple
    sampling: str = "grid"
    n: int | None = None
    seed: int = 0
    overrides: dict = field(default_factory=dict)
    metrics: tuple = ()
    options: dict = field(default_factory=dict)
    description: str = ""
    base_dir: str | None = None
    base_file: str | None = None
    source: str = "<memory>"
    raw: dict = field(default_factory=dict)

    # --- construction ----------------------------------------------------------
    @classmethod
    def from_dict(cls, data: Mapping, source=None, base_dir=None) -> "CampaignSpec":
        """Parse a campaign mapping; relative ``base`` is taken from ``base_dir`` (default: cwd)."""
        src = "<memory>" if source is None else str(source)
        if not isinstance(data, Mapping):
            raise ConfigError(src, None, f"expected a mapping at the top level, got {type(data).__name__}")
        reject_unknown(data, TOP_KEYS, src)
        raw = copy.deepcopy(dict(data))
        name = data.get("name")
        if not isinstance(name, str) or not name.strip():
            raise ConfigError(src, "name", f"expected a non-empty string, got {name!r}")
        if any(c in name for c in "/\\"):
            raise ConfigError(src, "name", f"expected a name without path separators, got {name!r}")
        desc = data.get("description", "")
        if not isinstance(desc, str):
            raise ConfigError(src, "description", f"expected a string, got {desc!r}")
        base = data.get("base")
        here = Path(base_dir) if base_dir is not None else Path.cwd()
        base_file = None
        if isinstance(base, (str, Path)):

            try:
                bp = resolve(base, "scenario", base=here)
            except UnknownExample as exc:
                raise ConfigError(src, "base", str(exc)) from None
            if not bp.is_file():
                raise ConfigError(src, "base", f"base scenario {bp} not found")
            base_data = load_yaml(bp)
            base_file = str(bp.resolve())
            bdir = str(bp.resolve().parent)
        elif isinstance(base, Mapping):
            base_data = copy.deepcopy(dict(base))
            bdir = str(here.resolve())
            raw["base"] = base_data
        else:
            raise ConfigError(src, "base", f"expected a scenario file name (relative to the campaign file) or a "
                                           f"mapping, got {base!r}")
        runner = data.get("runner")
        if not isinstance(runner, str) or not runner:
            raise ConfigError(src, "runner", f"expected a runner name (simulate, demo, cosim, override-timing) "
                                             f"or module:function, got {runner!r}")
        options = data.get("options") or {}
        if not isinstance(options, Mapping):
            raise ConfigError(src, "options", f"expected a mapping of runner options, got {options!r}")
        sampling = data.get("sampling", "grid")
        if sampling not in SAMPLERS:
            raise ConfigError(src, "sampling", f"unknown sampler {sampling!r}; expected one of {list(SAMPLERS)}")
        n = data.get("n")
        if sampling == "grid":
            if n is not None:
                raise ConfigError(src, "n", "a grid has as many cases as its product; n is for random, sobol, lhs")
        else:
            if isinstance(n, bool) or not isinstance(n, int) or n < 1:
                raise ConfigError(src, "n", f"sampling {sampling}: expected an integer number of cases >= 1, "
                                            f"got {n!r}")
            if n > MAX_CASES:
                raise ConfigError(src, "n", f"{n} cases; at most {MAX_CASES} per campaign (split the study)")
        seed = data.get("seed", 0)
        as_int(seed, "seed", src)
        overrides = data.get("set") or {}
        if not isinstance(overrides, Mapping) or not all(isinstance(k, str) and k for k in overrides):
            raise ConfigError(src, "set", f"expected a mapping of dotted keys to values, got {overrides!r}")
        vary = data.get("vary")
        if not isinstance(vary, Mapping) or not vary:
            raise ConfigError(src, "vary", f"expected a non-empty mapping of dotted keys to values or "
                                           f"distributions, got {vary!r}")
        axes = []
        for key, spec in vary.items():
            if not isinstance(key, str) or not key or any(not s for s in key.split(".")):
                raise ConfigError(src, "vary", f"expected dotted keys like 'current.speed_m_s', got {key!r}")
            if key in overrides:
                raise ConfigError(src, f"vary.{key}", "also fixed in set:; a key is either varied or set")
            axes.append(Axis.parse(key, spec, src, sampling))
        if sampling == "grid":
            size = math.prod(len(a.values) for a in axes)
            if size > MAX_CASES:
                raise ConfigError(src, "vary", f"the grid has {size} cases ("
                                               + " x ".join(str(len(a.values)) for a in axes)
                                               + f"); at most {MAX_CASES} per campaign")
        metrics = data.get("metrics") or []
        if not isinstance(metrics, (list, tuple)) or not all(isinstance(m, str) and m for m in metrics):
            raise ConfigError(src, "metrics", f"expected a list of metric names, got {metrics!r}")
        if len(set(metrics)) != len(metrics):
            raise ConfigError(src, "metrics", f"duplicate metric names in {metrics!r}")
        return cls(name=name.strip(), description=desc, base=base_data, base_dir=bdir, base_file=base_file,
                   runner=runner, options=dict(options), sampling=sampling, n=n, seed=seed,
                   overrides=dict(overrides), axes=tuple(axes), metrics=tuple(metrics), source=src, raw=raw)

    @classmethod
    def build(cls, *, name: str, base, runner: str, vary: Mapping, sampling: str = "grid", n: int | None = None,
              seed: int = 0, set: Mapping | None = None, metrics=(), options: Mapping | None = None,
              description: str = "", base_dir=None) -> "CampaignSpec":
        """A campaign in code; same checks and meaning as the file (``base`` a file name or a mapping)."""
        data = {"name": name, "description": description, "base": str(base) if isinstance(base, Path) else base,
                "runner": runner, "sampling": sampling, "seed": seed, "vary": dict(vary),
                "metrics": list(metrics), "options": dict(options or {}), "set": dict(set or {})}
        if n is not None:
            data["n"] = n
        return cls.from_dict(data, source="<memory>", base_dir=base_dir)

    # --- cases -------------------------------------------------------------------
    @property
    def keys(self) -> tuple:
        """The varied dotted keys, in file order."""
        return tuple(a.key for a in self.axes)

    def sample(self) -> list:
        """The varied values of every case: a list of dicts (dotted key -> value), in case order."""
        if self.sampling == "grid":
            combos = list(itertools.product(*[a.values for a in self.axes]))
            if not combos:
                raise ConfigError(self.source, "vary", "the grid product is empty")
            return [dict(zip(self.keys, c)) for c in combos]
        d = len(self.axes)
        if self.sampling == "random":
            u = np.random.default_rng(self.seed).random((self.n, d))
        else:
            import warnings

            from scipy.stats import qmc
            eng = (qmc.Sobol(d, scramble=True, seed=self.seed) if self.sampling == "sobol"
                   else qmc.LatinHypercube(d, seed=self.seed))
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # Sobol' balance warning for n not a power of 2
                u = eng.random(self.n)
        cols = [a.from_unit(u[:, j]) for j, a in enumerate(self.axes)]
        return [{a.key: cols[j][i] for j, a in enumerate(self.axes)} for i in range(self.n)]

    def resolve(self, params: Mapping) -> tuple:
        """``(scenario as written, scenario with absolute file references, added keys)`` for one case."""
        data = copy.deepcopy(self.base)
        added = []
        for k, v in list(self.overrides.items()) + list(params.items()):
            if set_path(data, k, _plain(v), self.source):
                added.append(k)
        return data, self.absolute(data), added

    def absolute(self, data: Mapping) -> dict:
        """A copy of ``data`` with the file references of :data:`PATH_KEYS` made absolute."""
        out = copy.deepcopy(dict(data))
        for k in PATH_KEYS:
            v = out.get(k)
            if isinstance(v, str) and self.base_dir is not None and not Path(v).is_absolute():
                out[k] = str((Path(self.base_dir) / v).resolve())
        return out

    def cases(self) -> list:
        """Every :class:`Case` in order (raises ConfigError on two cases with the same resolved scenario)."""
        out = []
        seen = {}
        for i, params in enumerate(self.sample()):
            written, resolved, _ = self.resolve(params)
            cid = case_hash(self.runner, self.options, written)
            if cid in seen:
                raise ConfigError(self.source, "vary", f"cases {seen[cid]} and {i} resolve to the same scenario "
                                                       f"({params}); remove the duplicate values")
            seen[cid] = i
            out.append(Case(index=i, case_id=cid, params={k: _plain(v) for k, v in params.items()},
                            scenario=resolved))
        return out

    def to_json(self) -> dict:
        """What ``campaign.json`` records about the spec."""
        return {"name": self.name, "description": self.description, "source": self.source,
                "base": self.base_file, "runner": self.runner, "options": self.options,
                "sampler": {"sampling": self.sampling, "n": self.n, "seed": self.seed},
                "set": self.overrides, "vary": {a.key: _axis_json(a) for a in self.axes},
                "metrics": list(self.metrics), "file": self.raw}


def _axis_json(a: Axis) -> dict:
    if a.kind in ("values", "range", "choice"):
        return {a.kind: list(a.values)}
    return {a.kind: [a.a, a.b]}


def load_campaign(path) -> CampaignSpec:
    """Load and check a campaign file (``base`` relative to it)."""
    p = Path(path)
    return CampaignSpec.from_dict(load_yaml(p), source=str(p), base_dir=p.resolve().parent)
