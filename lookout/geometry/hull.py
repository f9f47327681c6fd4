"""The own vessel's hull outline in {b}, from the vessel parameters, and a disk cover of it for fast checks.

milliAmpere1 is a double-ended ferry whose thrusters sit symmetrically about
the body origin (``thrusters.positions_m`` = (+-1.8, +-0.8) m), so the body
origin is taken at midships on the centreline. The outline is the rectangle
``hull.length_m`` x ``hull.beam_m`` centred there: the smallest rectangle
that holds the real waterline (whose corners are rounded), which keeps every
clearance on the safe side by at most the corner rounding.

The disk cover (n disks of one radius with centres on the centreline, n
chosen so that the cover sticks out of the rectangle by at most
``cover_tolerance_m``) turns "does the hull plus a margin stay in free
space?" into n look-ups of a distance field per pose sample: the cover
contains the outline, so a check that passes for the cover passes for the
hull.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vessel_model.config import as_float

from .shapes import ccw

__all__ = ["HullShape", "hull_shape"]


@dataclass(frozen=True)
class HullShape:
    """Hull outline in {b} and its disk cover.

    Attributes
    ----------
    outline_body_m : ndarray, shape (4, 2)
        The rectangle's corners [x, y] in {b} [m], positively oriented (``shapes.ccw``).
    length_m, beam_m : float
        Overall length and beam [m] (the parameter values).
    disk_centres_body_m : ndarray, shape (n, 2)
        Centres of the cover disks on the centreline [m].
    disk_radius_m : float
        Radius of every cover disk [m]; ``sqrt((L / 2n)^2 + (B / 2)^2)``.
    circumradius_m : float
        Distance from the body origin to the farthest outline vertex [m].
    """

    outline_body_m: np.ndarray
    length_m: float
    beam_m: float
    disk_centres_body_m: np.ndarray
    disk_radius_m: float
    circumradius_m: float

    def outline_world(self, pose) -> np.ndarray:
        """The outline (m, 2) in {n} [N, E] [m] at ``pose`` = [N, E, psi] [m, m, rad]."""
        c, s = math.cos(pose[2]), math.sin(pose[2])
        p = self.outline_body_m
        return np.column_stack([pose[0] + c * p[:, 0] - s * p[:, 1], pose[1] + s * p[:, 0] + c * p[:, 1]])

    def disks_world(self, poses: np.ndarray) -> np.ndarray:
        """Cover-disk centres (T, n, 2) in {n} [m] for poses (T, 3) [N, E, psi]."""
        poses = np.atleast_2d(np.asarray(poses, float))
        c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
        x, y = self.disk_centres_body_m[None, :, 0], self.disk_centres_body_m[None, :, 1]
        return np.stack([poses[:, :1] + c * x - s * y, poses[:, 1:2] + s * x + c * y], axis=-1)

    @property
    def half_extents_m(self) -> tuple:
        """(L / 2, B / 2) [m]: the outline is the box |x| <= L / 2, |y| <= B / 2 in {b}."""
        return self.length_m / 2, self.beam_m / 2

    @property
    def cover_overshoot_m(self) -> float:
        """How far the disk cover reaches past the beam [m] (``disk_radius_m - beam_m / 2``)."""
        return self.disk_radius_m - self.beam_m / 2


def hull_shape(params, cover_tolerance_m: float = 0.1) -> HullShape:
    """The hull outline and disk cover of a vessel.

    Parameters
    ----------
    params : vessel_model.params.VesselParams or HullParams
        The vessel parameter object; ``length_m`` and ``beam_m`` of its hull are read.
    cover_tolerance_m : float
        Largest overshoot of the disk cover past the beam [m], > 0.

    Returns
    -------
    HullShape
    """
    hull = getattr(params, "hull", params)
    src = getattr(params, "source", "<vessel parameters>")
    L = as_float(hull.length_m, "hull.length_m", src, positive=True)
    B = as_float(hull.beam_m, "hull.beam_m", src, positive=True)
    tol = as_float(cover_tolerance_m, "cover_tolerance_m", "hull_shape", positive=True)
    x, y = L / 2, B / 2
    outline = ccw(np.array([[x, y], [-x, y], [-x, -y], [x, -y]]))
    # n disks cover the rectangle when each covers a (L/n) x B cell: r = hypot(L / 2n, B / 2)
    n = 1
    while math.hypot(L / (2 * n), B / 2) - B / 2 > tol:
        n += 1
    r = math.hypot(L / (2 * n), B / 2)
    centres = np.column_stack([-L / 2 + L / (2 * n) + np.arange(n) * L / n, np.zeros(n)])
    return HullShape(outline_body_m=outline, length_m=L, beam_m=B, disk_centres_body_m=centres,
                     disk_radius_m=r, circumradius_m=float(np.max(np.hypot(outline[:, 0], outline[:, 1]))))
