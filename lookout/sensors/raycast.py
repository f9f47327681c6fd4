"""Vectorised 2-D ray casts against the obstacle map (polygons and circles in {n}).

:meth:`RayCaster.cast` takes one origin and a fan of equally spaced ray
angles and returns the range of the first hit of every ray. The cost is
kept to the ray-edge pairs that can hit:

1. edges are culled to those facing the origin (outward normal towards it:
   the first hit of a ray from outside a closed polygon is on such an edge)
   and within the maximum range;
2. each kept edge subtends an angular interval from the origin (less than pi);
   the rays inside it are found by index arithmetic on the fan, so the pairs
   are generated with ``np.repeat`` instead of testing every ray against every
   edge;
3. for a pair, the range is ``t = cross(a - o, e) / cross(d, e)`` (ray
   ``o + t d``, edge ``a + s e``); the smallest per ray wins
   (``np.minimum.at``).

Circles are tested densely against the rays that fall in their angular
interval the same way (``t = p - sqrt(r^2 - q^2)`` with ``p`` the projection
of the centre on the ray and ``q`` its distance from it). An origin inside a
polygon or circle (a sensor on land) sees nothing: every ray returns 0.
"""
from __future__ import annotations

import math

import numpy as np

from ..geometry.obstacles import ObstacleMap
from ..geometry.shapes import points_in_polygon

__all__ = ["RayCaster"]


