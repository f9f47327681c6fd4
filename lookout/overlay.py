"""The numbered candidate overlay that the VLM and the operator read.

Every candidate is drawn as a polyline from its first visible sample to a
filled, circled endpoint carrying its id. Sizes scale with the image
(``s = min(W / 1280, H / 720)``) with lower bounds so that the labels stay
legible at 640x360; labels are white with a black outline on a coloured disc
with a white ring, and the colours are a fixed high-contrast palette (id 1
gets the first colour, and so on). Lines are drawn first and labels last, in
reverse id order, so that the low ids stay on top where discs overlap.

All functions take and return RGB uint8 arrays (H, W, 3); inputs are not modified.
"""
from __future__ import annotations

import cv2
import numpy as np

from .candidate_set import STATION_KEEPING_ID, CandidateSet

__all__ = ["draw_overlay", "draw_choice", "encode_png", "candidate_colour", "PALETTE", "label_spots",
           "label_radius_px"]

# 15 distinct, saturated RGB colours (Kelly / Tableau-like), readable on water, sky and quays
PALETTE = (
    (255, 59, 48), (255, 204, 0), (52, 199, 89), (0, 199, 255), (255, 45, 170),
    (255, 149, 0), (175, 82, 222), (0, 255, 180), (255, 255, 255), (88, 86, 214),
    (200, 255, 0), (255, 120, 120), (0, 122, 255), (255, 214, 165), (160, 110, 60),
)
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def candidate_colour(cid: int) -> tuple:
    """RGB colour of candidate ``cid`` (1-based; the palette repeats after 15)."""
    return PALETTE[(int(cid) - 1) % len(PALETTE)]


def _check_image(image) -> np.ndarray:
    img = np.asarray(image)
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8:
        raise ValueError(f"expected an RGB uint8 image of shape (H, W, 3), got {img.dtype} {img.shape}")
    return np.ascontiguousarray(img).copy()


def _sizes(img) -> dict:
    h, w = img.shape[:2]
    s = min(w / 1280.0, h / 720.0)
    return {"line": max(2, int(round(3 * s))), "halo": max(4, int(round(6 * s))),
            "radius": max(13, int(round(18 * s))), "font": max(0.5, 0.75 * s),
            "text": max(1, int(round(2 * s))), "s": s}


def _scale_points(points, cs: CandidateSet, img) -> np.ndarray:
    """Pixels of the candidate set mapped onto ``img`` (which may be resized)."""
    h, w = img.shape[:2]
    cw, ch = cs.image_size
    p = np.asarray(points, dtype=float).reshape(-1, 2)
    return p * np.array([w / cw, h / ch])


def _outlined_text(img, text, centre, scale, thickness, colour=(255, 255, 255), outline=(0, 0, 0)):
    (tw, th), _ = cv2.getTextSize(text, _FONT, scale, thickness)
    org = (int(round(centre[0] - tw / 2)), int(round(centre[1] + th / 2)))
    cv2.putText(img, text, org, _FONT, scale, outline, thickness + 2 * max(1, thickness), cv2.LINE_AA)
    cv2.putText(img, text, org, _FONT, scale, colour, thickness, cv2.LINE_AA)


def _draw_line(img, pts, colour, width, halo):
    if len(pts) < 2:
        return
    poly = np.rint(pts).astype(np.int32).reshape(-1, 1, 2)
    cv2.polylines(img, [poly], False, (0, 0, 0), width + halo, cv2.LINE_AA)
    cv2.polylines(img, [poly], False, colour, width, cv2.LINE_AA)


