"""Human consensus ACCEPT and BEST sets from rater sheets.

For one scene with ``N`` raters, rater ``r`` marks an Acceptable set
``A_r`` (subset of {0..K}; an empty set means "none acceptable" and counts as
accepting 0, station keeping) and one Best pick ``b_r``.

::

    p_k   = (1/N) sum_r 1[k in A_r]                  acceptance share
    ACCEPT = {k : p_k >= 0.6}
    v_k   = sum_r 1[b_r = k]                         best votes
    theta = max(ceil(0.5 v_max), ceil(0.25 N))
    BEST  = {k : v_k >= theta} & ACCEPT, at most 3, ranked by
            larger v_k, then larger p_k, then smaller id.

Counts are compared as integers (``p_k >= 0.6`` as ``count >= 0.6 N``) so
that shares such as 3/5 sit exactly on the threshold.
"""
from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field

from ..candidate_set import STATION_KEEPING_ID

__all__ = ["RaterSheet", "Consensus", "consensus", "ACCEPT_SHARE", "BEST_REL", "BEST_ABS", "BEST_CAP"]

ACCEPT_SHARE = 0.6   # tau_acc
BEST_REL = 0.5       # share of the top vote count a BEST item must reach
BEST_ABS = 0.25      # share of the raters a BEST item must reach
BEST_CAP = 3         # at most this many BEST items

_EPS = 1e-9


@dataclass(frozen=True)
class RaterSheet:
    """One rater's judgement of one scene.

    Attributes
    ----------
    accept : frozenset of int
        Acceptable ids as written (empty = "none acceptable").
    best : int
        The single Best pick.
    """

    accept: frozenset
    best: int

    @property
    def effective_accept(self) -> frozenset:
        """The Acceptable set with "none acceptable" mapped to {0}."""
        return self.accept if self.accept else frozenset({STATION_KEEPING_ID})


@dataclass(frozen=True)
class Consensus:
    """ACCEPT and BEST of one scene.

    Attributes
    ----------
    accept : tuple of int
        ACCEPT, ascending.
    best : tuple of int
        BEST, ascending (``best_ranked`` keeps the ranking).
    best_ranked : tuple of int
        BEST in rank order (votes, then acceptance share, then id).
    n_raters : int
    accept_share : dict
        ``p_k`` for every id any rater accepted.
    best_votes : dict
        ``v_k`` for every id any rater picked as best.
    theta : int
        The best-vote threshold used.
    """

    accept: tuple
    best: tuple
    best_ranked: tuple
    n_raters: int
    accept_share: dict = field(default_factory=dict)
    best_votes: dict = field(default_factory=dict)
    theta: int = 0

    def to_dict(self) -> dict:
        return {"accept": list(self.accept), "best": list(self.best)}


def _ceil(x: float) -> int:
    return int(math.ceil(x - _EPS))


def consensus(sheets, accept_share: float = ACCEPT_SHARE, best_rel: float = BEST_REL,
              best_abs: float = BEST_ABS, best_cap: int = BEST_CAP) -> Consensus:
    """Consensus sets of one scene.

    Parameters
    ----------
    sheets : sequence of RaterSheet
        At least one rater.
    accept_share, best_rel, best_abs, best_cap
        The paper's constants (0.6, 0.5, 0.25, 3); change them only for
        sensitivity studies.

    Returns
    -------
    Consensus
    """
    sheets = list(sheets)
    n = len(sheets)
    if n == 0:
        raise ValueError("consensus: expected at least one rater sheet")
    acc_count = Counter()
    for s in sheets:
        acc_count.update(s.effective_accept)
    votes = Counter(s.best for s in sheets)
    share = {k: c / n for k, c in acc_count.items()}
    accept = sorted(k for k, c in acc_count.items() if c >= accept_share * n - _EPS)
    v_max = max(votes.values())
    theta = max(_ceil(best_rel * v_max), _ceil(best_abs * n))
    accept_set = set(accept)
    cands = [k for k, v in votes.items() if v >= theta and k in accept_set]
    cands.sort(key=lambda k: (-votes[k], -acc_count.get(k, 0), k))
    ranked = tuple(cands[:best_cap])
    return Consensus(accept=tuple(accept), best=tuple(sorted(ranked)), best_ranked=ranked,
                     n_raters=n, accept_share=dict(sorted(share.items())),
                     best_votes=dict(sorted(votes.items())), theta=theta)
