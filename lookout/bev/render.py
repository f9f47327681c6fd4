"""The BEV image: the occupancy grid around the vessel, north up, with the numbered candidates.

The image is centred on the vessel, north up and east to the right, at
``extent_m / size_px`` metres per pixel: free cells pale, unknown grey,
occupied black; range rings every ``ring_m``; the own hull (green, with a
bow tick); every candidate's track in its overlay colour
(:func:`lookout.overlay.candidate_colour`, so a number has the same colour
in the camera overlay and here) ending in a numbered disc; optionally the
scene's true obstacle outlines (thin red, for evaluation images only: a
selector must not see them) and a chosen id drawn thick. The caption names
the image's scale and that 0 means station keeping.

:func:`render_bev` returns RGB uint8 (H, W, 3); :func:`lookout.overlay.encode_png`
makes a PNG of it.
"""
from __future__ import annotations

import math

import cv2
import numpy as np

from ..geometry.hull import HullShape
from ..geometry.obstacles import ObstacleMap
from ..overlay import candidate_colour
from .grid import FREE, OCCUPIED, OccupancyGrid

__all__ = ["render_bev", "BEV_COLOURS"]

#: RGB of the cell classes.
BEV_COLOURS = {"free": (226, 236, 244), "unknown": (128, 130, 134), "occupied": (22, 22, 26)}
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def _to_px(points_n, centre, mpp, size):
    p = np.asarray(points_n, float).reshape(-1, 2)
    u = (p[:, 1] - centre[1]) / mpp + size / 2
    v = size / 2 - (p[:, 0] - centre[0]) / mpp
    return np.column_stack([u, v])


def _label(img, centre, text, colour, r):
    c = (int(round(centre[0])), int(round(centre[1])))
    cv2.circle(img, c, r + 2, (0, 0, 0), -1, cv2.LINE_AA)
    cv2.circle(img, c, r, colour, -1, cv2.LINE_AA)
    cv2.circle(img, c, r, (255, 255, 255), 1, cv2.LINE_AA)
    scale = 0.45 * r / 11 * (0.85 if len(text) > 1 else 1.0)
    (tw, th), _ = cv2.getTextSize(text, _FONT, scale, 1)
    org = (c[0] - tw // 2, c[1] + th // 2)
    light = 0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2] > 160
    fg, outline = ((0, 0, 0), (255, 255, 255)) if light else ((255, 255, 255), (0, 0, 0))
    cv2.putText(img, text, org, _FONT, scale, outline, 3, cv2.LINE_AA)
    cv2.putText(img, text, org, _FONT, scale, fg, 1, cv2.LINE_AA)


