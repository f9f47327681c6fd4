"""The runtime safety shield: the autonomy's order is stopped before its hull can touch what the sensors see.

Every ``period_s`` (default 0.2 s) while the autonomy executes an alert
order, the shield predicts where the order takes the hull over its stopping
distance and asks the latest BEV (:class:`lookout.bev.TrackGate` on the
:class:`lookout.bev.BevPerception` grid the supervisor keeps) whether the
hull plus the margin stays in observed free space::

    d_stop  = U (t_react + T_hold) + margin       U = |nu_xy| [m/s]
              (t_react = the check period + ``reaction_s``; T_hold the velocity time constant of
              station keeping, :data:`hil.supervisor.predict.FITTED`: the DP hold at the present pose
              decays the speed with that time constant, so the vessel stops within U T_hold)
    tracks  = the order's own track over max(d_stop, min_lookahead_m):
                FALLBACK_PATH     from the pose onto the active leg and along it (the LOS path), the
                                  hull aligned with the leg; ends at the leg's end
                FALLBACK_STATION  a turn on the spot to the station heading (turn-to-look primitive)
              and, for every order, the braking track: along the present velocity over d_stop

A blocked track (or a BEV that is not trusted: no healthy range sensor
updated within its ``stale_s``) on ``FALLBACK_PATH`` or a turning
``FALLBACK_STATION`` stops the manoeuvre: station keeping at the present pose
and heading (the DP reference starts from the motion, i.e. it brakes), event
``shield_stop`` with the reason; the supervisor then asks for a re-decision
at once where the receding horizon is on. On an order that is already a hold
the shield can do no more than hold: a blocked braking track is the event
``shield_alarm`` (once per order). The shield only changes the autonomy's
order: the operator's input, the blend and the arbiter's weights are not its
business (:mod:`hil.hmi`), and it never touches the voyage plan. The voyage
plan itself is not checked (the route planner's responsibility; the shield
guards what the fallback does).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hil.supervisor.predict import FITTED
from lookout.bev import TrackGate
from lookout.geometry import DEFAULT_MARGIN_M
from vessel_model.angles import wrap_angle

__all__ = ["SafetyShield", "ShieldConfig", "ShieldVerdict", "braking_track", "path_track", "turn_track_on_spot"]


@dataclass(frozen=True)
class ShieldConfig:
    """Settings of the shield (SI units).

    Attributes
    ----------
    enabled : bool
        ``supervisor.shield`` (default on; off only for paper-faithful comparisons).
    period_s : float
        Check period [s], in (0, 0.2].
    margin_m : float
        Clearance of the hull to anything not observed free [m] (default 1.0).
    reaction_s : float
        Added to the period in the stopping distance [s] (the DP's first response).
    min_lookahead_m : float
        Shortest track checked ahead [m] (also at rest).
    """

    enabled: bool = True
    period_s: float = 0.2
    margin_m: float = DEFAULT_MARGIN_M
    reaction_s: float = 0.5
    min_lookahead_m: float = 2.0

    def __post_init__(self):
        if not isinstance(self.enabled, bool):
            raise ValueError(f"shield: expected true or false, got {self.enabled!r}")
        if not (0.0 < self.period_s <= 0.2):
            raise ValueError(f"shield_period_s: expected a period in (0, 0.2] s, got {self.period_s!r}")
        if not (0.0 <= self.margin_m <= 10.0):
            raise ValueError(f"shield_margin_m: expected a margin in [0, 10] m, got {self.margin_m!r}")
        if not (0.0 <= self.reaction_s <= 10.0):
            raise ValueError(f"shield_reaction_s: expected [0, 10] s, got {self.reaction_s!r}")
        if not (0.0 < self.min_lookahead_m <= 50.0):
            raise ValueError(f"shield_min_lookahead_m: expected (0, 50] m, got {self.min_lookahead_m!r}")


@dataclass(frozen=True)
class ShieldVerdict:
    """One check: ``clear``; otherwise ``reason`` (text), ``track`` (which one), ``blocked_at_m`` (distance
    along it of the first blocked sample [m]) and ``min_clearance_m`` (the gate's smallest free clearance)."""

    clear: bool
    reason: str = ""
    track: str = ""
    blocked_at_m: float = math.nan
    min_clearance_m: float = math.nan
    stopping_distance_m: float = math.nan


def _samples(p0, direction, length_m: float, step_m: float = 0.5) -> np.ndarray:
    n = max(1, int(math.ceil(length_m / step_m)))
    s = np.linspace(0.0, length_m, n + 1)
    return p0[None, :] + s[:, None] * direction[None, :]


def braking_track(pose, velocity_n, length_m: float) -> np.ndarray:
    """Poses (T, 3): the hull at its heading moved along the present velocity ``velocity_n`` over ``length_m``."""
    p = np.asarray(pose, dtype=float)
    v = np.asarray(velocity_n, dtype=float)
    speed = float(np.hypot(v[0], v[1]))
    if speed < 1e-6:
        return p[None, :].copy()
    pts = _samples(p[:2], v / speed, length_m)
    return np.column_stack([pts, np.full(len(pts), p[2])])


def path_track(pose, waypoints, length_m: float) -> np.ndarray:
    """Poses (T, 3) of a LOS path over ``length_m``: from the pose onto the nearest leg, along it to its end.

    The first pose is the present one; the others lie on the leg (the hull along it), starting at the
    pose's projection on the leg, so the turn-in and the cross-track correction are covered by the
    densified segment from the present pose to the first leg point.
    """
    p = np.asarray(pose, dtype=float)
    wp = np.asarray(waypoints, dtype=float).reshape(-1, 2)
    if len(wp) < 2:
        return p[None, :].copy()
    best, leg = math.inf, 0
    for i in range(len(wp) - 1):           # the leg nearest the pose (fallback paths have one)
        a, d = wp[i], wp[i + 1] - wp[i]
        L2 = float(d @ d)
        s = 0.0 if L2 <= 0 else float(np.clip((p[:2] - a) @ d / L2, 0.0, 1.0))
        dist = float(np.hypot(*(a + s * d - p[:2])))
        if dist < best - 1e-9:
            best, leg = dist, i
    poses = [p]
    remaining = float(length_m)
    for i in range(leg, len(wp) - 1):
        a, d = wp[i], wp[i + 1] - wp[i]
        L = float(np.hypot(*d))
        if L < 1e-9:
            continue
        u = d / L
        s0 = float(np.clip((p[:2] - a) @ u, 0.0, L)) if i == leg else 0.0
        s1 = min(L, s0 + remaining)
        psi = math.atan2(u[1], u[0])
        pts = _samples(a + s0 * u, u, max(s1 - s0, 0.0))
        poses.extend(np.column_stack([pts, np.full(len(pts), psi)]))
        remaining -= s1 - s0
        if remaining <= 1e-9:
            break
    return np.array(poses)


def turn_track_on_spot(pose, heading_rad: float) -> np.ndarray:
    """Poses (T, 3): a turn on the spot from the present heading to ``heading_rad`` (the shorter way)."""
    p = np.asarray(pose, dtype=float)
    dpsi = float(wrap_angle(heading_rad - p[2]))
    n = max(1, int(math.ceil(abs(dpsi) / math.radians(5.0))))
    psi = p[2] + dpsi * np.linspace(0.0, 1.0, n + 1)
    return np.column_stack([np.full(n + 1, p[0]), np.full(n + 1, p[1]), psi])


class SafetyShield:
    """The shield's check against a BEV (module docstring).

    Parameters
    ----------
    bev : lookout.bev.BevPerception
        The BEV the supervisor keeps fused (the gate reads its grid at each check).
    hull : lookout.geometry.HullShape
    config : ShieldConfig, optional
    """

    def __init__(self, bev, hull, config: ShieldConfig | None = None):
        self.bev = bev
        self.hull = hull
        self.config = config or ShieldConfig()
        self.gate = TrackGate(bev.grid, hull, margin_m=self.config.margin_m)
        self.checks = 0
        self.check_wall_s = 0.0             # wall clock of the checks [s] (the supervisor's counter)
        self.check_cpu_s = 0.0              # their CPU time (this thread) [s]: the work without the queue

    def stopping_distance_m(self, speed_m_s: float) -> float:
        """d_stop [m] at ``speed_m_s`` (module docstring)."""
        c = self.config
        return float(speed_m_s) * (c.period_s + c.reaction_s + FITTED.t_hold_s) + c.margin_m

    def check(self, t: float, pose, velocity_n, kind: str, waypoints=None, heading_rad=None) -> ShieldVerdict:
        """Check one order: ``kind`` is ``"path"`` (``waypoints`` (n, 2) in {n}), ``"turn"`` (station heading
        ``heading_rad``) or ``"hold"``; ``pose`` [N, E, psi], ``velocity_n`` [m/s] in {n}."""
        self.checks += 1
        self.gate.grid = self.bev.grid        # the grid object the BEV fuses into (recentring keeps it)
        v = np.asarray(velocity_n, dtype=float)[:2]
        d_stop = self.stopping_distance_m(float(np.hypot(v[0], v[1])))
        if not self.bev.trusted(t):
            return ShieldVerdict(False, "the BEV is not trusted (no healthy range sensor within its stale time)",
                                 "bev", 0.0, math.nan, d_stop)
        tracks = [("braking", braking_track(pose, v, d_stop))]
        if kind == "path" and waypoints is not None:
            tracks.append(("path", path_track(pose, waypoints, max(d_stop, self.config.min_lookahead_m))))
        elif kind == "turn" and heading_rad is not None:
            tracks.append(("turn", turn_track_on_spot(pose, float(heading_rad))))
        # one gate call for every track (one distance-field window): densify each, gate them together
        dense = [self.gate.densify(poses) for _, poses in tracks]
        cl, _ = self.gate.clearance(np.concatenate(dense), dense=True)
        req = self.gate.required_m
        start = 0
        for (name, _), q in zip(tracks, dense):
            c = cl[start:start + len(q)]
            start += len(q)
            bad = np.flatnonzero(c < req)
            if len(bad):
                k = int(bad[0])
                along = float(np.sum(np.hypot(*np.diff(q[:k + 1, :2], axis=0).T))) if k > 0 else 0.0
                return ShieldVerdict(False, f"predicted contact: the {name} track meets unknown or occupied space "
                                            f"{along:.1f} m ahead (free clearance {float(c.min()):.2f} m "
                                            f"< {req:.2f} m)", name, along, float(c.min()), d_stop)
        return ShieldVerdict(True, stopping_distance_m=d_stop)
