"""The evaluated methods: the ``--methods`` grammar, method parameters and K subsets.

Grammar (comma-separated items)::

    keep-station | keep-course | keep-starboard | forward | clearance | oracle
    vlm:MODEL
    vlm:MODEL@KEY=VALUE[,KEY=VALUE...]

A ``vlm:`` method takes parameters after the last ``@`` of its item; the
items that follow it and look like ``KEY=VALUE`` continue its parameter list
(so ``vlm:m@prompt=neutral,k=8,keep-station`` is two methods). Keys:

``prompt``
    selector prompt variant (``conservative``, ``neutral``, ``proactive``);
    default ``--prompt``.
``version``
    prompt file version (default the newest).
``k``
    show the model at most K candidates (1..20): the scene's frozen set
    thinned to K by :func:`candidate_subset`; the choice is mapped back to
    the frozen ids, so consensus, risk relief and the judge score it as
    usual.
``votes``
    n of FB-n for this method (default ``--votes``).

A value may list alternatives with ``|``; the item then expands into one
method per combination, in the order written: ``vlm:m@prompt=conservative|
neutral|proactive`` is a prompt-sensitivity study, ``vlm:m@k=3|5|8|15`` a
K ablation, both in one command. A model name containing ``@`` (e.g. a
versioned cloud model) is kept whole unless the part after its last ``@``
is ``KEY=VALUE``. Each method's name is canonical:
``vlm:MODEL@prompt=P,version=V,k=K,votes=N`` with only the keys given, in
that order; two items with the same canonical name are a duplicate.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from enum import Enum

import numpy as np

from vessel_model.config import did_you_mean

from ..candidate_set import MAX_CANDIDATES, CandidateSet
from ..selector.offline import OFFLINE_SELECTORS
from ..selector.prompts import PromptVariant

__all__ = ["MethodKind", "MethodSpec", "parse_methods", "METHOD_PARAMS", "candidate_subset"]

#: method parameter keys, in the order of the canonical name
METHOD_PARAMS = ("prompt", "version", "k", "votes")
_PARAM_RE = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=(.*)$")


class MethodKind(str, Enum):
    """How a method decides."""

    OFFLINE = "offline"
    VLM = "vlm"


@dataclass(frozen=True)
class MethodSpec:
    """One evaluated method.

    Attributes
    ----------
    name : str
        Canonical name (``keep-course``, ``vlm:MODEL``, ``vlm:MODEL@prompt=neutral,k=8``).
    kind : MethodKind
    model : str or None
        Model name for ``vlm:`` methods.
    prompt : str or None
        Prompt variant of this method (None: the run's ``--prompt``).
    prompt_version : int or None
        Prompt file version (None: the newest).
    k : int or None
        Largest candidate count shown to the model (None: the frozen set as it is).
    votes : int or None
        n of FB-n (None: the run's ``--votes``).
    """

    name: str
    kind: MethodKind
    model: str | None = None
    prompt: str | None = None
    prompt_version: int | None = None
    k: int | None = None
    votes: int | None = None

    @property
    def label(self) -> str:
        """Name with its kind, for reports (offline selectors are marked as such)."""
        return self.name if self.kind is MethodKind.VLM else f"{self.name} (offline)"

    @property
    def params(self) -> dict:
        """The parameters given (``prompt``, ``version``, ``k``, ``votes``), for reports and ``run.json``."""
        vals = {"prompt": self.prompt, "version": self.prompt_version, "k": self.k, "votes": self.votes}
        return {key: vals[key] for key in METHOD_PARAMS if vals[key] is not None}


def _int_param(key: str, text: str, low: int, high: int | None, item: str) -> int:
    try:
        v = int(text)
    except ValueError:
        v = None
    if v is None or str(v) != text.strip().lstrip("+") or v < low or (high is not None and v > high):
        rng = f"{low}..{high}" if high is not None else f">= {low}"
        raise ValueError(f"--methods: {item!r}: {key} expects an integer {rng}, got {text!r}")
    return v


def _check_value(key: str, text: str, item: str):
    text = text.strip()
    if key == "prompt":
        valid = [v.value for v in PromptVariant]
        if text not in valid:
            raise ValueError(f"--methods: {item!r}: prompt expects one of {valid}, got {text!r}")
        return text
    if key == "version":
        return _int_param(key, text, 1, None, item)
    if key == "k":
        return _int_param(key, text, 1, MAX_CANDIDATES, item)
    return _int_param(key, text, 1, None, item)      # votes


def _split_items(text) -> list:
    """``[(head, [param texts])]``: each method item with the ``KEY=VALUE`` items that continue it."""
    items = text.split(",") if isinstance(text, str) else list(text)
    groups = []
    for raw in items:
        item = str(raw).strip()
        if not item:
            raise ValueError("--methods: empty method name in the list")
        m = _PARAM_RE.match(item)
        if m and ":" not in item.split("=", 1)[0]:
            if not groups or not groups[-1][0].startswith("vlm:") or "@" not in groups[-1][0]:
                raise ValueError(f"--methods: parameter {item!r} does not follow a vlm:MODEL@KEY=VALUE method")
            groups[-1][1].append(item)
        else:
            groups.append((item, []))
    return groups


def _vlm_specs(head: str, extra: list) -> list:
    body = head[4:]
    params = list(extra)
    model = body
    if "@" in body:
        left, right = body.rsplit("@", 1)
        if _PARAM_RE.match(right):
            model, params = left, [right] + params
        elif extra:
            raise ValueError(f"--methods: {head!r}: expected vlm:MODEL@KEY=VALUE before {extra[0]!r}")
    model = model.strip()
    if not model:
        raise ValueError("--methods: 'vlm:' needs a model name, e.g. vlm:gpt-4o")
    choices = {}
    for p in params:
        key, value = _PARAM_RE.match(p).groups()
        key = key.lower()
        if key not in METHOD_PARAMS:
            raise ValueError(f"--methods: vlm:{model}: unknown parameter {key!r}; expected some of "
                             f"{list(METHOD_PARAMS)}")
        if key in choices:
            raise ValueError(f"--methods: vlm:{model}: parameter {key!r} given twice")
        alts = value.split("|")
        if any(not a.strip() for a in alts):
            raise ValueError(f"--methods: vlm:{model}: {key} has an empty value in {value!r}")
        choices[key] = [_check_value(key, a, f"vlm:{model}@{p}") for a in alts]
    keys = [k for k in METHOD_PARAMS if k in choices]
    specs = []
    for combo in itertools.product(*(choices[k] for k in keys)):
        vals = dict(zip(keys, combo))
        suffix = ",".join(f"{k}={vals[k]}" for k in keys)
        name = f"vlm:{model}" + (f"@{suffix}" if suffix else "")
        specs.append(MethodSpec(name, MethodKind.VLM, model, prompt=vals.get("prompt"),
                                prompt_version=vals.get("version"), k=vals.get("k"), votes=vals.get("votes")))
    return specs


def parse_methods(text) -> tuple:
    """Method specs from ``"keep-station,keep-course,vlm:MODEL@prompt=neutral|proactive,k=8,..."``.

    ``text`` may also be a list of items. See the module docstring for the grammar.

    Raises
    ------
    ValueError
        Empty list or item, duplicate, unknown name or parameter, a bad
        parameter value, a parameter without a method, or ``vlm:`` without
        a model; the message names the item.
    """
    out, seen = [], set()
    for head, extra in _split_items(text):
        if head.startswith("vlm:"):
            specs = _vlm_specs(head, extra)
        elif head in OFFLINE_SELECTORS:
            specs = [MethodSpec(head, MethodKind.OFFLINE)]
        else:
            raise ValueError(f"--methods: unknown method {head!r}{did_you_mean(head, OFFLINE_SELECTORS)}; expected one of "
                             f"{sorted(OFFLINE_SELECTORS)} or vlm:MODEL[@KEY=VALUE,...]")
        for spec in specs:
            if spec.name in seen:
                raise ValueError(f"--methods: {spec.name!r} listed twice")
            seen.add(spec.name)
            out.append(spec)
    if not out:
        raise ValueError("--methods: expected at least one method")
    return tuple(out)


def candidate_subset(cset: CandidateSet, k: int) -> tuple:
    """The candidates a ``k=`` method shows: ``(subset, frozen_ids)``.

    ``subset`` has ids 1..K' (K' = min(k, K)) in thinning order and
    ``frozen_ids[i]`` is the frozen id shown as ``i + 1``. When the frozen set
    is itself a thinning of more gate survivors (``params.n_survivors > K``,
    as :func:`lookout.candidates.generate_candidates` records), its ids are in
    farthest-point selection order and the first k are exactly the thinning
    of the survivors to k; otherwise (the set holds every survivor, or its
    provenance is unknown) the set is thinned to k by
    :func:`lookout.candidates.farthest_point_thinning` on the endpoint
    pixels. A set with K <= k is returned unchanged.
    """
    from dataclasses import replace

    from ..candidates import farthest_point_thinning

    k = int(k)
    if cset.K <= k:
        return cset, tuple(c.id for c in cset.candidates)
    n_surv = cset.params.get("n_survivors") if isinstance(cset.params, dict) else None
    if isinstance(n_surv, int) and n_surv > cset.K:
        order = list(range(k))
    else:
        pts = np.array([c.endpoint_px for c in cset.candidates], dtype=float)
        order = [int(i) for i in farthest_point_thinning(pts, k)]
    chosen = [cset.candidates[i] for i in order]
    sub = tuple(replace(c, id=j) for j, c in enumerate(chosen, start=1))
    params = dict(cset.params) if isinstance(cset.params, dict) else {}
    params["subset_of_frozen_ids"] = [c.id for c in chosen]
    return replace(cset, candidates=sub, params=params), tuple(c.id for c in chosen)
