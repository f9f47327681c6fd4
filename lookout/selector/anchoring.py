"""World anchoring: freeze the candidates in {n} with the pose at the alert.

Perception and the model take seconds while the vessel keeps drifting, so
the candidates are fixed in the world once, at t_alert::

    p_n = [N, E] + R(psi) p_b,   R(psi) = [[cos psi, -sin psi], [sin psi, cos psi]]

(:func:`lookout.camera.body_to_world`). Guidance then tracks the frozen
polyline of the chosen id, or holds the station point (the position and
heading at the alert) for id 0.
"""
from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from lookout.camera import body_to_world
from lookout.candidate_set import STATION_KEEPING_ID, CandidateSet
from vessel_model.angles import wrap_angle

__all__ = ["FallbackPlan", "freeze"]


def _readonly(a) -> np.ndarray:
    arr = np.array(a, dtype=float)
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class FallbackPlan:
    """Candidates frozen in the world frame.

    Attributes
    ----------
    pose_at_alert : ndarray, shape (3,)
        [N, E, psi] at the alert [m, m, rad] (read-only).
    station_point : ndarray, shape (2,)
        Station-keeping position [N, E] in {n} [m] (read-only).
    station_heading_rad : float
        Heading to hold at the station point [rad].
    paths : Mapping[int, ndarray (N_l, 2)]
        World polyline of every candidate id, anchor first, endpoint last,
        in {n} [m] (read-only arrays).
    t_alert : float or None
        Alert time [s], when known.
    """

    pose_at_alert: np.ndarray
    station_point: np.ndarray
    station_heading_rad: float
    paths: MappingProxyType
    t_alert: float | None = None

    @property
    def ids(self) -> list:
        return sorted(self.paths)

    @property
    def station_pose(self) -> np.ndarray:
        """[N, E, psi] to hold for id 0."""
        return _readonly(np.r_[self.station_point, self.station_heading_rad])

    def path_for(self, choice_id: int):
        """World polyline (N_l, 2) for ``choice_id``; None for 0 (hold :attr:`station_pose`).

        Raises
        ------
        KeyError
            For an id that is neither 0 nor a frozen candidate.
        """
        cid = int(choice_id)
        if cid == STATION_KEEPING_ID:
            return None
        if cid not in self.paths:
            raise KeyError(f"no frozen candidate with id {cid} (ids are {self.ids}; 0 = station keeping)")
        return self.paths[cid]

    def endpoint_for(self, choice_id: int) -> np.ndarray:
        """World endpoint of ``choice_id``; the station point for 0 [m]."""
        path = self.path_for(choice_id)
        return self.station_point if path is None else path[-1]

    def to_dict(self) -> dict:
        return {"pose_at_alert": self.pose_at_alert.tolist(), "station_point": self.station_point.tolist(),
                "station_heading_rad": float(self.station_heading_rad), "t_alert": self.t_alert,
                "paths": {str(k): np.round(v, 4).tolist() for k, v in sorted(self.paths.items())}}


def freeze(candidates: CandidateSet, pose_at_alert, t_alert: float | None = None) -> FallbackPlan:
    """Fix every candidate's polyline in {n} with the pose at the alert.

    Parameters
    ----------
    candidates : CandidateSet
        Candidates with ``polyline_body_m`` in {b}.
    pose_at_alert : array_like, shape (3,)
        [N, E, psi] at t_alert [m, m, rad].
    t_alert : float, optional
        Alert time [s].

    Returns
    -------
    FallbackPlan
    """
    pose = np.asarray(pose_at_alert, dtype=float).reshape(-1)
    if pose.shape != (3,) or not np.all(np.isfinite(pose)):
        raise ValueError(f"pose_at_alert: expected finite [N, E, psi], got {pose_at_alert!r}")
    pose[2] = wrap_angle(pose[2])
    paths = {int(c.id): _readonly(body_to_world(c.polyline_body_m, pose)) for c in candidates}
    return FallbackPlan(pose_at_alert=_readonly(pose), station_point=_readonly(pose[:2]),
                        station_heading_rad=float(pose[2]), paths=MappingProxyType(paths),
                        t_alert=None if t_alert is None else float(t_alert))
