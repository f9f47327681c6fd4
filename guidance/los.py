"""Lookahead-based line-of-sight (LOS) path following (Fossen 2021, ch. 12.4).

For the active leg from waypoint p_k to p_{k+1} with path-tangential angle
pi_k = atan2(E_{k+1} - E_k, N_{k+1} - N_k), the along-track distance s and
the cross-track error e (positive to starboard of the leg) are

    [s, e]^T = R(pi_k)^T (p - p_k),

and the desired course is

    chi_d = pi_k - atan(e / Delta)            (Delta = lookahead distance [m]).

Waypoint switching: the leg ends when the vessel enters the acceptance circle
of radius R around p_{k+1}, or (safe fallback, so a vessel pushed wide of the
circle never turns back for it) when it passes the normal of the leg end,
s >= L_k. The path is finished when the last leg ends.
"""
from __future__ import annotations

import math

from vessel_model.angles import wrap_angle
from vessel_model.config import as_float

from .path import DEFAULT_ACCEPTANCE_RADIUS_M, DEFAULT_LOOKAHEAD_M, Path

__all__ = ["LOSGuidance"]


class LOSGuidance:
    """Lookahead-based LOS guidance with waypoint switching.

    Parameters
    ----------
    path : Path
        The world polyline to follow (never modified).
    lookahead : float, optional
        Lookahead distance Delta [m] (paper: 10 m).
    acceptance_radius : float, optional
        Acceptance circle radius R [m] (paper: 7.5 m). If ``None`` the path's
        own radius is used.

    Notes
    -----
    ``step`` returns ``psi_d`` as the desired *course* chi_d [rad]; the
    heading autopilot underneath may subtract the estimated sideslip (see
    :class:`guidance.MotionController`).
    """

    def __init__(self, path: Path, lookahead: float = DEFAULT_LOOKAHEAD_M,
                 acceptance_radius: float | None = DEFAULT_ACCEPTANCE_RADIUS_M):
        if not isinstance(path, Path):
            raise TypeError(f"path: expected a guidance.Path, got {type(path).__name__}")
        self.path = path
        self.lookahead = as_float(lookahead, "lookahead", positive=True)
        R = path.acceptance_radius if acceptance_radius is None else acceptance_radius
        self.acceptance_radius = as_float(R, "acceptance_radius", positive=True)
        # Plain Python copies of the (read-only) path for the hot loop.
        self._wp = [tuple(map(float, p)) for p in path.waypoints]
        self._ang = [float(a) for a in path.leg_angles]
        self._len = [float(L) for L in path.leg_lengths]
        self._spd = [float(s) for s in path.speeds_m_s]
        self._cs = [(math.cos(a), math.sin(a)) for a in self._ang]      # per leg, for leg_frame
        self.wp_index = 1          # index of the waypoint being approached
        self.finished = False
        self.reached = 0           # number of waypoints reached, the start one included

    def reset(self) -> None:
        """Restart at the first leg."""
        self.wp_index = 1
        self.finished = False
        self.reached = 0

    def leg_frame(self, north: float, east: float, leg: int) -> tuple[float, float]:
        """Along-track s and cross-track e [m] of a position relative to leg ``leg``."""
        n0, e0 = self._wp[leg]
        c, s = self._cs[leg]
        dn, de = north - n0, east - e0
        return c * dn + s * de, -s * dn + c * de

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """One guidance step.

        Parameters
        ----------
        t, dt : float
            Time and step [s] (unused; the law is static).
        inputs : dict
            ``"eta"``: array, shape (3,), the (estimated) pose [N, E, psi] in {n}.

        Returns
        -------
        dict
            ``psi_d`` desired course [rad], ``U_d`` commanded speed [m/s] (leg
            speed; 0 once finished), ``cross_track_m`` e [m] (positive to
            starboard of the active leg), ``along_track_m`` s [m],
            ``wp_index`` waypoint being approached (1..n-1; n-1 stays after
            the end), ``waypoints_reached`` (0..n, the start waypoint
            included) and ``finished``.
        """
        eta = inputs["eta"]
        north, east = float(eta[0]), float(eta[1])
        last = len(self._wp) - 1
        R2 = self.acceptance_radius * self.acceptance_radius
        if self.reached == 0:
            # The start waypoint counts as reached once the vessel is inside its
            # acceptance circle or past the normal of the first leg's start.
            s0, _ = self.leg_frame(north, east, 0)
            n0, e0 = self._wp[0]
            if s0 >= 0.0 or (north - n0) ** 2 + (east - e0) ** 2 <= R2:
                self.reached = 1
        while not self.finished:
            k = self.wp_index
            s_along, _ = self.leg_frame(north, east, k - 1)
            nk, ek = self._wp[k]
            inside = (north - nk) ** 2 + (east - ek) ** 2 <= R2
            if inside or s_along >= self._len[k - 1]:
                self.reached = max(self.reached, k) + 1
                if k >= last:
                    self.finished = True
                else:
                    self.wp_index = k + 1
            else:
                break
        leg = self.wp_index - 1
        s_along, e = self.leg_frame(north, east, leg)
        chi_d = wrap_angle(self._ang[leg] - math.atan(e / self.lookahead))
        return {
            "psi_d": chi_d,
            "U_d": 0.0 if self.finished else self._spd[leg],
            "cross_track_m": e,
            "along_track_m": s_along,
            "wp_index": self.wp_index,
            "waypoints_reached": self.reached,
            "finished": self.finished,
        }
