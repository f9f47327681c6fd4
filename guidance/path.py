"""World-fixed paths: the voyage plan and the frozen fallback polylines.

A :class:`Path` is an immutable polyline in the world frame {n} (north, east)
[m] with one commanded speed per leg. It is the object the voyage plan, the
fallback maneuver candidates (frozen in {n} at the alert) and the LOS follower
share. Nobody may modify a published path (the IMO MASS draft forbids editing
the voyage plan without approval), so every array it holds is read-only and
the class is a frozen dataclass.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from vessel_model.config import ConfigError, as_array, as_float

__all__ = ["Path", "DEFAULT_ACCEPTANCE_RADIUS_M", "DEFAULT_LOOKAHEAD_M"]

#: LOS acceptance radius of the paper (appendix "platform") [m].
DEFAULT_ACCEPTANCE_RADIUS_M = 7.5
#: LOS lookahead distance of the paper [m].
DEFAULT_LOOKAHEAD_M = 10.0


def _readonly(a: np.ndarray) -> np.ndarray:
    a = np.array(a, dtype=float)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, init=False)
class Path:
    """An immutable world polyline with per-leg speeds.

    Parameters
    ----------
    waypoints : array_like, shape (n, 2)
        Waypoints [north, east] in {n} [m], n >= 2.
    speeds_m_s : float or array_like, shape (n - 1,)
        Commanded speed on each leg [m/s] (one number for all legs); > 0.
    acceptance_radius : float, optional
        Acceptance circle radius [m]; every leg must be longer than it.
    source : str or path, optional
        File the path came from, named in every :class:`ConfigError`.
    key : str, optional
        Configuration key of the waypoint list (``"waypoints"``), used in
        errors; the speed key is ``key`` with ``waypoints`` replaced by
        ``speeds``.

    Raises
    ------
    ConfigError
        Fewer than two waypoints, NaN/inf, a non-positive speed, or a leg not
        longer than the acceptance radius (naming the file and the key).

    Attributes
    ----------
    waypoints : ndarray, shape (n, 2), read-only
    speeds_m_s : ndarray, shape (n - 1,), read-only
    leg_lengths : ndarray, shape (n - 1,), read-only  [m]
    leg_angles : ndarray, shape (n - 1,), read-only  path-tangential angle of each leg [rad]
    """

    waypoints: np.ndarray
    speeds_m_s: np.ndarray
    acceptance_radius: float
    source: str | None = None
    leg_lengths: np.ndarray = field(repr=False, compare=False, default=None)
    leg_angles: np.ndarray = field(repr=False, compare=False, default=None)

    def __init__(self, waypoints, speeds_m_s, acceptance_radius: float = DEFAULT_ACCEPTANCE_RADIUS_M,
                 source=None, key: str = "waypoints"):
        skey = key.replace("waypoints", "speeds") if "waypoints" in key else f"{key}.speeds"
        wp = as_array(waypoints, key, (None, 2), source)
        if wp.shape[0] < 2:
            raise ConfigError(source, key, f"expected at least 2 waypoints, got {wp.shape[0]}")
        R = as_float(acceptance_radius, "acceptance_radius", source, positive=True)
        d = np.diff(wp, axis=0)
        lengths = np.hypot(d[:, 0], d[:, 1])
        for i, L in enumerate(lengths):
            if L <= R:
                raise ConfigError(
                    source, f"{key}[{i + 1}]",
                    f"leg {i} is {L:.2f} m long; expected legs longer than the acceptance radius {R} m",
                )
        n_legs = wp.shape[0] - 1
        if np.ndim(speeds_m_s) == 0:
            sp = np.full(n_legs, as_float(speeds_m_s, skey, source, positive=True))
        else:
            sp = as_array(speeds_m_s, skey, (n_legs,), source)
            for i, s in enumerate(sp):
                if s <= 0.0:
                    raise ConfigError(source, f"{skey}[{i}]", f"expected a positive speed, got {s}")
        object.__setattr__(self, "waypoints", _readonly(wp))
        object.__setattr__(self, "speeds_m_s", _readonly(sp))
        object.__setattr__(self, "acceptance_radius", R)
        object.__setattr__(self, "source", None if source is None else str(source))
        object.__setattr__(self, "leg_lengths", _readonly(lengths))
        object.__setattr__(self, "leg_angles", _readonly(np.arctan2(d[:, 1], d[:, 0])))

    @property
    def n_waypoints(self) -> int:
        """Number of waypoints n."""
        return int(self.waypoints.shape[0])

    @property
    def n_legs(self) -> int:
        """Number of legs n - 1."""
        return int(self.waypoints.shape[0]) - 1

    @property
    def length(self) -> float:
        """Total length [m]."""
        return float(self.leg_lengths.sum())

    @property
    def end(self) -> np.ndarray:
        """Last waypoint [north, east] [m] (a read-only view)."""
        return self.waypoints[-1]

    def turn_angles(self) -> np.ndarray:
        """Course change at each inner waypoint, shape (n - 2,) [rad], wrapped to [-pi, pi)."""
        from vessel_model.angles import wrap_angle
        return np.asarray(wrap_angle(np.diff(self.leg_angles)), dtype=float).reshape(-1)

    def distance_to(self, point) -> float:
        """Shortest distance [m] from ``point`` [north, east] to the polyline."""
        p = np.asarray(point, dtype=float)
        best = math.inf
        for i in range(self.n_legs):
            a = self.waypoints[i]
            ab = self.waypoints[i + 1] - a
            s = min(max(float(np.dot(p - a, ab)) / float(np.dot(ab, ab)), 0.0), 1.0)
            q = a + s * ab
            best = min(best, math.hypot(p[0] - q[0], p[1] - q[1]))
        return best

    def distances_to(self, points) -> np.ndarray:
        """Vectorised :meth:`distance_to` for ``points`` shape (m, 2); returns (m,) [m]."""
        P = np.asarray(points, dtype=float).reshape(-1, 2)
        best = np.full(P.shape[0], np.inf)
        for i in range(self.n_legs):
            a = self.waypoints[i]
            ab = self.waypoints[i + 1] - a
            s = np.clip((P - a) @ ab / float(ab @ ab), 0.0, 1.0)
            q = a + s[:, None] * ab
            best = np.minimum(best, np.hypot(*(P - q).T))
        return best

    def __eq__(self, other) -> bool:
        if not isinstance(other, Path):
            return NotImplemented
        return (np.array_equal(self.waypoints, other.waypoints)
                and np.array_equal(self.speeds_m_s, other.speeds_m_s)
                and self.acceptance_radius == other.acceptance_radius)

    def __hash__(self):
        return hash((self.waypoints.tobytes(), self.speeds_m_s.tobytes(), self.acceptance_radius))
