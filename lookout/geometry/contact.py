"""Signed clearance of the hull to every obstacle, contact and grounding detection with penetration depth.

Definitions (hull outline H at a pose, obstacle O, both in {n} [m]):

- **signed clearance** c(H, O): the smallest distance between the outlines
  when they are apart (c > 0); minus the penetration depth when they overlap
  (c < 0); 0 when they touch.
- **penetration depth**: the largest distance by which a point of either
  outline lies inside the other (the deepest point of H inside O, or of O
  inside H), measured to the other's boundary. For a corner or a face pushed
  into the other shape, it is the distance the vessel would have to back out
  (the minimum translation distance); for a narrow pier crossed right through
  amidships it is half the beam (the pier's edge that far inside the hull's
  sides), less than the distance needed to back out. It is found on
  the outlines sampled every ``depth_spacing_m`` (default 2 cm) and on the
  vertices, so it is exact to within that spacing; a circle whose centre is
  outside H has the closed form ``r - d(centre, H)``.
- **contact**: c < 0 with a water obstacle (pier, boat, buoy, hazard);
  **grounding**: c < 0 with land (quay, building).

Per step (the closed loop calls :meth:`ContactModel.clearance` every step),
the clearance is exact and vectorised: vertex-to-edge distances both ways
(the minimum distance between two disjoint polygons is attained at a vertex
of one of them), edge crossings and one containment test per polygon decide
overlap; only overlapping obstacles pay for the sampled depth.
:class:`ContactMonitor` is the closed-loop block: events (``contact`` /
``grounding`` when an overlap starts, ``clearance_below`` when the clearance
first drops below the margin) and the summary (minimum clearance with its
object, number of contacts, time in contact).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vessel_model.config import as_float

from .hull import HullShape
from .obstacles import ObstacleMap
from .shapes import (circle_outline, point_edge_distances, points_in_convex, points_in_polygon, polygon_edges,
                     sample_outline)

__all__ = ["Clearance", "Contact", "ContactModel", "ContactMonitor", "DEFAULT_MARGIN_M"]

#: Clearance margin [m] below which a ``clearance_below`` event is raised (the issue's default).
DEFAULT_MARGIN_M = 1.0


@dataclass(frozen=True)
class Clearance:
    """The nearest (or deepest) obstacle at one pose.

    Attributes
    ----------
    distance_m : float
        Signed clearance [m] (> 0 apart, < 0 minus the penetration depth); ``inf`` without obstacles.
    index : int
        Index of the obstacle in the map (-1 without obstacles).
    name, kind : str
        The obstacle's scene key (``boats[10]``) and kind (``boat``); empty without obstacles.
    land : bool
        The obstacle is land (a negative clearance is a grounding).
    """

    distance_m: float
    index: int
    name: str
    kind: str
    land: bool

    @property
    def in_contact(self) -> bool:
        return self.distance_m < 0.0


@dataclass(frozen=True)
class Contact:
    """One overlap of the hull with an obstacle: ``depth_m`` > 0 [m]; ``grounding`` when it is land."""

    index: int
    name: str
    kind: str
    depth_m: float
    grounding: bool


class ContactModel:
    """Hull-versus-scene geometry at any pose (pure: no state).

    Parameters
    ----------
    obstacles : ObstacleMap
    hull : HullShape
    depth_spacing_m : float
        Sampling of the outlines for the penetration depth [m], > 0.
    """

    def __init__(self, obstacles: ObstacleMap, hull: HullShape, depth_spacing_m: float = 0.02):
        self.obstacles = obstacles
        self.hull = hull
        self.depth_spacing_m = as_float(depth_spacing_m, "depth_spacing_m", "ContactModel", positive=True)
        self._hull_samples_b = sample_outline(hull.outline_body_m, self.depth_spacing_m)
        om = obstacles
        self._n = len(om)
        self._has_poly = len(om.poly_index) > 0
        hx, hy = hull.half_extents_m
        self._h = np.array([hx, hy])
        self._corners = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
        self._dd = np.maximum(np.einsum("ij,ij->i", om.edge_d, om.edge_d), 1e-300)
        # index of each edge's end vertex (the next edge's start, within its polygon): the parity test
        # must read the same number for a vertex as the end of one edge and the start of the next
        nxt = np.arange(len(om.edge_a)) + 1
        ends = np.append(om.edge_starts[1:], len(om.edge_a)) if self._has_poly else np.zeros(0, np.intp)
        nxt[ends - 1] = om.edge_starts
        self._next = nxt

    # ------------------------------------------------------------ per step
    def distances(self, pose) -> np.ndarray:
        """Signed clearance (n_obstacles,) [m] of the hull at ``pose`` = [N, E, psi] to every obstacle.

        In {b} the hull is the box |x| <= L/2, |y| <= B/2, so per polygon edge (all edges at once):
        the distance of its start vertex to the box, the distance of the box corners to the edge,
        a Liang-Barsky clip of the edge against the box (crossing), and the parity of the edges
        crossed by the ray from the body origin along +x (the hull inside a polygon).
        """
        om = self.obstacles
        c, s = math.cos(pose[2]), math.sin(pose[2])
        R = np.array([[c, -s], [s, c]])             # p_b = R^T (p_n - [N, E]); row vectors: (p_n - [N, E]) @ R
        origin = np.array([pose[0], pose[1]], dtype=float)
        out = np.empty(self._n)
        overlap = np.zeros(self._n, dtype=bool)
        h = self._h
        if self._has_poly:
            st = om.edge_starts
            V = (om.edge_a - origin) @ R                # polygon vertices in {b}
            D = om.edge_d @ R                           # edge vectors in {b}
            q = np.maximum(np.abs(V) - h, 0.0)
            dv = np.sqrt(q[:, 0] * q[:, 0] + q[:, 1] * q[:, 1])   # vertex -> box
            w = self._corners[:, None, :] - V[None]     # (4, E, 2)
            sp = np.clip((w[..., 0] * D[:, 0] + w[..., 1] * D[:, 1]) / self._dd, 0.0, 1.0)
            ex = w[..., 0] - sp * D[:, 0]
            ey = w[..., 1] - sp * D[:, 1]
            dc = np.sqrt((ex * ex + ey * ey).min(axis=0))         # box corners -> edge
            dist = np.minimum.reduceat(np.minimum(dv, dc), st)
            with np.errstate(divide="ignore", invalid="ignore"):
                t1 = (-h - V) / D
                t2 = (h - V) / D
                t_in = np.maximum(np.minimum(t1, t2).max(axis=1), 0.0)
                t_out = np.minimum(np.maximum(t1, t2).min(axis=1), 1.0)
                y0, y1 = V[:, 1], V[self._next, 1]
                xc = V[:, 0] - y0 / D[:, 1] * D[:, 0]
            crossing = np.logical_or.reduceat(t_in <= t_out, st)
            ray = ((y0 > 0.0) != (y1 > 0.0)) & (xc > 0.0)
            inside = (np.add.reduceat(ray.astype(np.intp), st) % 2) == 1
            out[om.poly_index] = dist
            overlap[om.poly_index] = crossing | inside
        if len(om.circle_index):
            q = np.abs((om.circle_centre - origin) @ R) - h
            qp = np.maximum(q, 0.0)
            sd = np.where((q[:, 0] < 0) & (q[:, 1] < 0), q.max(axis=1), np.sqrt(qp[:, 0] ** 2 + qp[:, 1] ** 2))
            out[om.circle_index] = sd - om.circle_radius
            overlap[om.circle_index] = out[om.circle_index] < 0
        if overlap.any():
            H = self.hull.outline_world(pose)
            for i in np.flatnonzero(overlap):
                out[i] = -self.depth(int(i), pose, H)
        return out

    def clearance_many(self, poses, depth: bool = False) -> np.ndarray:
        """Smallest signed clearance (T,) [m] at each of many poses (T, 3), vectorised over the poses.

        Apart, the exact smallest distance; in overlap, minus the penetration depth with ``depth``
        (one :meth:`distances` call per overlapping pose), else ``-1e-9`` (only the sign is known).
        """
        P = np.atleast_2d(np.asarray(poses, float))
        T = len(P)
        om = self.obstacles
        best = np.full(T, np.inf)
        over = np.zeros(T, dtype=bool)
        c, s = np.cos(P[:, 2]), np.sin(P[:, 2])
        h = self._h
        for a in range(0, T, 64):                   # chunks keep the (T, 4, E) arrays small
            sl = slice(a, min(T, a + 64))
            cc, ss, org = c[sl, None], s[sl, None], P[sl, :2]
            if self._has_poly:
                st = om.edge_starts
                wx = om.edge_a[None, :, 0] - org[:, None, 0]
                wy = om.edge_a[None, :, 1] - org[:, None, 1]
                Vx, Vy = cc * wx + ss * wy, -ss * wx + cc * wy             # vertices in {b}: (t, E)
                Dx = cc * om.edge_d[None, :, 0] + ss * om.edge_d[None, :, 1]
                Dy = -ss * om.edge_d[None, :, 0] + cc * om.edge_d[None, :, 1]
                qx, qy = np.maximum(np.abs(Vx) - h[0], 0.0), np.maximum(np.abs(Vy) - h[1], 0.0)
                dv = np.sqrt(qx * qx + qy * qy)
                dc = np.full(dv.shape, np.inf)
                for cx, cy in self._corners:
                    w0, w1 = cx - Vx, cy - Vy
                    sp = np.clip((w0 * Dx + w1 * Dy) / self._dd, 0.0, 1.0)
                    ex, ey = w0 - sp * Dx, w1 - sp * Dy
                    np.minimum(dc, ex * ex + ey * ey, out=dc)
                d = np.minimum.reduceat(np.minimum(dv, np.sqrt(dc)), st, axis=1)
                with np.errstate(divide="ignore", invalid="ignore"):
                    t1x, t2x = (-h[0] - Vx) / Dx, (h[0] - Vx) / Dx
                    t1y, t2y = (-h[1] - Vy) / Dy, (h[1] - Vy) / Dy
                    t_in = np.maximum(np.maximum(np.minimum(t1x, t2x), np.minimum(t1y, t2y)), 0.0)
                    t_out = np.minimum(np.minimum(np.maximum(t1x, t2x), np.maximum(t1y, t2y)), 1.0)
                    xc = Vx - Vy / Dy * Dx
                cross = np.logical_or.reduceat(t_in <= t_out, st, axis=1)
                ray = ((Vy > 0.0) != (Vy[:, self._next] > 0.0)) & (xc > 0.0)
                inside = (np.add.reduceat(ray.astype(np.intp), st, axis=1) % 2) == 1
                ov = cross | inside
                best[sl] = np.minimum(best[sl], np.where(ov, np.inf, d).min(axis=1))
                over[sl] |= ov.any(axis=1)
            if len(om.circle_index):
                wx = om.circle_centre[None, :, 0] - org[:, None, 0]
                wy = om.circle_centre[None, :, 1] - org[:, None, 1]
                qx, qy = np.abs(cc * wx + ss * wy) - h[0], np.abs(-ss * wx + cc * wy) - h[1]
                ins = (qx < 0) & (qy < 0)
                sd = np.where(ins, np.maximum(qx, qy), np.hypot(np.maximum(qx, 0.0), np.maximum(qy, 0.0)))
                cl = sd - om.circle_radius[None]
                best[sl] = np.minimum(best[sl], np.where(cl < 0, np.inf, cl).min(axis=1))
                over[sl] |= (cl < 0).any(axis=1)
        for i in np.flatnonzero(over):
            best[i] = float(self.distances(P[i]).min()) if depth else -1e-9
        return best

    def clearance(self, pose) -> Clearance:
        """The smallest signed clearance at ``pose`` and its obstacle."""
        if self._n == 0:
            return Clearance(math.inf, -1, "", "", False)
        d = self.distances(pose)
        i = int(np.argmin(d))
        o = self.obstacles[i]
        return Clearance(float(d[i]), i, o.name, o.kind.value, o.land)

    def contacts(self, pose) -> list:
        """Every overlap at ``pose`` (:class:`Contact`, deepest first)."""
        if self._n == 0:
            return []
        d = self.distances(pose)
        out = [Contact(int(i), self.obstacles[i].name, self.obstacles[i].kind.value, float(-d[i]),
                       self.obstacles[i].land) for i in np.flatnonzero(d < 0)]
        return sorted(out, key=lambda c: -c.depth_m)

    # -------------------------------------------------------------- depth
    def depth(self, i: int, pose, H: np.ndarray | None = None) -> float:
        """Penetration depth [m] of the hull at ``pose`` and obstacle ``i`` (0 when they do not overlap)."""
        H = self.hull.outline_world(pose) if H is None else H
        ha, hd = polygon_edges(H)
        o = self.obstacles[i]
        h = self.depth_spacing_m
        c, s = math.cos(pose[2]), math.sin(pose[2])
        hs = self._hull_samples_b
        hull_pts = np.column_stack([pose[0] + c * hs[:, 0] - s * hs[:, 1], pose[1] + s * hs[:, 0] + c * hs[:, 1]])
        centre = H.mean(axis=0)
        reach = self.hull.circumradius_m + h
        if o.is_circle:
            dc = float(point_edge_distances(o.centre[None], ha, hd).min())
            if not points_in_convex(o.centre[None], H)[0]:
                return max(0.0, o.radius_m - dc)
            obs_pts = circle_outline(o.centre, o.radius_m, h)
            hull_in = np.hypot(hull_pts[:, 0] - o.centre[0], hull_pts[:, 1] - o.centre[1]) < o.radius_m
            d_hull = o.radius_m - np.hypot(hull_pts[hull_in, 0] - o.centre[0], hull_pts[hull_in, 1] - o.centre[1])
        else:
            oa, od = polygon_edges(o.polygon)
            obs_pts = _outline_near(o.polygon, centre, reach, h)
            hull_in = points_in_polygon(hull_pts, oa, od)
            d_hull = point_edge_distances(hull_pts[hull_in], oa, od).min(axis=1) if hull_in.any() else np.zeros(0)
        depth = float(d_hull.max()) if len(d_hull) else 0.0
        if len(obs_pts):
            inside = points_in_convex(obs_pts, H)
            if inside.any():
                depth = max(depth, float(point_edge_distances(obs_pts[inside], ha, hd).min(axis=1).max()))
        return depth


def _outline_near(poly: np.ndarray, centre: np.ndarray, reach: float, spacing: float) -> np.ndarray:
    """Samples (M, 2), ``spacing`` apart, of the parts of ``poly``'s outline within ``reach`` of ``centre``."""
    a, d = polygon_edges(poly)
    dd = np.einsum("ij,ij->i", d, d)
    w = centre[None] - a
    # the segment a + s d enters and leaves the disk |p - centre| <= reach at the roots of a quadratic in s
    b = np.einsum("ij,ij->i", w, d)
    cc = np.einsum("ij,ij->i", w, w) - reach * reach
    disc = b * b - dd * cc
    out = []
    for k in np.flatnonzero(disc >= 0):
        r = math.sqrt(disc[k])
        s0, s1 = max(0.0, (b[k] - r) / dd[k]), min(1.0, (b[k] + r) / dd[k])
        if s1 < s0:
            continue
        length = (s1 - s0) * math.sqrt(dd[k])
        n = max(1, int(math.ceil(length / spacing)))
        t = s0 + (s1 - s0) * np.arange(n + 1) / n
        out.append(a[k] + t[:, None] * d[k])
    return np.concatenate(out) if out else np.zeros((0, 2))