def render_bev(grid: OccupancyGrid, pose, hull: HullShape | None = None, candidates=None, size_px: int = 640,
               extent_m: float = 80.0, ring_m: float = 10.0, truth: ObstacleMap | None = None,
               chosen: int | None = None, caption: str | None = None, trust=None) -> np.ndarray:
    """Draw the BEV around ``pose``.

    Parameters
    ----------
    grid : OccupancyGrid
    pose : array_like, shape (3,)
        Vessel pose [N, E, psi] (the image centre) [m, m, rad].
    hull : HullShape, optional
        Drawn at ``pose``.
    candidates : iterable, optional
        Objects with ``id`` and ``poses`` (T, 3) in {n}, e.g. a
        :class:`~lookout.bev.around.MetricCandidateSet`, or (id, polyline (T, 2) in {n}) pairs.
    size_px : int
        Width and height of the square image [px].
    extent_m : float
        Side of the square shown [m].
    truth : ObstacleMap, optional
        True obstacle outlines (evaluation images only).
    chosen : int, optional
        The chosen id (drawn thick; 0: a "KEEP STATION" caption).
    trust : SensorTrust, optional
        Written in a second caption line: the sensors the map rests on and the degraded ones.

    Returns
    -------
    ndarray of uint8, shape (size_px, size_px, 3)
    """
    pose = np.asarray(pose, float)
    S = int(size_px)
    mpp = float(extent_m) / S
    centre = pose[:2]
    # pixel centres -> world -> cell classes
    jj, ii = np.meshgrid(np.arange(S) + 0.5, np.arange(S) + 0.5)
    north = centre[0] + (S / 2 - ii) * mpp
    east = centre[1] + (jj - S / 2) * mpp
    q = np.floor(grid.to_cell(np.stack([north, east], axis=-1))).astype(np.intp)
    inside = (q[..., 0] >= 0) & (q[..., 0] < grid.n) & (q[..., 1] >= 0) & (q[..., 1] < grid.n)
    cls = np.ones((S, S), np.uint8)
    classes = grid.classes()
    cls[inside] = classes[q[inside][:, 0], q[inside][:, 1]]
    img = np.empty((S, S, 3), np.uint8)
    img[:] = BEV_COLOURS["unknown"]
    img[cls == FREE] = BEV_COLOURS["free"]
    img[cls == OCCUPIED] = BEV_COLOURS["occupied"]
    c_px = (S // 2, S // 2)
    for r in np.arange(ring_m, extent_m, ring_m):
        rad = int(round(r / mpp))
        cv2.circle(img, c_px, rad, (170, 178, 190), 1, cv2.LINE_AA)
        cv2.putText(img, f"{r:g} m", (c_px[0] + 3, c_px[1] - rad + 12), _FONT, 0.35, (90, 96, 110), 1, cv2.LINE_AA)
    if truth is not None:
        for o in truth.obstacles:
            if o.is_circle:
                cc = _to_px(o.centre, centre, mpp, S)[0]
                cv2.circle(img, tuple(int(v) for v in np.rint(cc)), max(1, int(round(o.radius_m / mpp))),
                           (220, 40, 40), 1, cv2.LINE_AA)
            else:
                pts = np.rint(_to_px(o.polygon, centre, mpp, S)).astype(np.int32).reshape(-1, 1, 2)
                cv2.polylines(img, [pts], True, (220, 40, 40), 1, cv2.LINE_AA)
    if hull is not None:
        pts = np.rint(_to_px(hull.outline_world(pose), centre, mpp, S)).astype(np.int32).reshape(-1, 1, 2)
        cv2.fillPoly(img, [pts], (40, 170, 70), cv2.LINE_AA)
        cv2.polylines(img, [pts], True, (0, 60, 20), 1, cv2.LINE_AA)
        bow = _to_px(pose[:2] + (hull.length_m / 2 + 1.5) * np.array([math.cos(pose[2]), math.sin(pose[2])]),
                     centre, mpp, S)[0]
        cv2.line(img, c_px, tuple(int(v) for v in np.rint(bow)), (0, 60, 20), 2, cv2.LINE_AA)
    items = []
    for c in (candidates or []):
        if isinstance(c, tuple):
            cid, poly = int(c[0]), np.asarray(c[1], float)[:, :2]
        else:
            cid, poly = int(c.id), np.asarray(c.poses, float)[:, :2]
        items.append((cid, _to_px(poly, centre, mpp, S)))
    r_label = max(9, S // 55)
    for cid, px in reversed(items):
        width = 4 if chosen == cid else 2
        colour = candidate_colour(cid) if chosen in (None, cid) else (150, 150, 150)
        pts = np.rint(px).astype(np.int32).reshape(-1, 1, 2)
        cv2.polylines(img, [pts], False, (0, 0, 0), width + 3, cv2.LINE_AA)
        cv2.polylines(img, [pts], False, colour, width, cv2.LINE_AA)
    for cid, px in reversed(items):
        colour = candidate_colour(cid) if chosen in (None, cid) else (90, 90, 90)
        _label(img, px[-1], str(cid), colour, int(r_label * (1.3 if chosen == cid else 1.0)))
    # north arrow and caption
    cv2.arrowedLine(img, (S - 24, 46), (S - 24, 14), (20, 20, 20), 2, cv2.LINE_AA, tipLength=0.35)
    cv2.putText(img, "N", (S - 30, 62), _FONT, 0.5, (20, 20, 20), 1, cv2.LINE_AA)
    text = caption or (f"BEV {extent_m:g} m x {extent_m:g} m, north up" +
                       ("; 0 = keep station" if chosen is None else
                        ("; CHOICE 0: KEEP STATION" if chosen == 0 else f"; CHOICE {chosen}")))
    (tw, th), base = cv2.getTextSize(text, _FONT, 0.45, 1)
    cv2.rectangle(img, (4, 4), (12 + tw, 12 + th + base), (40, 40, 40), -1)
    cv2.putText(img, text, (8, 8 + th), _FONT, 0.45, (255, 255, 255), 1, cv2.LINE_AA)
    if trust is not None:
        line = "sensors: " + (", ".join(trust.trusted) or "none")
        if trust.degraded:
            line += "; degraded: " + ", ".join(sorted(trust.degraded))
        (tw2, th2), base2 = cv2.getTextSize(line, _FONT, 0.45, 1)
        y0 = 16 + th + base
        cv2.rectangle(img, (4, y0), (12 + tw2, y0 + 8 + th2 + base2), (40, 40, 40), -1)
        cv2.putText(img, line, (8, y0 + 4 + th2), _FONT, 0.45, (255, 220, 120) if trust.degraded else
                    (255, 255, 255), 1, cv2.LINE_AA)
    return img
