"""FB-n aggregation: strict majority over the calls' votes, else station keeping.

With n votes a_1..a_n (an invalid call votes 0) and counts c_k::

    a = argmax_k c_k   if max_k c_k > floor(n / 2)
    a = 0              otherwise (fallback_reason = no_majority)

Which ``fallback_reason`` a 0 carries:

1. K = 0: ``no_candidates`` (no call is made).
2. A strict majority for a candidate k >= 1: ``None``.
3. A strict majority for 0 made of *valid* votes for 0 alone: ``None``
   (the model chose to keep station).
4. Otherwise, when some calls failed and their forced zeros made up the
   majority for 0: the most frequent failure reason among the failed calls;
   a tie in count goes to the first of ``timeout``, ``http_error``,
   ``invalid_json``, ``out_of_range``.
5. No strict majority at all: ``no_majority``.
"""
from __future__ import annotations

from collections import Counter

from .decision import REASON_PRECEDENCE, FallbackReason

__all__ = ["strict_majority", "aggregate_calls"]


def strict_majority(votes) -> int | None:
    """The id with more than floor(n/2) of the ``n`` votes, or None."""
    votes = [int(v) for v in votes]
    if not votes:
        return None
    winner, count = Counter(votes).most_common(1)[0]
    return winner if count > len(votes) // 2 else None


def aggregate_calls(calls) -> tuple:
    """Choose from call records.

    Parameters
    ----------
    calls : sequence of CallRecord
        At least one call.

    Returns
    -------
    (choice_id, fallback_reason, text_call)
        ``text_call`` is the first valid call that voted for ``choice_id``
        (None if there is none).
    """
    calls = list(calls)
    if not calls:
        raise ValueError("aggregate_calls needs at least one call")
    n = len(calls)
    winner = strict_majority(c.choice_id for c in calls)
    if winner is None:
        choice, reason = 0, FallbackReason.NO_MAJORITY
    elif winner != 0:
        choice, reason = winner, None
    else:
        choice = 0
        valid_zero = sum(1 for c in calls if c.valid and c.choice_id == 0)
        if valid_zero > n // 2:
            reason = None
        else:
            reason = _dominant_failure(calls)
    text_call = next((c for c in calls if c.valid and c.choice_id == choice), None)
    return choice, reason, text_call


def _dominant_failure(calls) -> FallbackReason:
    counts = Counter(c.reason for c in calls if not c.valid and c.reason is not None)
    if not counts:
        return FallbackReason.NO_MAJORITY
    best = max(counts.values())
    for reason in REASON_PRECEDENCE:
        if counts.get(reason, 0) == best:
            return reason
    return max(counts, key=counts.get)
