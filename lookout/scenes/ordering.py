"""Drawing order for the painter's algorithm on a 2.5-D harbour.

Every object of a scene stands on the water plane and is bounded by a
vertical prism over a convex footprint (a quay-wall segment, a boat hull, a
building, a pier chunk, a hazard). For two such objects with disjoint
footprints a separating line exists (an edge normal of one of them: the 2-D
separating-axis theorem), and a vertical plane through it splits the world
so that the object on the camera's side can hide the other but never the
reverse. That gives an exact pairwise "drawn before" relation; the order is
its topological sort, far objects first among the free choices. Pairs that
cannot be separated (a fire standing on the boat it burns) fall back to the
distance key (nearest footprint point to the camera, with a per-object bias).
Only pairs whose screen boxes overlap are compared.
"""
from __future__ import annotations

import heapq

import cv2
import numpy as np

__all__ = ["FootprintSet", "draw_order"]

_PAD = 8


class FootprintSet:
    """Convex footprints (n_obj, PAD, 2) and their separating axes (n_obj, 2 PAD, 2), padded."""

    def __init__(self, footprints, groups=None):
        n = len(footprints)
        self.groups = np.array([-2 - i if g is None else g for i, g in enumerate(groups)]) if groups is not None \
            else -2 - np.arange(n)
        self.verts = np.zeros((n, _PAD, 2))
        self.axes = np.zeros((n, _PAD, 2))
        for i, fp in enumerate(footprints):
            fp = np.asarray(fp, float).reshape(-1, 2)
            if len(fp) > 2:
                hull = cv2.convexHull(fp.astype(np.float32)).reshape(-1, 2).astype(float)
                if len(hull) >= 3:
                    fp = hull
            if len(fp) > _PAD:   # keep the footprint conservative: its bounding rectangle
                lo, hi = fp.min(axis=0), fp.max(axis=0)
                fp = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
            if len(fp) == 1:
                fp = np.vstack([fp, fp + [1e-3, 0.0]])
            if len(fp) == 2:
                d = fp[1] - fp[0]
                d = d / (np.linalg.norm(d) + 1e-12)
                axes = np.array([[-d[1], d[0]], d])
            else:
                e = np.roll(fp, -1, axis=0) - fp
                axes = np.column_stack([-e[:, 1], e[:, 0]])
                axes /= np.linalg.norm(axes, axis=1, keepdims=True) + 1e-12
            self.verts[i, :len(fp)] = fp
            self.verts[i, len(fp):] = fp[0]
            self.axes[i, :len(axes)] = axes
            self.axes[i, len(axes):] = axes[0]


def _in_front(fs: FootprintSet, I, J, cam_xy, key):
    """For pairs (I[k], J[k]): True where I[k] is in front of (drawn after) J[k]."""
    axes = np.concatenate([fs.axes[I], fs.axes[J]], axis=1)                 # (P, 2 PAD, 2)
    pi = np.einsum("pad,pvd->pav", axes, fs.verts[I])
    pj = np.einsum("pad,pvd->pav", axes, fs.verts[J])
    imin, imax = pi.min(axis=2), pi.max(axis=2)
    jmin, jmax = pj.min(axis=2), pj.max(axis=2)
    c = axes @ cam_xy                                                         # (P, 2 PAD)
    eps = 1e-6
    i_low = imax <= jmin + eps
    j_low = jmax <= imin + eps
    sep = i_low | j_low
    any_sep = sep.any(axis=1)
    a = np.argmax(sep, axis=1)
    rows = np.arange(len(I))
    il = i_low[rows, a]
    mid = np.where(il, 0.5 * (imax[rows, a] + jmin[rows, a]), 0.5 * (jmax[rows, a] + imin[rows, a]))
    cam_low = c[rows, a] < mid
    front_sep = np.where(il, cam_low, ~cam_low)
    return np.where(any_sep, front_sep, key[I] < key[J])


def draw_order(fs: FootprintSet, members, boxes, cam_xy, key) -> list:
    """Back-to-front order of the objects ``members`` (indices) of one layer.

    Parameters
    ----------
    fs : FootprintSet
    members : ndarray of int
        Object indices to order.
    boxes : ndarray, shape (n_obj, 4)
        Screen boxes [u0, v0, u1, v1] [px] (only ``members`` are read).
    cam_xy : ndarray, shape (2,)
        Camera position in {n} [m].
    key : ndarray, shape (n_obj,)
        Distance key [m]: larger is farther.
    """
    members = np.asarray(members, dtype=np.intp)
    m = len(members)
    if m <= 1:
        return members.tolist()
    b = boxes[members]
    ov = ((b[:, None, 0] <= b[None, :, 2]) & (b[None, :, 0] <= b[:, None, 2]) &
          (b[:, None, 1] <= b[None, :, 3]) & (b[None, :, 1] <= b[:, None, 3]))
    g = fs.groups[members]
    ov &= g[:, None] != g[None, :]
    ii, jj = np.nonzero(np.triu(ov, 1))
    if len(ii) == 0:
        return members[np.argsort(-key[members], kind="stable")].tolist()
    I, J = members[ii], members[jj]
    i_front = _in_front(fs, I, J, cam_xy, key)
    # edge behind -> front (behind is drawn first)
    behind = np.where(i_front, jj, ii)
    front = np.where(i_front, ii, jj)
    indeg = np.bincount(front, minlength=m)
    succ = [[] for _ in range(m)]
    for bk, fr in zip(behind.tolist(), front.tolist()):
        succ[bk].append(fr)
    k = key[members]
    heap = [(-k[x], x) for x in range(m) if indeg[x] == 0]
    heapq.heapify(heap)
    done = np.zeros(m, bool)
    out = []
    while len(out) < m:
        if not heap:   # a cycle: release the farthest remaining object
            rest = np.nonzero(~done)[0]
            x = int(rest[np.argmax(k[rest])])
            indeg[x] = 0
            heapq.heappush(heap, (-k[x], x))
        _, x = heapq.heappop(heap)
        if done[x]:
            continue
        done[x] = True
        out.append(int(members[x]))
        for y in succ[x]:
            indeg[y] -= 1
            if indeg[y] == 0 and not done[y]:
                heapq.heappush(heap, (-k[y], y))
    return out
