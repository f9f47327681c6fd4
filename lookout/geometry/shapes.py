"""Planar polygon primitives on numpy arrays: orientation, validation, point-to-edge distances, containment.

Everything is 2-D in whatever frame the caller uses (world NED {n} [N, E] or
body {b} [x, y]); lengths in metres. Polygons are arrays of shape (n, 2),
closed implicitly (the last vertex joins the first). The functions are
vectorised over many points and many edges so the per-step paths of the
contact model and the range sensors stay in numpy.
"""
from __future__ import annotations

import numpy as np

from ..scenes.polygons import signed_area, validate_polygon

__all__ = ["signed_area", "ccw", "is_convex", "validate_polygon", "polygon_edges", "point_edge_distances",
           "points_in_polygon", "points_in_convex", "segments_cross", "sample_outline", "circle_outline"]


def ccw(poly: np.ndarray) -> np.ndarray:
    """``poly`` (n, 2) as a float copy ordered with positive :func:`signed_area`."""
    p = np.array(poly, dtype=float)
    return p if signed_area(p) > 0 else p[::-1].copy()


def is_convex(poly: np.ndarray, tol: float = 1e-9) -> bool:
    """True when every turn of the positively oriented ``poly`` (n, 2) has the same sign (collinear allowed)."""
    p = ccw(poly)
    d = np.roll(p, -1, axis=0) - p
    cross = d[:, 0] * np.roll(d, -1, axis=0)[:, 1] - d[:, 1] * np.roll(d, -1, axis=0)[:, 0]
    return bool(np.all(cross >= -tol * max(1.0, float(np.abs(cross).max()))))




def polygon_edges(poly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Edge starts ``a`` (n, 2) and edge vectors ``d = b - a`` (n, 2) of the closed polygon ``poly``."""
    p = np.asarray(poly, float)
    return p, np.roll(p, -1, axis=0) - p


def point_edge_distances(points: np.ndarray, a: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Distances (P, E) [m] from points (P, 2) to segments a + s d, s in [0, 1] (a, d of shape (E, 2))."""
    pts = np.asarray(points, float)
    w0 = pts[:, None, 0] - a[None, :, 0]
    w1 = pts[:, None, 1] - a[None, :, 1]
    dd = np.maximum(d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1], 1e-300)
    s = np.clip((w0 * d[None, :, 0] + w1 * d[None, :, 1]) / dd[None, :], 0.0, 1.0)
    e0 = w0 - s * d[None, :, 0]
    e1 = w1 - s * d[None, :, 1]
    return np.sqrt(e0 * e0 + e1 * e1)


def points_in_polygon(points: np.ndarray, a: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Even-odd containment (P,) bool of points (P, 2) in the closed polygon with edges ``a``, ``d`` (E, 2).

    Crossing number of a ray in +E from each point; points exactly on an edge may go either way. The
    end of edge k is read as the start of edge k + 1 (the same number), so a ray through a vertex
    counts once.
    """
    pts = np.asarray(points, float)
    y0 = a[None, :, 1]
    y1 = np.roll(a[:, 1], -1)[None, :]
    py = pts[:, None, 1]
    straddle = (y0 > py) != (y1 > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (py - y0) / (y1 - y0)
    xcross = a[None, :, 0] + t * d[None, :, 0]
    hits = straddle & (xcross > pts[:, None, 0])
    return (np.count_nonzero(hits, axis=1) % 2) == 1


def points_in_convex(points: np.ndarray, poly_ccw: np.ndarray) -> np.ndarray:
    """Containment (P,) bool of points in a positively oriented convex polygon (boundary counts as inside)."""
    pts = np.asarray(points, float)
    a, d = polygon_edges(poly_ccw)
    # positive orientation: the interior is on the side where cross(d, p - a) >= 0 (left of every edge)
    cross = d[None, :, 0] * (pts[:, None, 1] - a[None, :, 1]) - d[None, :, 1] * (pts[:, None, 0] - a[None, :, 0])
    return np.all(cross >= -1e-12, axis=1)


def segments_cross(a1: np.ndarray, d1: np.ndarray, a2: np.ndarray, d2: np.ndarray) -> np.ndarray:
    """(E1, E2) bool: segment i of (a1, d1) and segment j of (a2, d2) intersect (touching included)."""
    rx = a2[None, :, 0] - a1[:, None, 0]
    ry = a2[None, :, 1] - a1[:, None, 1]
    den = d1[:, None, 0] * d2[None, :, 1] - d1[:, None, 1] * d2[None, :, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (rx * d2[None, :, 1] - ry * d2[None, :, 0]) / den
        u = (rx * d1[:, None, 1] - ry * d1[:, None, 0]) / den
    return (np.abs(den) > 1e-15) & (s >= 0) & (s <= 1) & (u >= 0) & (u <= 1)


def sample_outline(poly: np.ndarray, spacing_m: float) -> np.ndarray:
    """Points (M, 2) along the closed outline of ``poly`` at most ``spacing_m`` apart, vertices included."""
    p = np.asarray(poly, float)
    out = []
    for i in range(len(p)):
        a, b = p[i], p[(i + 1) % len(p)]
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / spacing_m)))
        t = np.arange(n)[:, None] / n
        out.append(a + t * (b - a))
    return np.concatenate(out)


def circle_outline(centre, radius_m: float, spacing_m: float) -> np.ndarray:
    """Points (M, 2) on a circle at most ``spacing_m`` apart (at least 8)."""
    n = max(8, int(np.ceil(2 * np.pi * radius_m / spacing_m)))
    a = np.arange(n) * (2 * np.pi / n)
    return np.column_stack([centre[0] + radius_m * np.cos(a), centre[1] + radius_m * np.sin(a)])
