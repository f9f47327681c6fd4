"""Offline selectors: geometry baselines and the simulation's ground-truth oracle.

They share the interface of :class:`lookout.selector.vlm.VLMSelector`
(``name``, ``select(candidates, overlay=None) -> Decision``), ignore the
overlay, and label every decision with their own name. With K = 0 every
selector returns 0 with ``no_candidates``. Ties go to the smaller id.

==================  ===========================================================
name                choice
==================  ===========================================================
``keep-station``    always 0
``keep-course``     smallest |bearing| of the endpoint from the anchor
``keep-starboard``  largest bearing (most to starboard, bearing > 0 starboard)
``forward``         largest endpoint x in {b}
``clearance``       largest minimum clearance along the path: the BEV's
                    metric clearance [m] when every candidate has one
                    (``min_clearance_m``), else the camera's [px]
``oracle``          largest standoff from the known hazards (the nearest one
                    counts) ``horizon_s`` = 30 s into the maneuver at 1 kn,
                    0 included (station keeping stays at the anchor);
                    simulation and evaluation only
==================  ===========================================================
"""
from __future__ import annotations

import time

import numpy as np

from lookout.candidate_set import CandidateSet
from lookout.risk import candidate_standoffs, maneuver_start_s

from .decision import Decision, FallbackReason

__all__ = ["OfflineSelector", "KeepStation", "KeepCourse", "KeepStarboard", "Forward", "Clearance", "Oracle",
           "OFFLINE_SELECTORS"]


class OfflineSelector:
    """Base class: subclasses implement :meth:`choose` for K >= 1."""

    name = "offline"

    def choose(self, candidates: CandidateSet) -> int:  # pragma: no cover - abstract
        raise NotImplementedError

    def select(self, candidates: CandidateSet, overlay=None, bev=None) -> Decision:
        """Choose 0..K (the overlay and the BEV map are not used)."""
        t0 = time.perf_counter()
        if candidates.K == 0:
            choice, reason = 0, FallbackReason.NO_CANDIDATES
        else:
            choice, reason = int(self.choose(candidates)), None
        return Decision(choice_id=choice, selector=self.name, votes=(choice,), fallback_reason=reason,
                        latency_s=time.perf_counter() - t0, prompt_sha256=None, calls=())

    def __repr__(self) -> str:
        return f"{type(self).__name__}()"


def _argbest(candidates: CandidateSet, key) -> int:
    """Id maximising ``key(candidate)``; the smaller id on ties."""
    best = max(candidates, key=lambda c: (key(c), -c.id))
    return best.id


class KeepStation(OfflineSelector):
    name = "keep-station"

    def choose(self, candidates):
        return 0


class KeepCourse(OfflineSelector):
    name = "keep-course"

    def choose(self, candidates):
        return _argbest(candidates, lambda c: -abs(c.bearing_rad))


class KeepStarboard(OfflineSelector):
    name = "keep-starboard"

    def choose(self, candidates):
        return _argbest(candidates, lambda c: c.bearing_rad)


class Forward(OfflineSelector):
    name = "forward"

    def choose(self, candidates):
        return _argbest(candidates, lambda c: float(c.endpoint_body_m[0]))


class Clearance(OfflineSelector):
    name = "clearance"

    def choose(self, candidates):
        if all(c.min_clearance_m is not None for c in candidates):
            return _argbest(candidates, lambda c: float(c.min_clearance_m))
        return _argbest(candidates, lambda c: float(c.min_clearance_px))


class Oracle(OfflineSelector):
    """Ground-truth selector for simulation and evaluation.

    Parameters
    ----------
    hazards_body_m : array_like, shape (J, 2) or (2,)
        Hazard points on the water plane in {b} at the alert pose [m]; at least one.
    horizon_s : float
        Horizon H [s] (30 s): H seconds of maneuver, counted from when the
        maneuvers start (:func:`lookout.risk.maneuver_start_s`): the frame for
        the paper's straight set (the paper's kinematics: at rest at the
        anchor, no latency), the predicted turn-in time (the decision's
        arrival) for a dynamics-aware set. Counted from the frame instead, a
        latency close to H would leave every choice on the same track until
        the horizon (all scores equal, station keeping by the tie rule), and
        any latency would cut the time a leg has to gain by it.
    speed_m_s : float, optional
        Maneuver speed [m/s]; default the vessel's anomaly speed (1 kn).

    Raises
    ------
    ValueError
        When no hazard is given: the oracle has nothing to judge by.
    """

    name = "oracle"

    def __init__(self, hazards_body_m=None, horizon_s: float = 30.0, speed_m_s: float | None = None):
        if hazards_body_m is None:
            raise ValueError("oracle: no hazard known; give hazards_body_m (from the scene's ground truth)")
        hz = np.asarray(hazards_body_m, dtype=float)
        if hz.ndim == 1:
            hz = hz.reshape(1, -1)
        if hz.ndim != 2 or hz.shape[1] != 2 or hz.shape[0] == 0 or not np.all(np.isfinite(hz)):
            raise ValueError(f"oracle: hazards_body_m must be finite points of shape (J, 2), J >= 1; got {hz.shape}")
        self.hazards_body_m = hz
        self.horizon_s = float(horizon_s)
        self.speed_m_s = speed_m_s

    def score_time_s(self, candidates: CandidateSet, horizon_s: float | None = None) -> float:
        """When the standoff is scored, from the frame [s]: the maneuvers' start plus the horizon."""
        return maneuver_start_s(candidates) + float(self.horizon_s if horizon_s is None else horizon_s)

    def standoffs(self, candidates: CandidateSet) -> dict:
        """``{id: standoff horizon_s into the maneuver [m]}`` for 0 and every candidate (predicted tracks when the
        set has them; :meth:`score_time_s`)."""
        return candidate_standoffs(candidates, self.hazards_body_m, self.score_time_s(candidates), self.speed_m_s)

    def choose(self, candidates):
        d = self.standoffs(candidates)
        return max(d, key=lambda k: (d[k], -k))

    def __repr__(self) -> str:
        return f"Oracle(hazards_body_m={self.hazards_body_m.tolist()}, horizon_s={self.horizon_s})"


OFFLINE_SELECTORS = {cls.name: cls for cls in (KeepStation, KeepCourse, KeepStarboard, Forward, Clearance, Oracle)}
