"""The fast anomaly monitor: caption embedding vs. a nominal cache.

With unit-norm embeddings e and a nominal cache D = {e_1..e_N}::

    s(e; D) = 1 - max_i e_i . e                                  (anomaly score)
    s_i     = s(e_i; D minus e_i)                                (leave-one-out)
    tau     = inf{q : |{i : s_i <= q}| / N >= alpha}            (alpha = 0.95)
            = the k-th smallest s_i with k = ceil(alpha N)
    anomalous  <=>  s(e; D) > tau

``k`` is computed exactly for decimal alphas (0.95 * 200 is 190, not the
191 a floating-point ceil would give).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from fractions import Fraction
from pathlib import Path

import numpy as np

from vessel_model.config import ConfigError, read_text
from vessel_model.files import atomic_path

__all__ = ["anomaly_scores", "leave_one_out_scores", "quantile_threshold", "NominalCache", "AnomalyScore",
           "AnomalyMonitor", "calibrate", "read_captions", "DEFAULT_ALPHA", "NOMINAL_CAPTIONS",
           "ANOMALOUS_CAPTIONS"]

DEFAULT_ALPHA = 0.95
DATA_DIR = Path(__file__).resolve().parent / "data"
NOMINAL_CAPTIONS = DATA_DIR / "nominal_captions.txt"
ANOMALOUS_CAPTIONS = DATA_DIR / "anomalous_captions.txt"


def _unit(x) -> np.ndarray:
    x = np.atleast_2d(np.asarray(x, dtype=float))
    n = np.linalg.norm(x, axis=1, keepdims=True)
    if np.any(n == 0):
        raise ValueError("embeddings must be non-zero vectors")
    return x / n


def anomaly_scores(queries, cache) -> np.ndarray:
    """s = 1 - max cosine similarity of each query (M, d) to the cache (N, d); shape (M,)."""
    q, c = _unit(queries), _unit(cache)
    if q.shape[1] != c.shape[1]:
        raise ValueError(f"embedding sizes differ: queries {q.shape[1]}, cache {c.shape[1]}")
    return 1.0 - (q @ c.T).max(axis=1)


def leave_one_out_scores(cache) -> np.ndarray:
    """s_i = 1 - max_{j != i} cos(e_i, e_j) for every cache entry; shape (N,), N >= 2."""
    c = _unit(cache)
    if c.shape[0] < 2:
        raise ValueError("leave-one-out scores need at least 2 cache entries")
    sim = c @ c.T
    np.fill_diagonal(sim, -np.inf)
    return 1.0 - sim.max(axis=1)


def quantile_threshold(scores, alpha: float = DEFAULT_ALPHA) -> float:
    """tau = inf{q : share of scores <= q >= alpha} (an order statistic of ``scores``)."""
    s = np.sort(np.asarray(scores, dtype=float).ravel())
    if s.size == 0:
        raise ValueError("no scores to take a quantile of")
    if not 0.0 < float(alpha) <= 1.0:
        raise ValueError(f"alpha: expected 0 < alpha <= 1, got {alpha!r}")
    k = math.ceil(Fraction(str(float(alpha))) * s.size)      # exact for decimal alphas
    return float(s[max(k, 1) - 1])


def read_captions(path) -> list:
    """One caption a line; blank lines are skipped, surrounding whitespace stripped."""
    text = read_text(path, "a UTF-8 text file with one caption a line")
    captions = [line.strip() for line in text.splitlines() if line.strip()]
    if not captions:
        raise ConfigError(path, None, "no captions (expected one caption a line)")
    return captions


@dataclass(frozen=True)
class NominalCache:
    """Embeddings of nominal captions with their calibrated threshold.

    Attributes
    ----------
    embeddings : ndarray, shape (N, d)
        Unit-norm rows.
    captions : tuple of str
    loo_scores : ndarray, shape (N,)
    threshold : float
        tau at ``alpha``.
    alpha : float
    embedder_id : str
        ``id`` of the embedder that made the embeddings.
    """

    embeddings: np.ndarray
    captions: tuple
    loo_scores: np.ndarray
    threshold: float
    alpha: float
    embedder_id: str

    def save(self, path) -> Path:
        """Write an ``.npz`` atomically (no pickles)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        meta = json.dumps({"threshold": self.threshold, "alpha": self.alpha, "embedder_id": self.embedder_id,
                           "format": "semantic-lookout nominal cache v1"})
        with atomic_path(path, suffix=".part.npz") as tmp:
            np.savez(tmp, embeddings=self.embeddings.astype(np.float32), captions=np.array(self.captions, dtype=str),
                     loo_scores=self.loo_scores, meta=np.array(meta))
        return path

    @classmethod
    def load(cls, path) -> "NominalCache":
        path = Path(path)
        if not path.is_file():
            raise ConfigError(path, None, "file not found (expected a cache from 'semantic-lookout anomaly calibrate')")
        try:
            with np.load(path, allow_pickle=False) as z:
                meta = json.loads(str(z["meta"]))
                return cls(embeddings=np.asarray(z["embeddings"], dtype=np.float32),
                           captions=tuple(str(c) for c in z["captions"]), loo_scores=np.asarray(z["loo_scores"]),
                           threshold=float(meta["threshold"]), alpha=float(meta["alpha"]),
                           embedder_id=str(meta["embedder_id"]))
        except (KeyError, ValueError, OSError) as exc:
            raise ConfigError(path, None, f"not a nominal cache: {exc}") from None


