"""Metric gating: a predicted track survives only if the swept hull plus a margin stays in observed free space.

A track is a sequence of poses (T, 3) [N, E, psi] in {n} (a straight leg
from :func:`leg_track`, a turn-to-look primitive, or any prediction such as
the closed loop's track predictor). The check, per :class:`TrackGate`:

1. the track is resampled so that no cover disk of the hull
   (:class:`~lookout.geometry.HullShape`) moves more than ``spacing_m``
   between samples (:meth:`TrackGate.densify`);
2. the exact distance field of the grid's free cells
   (:meth:`~lookout.bev.grid.OccupancyGrid.clearance_window`, over the
   window the track can reach) gives, for every disk centre p in cell c, a
   lower bound on the distance from p to anything not observed free:
   ``field(c) - |p - c| - res / sqrt 2`` (the last term: the extent of the
   non-free cell);
3. the free clearance of a sample is the smallest bound over its disks less
   the disk radius; the track is clear when every sample has at least
   ``margin_m + spacing_m / 2`` (between two samples a disk is within half
   the spacing of one of them).

Every step of the bound errs on the safe side (the disks hold the hull, the
cells' extents are subtracted, unknown counts as blocked), so a track that
passes keeps the hull plus the margin in cells the sensors saw free.

:func:`ground_truth_clearance` gives the same tracks' verdict from the
scene's polygons (:class:`~lookout.geometry.ContactModel`), to measure the
false rejects and to check that no accepted track touches an object.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vessel_model.config import ConfigError, as_array, as_float

from ..geometry.contact import DEFAULT_MARGIN_M, ContactModel
from ..geometry.hull import HullShape
from .grid import OccupancyGrid

__all__ = ["TrackGate", "GateVerdict", "densify_track", "resample_track", "leg_track", "turn_track",
           "ground_truth_clearance", "wrap_angle"]


def wrap_angle(a):
    """Angles wrapped to [-pi, pi)."""
    return (np.asarray(a, float) + math.pi) % (2 * math.pi) - math.pi


@dataclass(frozen=True)
class GateVerdict:
    """The result of gating one track.

    Attributes
    ----------
    clear : bool
        Every sample keeps the hull plus the margin in observed free space.
    first_blocked : int
        Index (into ``poses``) of the first sample that does not; -1 when clear.
    min_clearance_m : float
        Smallest free clearance over the samples [m] (a lower bound; may be negative).
    poses : ndarray, shape (T, 3)
        The resampled track.
    clearance_m : ndarray, shape (T,)
        Free clearance of every sample [m].
    """

    clear: bool
    first_blocked: int
    min_clearance_m: float
    poses: np.ndarray
    clearance_m: np.ndarray


class TrackGate:
    """Tracks against one occupancy grid (which it reads at each call: the latest fused state).

    Parameters
    ----------
    grid : OccupancyGrid
    hull : HullShape
    margin_m : float
        Required clearance of the hull to anything not observed free [m], >= 0 (default 1.0).
    spacing_m : float
        Largest motion of a cover disk between samples [m], > 0 (default 0.2).
    clearance_cap_m : float, optional
        Clearances are computed exactly (as the bound above) up to this value and reported capped at it
        [m], so a track's figure does not depend on the window the other tracks of the same call make
        the distance field over. Default (None): the requirement itself, the smallest window and the
        fastest check (the shield's yes / no); the candidates ask for 5 m to rank by clearance.
    """

    def __init__(self, grid: OccupancyGrid, hull: HullShape, margin_m: float = DEFAULT_MARGIN_M,
                 spacing_m: float = 0.2, clearance_cap_m: float | None = None):
        self.grid = grid
        self.hull = hull
        self.margin_m = as_float(margin_m, "margin_m", "TrackGate", min_value=0.0)
        self.spacing_m = as_float(spacing_m, "spacing_m", "TrackGate", positive=True)
        self._dx = hull.disk_centres_body_m[None, :, 0].copy()
        self._dy = hull.disk_centres_body_m[None, :, 1].copy()
        self._arm = float(np.max(np.abs(hull.disk_centres_body_m[:, 0]))) if len(hull.disk_centres_body_m) else 0.0
        self._cell_extent = grid.res * math.sqrt(0.5)
        cap = 0.0 if clearance_cap_m is None else as_float(clearance_cap_m, "clearance_cap_m", "TrackGate",
                                                           positive=True)
        self.clearance_cap_m = max(cap, self.required_m)
        self._reach_cells = (hull.disk_radius_m + self.clearance_cap_m) / grid.res + 2.0

    @property
    def required_m(self) -> float:
        """Free clearance every sample needs [m]: the margin plus half the sample spacing."""
        return self.margin_m + 0.5 * self.spacing_m

    def densify(self, poses) -> np.ndarray:
        """The track resampled for this gate's hull and spacing (:func:`densify_track`)."""
        return resample_track(poses, self._arm, self.spacing_m)

    def clearance(self, poses, dense: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Free clearance (T,) [m] of the hull at each sample of the (resampled) track, and the samples.

        ``dense``: the poses are already spaced (skip :meth:`densify`).
        """
        p = np.asarray(poses, float) if dense else self.densify(poses)
        if p.ndim != 2 or p.shape[1] != 3:
            p = np.reshape(p, (-1, 3))
        g = self.grid
        res = g.res
        # cover-disk centres (T, n) in fractional cells, straight from the poses (hull.disks_world inlined)
        c, s = np.cos(p[:, 2:3]), np.sin(p[:, 2:3])
        qn = (p[:, 0:1] + c * self._dx - s * self._dy - g.origin[0]) * (1.0 / res)
        qe = (p[:, 1:2] + s * self._dx + c * self._dy - g.origin[1]) * (1.0 / res)
        # the window the disks can reach: their bounding box plus the disk radius, the requirement and 2 cells
        reach = self._reach_cells
        lo = (int(math.floor(qn.min() - reach)), int(math.floor(qe.min() - reach)))
        hi = (int(math.ceil(qn.max() + reach)) + 1, int(math.ceil(qe.max() + reach)) + 1)
        field, lo_c = g.clearance_window(lo, hi)
        rn, re_ = np.floor(qn), np.floor(qe)
        r = rn.astype(np.intp) - lo_c[0]
        col = re_.astype(np.intp) - lo_c[1]
        h, w = field.shape
        if h == 0 or w == 0:
            return np.full(len(p), -np.inf), p
        inside = (r >= 0) & (r < h) & (col >= 0) & (col < w)
        clipped = not inside.all()
        if clipped:                       # the track leaves the grid: nothing is known there
            r = np.clip(r, 0, h - 1)
            col = np.clip(col, 0, w - 1)
        f = field[r, col]
        off = np.hypot(qn - rn - 0.5, qe - re_ - 0.5) * res
        bound = f - off - self._cell_extent
        bound[f <= 0] = -np.inf
        if clipped:
            bound[~inside] = -np.inf
        # exact up to the cap whatever the window (it reaches the cap beyond every disk), capped there
        return np.minimum(bound.min(axis=1) - self.hull.disk_radius_m, self.clearance_cap_m), p

    def check(self, poses, dense: bool = False) -> GateVerdict:
        """Gate one track (T, 3) [N, E, psi]; see the module docstring."""
        cl, p = self.clearance(poses, dense)
        bad = np.flatnonzero(cl < self.required_m)
        first = int(bad[0]) if len(bad) else -1
        return GateVerdict(first < 0, first, float(cl.min()) if len(cl) else math.inf, p, cl)

    def track_clear(self, poses) -> bool:
        """The runtime shield's question: does the hull plus the margin stay in observed free space?"""
        cl, _ = self.clearance(poses)
        return bool(len(cl) == 0 or cl.min() >= self.required_m)


def densify_track(poses, hull: HullShape, spacing_m: float) -> np.ndarray:
    """Poses (T', 3) with at most ``spacing_m`` of cover-disk motion between consecutive samples.

    Each segment of ``poses`` (T, 3) [N, E, psi] is split evenly into ``ceil((|dp| + |dpsi| a) / spacing)``
    parts, ``a`` the largest disk offset from the body origin; headings follow the shorter turn.
    """
    arm = float(np.max(np.abs(hull.disk_centres_body_m[:, 0]))) if len(hull.disk_centres_body_m) else 0.0
    return resample_track(poses, arm, spacing_m)


def resample_track(poses, arm_m: float, spacing_m: float) -> np.ndarray:
    """:func:`densify_track` for a body point at most ``arm_m`` from the body origin (the hull's disks)."""
    p = np.asarray(poses, float)
    if p.ndim == 1:
        p = p[None]
    if p.ndim != 2 or p.shape[1] != 3 or not np.isfinite(p).all():
        raise ConfigError("track", "poses", f"expected finite poses of shape (T, 3), got {p.shape}")
    if len(p) < 2:
        return p.copy()
    d = p[1:] - p[:-1]
    d[:, 2] = (d[:, 2] + math.pi) % (2 * math.pi) - math.pi
    move = np.hypot(d[:, 0], d[:, 1]) + np.abs(d[:, 2]) * arm_m
    n = np.ceil(move * (1.0 / spacing_m)).astype(np.intp)
    np.maximum(n, 1, out=n)
    if len(d) == 1:
        k = int(n[0])
        out = np.empty((k + 1, 3))
        out[:k] = p[0] + (np.arange(k) * (1.0 / k))[:, None] * d[0]
        out[k] = p[-1]
        return out
    idx = np.repeat(np.arange(len(d)), n)
    first = np.cumsum(n) - n
    frac = (np.arange(int(n.sum())) - first[idx]) / n[idx]
    out = p[idx] + frac[:, None] * d[idx]
    return np.vstack([out, p[-1:]])


def leg_track(pose0, end_n, turn_rate_rad_s: float = 0.2, speed_m_s: float = 0.5144,
              astern: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """A kinematic straight leg: turn on the spot to the leg's bearing, then move to ``end_n`` along it.

    Parameters
    ----------
    pose0 : array_like, shape (3,)
        Start pose [N, E, psi] in {n} [m, m, rad].
    end_n : array_like, shape (2,)
        Endpoint [N, E] [m].
    turn_rate_rad_s, speed_m_s : float
        Yaw rate of the turn [rad/s] and speed along the leg [m/s] (for the times only).
    astern : bool
        A leg more than 90 deg off the bow is run stern first (the ferry is double-ended): the turn is
        to the reciprocal bearing.

    Returns
    -------
    poses : ndarray, shape (4, 3)
        Start, after the turn, the endpoint (heading along the leg), and the endpoint again; dense
        sampling is :meth:`TrackGate.densify`'s job.
    t_s : ndarray, shape (4,)
        Time of each pose from the start [s].
    """
    p0 = as_array(pose0, "pose0", (3,), "leg_track")
    e = as_array(end_n, "end_n", (2,), "leg_track")
    d = e - p0[:2]
    dist = float(np.hypot(d[0], d[1]))
    bearing = math.atan2(d[1], d[0]) if dist > 1e-9 else float(p0[2])
    if astern and abs(float(wrap_angle(bearing - p0[2]))) > math.pi / 2:
        bearing = bearing + math.pi
    dpsi = float(wrap_angle(bearing - p0[2]))
    psi1 = p0[2] + dpsi
    t_turn = abs(dpsi) / max(turn_rate_rad_s, 1e-9)
    t_leg = dist / max(speed_m_s, 1e-9)
    poses = np.array([p0, [p0[0], p0[1], psi1], [e[0], e[1], psi1], [e[0], e[1], psi1]])
    return poses, np.array([0.0, t_turn, t_turn + t_leg, t_turn + t_leg])


def turn_track(pose0, dpsi_rad: float, ahead_m: float = 0.0) -> np.ndarray:
    """A turn-to-look primitive: turn on the spot by ``dpsi_rad``, then (optionally) ``ahead_m`` along the new heading.

    Returns poses (3, 3) [N, E, psi]: the start, after the turn, and the end of the leg.
    """
    p0 = as_array(pose0, "pose0", (3,), "turn_track")
    psi1 = p0[2] + float(dpsi_rad)
    end = p0[:2] + ahead_m * np.array([math.cos(psi1), math.sin(psi1)])
    return np.array([p0, [p0[0], p0[1], psi1], [end[0], end[1], psi1]])


def ground_truth_clearance(model: ContactModel, poses) -> np.ndarray:
    """Signed clearance (T,) [m] of the hull to the scene's obstacles at every pose (T, 3) (exact, per pose)."""
    p = np.atleast_2d(np.asarray(poses, float))
    if not len(model.obstacles):
        return np.full(len(p), np.inf)
    return model.clearance_many(p)
