"""The BEV on the live map: the supervisor's occupancy grid, shown while a scenario runs in bev perception mode.

In ``perception.mode: bev`` the supervisor keeps a bird's-eye-view occupancy
grid (:class:`lookout.bev.BevPerception`, fused from LiDAR, radar and the
camera) and gates the candidates all around the vessel on it. The live page
shows that grid in the corner of its map, drawn by
:func:`lookout.bev.render_bev` (north up, the vessel at the centre, the
numbered candidates of the latest alert, the chosen one thick).

What the supervisor must expose for it (looked up by name, so a supervisor
without a BEV simply shows none):

- ``bev_mode``: true when the scenario's perception mode is ``bev``;
- ``bev``: the :class:`~lookout.bev.BevPerception` (``None`` until built),
  whose ``grid`` is an :class:`~lookout.bev.OccupancyGrid`;
- ``hull`` (optional): the vessel's :class:`lookout.geometry.HullShape`;
- ``perception.bev_candidates`` (optional): the alert frame's
  :class:`~lookout.bev.MetricCandidateSet`.

Threads: the grid belongs to the loop thread (every step may update it), so
:meth:`BevSnapshots.take` copies it there, at most every ``period_s`` of
wall time; the camera thread renders the copy (:func:`render_snapshot`),
never the live grid.
"""
from __future__ import annotations

import copy
import time
from dataclasses import dataclass
from typing import Optional

import cv2
import numpy as np

__all__ = ["BevSnapshot", "BevSnapshots", "bev_grid", "render_snapshot", "BEV_EXTENT_M", "BEV_SIZE_PX"]

#: Side of the square of water the page's BEV shows [m].
BEV_EXTENT_M = 80.0
#: Width and height of the BEV image sent to the page [px].
BEV_SIZE_PX = 360


def bev_grid(supervisor):
    """The supervisor's BEV occupancy grid when it runs in bev perception mode, else None (module docstring)."""
    if not getattr(supervisor, "bev_mode", False):
        return None
    return getattr(getattr(supervisor, "bev", None), "grid", None)


@dataclass(frozen=True)
class BevSnapshot:
    """A copy of the grid at one step, with what is drawn over it."""

    seq: int
    t: float
    pose: np.ndarray
    grid: object
    hull: object = None
    candidates: object = None
    chosen: Optional[int] = None


class BevSnapshots:
    """Copies of the supervisor's BEV taken in the loop thread, at most one per ``period_s`` of wall time.

    Parameters
    ----------
    period_s : float
        Least wall time between two copies [s] (the page's BEV refresh, default 0.5).
    """

    def __init__(self, period_s: float = 0.5, clock=time.monotonic):
        self.period_s = float(period_s)
        self.clock = clock
        self.latest: Optional[BevSnapshot] = None
        self._next = -float("inf")
        self._seq = 0

    def take(self, t: float, supervisor, pose, force: bool = False) -> Optional[BevSnapshot]:
        """Copy the grid if it exists and a copy is due (or ``force``); returns the new snapshot or None."""
        grid = bev_grid(supervisor)
        if grid is None:
            return None
        now = self.clock()
        if not force and now < self._next:
            return None
        self._next = now + self.period_s
        p = getattr(supervisor, "perception", None)
        mset = getattr(p, "bev_candidates", None) if p is not None else None
        chosen = None
        if p is not None and getattr(supervisor, "decided", False):
            chosen = int(p.decision.choice_id)
        self._seq += 1
        self.latest = BevSnapshot(seq=self._seq, t=float(t), pose=np.array(pose[:3], dtype=float),
                                  grid=copy.deepcopy(grid), hull=getattr(supervisor, "hull", None),
                                  candidates=getattr(mset, "candidates", mset), chosen=chosen)
        return self.latest


def render_snapshot(snap: BevSnapshot, size_px: int = BEV_SIZE_PX,
                    extent_m: float = BEV_EXTENT_M) -> tuple[dict, bytes]:
    """The binary frame of one snapshot: ``(header, PNG bytes)`` of :func:`lookout.bev.render_bev`."""
    from lookout.bev import render_bev

    img = render_bev(snap.grid, snap.pose, snap.hull, snap.candidates, size_px=int(size_px),
                     extent_m=float(extent_m), chosen=snap.chosen)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(img), cv2.COLOR_RGB2BGR))
    if not ok:
        raise ValueError("PNG encoding of the BEV failed")
    header = {"kind": "bev", "seq": snap.seq, "t": snap.t, "tw": time.time() * 1000.0, "mime": "image/png",
              "extent_m": float(extent_m), "width": int(img.shape[1]), "height": int(img.shape[0])}
    return header, buf.tobytes()