def calibrate(captions, embedder, alpha: float = DEFAULT_ALPHA) -> NominalCache:
    """Embed nominal ``captions`` and set the leave-one-out alpha-quantile threshold."""
    captions = tuple(str(c) for c in captions)
    if len(captions) < 2:
        raise ValueError("calibration needs at least 2 nominal captions")
    e = np.asarray(embedder.embed(list(captions)), dtype=np.float32)
    loo = leave_one_out_scores(e)
    return NominalCache(embeddings=e, captions=captions, loo_scores=loo, threshold=quantile_threshold(loo, alpha),
                        alpha=float(alpha), embedder_id=str(embedder.id))


@dataclass(frozen=True)
class AnomalyScore:
    """One scored caption (the JSON line of ``semantic-lookout anomaly score``)."""

    caption: str
    score: float
    threshold: float
    anomalous: bool
    nearest: str | None = None

    def to_dict(self) -> dict:
        return {"caption": self.caption, "score": round(float(self.score), 6),
                "threshold": round(float(self.threshold), 6), "anomalous": bool(self.anomalous)}


class AnomalyMonitor:
    """Scores captions against a nominal cache.

    Parameters
    ----------
    cache : NominalCache
    embedder : embedder, optional
        Must have the cache's ``embedder_id``; by default the one named there.

    Notes
    -----
    :meth:`step` is the block form for a fixed-step loop: inputs
    ``{"caption": str | None}``; a step without a caption repeats the last
    output (the monitor runs at the captioner's rate, below the loop's).
    """

    def __init__(self, cache: NominalCache, embedder=None):
        if embedder is None:
            from .embedder import get_embedder

            embedder = get_embedder(cache.embedder_id)
        if str(embedder.id) != cache.embedder_id:
            raise ValueError(f"the cache was built with embedder {cache.embedder_id!r}, not {embedder.id!r}; "
                             "recalibrate with this embedder")
        self.cache = cache
        self.embedder = embedder
        self._cache_unit = _unit(cache.embeddings).astype(np.float32)
        self._last = {"score": 0.0, "anomalous": False, "threshold": cache.threshold}

    @property
    def threshold(self) -> float:
        return self.cache.threshold

    def score_many(self, captions) -> list:
        captions = [str(c) for c in captions]
        if not captions:
            return []
        from .embedder import single_thread_blas

        e = self.embedder.embed(captions)
        with single_thread_blas():   # a (M x d) by (d x N) product: threads only cost here
            sim = _unit(e).astype(np.float32) @ self._cache_unit.T
        best = sim.argmax(axis=1)
        s = 1.0 - sim[np.arange(len(captions)), best]
        return [AnomalyScore(caption=c, score=float(si), threshold=self.threshold, anomalous=bool(si > self.threshold),
                             nearest=self.cache.captions[b]) for c, si, b in zip(captions, s, best)]

    def score(self, caption: str) -> AnomalyScore:
        return self.score_many([caption])[0]

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        caption = inputs.get("caption")
        if caption:
            r = self.score(caption)
            self._last = {"score": r.score, "anomalous": r.anomalous, "threshold": r.threshold}
        return dict(self._last)