def _draw_label(img, centre, cid, colour, sz, radius=None, ring=(255, 255, 255)):
    r = sz["radius"] if radius is None else radius
    c = (int(round(centre[0])), int(round(centre[1])))
    cv2.circle(img, c, r + max(1, sz["line"] // 2) + 1, (0, 0, 0), -1, cv2.LINE_AA)
    cv2.circle(img, c, r, colour, -1, cv2.LINE_AA)
    cv2.circle(img, c, r, ring, max(1, sz["line"] // 2 + 1), cv2.LINE_AA)
    text = str(cid)
    scale = sz["font"] * r / sz["radius"]
    if len(text) > 1:
        scale *= 0.85
    light = 0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2] > 160
    fg, outline = ((0, 0, 0), (255, 255, 255)) if light else ((255, 255, 255), (0, 0, 0))
    _outlined_text(img, text, c, scale, sz["text"], fg, outline)


def draw_overlay(image, candidate_set: CandidateSet, declutter: bool = False) -> np.ndarray:
    """Draw every candidate with its numbered endpoint.

    ``declutter`` (the operator's view, not what the selector is sent): a label that would sit on
    another candidate's line or on another label moves to the nearest clear spot, with a leader in
    its colour back to its endpoint (marked by a dot).

    Parameters
    ----------
    image : ndarray of uint8, shape (H, W, 3)
        RGB frame; it may be a resized copy of the frame the candidates were
        made for (pixels are rescaled from ``candidate_set.image_size``).
    candidate_set : CandidateSet

    Returns
    -------
    ndarray of uint8, shape (H, W, 3)
        A new RGB image.
    """
    img = _check_image(image)
    sz = _sizes(img)
    cands = list(candidate_set)
    for c in reversed(cands):
        _draw_line(img, _scale_points(c.polyline_px, candidate_set, img), candidate_colour(c.id), sz["line"], sz["halo"])
    if not declutter:
        for c in reversed(cands):
            _draw_label(img, _scale_points(c.endpoint_px, candidate_set, img)[0], c.id, candidate_colour(c.id), sz)
    else:
        spots = label_spots(candidate_set, img)
        for c in cands:
            end = _scale_points(c.endpoint_px, candidate_set, img)[0]
            at = spots[c.id]
            if np.hypot(*(at - end)) > 0.5:
                colour = candidate_colour(c.id)
                cv2.line(img, tuple(int(v) for v in np.rint(end)), tuple(int(v) for v in np.rint(at)), (0, 0, 0),
                         sz["line"] + 2, cv2.LINE_AA)
                cv2.line(img, tuple(int(v) for v in np.rint(end)), tuple(int(v) for v in np.rint(at)), colour,
                         max(1, sz["line"] // 2 + 1), cv2.LINE_AA)
                cv2.circle(img, tuple(int(v) for v in np.rint(end)), max(3, sz["line"] + 1), colour, -1, cv2.LINE_AA)
        for c in reversed(cands):
            _draw_label(img, spots[c.id], c.id, candidate_colour(c.id), sz)
    _badge(img, "0 = keep station" if cands else "no candidate: 0 = keep station", sz, (40, 40, 40))
    return img


def label_radius_px(image) -> int:
    """Radius [px] of a candidate's label disc on ``image``."""
    return int(_sizes(np.asarray(image))["radius"])


def label_spots(candidate_set: CandidateSet, image) -> dict:
    """Where ``draw_overlay(..., declutter=True)`` puts each label: ``{id: (u, v)}`` [px of ``image``].

    In id order, each label goes to its endpoint if that is clear of every other candidate's line
    and of the labels already placed, else to the nearest clear spot on rings around it.
    """
    img = np.asarray(image)
    sz = _sizes(img)
    cands = list(candidate_set)
    lines = {c.id: _scale_points(c.polyline_px, candidate_set, img) for c in cands}
    placed, spots = [], {}
    for c in cands:
        end = _scale_points(c.endpoint_px, candidate_set, img)[0]
        avoid = [(poly, sz["line"] + sz["halo"]) for cid, poly in lines.items() if cid != c.id]
        at = _clear_spot(end, sz["radius"], avoid, placed, img.shape)
        placed.append((at, sz["radius"]))
        spots[c.id] = at
    return spots


def _badge(img, text, sz, fill, colour=(255, 255, 255), big=False):
    """A text box in the top-left corner."""
    scale = sz["font"] * (1.1 if big else 0.8)
    thick = sz["text"] + (1 if big else 0)
    (tw, th), base = cv2.getTextSize(text, _FONT, scale, thick)
    pad = max(4, int(round(8 * sz["s"])))
    x0, y0 = pad, pad
    cv2.rectangle(img, (x0, y0), (x0 + tw + 2 * pad, y0 + th + base + 2 * pad), fill, -1)
    cv2.rectangle(img, (x0, y0), (x0 + tw + 2 * pad, y0 + th + base + 2 * pad), (255, 255, 255), max(1, thick // 2))
    _outlined_text(img, text, (x0 + pad + tw / 2, y0 + pad + th / 2 + base / 2), scale, thick, colour)


def draw_choice(image, candidate_set: CandidateSet, choice_id: int) -> np.ndarray:
    """Highlight one chosen candidate (or station keeping for id 0).

    The other candidates are drawn thin and grey, their labels moved (with a leader) off the chosen
    path, the other lines and each other; the chosen one thick in its colour with a larger label, and
    a badge names the choice. ``choice_id = 0``
    draws every candidate greyed out and a "KEEP STATION" badge.

    Raises
    ------
    KeyError
        ``choice_id`` is neither 0 nor an id of the set.
    """
    img = _check_image(image)
    sz = _sizes(img)
    cid = int(choice_id)
    if cid != STATION_KEEPING_ID:
        chosen = candidate_set.get(cid)
    grey = (150, 150, 150)
    thin = dict(sz, line=max(1, sz["line"] // 2), halo=max(2, sz["halo"] // 2))
    for c in candidate_set:
        if c.id == cid:
            continue
        _draw_line(img, _scale_points(c.polyline_px, candidate_set, img), grey, thin["line"], thin["halo"])
    r_grey = max(9, int(round(sz["radius"] * 0.7)))
    lines = {c.id: _scale_points(c.polyline_px, candidate_set, img) for c in candidate_set}
    avoid = []
    if cid != STATION_KEEPING_ID:
        avoid.append((lines[cid], 2 * sz["line"] + 2 * sz["halo"]))
    placed = [] if cid == STATION_KEEPING_ID else [(_scale_points(chosen.endpoint_px, candidate_set, img)[0],
                                                    int(round(sz["radius"] * 1.4)))]
    for c in candidate_set:
        if c.id == cid:
            continue
        end = _scale_points(c.endpoint_px, candidate_set, img)[0]
        others = [(poly, thin["line"] + thin["halo"]) for k, poly in lines.items() if k not in (c.id, cid)]
        at = _clear_spot(end, r_grey, avoid + others, placed, img.shape)
        if np.hypot(*(at - end)) > 0.5:      # moved off the chosen path or another label: a leader to the end
            cv2.line(img, tuple(int(v) for v in np.rint(end)), tuple(int(v) for v in np.rint(at)), grey,
                     max(1, sz["line"] // 2), cv2.LINE_AA)
            cv2.circle(img, tuple(int(v) for v in np.rint(end)), max(2, sz["line"]), grey, -1, cv2.LINE_AA)
        placed.append((at, r_grey))
        _draw_label(img, at, c.id, (90, 90, 90), sz, radius=r_grey, ring=grey)
    if cid == STATION_KEEPING_ID:
        _badge(img, "CHOICE 0: KEEP STATION", sz, (200, 30, 30), big=True)
        return img
    colour = candidate_colour(cid)
    bold = dict(sz, line=2 * sz["line"], halo=2 * sz["halo"])
    _draw_line(img, _scale_points(chosen.polyline_px, candidate_set, img), colour, bold["line"], bold["halo"])
    _draw_label(img, _scale_points(chosen.endpoint_px, candidate_set, img)[0], cid, colour, sz,
                radius=int(round(sz["radius"] * 1.4)))
    _badge(img, f"CHOICE {cid}", sz, (20, 110, 40), big=True)
    return img


def _seg_distance(p, poly) -> float:
    """Distance [px] from point ``p`` to the polyline ``poly`` (n, 2)."""
    if len(poly) == 0:
        return np.inf
    if len(poly) == 1:
        return float(np.hypot(*(p - poly[0])))
    a, b = poly[:-1], poly[1:]
    ab = b - a
    t = np.clip(((p - a) * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-12), 0.0, 1.0)
    return float(np.min(np.hypot(*(a + t[:, None] * ab - p).T)))


def _clear_spot(centre, r, avoid, placed, shape) -> np.ndarray:
    """Where to draw a label of radius ``r`` near ``centre``: clear of the chosen path and the labels placed.

    ``avoid``: (polyline, half width), a list of them, or None; ``placed``: [(centre, radius)]. Tries the
    endpoint first, then rings of 8 directions at growing distance; falls back to the endpoint.
    """
    h, w = shape[:2]
    centre = np.asarray(centre, dtype=float)
    avoid = [] if avoid is None else ([avoid] if isinstance(avoid, tuple) else list(avoid))

    def clear(q):
        if not (r <= q[0] <= w - r and r <= q[1] <= h - r):
            return False
        if any(_seg_distance(q, poly) < r + half for poly, half in avoid):
            return False
        return all(np.hypot(*(q - c)) >= r + rc + 2 for c, rc in placed)

    if clear(centre):
        return centre
    for k in range(1, 6):
        for ang in np.radians([-90, 90, -45, 45, -135, 135, 0, 180]):   # up first: away from the near water
            q = centre + k * 1.2 * r * np.array([np.cos(ang), np.sin(ang)])
            if clear(q):
                return q
    return centre


def encode_png(image) -> bytes:
    """PNG bytes of an RGB uint8 image (for HTTP clients and data URLs)."""
    img = _check_image(image)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(img, cv2.COLOR_RGB2BGR))
    if not ok:  # pragma: no cover - OpenCV failure
        raise RuntimeError("PNG encoding failed")
    return buf.tobytes()
