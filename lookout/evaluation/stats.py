"""Interval estimates used in every evaluation table.

Proportions (Accept@1, Best@1) get the Wilson score interval; continuous
outcomes (awareness, latency, standoff) get the Student-t interval of the
mean. Both at 95 % by default, as the paper reports them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["wilson_interval", "MeanCI", "mean_ci", "Z_95"]

#: two-sided 97.5 % quantile of the standard normal distribution
Z_95 = 1.959963984540054


def wilson_interval(successes: int, n: int, z: float = Z_95) -> tuple[float, float, float]:
    """Wilson score interval of a binomial proportion.

    With ``p = k/n``::

        centre = (p + z^2 / (2n)) / (1 + z^2/n)
        half   = z / (1 + z^2/n) * sqrt(p (1 - p) / n + z^2 / (4 n^2))

    Parameters
    ----------
    successes : int
        Number of successes ``k`` (0 <= k <= n).
    n : int
        Number of trials; ``n = 0`` gives ``(nan, nan, nan)``.
    z : float
        Normal quantile (1.96 for 95 %).

    Returns
    -------
    (p, low, high) : tuple of float
        Point estimate and interval bounds in [0, 1].
    """
    k, n = int(successes), int(n)
    if n < 0 or k < 0 or k > n:
        raise ValueError(f"wilson_interval: expected 0 <= successes <= n, got successes={k}, n={n}")
    if n == 0:
        return math.nan, math.nan, math.nan
    p = k / n
    z2 = z * z
    denom = 1.0 + z2 / n
    centre = (p + z2 / (2.0 * n)) / denom
    half = z / denom * math.sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n))
    return p, max(0.0, centre - half), min(1.0, centre + half)


@dataclass(frozen=True)
class MeanCI:
    """Mean with a two-sided Student-t confidence interval and the median.

    Attributes
    ----------
    n : int
        Number of finite samples used.
    mean, low, high, median : float
        ``nan`` when ``n = 0``; ``low = high = mean`` when ``n = 1`` (no spread
        can be estimated from one sample, the interval is reported as
        degenerate rather than invented).
    half_width : float
        ``high - mean``.
    """

    n: int
    mean: float
    low: float
    high: float
    median: float

    @property
    def half_width(self) -> float:
        return self.high - self.mean


def mean_ci(values, confidence: float = 0.95) -> MeanCI:
    """Mean, t-interval and median of the finite entries of ``values``.

    ``mean +- t_{(1+c)/2, n-1} * s / sqrt(n)`` with ``s`` the sample standard
    deviation (ddof = 1).
    """
    x = np.asarray(list(values) if not isinstance(values, np.ndarray) else values, dtype=float).ravel()
    x = x[np.isfinite(x)]
    n = int(x.size)
    if n == 0:
        return MeanCI(0, math.nan, math.nan, math.nan, math.nan)
    mean = float(x.mean())
    median = float(np.median(x))
    if n == 1:
        return MeanCI(1, mean, mean, mean, median)
    from scipy.special import stdtrit  # Student-t quantile (lighter import than scipy.stats)

    half = float(stdtrit(n - 1, 0.5 + confidence / 2.0) * x.std(ddof=1) / math.sqrt(n))
    return MeanCI(n, mean, mean - half, mean + half, median)
