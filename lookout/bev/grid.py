"""World-frame occupancy grid (log-odds) fused from LiDAR, radar and the camera's water mask.

The grid is a square of ``size_m`` x ``size_m`` cells of ``resolution_m``
in {n}, rows along north and columns along east (cell (i, j) has its centre
at ``origin + ((i + 0.5) res, (j + 0.5) res)``). Each cell holds the
log-odds ``L = log(p / (1 - p))`` of being occupied, 0 = unknown, stored as
int8 in steps of :data:`LOGODDS_STEP` = 0.05 (every weight and threshold of
the config is rounded to that step; saturating int8 arithmetic through
OpenCV keeps a 640 x 640 update near 0.4 ms); an update adds a sensor's
evidence and clamps ``L`` to ``[l_min, l_max]`` (the clamp keeps the grid
able to change its mind within a few scans). A cell is
**free** when ``L < free_below``, **occupied** when ``L > occupied_above``,
and unknown otherwise; only free cells count as observed water for the
gating (:mod:`lookout.bev.gating`).

Updates (all evidence weights are keys of :class:`GridConfig`):

- **range scans** (:meth:`OccupancyGrid.update_scan`): the free space of a
  scan is the star-shaped polygon around the sensor whose vertex on ray ``k`` is at
  ``min(f_{k-1}, f_k, f_{k+1})``, each ``f`` being the ray's range less one
  cell and three sigma of its range noise (and less half a range bin for
  the radar), the full ``max_range_m``
  (LiDAR: ``lidar_free_range_m``) for a ray without a return, and 0 for an
  invalid ray; taking the neighbours' minimum keeps an obstacle's corner that
  falls between two rays out of the free polygon. It is filled with
  ``cv2.fillPoly`` (one call per scan), less the sensor's blind disk of
  ``min_range_m``, and eroded by one cell (a free polygon marks only cells
  it holds together with their eight neighbours, so no cell whose centre
  lies outside it). Every return (LiDAR) or echo (radar, clutter included)
  adds occupied evidence to its cell (once per scan).
- **camera water mask** (:meth:`OccupancyGrid.update_camera`): in every
  ``camera_column_step_px``-th column the run of water pixels from the
  bottom of the frame up to the first non-water pixel is projected onto the
  water plane through the camera model (``Camera.backproject`` and the
  pose); the polygon of the near ends and the far ends is free evidence up
  to ``camera_max_range_m`` from the camera, and a far end that stops at a
  non-water pixel below the horizon is weak occupied evidence (the foot of
  what stands there). The segmenter's errors are why the camera's weights
  are the smallest: a LiDAR or radar return outweighs it, and a column's
  free water ends before the first cell a range sensor found occupied along
  its ray (the camera does not see through what the LiDAR hit, so a
  segmenter that takes a quay wall for water cannot open the land behind).

The grid is world-frozen memory: it keeps its cells across updates (the
whole fallback), and :meth:`OccupancyGrid.recentre` shifts it by whole cells
when the vessel nears its border, forgetting only what falls off.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import cv2
import numpy as np

from vessel_model.config import ConfigError, as_array, as_float, reject_unknown

from ..camera import Camera, body_to_world
from ..sensors.scan import Scan, SensorKind

__all__ = ["GridConfig", "grid_config", "OccupancyGrid", "FREE", "UNKNOWN", "OCCUPIED", "LOGODDS_STEP", "GRID_KEYS"]

FREE, UNKNOWN, OCCUPIED = 0, 1, 2
#: Log-odds per int8 unit of the stored grid.
LOGODDS_STEP = 0.05
_SHIFT = 3                       # fillPoly sub-cell bits
_ERODE = np.ones((3, 3), np.uint8)


def _rot(psi: float) -> np.ndarray:
    """Rotation {b} -> {n} of the heading ``psi`` [rad] (2 x 2)."""
    c, s = math.cos(psi), math.sin(psi)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class GridConfig:
    """BEV grid settings (the keys of ``perception.bev`` in a scenario; ranges in :data:`GRID_KEYS`).

    Attributes
    ----------
    resolution_m : float
        Cell size [m].
    size_m : float
        Side of the square grid [m].
    l_occ_lidar, l_free_lidar, l_occ_radar, l_free_radar, l_occ_camera, l_free_camera : float
        Log-odds evidence of one scan, sweep or frame (occupied > 0, free < 0).
    l_min, l_max : float
        Clamp of the log-odds.
    free_below, occupied_above : float
        Thresholds of the free and occupied classes.
    camera_max_range_m : float
        The camera's free space is trusted this far from the camera [m].
    camera_column_step_px : int
        Every n-th image column is projected.
    lidar_free_range_m : float or None
        A LiDAR ray without a return clears this far [m] (None: its ``max_range_m``).
    """

    resolution_m: float = 0.25
    size_m: float = 160.0
    l_occ_lidar: float = 0.9
    l_free_lidar: float = -0.4
    l_occ_radar: float = 0.6
    l_free_radar: float = -0.25
    l_occ_camera: float = 0.2
    l_free_camera: float = -0.15
    l_min: float = -2.0
    l_max: float = 3.5
    free_below: float = -0.6
    occupied_above: float = 0.6
    camera_max_range_m: float = 40.0
    camera_column_step_px: int = 8
    lidar_free_range_m: float | None = None

    def q(self, name: str) -> int:
        """The int8 value of a log-odds key (rounded to :data:`LOGODDS_STEP`)."""
        return int(round(getattr(self, name) / LOGODDS_STEP))

    @property
    def n_cells(self) -> int:
        """Cells per side."""
        return int(math.ceil(self.size_m / self.resolution_m))


#: key: (lower, upper) inclusive, with the sign rules checked in :func:`grid_config`.
GRID_KEYS = {
    "resolution_m": (0.02, 5.0), "size_m": (1.0, 4000.0),
    "l_occ_lidar": (0.05, 6.0), "l_free_lidar": (-6.0, -0.05), "l_occ_radar": (0.05, 6.0),
    "l_free_radar": (-6.0, -0.05), "l_occ_camera": (0.05, 6.0), "l_free_camera": (-6.0, -0.05),
    "l_min": (-6.35, -0.05), "l_max": (0.05, 6.35), "free_below": (-6.35, -0.05), "occupied_above": (0.05, 6.35),
    "camera_max_range_m": (0.0, 1000.0), "camera_column_step_px": (1, 256), "lidar_free_range_m": (0.0, 1000.0),
}


def grid_config(data: Mapping | None, source=None, prefix: str = "perception.bev.") -> GridConfig:
    """A :class:`GridConfig` from a mapping; out-of-range values raise :class:`ConfigError` naming the key."""
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(source, prefix.rstrip("."), f"expected a mapping, got {data!r}")
    reject_unknown(data, GRID_KEYS, source, prefix)
    kw = {}
    for key, (lo, hi) in GRID_KEYS.items():
        if key not in data:
            continue
        v = data[key]
        if key == "lidar_free_range_m" and v is None:
            kw[key] = None
            continue
        if key == "camera_column_step_px":
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise ConfigError(source, f"{prefix}{key}", f"expected an integer in [{lo}, {hi}], got {v!r}")
            kw[key] = v
            continue
        x = as_float(v, f"{prefix}{key}", source)
        strict_zero = key in ("resolution_m", "size_m", "camera_max_range_m", "lidar_free_range_m")
        if not lo <= x <= hi or (strict_zero and x == 0.0):
            what = "non-zero " if strict_zero else ""
            raise ConfigError(source, f"{prefix}{key}", f"expected a {what}number in [{lo:g}, {hi:g}], got {v!r}")
        kw[key] = x
    cfg = GridConfig(**kw)
    if not cfg.l_min < cfg.free_below < 0 < cfg.occupied_above < cfg.l_max:
        raise ConfigError(source, f"{prefix}free_below", "expected l_min < free_below < 0 < occupied_above < l_max, "
                                                         f"got {cfg.l_min:g}, {cfg.free_below:g}, "
                                                         f"{cfg.occupied_above:g}, {cfg.l_max:g}")
    if cfg.size_m < 8 * cfg.resolution_m:
        raise ConfigError(source, f"{prefix}size_m", f"expected at least 8 cells per side "
                                                     f"(size_m >= {8 * cfg.resolution_m:g} m), got {cfg.size_m:g}")
    return cfg


class OccupancyGrid:
    """The log-odds grid (state) with its updates and class queries.

    Parameters
    ----------
    config : GridConfig
    centre_n : array_like, shape (2,)
        World point [N, E] [m] at the centre of the grid.
    """

    def __init__(self, config: GridConfig, centre_n):
        self.config = config
        self.n = config.n_cells
        self.res = config.resolution_m
        c = as_array(centre_n, "centre_n", (2,), "OccupancyGrid")
        self.origin = np.floor(c / self.res) * self.res - (self.n // 2) * self.res
        self.cells = np.zeros((self.n, self.n), np.int8)          # log-odds / LOGODDS_STEP
        self.version = 0                 # bumped by every update (derived fields are cached against it)
        self._mask = np.zeros((self.n, self.n), np.uint8)
        self._lmin, self._lmax = config.q("l_min"), config.q("l_max")
        self._free_q, self._occ_q = config.q("free_below"), config.q("occupied_above")
        self._field = None               # (key, distance field) of the last clearance window
        self.updates = {"lidar": 0, "radar": 0, "camera": 0}

    # ----------------------------------------------------------- frames
    def to_cell(self, points_n) -> np.ndarray:
        """Fractional cell coordinates (..., 2) [row, col] of world points (..., 2) (cell centres at k + 0.5)."""
        return (np.asarray(points_n, float) - self.origin) / self.res

    def cell_centres(self, rows, cols) -> np.ndarray:
        """World positions (..., 2) of cell centres."""
        return self.origin + (np.stack([rows, cols], axis=-1) + 0.5) * self.res

    def contains(self, points_n, margin_m: float = 0.0) -> np.ndarray:
        q = (np.asarray(points_n, float) - self.origin)
        lo, hi = margin_m, self.n * self.res - margin_m
        return np.all((q >= lo) & (q <= hi), axis=-1)

    def recentre(self, centre_n) -> None:
        """Move the grid so that ``centre_n`` is near its centre; cells that stay in view keep their log-odds."""
        c = np.asarray(centre_n, float)
        new_origin = np.floor(c / self.res) * self.res - (self.n // 2) * self.res
        shift = np.rint((new_origin - self.origin) / self.res).astype(int)
        if not shift.any():
            return
        out = np.zeros_like(self.cells)
        di, dj = int(shift[0]), int(shift[1])
        n = self.n
        src_i = slice(max(0, di), min(n, n + di))
        dst_i = slice(max(0, -di), min(n, n - di))
        src_j = slice(max(0, dj), min(n, n + dj))
        dst_j = slice(max(0, -dj), min(n, n - dj))
        out[dst_i, dst_j] = self.cells[src_i, src_j]
        self.cells = out
        self.origin = self.origin + shift * self.res
        self.version += 1

    def ensure_inside(self, point_n, margin_m: float) -> bool:
        """Recentre on ``point_n`` when it is closer than ``margin_m`` to the border; True when it moved."""
        if bool(self.contains(point_n, margin_m)):
            return False
        self.recentre(point_n)
        return True

    # ------------------------------------------------------------ updates
    @property
    def logodds(self) -> np.ndarray:
        """(n, n) float32 log-odds of every cell (a copy)."""
        return self.cells.astype(np.float32) * np.float32(LOGODDS_STEP)

    def _add_polygon(self, poly_n: np.ndarray, value: int, hole_centre=None, hole_radius: float = 0.0) -> None:
        """Add ``value`` (int8 units) to every cell whose centre is inside the world polygon ``poly_n`` (k, 2)."""
        q = self.to_cell(poly_n) - 0.5                 # cell centres at integer coordinates
        lo = np.maximum(np.floor(q.min(axis=0)).astype(int), 0)
        hi = np.minimum(np.ceil(q.max(axis=0)).astype(int) + 1, self.n)
        if np.any(hi <= lo):
            return
        i0, j0 = int(lo[0]), int(lo[1])
        m = self._mask[i0:hi[0], j0:hi[1]]
        m.fill(0)
        # fillPoly takes (x, y) = (col, row)
        pts = np.rint((q[:, ::-1] - [j0, i0]) * (1 << _SHIFT)).astype(np.int32).reshape(-1, 1, 2)
        cv2.fillPoly(m, [pts], 1, cv2.LINE_8, _SHIFT)
        if hole_radius > 0:
            hc = self.to_cell(hole_centre) - 0.5
            cv2.circle(m, (int(round((hc[1] - j0) * (1 << _SHIFT))), int(round((hc[0] - i0) * (1 << _SHIFT)))),
                       int(math.ceil(hole_radius / self.res * (1 << _SHIFT))), 0, -1, cv2.LINE_8, _SHIFT)
        if value < 0:
            # free evidence only for cells the polygon holds with their neighbours: fillPoly's scanlines take
            # in cells whose centres lie up to about half a cell outside an edge, the 3 x 3 erosion drops them
            m[...] = cv2.erode(m, _ERODE, borderType=cv2.BORDER_CONSTANT, borderValue=0)
        roi = self.cells[i0:hi[0], j0:hi[1]]
        cv2.add(roi, int(value), dst=roi, mask=m)                   # saturating int8
        if value < 0:
            cv2.max(roi, self._lmin, dst=roi)
        else:
            cv2.min(roi, self._lmax, dst=roi)

    def _add_points(self, points_n: np.ndarray, value: int) -> None:
        """Add ``value`` (int8 units) once to each cell holding one of ``points_n`` (k, 2)."""
        if not len(points_n):
            return
        q = np.floor(self.to_cell(points_n)).astype(np.intp)
        ok = (q[:, 0] >= 0) & (q[:, 0] < self.n) & (q[:, 1] >= 0) & (q[:, 1] < self.n)
        # a cell hit twice is read twice from the same old value and written twice with the same new one:
        # the evidence counts once per update without a sort (np.unique)
        flat = q[ok, 0] * self.n + q[ok, 1]
        L = self.cells.reshape(-1)
        L[flat] = np.clip(L[flat].astype(np.int16) + value, self._lmin, self._lmax).astype(np.int8)

    def update_scan(self, scan: Scan) -> None:
        """Fuse one LiDAR scan or radar sweep (module docstring)."""
        cfg = self.config
        lidar = scan.kind is SensorKind.LIDAR
        l_free = cfg.q("l_free_lidar" if lidar else "l_free_radar")
        l_occ = cfg.q("l_occ_lidar" if lidar else "l_occ_radar")
        r = scan.ranges_m
        pad = self.res + 3.0 * scan.range_noise_m + (0.0 if lidar else 0.5 * scan.range_bin_m)
        clear = (cfg.lidar_free_range_m or scan.max_range_m) if lidar else scan.max_range_m
        f = np.where(np.isnan(r), 0.0, np.where(np.isinf(r), clear, np.maximum(r - pad, 0.0)))
        if scan.full_circle:
            g = np.concatenate([f[-1:], f, f[:1]])
        else:
            g = np.concatenate([[0.0], f, [0.0]])
        f = np.minimum(g[1:-1], np.minimum(g[:-2], g[2:]))
        if np.any(f > scan.min_range_m):
            # one vertex per ray: the chord between rays k and k + 1 stays within min(f_k, f_k+1) of the sensor
            a = scan.angles_rad
            poly = np.column_stack([scan.origin_n[0] + f * np.cos(a), scan.origin_n[1] + f * np.sin(a)])
            if not scan.full_circle:
                poly = np.vstack([scan.origin_n[None], poly])
            self._add_polygon(poly, l_free, scan.origin_n, scan.min_range_m)
        if lidar:
            self._add_points(scan.points_n(), l_occ)
        elif len(scan.echo_ray):
            a = scan.theta0_rad + scan.echo_ray * scan.dtheta_rad
            pts = np.column_stack([scan.origin_n[0] + scan.echo_range_m * np.cos(a),
                                   scan.origin_n[1] + scan.echo_range_m * np.sin(a)])
            self._add_points(pts, l_occ)
        self.version += 1
        self.updates["lidar" if lidar else "radar"] += 1

    def update_own_hull(self, outline_n) -> None:
        """Free evidence (``l_free_lidar``) for the water under the own hull (outline (m, 2) in {n}).

        Nothing else can be where the vessel is (the contact model reports it if something is), and
        the sensors cannot see under their own mount (the LiDAR's ``min_range_m``, the radar's blind
        zone), so without this the cells under a vessel that has not moved would stay unknown.
        """
        self._add_polygon(np.asarray(outline_n, float), self.config.q("l_free_lidar"))
        self.version += 1

    def update_camera(self, water_mask, camera: Camera, pose) -> int:
        """Fuse a water mask (H, W) bool seen by ``camera`` at vessel ``pose``; returns the columns used.

        The mask must be of the camera's image size; with a distorted calibration the sampled pixels
        are undistorted before the back-projection.
        """
        cfg = self.config
        mask = np.asarray(water_mask, bool)
        W, H = camera.image_size
        if mask.shape != (H, W):
            raise ValueError(f"water mask of shape {mask.shape} does not match the camera's image size {(H, W)}")
        cols = np.arange(cfg.camera_column_step_px // 2, W, cfg.camera_column_step_px)
        sub = mask[::-1, cols]                              # bottom row first
        run = np.where(sub.all(axis=0), H, np.argmin(sub, axis=0))   # water pixels from the bottom
        has = run > 0
        if not has.any():
            self.updates["camera"] += 1
            return 0
        cols, run = cols[has], run[has]
        v_near = np.full(len(cols), H - 1.0)
        v_far = H - run + 0.0                               # the top water pixel of the run (row H - run)
        horizon = camera.horizon_row(cols.astype(float))
        near_px = np.column_stack([cols + 0.5, v_near + 0.5])
        far_px = np.column_stack([cols + 0.5, np.maximum(v_far, horizon + 1.0) + 0.5])
        if not camera.rectified:
            und = cv2.undistortPoints(np.concatenate([near_px, far_px]).reshape(-1, 1, 2).astype(np.float64),
                                      camera.K, camera.distortion, P=camera.K).reshape(-1, 2)
            near_px, far_px = und[:len(cols)], und[len(cols):]
        near_b, ok_n = camera.backproject(near_px)
        far_b, ok_f = camera.backproject(far_px)
        ok = ok_n & ok_f
        if not ok.any():
            self.updates["camera"] += 1
            return 0
        cam_xy = camera.r_cb[:2]
        d_far = far_b - cam_xy
        rng_far = np.hypot(d_far[:, 0], d_far[:, 1])
        lim = cfg.camera_max_range_m
        # the obstacle foot: the run stopped at a non-water pixel below the horizon, within the trusted range
        foot = ok & (run < H) & (v_far > horizon + 1.0) & (rng_far <= lim)
        near_c = near_b
        keep = ok & (np.hypot(near_c[:, 0] - cam_xy[0], near_c[:, 1] - cam_xy[1]) < lim)
        # free water along each column's ray: to the far end less one cell, and no farther than either
        # neighbour column's (an object's corner between two columns stays out of the polygon, as for the
        # range scans); one polygon per run of neighbouring columns (a column without water splits the fan)
        reach = np.minimum(rng_far, lim) - self.res
        unit = d_far / np.maximum(rng_far, 1e-9)[:, None]
        # the camera does not see through what a range sensor found: each column's free water ends before
        # the first occupied cell along its ray (a segmenter that takes a quay wall for water cannot open
        # the land behind the wall's returns)
        reach = np.minimum(reach, self._occupied_along(body_to_world(cam_xy[None], pose)[0],
                                                       unit @ _rot(pose[2]).T, np.minimum(rng_far, lim)) - self.res)
        k = np.flatnonzero(keep)
        used = 0
        if len(k) >= 2:
            breaks = np.flatnonzero(np.diff(cols[k]) != cfg.camera_column_step_px) + 1
            for run_k in np.split(k, breaks):
                if len(run_k) < 2:
                    continue
                r = reach[run_k]
                g = np.concatenate([[r[0]], r, [r[-1]]])
                r = np.minimum(r, np.minimum(g[:-2], g[2:]))
                near_r = np.hypot(near_c[run_k, 0] - cam_xy[0], near_c[run_k, 1] - cam_xy[1])
                if np.all(r <= near_r):
                    continue
                far_pts = cam_xy + unit[run_k] * np.maximum(r, near_r)[:, None]
                poly_b = np.vstack([far_pts, near_c[run_k][::-1]])
                self._add_polygon(body_to_world(poly_b, pose), cfg.q("l_free_camera"))
                used += len(run_k)
        if foot.any():
            # half a cell beyond the last water pixel: the foot itself, not the water before it
            self._add_points(body_to_world(far_b[foot] + 0.5 * self.res * unit[foot], pose), cfg.q("l_occ_camera"))
        self.version += 1
        self.updates["camera"] += 1
        return used

    def _occupied_along(self, origin_n, dirs_n, length_m) -> np.ndarray:
        """Distance [m] along each ray ``origin_n + s dirs_n[k]`` to its first occupied cell (``length_m`` if none).

        The rays are sampled every half cell up to their ``length_m`` (k,); outside the grid counts as not occupied.
        """
        length_m = np.asarray(length_m, float)
        step = 0.5 * self.res
        n = int(np.ceil(float(np.max(length_m, initial=0.0)) / step)) + 1
        s = (np.arange(n) * step).astype(np.float32)
        o = ((np.asarray(origin_n, float) - self.origin) / self.res).astype(np.float32)
        d = (np.asarray(dirs_n, float) / self.res).astype(np.float32)
        qi = np.floor(o[0] + d[:, :1] * s[None, :]).astype(np.intp)              # (k, n) rows
        qj = np.floor(o[1] + d[:, 1:] * s[None, :]).astype(np.intp)              # (k, n) cols
        N = self.n
        out = (qi < 0) | (qi >= N) | (qj < 0) | (qj >= N)
        np.clip(qi, 0, N - 1, out=qi)
        np.clip(qj, 0, N - 1, out=qj)
        occ = self.cells.reshape(-1)[qi * N + qj] > self._occ_q
        occ &= ~out
        occ &= s[None, :] <= length_m[:, None]
        hit = occ.any(axis=1)
        first = np.argmax(occ, axis=1)
        return np.where(hit, s[first].astype(float), length_m)

    # ------------------------------------------------------------ queries
    def classes(self) -> np.ndarray:
        """(n, n) uint8: :data:`FREE`, :data:`UNKNOWN` or :data:`OCCUPIED` per cell."""
        L = self.cells
        out = np.full(L.shape, UNKNOWN, np.uint8)
        out[L < self._free_q] = FREE
        out[L > self._occ_q] = OCCUPIED
        return out

    def free_mask(self) -> np.ndarray:
        """(n, n) bool: observed free cells."""
        return self.cells < self._free_q

    def clearance_window(self, lo, hi) -> tuple[np.ndarray, np.ndarray]:
        """Distance [m] from each cell centre of the window rows lo[0]:hi[0], cols lo[1]:hi[1] to the nearest
        non-free cell centre (0 where not free), and the window's first cell ``lo``.

        The exact Euclidean distance transform (``cv2.DIST_MASK_PRECISE``) of the window alone: cells
        outside it count as not free, so a distance d is exact when the window reaches d beyond the
        cell, and a lower bound otherwise (the grid's border is not free either: outside it nothing is
        known). The last window of each grid version is cached.
        """
        n = self.n
        i0, j0 = min(max(int(lo[0]), 0), n), min(max(int(lo[1]), 0), n)
        i1, j1 = min(max(int(hi[0]), 0), n), min(max(int(hi[1]), 0), n)
        key = (self.version, i0, j0, i1, j1)
        if self._field is not None and self._field[0] == key:
            return self._field[1], self._field[2]
        lo, hi = (i0, j0), (i1, j1)
        if i1 <= i0 or j1 <= j0:
            field = np.zeros((max(0, i1 - i0), max(0, j1 - j0)), np.float32)
        else:
            free = np.zeros((i1 - i0 + 2, j1 - j0 + 2), np.uint8)
            # the zero frame: cells outside the window are not free
            np.less(self.cells[i0:i1, j0:j1], self._free_q, out=free[1:-1, 1:-1].view(bool))
            field = cv2.distanceTransform(free, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)[1:-1, 1:-1]
            field *= np.float32(self.res)
        lo_a = np.array(lo)
        self._field = (key, field, lo_a)
        return field, lo_a

    def clearance_field(self) -> np.ndarray:
        """The distance field of :meth:`clearance_window` over the whole grid, (n, n) float32 [m]."""
        return self.clearance_window((0, 0), (self.n, self.n))[0]

    def state_at(self, points_n) -> np.ndarray:
        """Class (k,) of the cells holding world points (k, 2); :data:`UNKNOWN` outside the grid."""
        q = np.floor(self.to_cell(points_n)).astype(np.intp).reshape(-1, 2)
        ok = (q[:, 0] >= 0) & (q[:, 0] < self.n) & (q[:, 1] >= 0) & (q[:, 1] < self.n)
        out = np.full(len(q), UNKNOWN, np.uint8)
        L = self.cells[q[ok, 0], q[ok, 1]]
        out[ok] = np.where(L < self._free_q, FREE, np.where(L > self._occ_q, OCCUPIED, UNKNOWN))
        return out

    def counts(self) -> dict:
        """Cells per class (for logs)."""
        c = np.bincount(self.classes().reshape(-1), minlength=3)
        return {"free": int(c[FREE]), "unknown": int(c[UNKNOWN]), "occupied": int(c[OCCUPIED])}