class ContactMonitor:
    """The contact model as a closed-loop block: events and a running summary.

    ``step(t, dt, {"x": state})`` (or ``{"pose": [N, E, psi]}``) returns ``clearance``
    (:class:`Clearance`), ``exact`` (bool) and ``events``: a list of dicts, each with
    ``event`` and ``t_s``:

    - ``contact`` / ``grounding``: an overlap with an obstacle starts (``object``,
      ``kind``, ``depth_m``; the summary keeps the largest depth while it lasts);
    - ``contact_end``: it ends (``object``, ``max_depth_m``, ``duration_s``);
    - ``clearance_below``: the clearance drops below ``margin_m`` (``object``,
      ``clearance_m``, ``margin_m``); raised again only after it has been back
      above the margin.

    Cost. Between two steps every hull point moves by at most
    ``delta = |dp| + |dpsi| r_c`` (r_c the hull's circumradius), so no clearance can
    shrink by more than the accumulated ``delta`` since the last exact evaluation
    ``c_0``. The monitor evaluates exactly when that bound ``c_0 - delta`` falls
    below ``exact_within_m`` or below ``(1 - rel_tol) c_0``, and otherwise reports the
    bound (``exact`` False). So every step closer than ``exact_within_m`` (which
    includes every contact and every margin crossing) is exact, and far from
    everything the reported clearance and the summary's minimum are within
    ``rel_tol`` of the truth, on the safe side.

    Parameters
    ----------
    model : ContactModel
    margin_m : float
        Clearance margin [m], >= 0 (default 1.0).
    exact_within_m : float
        Below this lower bound every step is evaluated exactly [m] (default: 2 m plus the margin).
    rel_tol : float
        Relative slack of the lower bound far from obstacles, in [0, 1) (default 0.1; 0: every step exact).
    """

    def __init__(self, model: ContactModel, margin_m: float = DEFAULT_MARGIN_M, exact_within_m: float | None = None,
                 rel_tol: float = 0.1):
        self.model = model
        self.margin_m = as_float(margin_m, "margin_m", "ContactMonitor", min_value=0.0)
        self.exact_within_m = (self.margin_m + 2.0 if exact_within_m is None else
                               as_float(exact_within_m, "exact_within_m", "ContactMonitor", min_value=0.0))
        self.rel_tol = as_float(rel_tol, "rel_tol", "ContactMonitor", min_value=0.0, max_value=0.999)
        self.reset()

    def reset(self) -> None:
        """Forget the history (a new run)."""
        self.min_clearance = Clearance(math.inf, -1, "", "", False)
        self.t_min_clearance_s = math.nan
        self.contacts = 0
        self.groundings = 0
        self.time_in_contact_s = 0.0
        self.max_depth_m = 0.0
        self.exact_evaluations = 0
        self.steps = 0
        self._active: dict = {}          # obstacle index -> [t_start, max_depth]
        self._below = False
        self._last = None                # (exact Clearance, pose) of the last exact evaluation
        self._moved = 0.0                # accumulated bound on the hull's motion since then [m]
        self._prev_pose = None

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Clearance at the state's pose and the events it raises (see the class docstring)."""
        pose = np.asarray(inputs["pose"] if "pose" in inputs else inputs["x"], float)[:3]
        self.steps += 1
        if self._prev_pose is not None:
            dpsi = abs((pose[2] - self._prev_pose[2] + math.pi) % (2 * math.pi) - math.pi)
            self._moved += math.hypot(pose[0] - self._prev_pose[0], pose[1] - self._prev_pose[1]) + \
                dpsi * self.model.hull.circumradius_m
        self._prev_pose = pose
        if self._last is not None:
            c0 = self._last.distance_m
            bound = c0 - self._moved
            if bound >= self.exact_within_m and bound >= (1.0 - self.rel_tol) * c0:
                cl = Clearance(bound, self._last.index, self._last.name, self._last.kind, self._last.land)
                return {"clearance": cl, "exact": False, "events": []}
        return self._exact_step(t, dt, pose)

    def _exact_step(self, t, dt, pose) -> dict:
        self.exact_evaluations += 1
        d = self.model.distances(pose) if len(self.model.obstacles) else np.zeros(0)
        events = []
        if len(d):
            i = int(np.argmin(d))
            o = self.model.obstacles[i]
            cl = Clearance(float(d[i]), i, o.name, o.kind.value, o.land)
        else:
            cl = Clearance(math.inf, -1, "", "", False)
        self._last, self._moved = cl, 0.0
        if cl.distance_m < self.min_clearance.distance_m:
            self.min_clearance, self.t_min_clearance_s = cl, float(t)
        if cl.distance_m < self.margin_m and not self._below and len(d):
            events.append({"event": "clearance_below", "t_s": float(t), "object": cl.name, "kind": cl.kind,
                           "clearance_m": round(cl.distance_m, 4), "margin_m": self.margin_m})
        self._below = cl.distance_m < self.margin_m
        now = set(np.flatnonzero(d < 0).tolist())
        if now:
            self.time_in_contact_s += float(dt)
        for k in sorted(now):
            depth = float(-d[k])
            self.max_depth_m = max(self.max_depth_m, depth)
            if k in self._active:
                self._active[k][1] = max(self._active[k][1], depth)
                continue
            o = self.model.obstacles[k]
            self._active[k] = [float(t), depth]
            if o.land:
                self.groundings += 1
            else:
                self.contacts += 1
            events.append({"event": "grounding" if o.land else "contact", "t_s": float(t), "object": o.name,
                           "kind": o.kind.value, "depth_m": round(depth, 4)})
        for k in sorted(set(self._active) - now):
            t0, dmax = self._active.pop(k)
            events.append({"event": "contact_end", "t_s": float(t), "object": self.model.obstacles[k].name,
                           "max_depth_m": round(dmax, 4), "duration_s": round(float(t) - t0, 4)})
        return {"clearance": cl, "exact": True, "events": events}

    def summary(self) -> dict:
        """``min_clearance_m`` with ``min_clearance_object`` / ``_kind`` / ``_t_s``, ``contacts``
        (overlaps with water obstacles started), ``groundings``, ``time_in_contact_s``, ``max_depth_m``,
        and ``clearance_exact_share`` (the share of steps evaluated exactly)."""
        mc = self.min_clearance
        return {"min_clearance_m": None if not math.isfinite(mc.distance_m) else round(mc.distance_m, 4),
                "min_clearance_object": mc.name or None, "min_clearance_kind": mc.kind or None,
                "min_clearance_t_s": None if math.isnan(self.t_min_clearance_s) else self.t_min_clearance_s,
                "contacts": self.contacts, "groundings": self.groundings,
                "time_in_contact_s": round(self.time_in_contact_s, 4), "max_depth_m": round(self.max_depth_m, 4),
                "clearance_exact_share": round(self.exact_evaluations / self.steps, 4) if self.steps else None}