class RayCaster:
    """Ray casts against one :class:`~lookout.geometry.ObstacleMap` (its arrays are read, never copied)."""

    def __init__(self, obstacles: ObstacleMap):
        self.obstacles = obstacles
        om = obstacles
        self._a = om.edge_a
        self._e = om.edge_d
        self._n = om.edge_normal
        self._b = om.edge_a + om.edge_d
        self._cc = om.circle_centre
        self._cr = om.circle_radius
        # per polygon bounding boxes (for the origin-inside test)
        self._pbox = om.bboxes[om.poly_index] if len(om.poly_index) else np.zeros((0, 4))

    def cast(self, origin, theta0: float, dtheta: float, n: int, max_range: float) -> tuple[np.ndarray, np.ndarray]:
        """First hits of the fan ``theta_k = theta0 + k dtheta``, k = 0..n-1 (angles in {n}, from north to east).

        Parameters
        ----------
        origin : array_like, shape (2,)
            Ray origin [N, E] in {n} [m].
        theta0, dtheta : float
            Angle of the first ray and the spacing [rad], dtheta > 0.
        n : int
            Number of rays.
        max_range : float
            Hits beyond are ignored [m].

        Returns
        -------
        ranges : ndarray, shape (n,)
            Range of the first hit [m]; ``inf`` where nothing is hit within ``max_range``.
        hit : ndarray, shape (n,), int
            Index of the obstacle hit (-1: none).
        """
        o = np.asarray(origin, float)
        ranges = np.full(n, np.inf)
        owner = np.full(n, -1, dtype=np.intp)
        om = self.obstacles
        if self._inside_any(o):
            ranges[:] = 0.0
            return ranges, owner
        if len(self._a):
            w = self._a - o
            wb = self._b - o
            front = (self._n[:, 0] * w[:, 0] + self._n[:, 1] * w[:, 1]) < 0.0
            # distance from o to each segment (cull the ones entirely beyond max_range)
            ee = np.maximum(self._e[:, 0] ** 2 + self._e[:, 1] ** 2, 1e-300)
            s = np.clip(-(w[:, 0] * self._e[:, 0] + w[:, 1] * self._e[:, 1]) / ee, 0.0, 1.0)
            px = w[:, 0] + s * self._e[:, 0]
            py = w[:, 1] + s * self._e[:, 1]
            keep = np.flatnonzero(front & (px * px + py * py <= max_range * max_range))
            if len(keep):
                wk, wbk, ek = w[keep], wb[keep], self._e[keep]
                ang_a = np.arctan2(wk[:, 1], wk[:, 0])
                ang_b = np.arctan2(wbk[:, 1], wbk[:, 0])
                span = (ang_b - ang_a + math.pi) % (2 * math.pi) - math.pi
                lo_ang = np.where(span >= 0, ang_a, ang_b)
                rel = (lo_ang - theta0) % (2 * math.pi)
                tnum = wk[:, 0] * ek[:, 1] - wk[:, 1] * ek[:, 0]          # cross(a - o, e)
                self._scatter(ranges, owner, rel, np.abs(span), n, theta0, dtheta,
                              lambda cosd, sind, j: tnum[j] / (cosd * ek[j, 1] - sind * ek[j, 0]),
                              om.edge_owner[keep])
        if len(self._cc):
            c = self._cc - o
            dist = np.hypot(c[:, 0], c[:, 1])
            kc = np.flatnonzero(dist - self._cr <= max_range)
            if len(kc):
                ck, rk, dk = c[kc], self._cr[kc], dist[kc]
                half = np.arcsin(np.clip(rk / dk, 0.0, 1.0))
                rel = (np.arctan2(ck[:, 1], ck[:, 0]) - half - theta0) % (2 * math.pi)

                def circle_t(cosd, sind, j):
                    p = ck[j, 0] * cosd + ck[j, 1] * sind
                    q2 = dk[j] ** 2 - p * p
                    return p - np.sqrt(np.maximum(rk[j] ** 2 - q2, 0.0))

                self._scatter(ranges, owner, rel, 2 * half, n, theta0, dtheta, circle_t,
                              om.circle_index[kc])
        far = ranges > max_range
        ranges[far] = np.inf
        owner[far] = -1
        return ranges, owner

    @staticmethod
    def _scatter(ranges, owner, rel, width, n, theta0, dtheta, t_of, obj):
        """Min-reduce ``t_of`` over the rays inside each interval [theta0 + rel, theta0 + rel + width].

        ``rel`` in [0, 2 pi): an interval reaching past 2 pi continues at ray 0 (the angles are modulo
        2 pi), so each interval is at most two runs of ray indices, both clipped to 0..n-1.
        """
        lo1 = np.ceil(rel / dtheta - 1e-9).astype(np.intp)
        hi1 = np.minimum(np.floor((rel + width) / dtheta + 1e-9).astype(np.intp), n - 1)
        hi2 = np.minimum(np.floor((rel + width - 2 * math.pi) / dtheta + 1e-9).astype(np.intp), n - 1)
        lo = np.concatenate([lo1, np.zeros_like(hi2)])
        hi = np.concatenate([hi1, hi2])
        counts = np.maximum(hi - lo + 1, 0)
        total = int(counts.sum())
        if total == 0:
            return
        src = np.concatenate([np.arange(len(rel)), np.arange(len(rel))])
        j = np.repeat(src, counts)
        k = np.repeat(lo - np.cumsum(counts) + counts, counts) + np.arange(total)
        ang = theta0 + k * dtheta
        with np.errstate(divide="ignore", invalid="ignore"):
            t = t_of(np.cos(ang), np.sin(ang), j)
        ok = np.isfinite(t) & (t >= 0.0)
        k, t, j = k[ok], t[ok], j[ok]
        if not len(k):
            return
        np.minimum.at(ranges, k, t)
        # the owner of the hit: the pair whose t equals the ray's minimum
        won = t <= ranges[k]
        owner[k[won]] = obj[j[won]]

    def _inside_any(self, o) -> bool:
        om = self.obstacles
        if len(self._cc) and np.any(np.hypot(self._cc[:, 0] - o[0], self._cc[:, 1] - o[1]) < self._cr):
            return True
        if not len(self._pbox):
            return False
        b = self._pbox
        near = np.flatnonzero((b[:, 0] <= o[0]) & (o[0] <= b[:, 2]) & (b[:, 1] <= o[1]) & (o[1] <= b[:, 3]))
        for p in near:
            s = om.edge_starts[p]
            e = om.edge_starts[p + 1] if p + 1 < len(om.edge_starts) else len(om.edge_a)
            if points_in_polygon(o[None], om.edge_a[s:e], om.edge_d[s:e])[0]:
                return True
        return False
