"""Action alignment with the human consensus: Accept@1 and Best@1.

For a method's (majority) choice ``c_s`` on scene ``s``::

    Accept@1 = mean_s 1[c_s in ACCEPT_s]        Best@1 = mean_s 1[c_s in BEST_s]

each with its 95 % Wilson interval, over the whole set (category ``all``)
and per category.
"""
from __future__ import annotations

from dataclasses import dataclass



from .stats import mean_ci, wilson_interval

__all__ = ["AlignmentRow", "alignment_table", "ALL"]

ALL = "all"


@dataclass(frozen=True)
class AlignmentRow:
    """One line of ``alignment.csv``.

    Attributes
    ----------
    method, category : str
    n : int
        Scenes.
    accept_hits, best_hits : int
    accept_at_1, accept_low, accept_high : float
    best_at_1, best_low, best_high : float
    latency_mean_s : float
        Mean per-decision latency [s].
    latency_low_s, latency_high_s, latency_median_s : float
        Its 95 % t-interval and median [s].
    """

    method: str
    category: str
    n: int
    accept_hits: int
    best_hits: int
    accept_at_1: float
    accept_low: float
    accept_high: float
    best_at_1: float
    best_low: float
    best_high: float
    latency_mean_s: float
    latency_low_s: float
    latency_high_s: float
    latency_median_s: float

    CSV_COLUMNS = ("method", "category", "n", "accept_at_1", "accept_low", "accept_high",
                   "best_at_1", "best_low", "best_high", "latency_mean_s")

    def csv_row(self) -> list:
        return [getattr(self, c) for c in self.CSV_COLUMNS]


def _row(method: str, category: str, items) -> AlignmentRow:
    n = len(items)
    acc = sum(1 for sc, choice, _ in items if choice in sc.consensus.accept)
    best = sum(1 for sc, choice, _ in items if choice in sc.consensus.best)
    pa, la, ha = wilson_interval(acc, n)
    pb, lb, hb = wilson_interval(best, n)
    lat = mean_ci([t for _, _, t in items])
    return AlignmentRow(method, category, n, acc, best, pa, la, ha, pb, lb, hb,
                        lat.mean, lat.low, lat.high, lat.median)


def alignment_table(scenes, choices: dict, methods) -> list:
    """Alignment rows, per method: ``all`` first, then each category present.

    Parameters
    ----------
    scenes : sequence of Scene
    choices : dict
        ``choices[method][scene_id] = (choice_id, decision_latency_s)``.
    methods : sequence of str
        Order of the output.

    Returns
    -------
    list of AlignmentRow
    """
    from .dataset import Category

    rows = []
    present = [c for c in Category if any(s.category is c for s in scenes)]
    for m in methods:
        per = choices[m]
        items = [(s, int(per[s.scene_id][0]), float(per[s.scene_id][1])) for s in scenes if s.scene_id in per]
        rows.append(_row(m, ALL, items))
        for cat in present:
            sub = [it for it in items if it[0].category is cat]
            if sub:   # a method not applicable to a category (the oracle without hazard points) has no row
                rows.append(_row(m, cat.value, sub))
    return rows


