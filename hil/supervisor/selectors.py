"""A ground-truth selector for dynamics-aware candidates that does not trade the near term for the far.

``oracle-safe`` (simulation and evaluation only, like ``oracle``): among 0 and
the candidates whose predicted standoff ``horizon_s`` (30 s) into the maneuver
is not below station keeping's, the one with the largest predicted standoff
``late_horizon_s`` (60 s) into it (both counted from the decision's arrival,
as the ``oracle``'s horizon); ties to the smaller id. With straight
candidates the predictions are the paper's kinematics; with dynamics-aware
ones (``candidates.model: dynamics``) the predicted tracks
(:func:`lookout.risk.candidate_standoffs`). Why: the paper's oracle looks 30 s
ahead only; with the vessel's dynamics almost no leg gains standoff 30 s into
it, so it keeps station even where a leg would gain by 60 s without costing
anything at 30 s.
"""
from __future__ import annotations

from lookout.risk import candidate_standoffs
from lookout.selector import Oracle

__all__ = ["SafetyFirstOracle", "SAFE_ORACLE"]

SAFE_ORACLE = "oracle-safe"


class SafetyFirstOracle(Oracle):
    """See the module docstring. ``standoffs`` (the re-decision's score) stays the 30 s one."""

    name = SAFE_ORACLE

    def __init__(self, hazards_body_m=None, horizon_s: float = 30.0, speed_m_s: float | None = None,
                 late_horizon_s: float = 60.0):
        super().__init__(hazards_body_m, horizon_s, speed_m_s)
        if not late_horizon_s >= horizon_s:
            raise ValueError(f"late_horizon_s: expected >= horizon_s ({horizon_s}), got {late_horizon_s!r}")
        self.late_horizon_s = float(late_horizon_s)

    def choose(self, candidates):
        near = candidate_standoffs(candidates, self.hazards_body_m, self.score_time_s(candidates), self.speed_m_s)
        late = candidate_standoffs(candidates, self.hazards_body_m, self.score_time_s(candidates, self.late_horizon_s),
                                   self.speed_m_s)
        ok = [k for k in near if near[k] >= near[0] - 1e-9]
        return max(ok, key=lambda k: (late[k], -k))
