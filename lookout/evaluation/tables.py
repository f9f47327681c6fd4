"""Summary tables of a run: awareness, latency, risk relief (alignment lives in :mod:`.alignment`)."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .alignment import ALL
from .dataset import Category
from .risk_relief import HORIZONS_S, summarise_relief
from .stats import mean_ci

__all__ = ["AwarenessRow", "awareness_table", "LatencyRow", "latency_table", "risk_table", "pareto_front"]


@dataclass(frozen=True)
class AwarenessRow:
    """One line of ``awareness.csv`` (per-call scores of one VLM method).

    Attributes
    ----------
    method, category : str
    n_calls : int
        Calls with a score (judged, or scored 0 for giving no report).
    n_unreported : int
        Of those, calls without a report (scored 0 without the judge).
    n_judge_failed : int
        Calls the judge could not grade (left out).
    awareness_mean, awareness_low, awareness_high : float
        Mean and 95 % t-interval.
    hazard_mean, implication_mean, action_mean : float
    latency_call_mean_s, latency_call_low_s, latency_call_high_s, latency_call_median_s : float
        Per-call latency of the scored calls [s].
    """

    method: str
    category: str
    n_calls: int
    n_unreported: int
    n_judge_failed: int
    awareness_mean: float
    awareness_low: float
    awareness_high: float
    hazard_mean: float
    implication_mean: float
    action_mean: float
    latency_call_mean_s: float
    latency_call_low_s: float
    latency_call_high_s: float
    latency_call_median_s: float

    CSV_COLUMNS = ("method", "category", "n_calls", "n_unreported", "n_judge_failed", "awareness_mean",
                   "awareness_low", "awareness_high", "hazard_mean", "implication_mean", "action_mean",
                   "latency_call_mean_s", "latency_call_low_s", "latency_call_high_s", "latency_call_median_s")

    def csv_row(self) -> list:
        return [getattr(self, c) for c in self.CSV_COLUMNS]


def _mean(xs) -> float:
    xs = [x for x in xs if np.isfinite(x)]
    return float(np.mean(xs)) if xs else float("nan")


def awareness_table(scenes, judgements: dict, methods) -> list:
    """Awareness rows per VLM method, ``all`` first then each category present.

    Parameters
    ----------
    scenes : sequence of Scene
    judgements : dict
        ``{method: [CallJudgement, ...]}``.
    methods : sequence of str
    """
    cat_of = {s.scene_id: s.category for s in scenes}
    present = [c for c in Category if c in set(cat_of.values())]
    rows = []
    for m in methods:
        if m not in judgements:
            continue
        js = judgements[m]
        groups = [(ALL, js)] + [(c.value, [j for j in js if cat_of.get(j.scene_id) is c]) for c in present]
        for cat, g in groups:
            ok = [j for j in g if j.scores.valid]
            aw = mean_ci([j.scores.awareness for j in ok])
            lat = mean_ci([j.call_latency_s for j in ok])
            rows.append(AwarenessRow(m, cat, len(ok), sum(1 for j in ok if not j.judged),
                                     sum(1 for j in g if not j.scores.valid), aw.mean, aw.low, aw.high,
                                     _mean([j.scores.hazard for j in ok]),
                                     _mean([j.scores.implication for j in ok]),
                                     _mean([j.scores.action for j in ok]),
                                     lat.mean, lat.low, lat.high, lat.median))
    return rows


@dataclass(frozen=True)
class LatencyRow:
    """One line of ``latency.csv``.

    Attributes
    ----------
    method, category : str
    level : str
        ``call`` (every model call) or ``decision`` (one per scene).
    n : int
    mean_s, low_s, high_s, median_s : float
        Mean, 95 % t-interval and median [s].
    """

    method: str
    category: str
    level: str
    n: int
    mean_s: float
    low_s: float
    high_s: float
    median_s: float

    CSV_COLUMNS = ("method", "category", "level", "n", "mean_s", "low_s", "high_s", "median_s")

    def csv_row(self) -> list:
        return [getattr(self, c) for c in self.CSV_COLUMNS]


def latency_table(scenes, decisions: dict, methods) -> list:
    """Per-call (model methods only) and per-decision latency, overall and per category."""
    present = [c for c in Category if any(s.category is c for s in scenes)]
    rows = []
    for m in methods:
        per = decisions.get(m, {})
        groups = [(ALL, scenes)] + [(c.value, [s for s in scenes if s.category is c]) for c in present]
        for cat, g in groups:
            ds = [per[s.scene_id] for s in g if s.scene_id in per]
            calls = [c.latency_s for d in ds for c in d.calls]
            if calls:
                ci = mean_ci(calls)
                rows.append(LatencyRow(m, cat, "call", ci.n, ci.mean, ci.low, ci.high, ci.median))
            ci = mean_ci([d.latency_s for d in ds])
            rows.append(LatencyRow(m, cat, "decision", ci.n, ci.mean, ci.low, ci.high, ci.median))
    return rows


def risk_table(scenes, decisions: dict, methods, categories=None) -> list:
    """:class:`~lookout.evaluation.risk_relief.RiskSummary` per method.

    Uses the scenes with a hazard point (and, if ``categories`` is given,
    only those categories) that the method decided.
    """
    use = [s for s in scenes if s.hazard_body_m is not None
           and (categories is None or s.category.value in categories)]
    out = []
    for m in methods:
        per = decisions.get(m, {})
        out.append(summarise_relief(m, [(s.scene_id, s.candidates, per[s.scene_id].choice_id, s.hazard_body_m)
                                         for s in use if s.scene_id in per], HORIZONS_S))
    return out


def pareto_front(latency, score) -> list:
    """Indices of the points no other point beats (latency <= and score >= with one strict), by latency.

    Parameters
    ----------
    latency, score : sequence of float
        Lower latency and higher score are better; non-finite points never
        belong to the front.
    """
    lat = np.asarray(latency, dtype=float)
    sc = np.asarray(score, dtype=float)
    idx = [i for i in range(lat.size) if np.isfinite(lat[i]) and np.isfinite(sc[i])]
    front = []
    for i in idx:
        dominated = any((lat[j] <= lat[i] and sc[j] >= sc[i]) and (lat[j] < lat[i] or sc[j] > sc[i])
                        for j in idx if j != i)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: (lat[i], -sc[i]))
