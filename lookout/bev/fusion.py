"""The BEV as a closed-loop block: range sensors on their schedules, camera frames, health, the grid.

:class:`BevPerception` owns an :class:`~lookout.bev.grid.OccupancyGrid` and
any number of :class:`~lookout.sensors.RangeSensor` objects (simulated, or
replays of recorded data). ``step(t, dt, inputs)`` fires every sensor whose
next scan is due (``rate_hz``), checks each scan and camera frame
(:func:`~lookout.sensors.scan_health`, :func:`~lookout.sensors.frame_health`)
and fuses only what passes; a sensor that stops passing raises one
``sensor_degraded`` event with the reason (and ``sensor_recovered`` when it
passes again). The water under the own hull is marked free at every update
(:meth:`~lookout.bev.grid.OccupancyGrid.update_own_hull`), and the grid
recentres on the vessel when it comes within ``recentre_margin_m`` of the
border.

``trust`` in the output (:class:`SensorTrust`) says which sensors the BEV
may rely on now: a sensor is trusted when its last check passed and it fused
within ``stale_s``. The gating may use the grid when at least one source is
trusted (a range sensor, or the camera when ``camera_alone`` allows it);
otherwise ``station_keeping_only`` is True and the consumer keeps station
(nothing is trustworthy), recording the reasons.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

from vessel_model.config import ConfigError, as_float, reject_unknown

from ..geometry.hull import HullShape
from ..geometry.obstacles import ObstacleMap
from ..sensors.config import SensorSuiteConfig, sensor_suite_config
from ..sensors.health import frame_health, scan_health
from ..sensors.scan import RangeSensor, SimulatedLidar, SimulatedRadar
from .grid import GRID_KEYS, GridConfig, OccupancyGrid, grid_config

__all__ = ["BevConfig", "bev_config", "BevPerception", "SensorTrust"]


@dataclass(frozen=True)
class SensorTrust:
    """Which sensors the BEV relies on at one time (the supervisor's input for degraded modes).

    Attributes
    ----------
    t_s : float
        Time of the verdict [s].
    trusted : tuple of str
        Sensors whose last check passed and that fused within ``stale_s`` (``lidar``, ``radar``, ``camera``).
    degraded : dict
        Sensor -> reason of its last failed check (``"camera: dark"``, ``"lidar: 12% valid rays (< 50%)"``).
    stale : tuple of str
        Sensors without a degraded verdict that have not fused within ``stale_s`` (or never).
    range_trusted : bool
        At least one range sensor (LiDAR, radar) is trusted.
    station_keeping_only : bool
        Nothing the gating may use is trusted: only station keeping may be offered.
    """

    t_s: float
    trusted: tuple
    degraded: dict
    stale: tuple
    range_trusted: bool
    station_keeping_only: bool

    @property
    def reason(self) -> str:
        """One line for an event: why the BEV is (not) usable."""
        if not self.station_keeping_only:
            return "trusted: " + ", ".join(self.trusted)
        parts = [self.degraded[k] for k in sorted(self.degraded)] + [f"{k}: no data" for k in self.stale]
        return "no trustworthy sensor (" + ("; ".join(parts) or "no sensors") + ")"

    def to_dict(self) -> dict:
        return {"t_s": self.t_s, "trusted": list(self.trusted), "degraded": dict(self.degraded),
                "stale": list(self.stale), "range_trusted": self.range_trusted,
                "station_keeping_only": self.station_keeping_only}


@dataclass(frozen=True)
class BevConfig:
    """Settings of the BEV block.

    Attributes
    ----------
    grid : GridConfig
    sensors : SensorSuiteConfig
    use_camera : bool
        Fuse the camera's water mask (when a frame is given).
    recentre_margin_m : float
        Recentre the grid when the vessel is closer than this to its border [m].
    min_valid_share : float
        A scan with fewer valid rays is not fused (0..1).
    stale_s : float
        A sensor without a fused scan or frame for this long is no longer trusted [s].
    camera_alone : bool
        The camera alone (no range sensor trusted) may make the BEV usable for gating. Off by default:
        the segmenter's errors (dark quay walls labelled water) are what the range sensors guard against.
    max_echoes_per_bearing : float
        A radar sweep with more echoes per bearing is clutter and not fused (:func:`~lookout.sensors.scan_health`).
    """

    grid: GridConfig = field(default_factory=GridConfig)
    sensors: SensorSuiteConfig = field(default_factory=SensorSuiteConfig)
    use_camera: bool = True
    recentre_margin_m: float = 40.0
    min_valid_share: float = 0.5
    stale_s: float = 3.0
    camera_alone: bool = False
    max_echoes_per_bearing: float = 2.0


def bev_config(data: Mapping | None, sensors: Mapping | None = None, source=None,
               prefix: str = "perception.bev.", sensors_prefix: str = "sensors.", sensor_extra_keys=()) -> BevConfig:
    """A :class:`BevConfig` from the ``perception.bev`` mapping and the ``sensors`` mapping of a file.

    ``data`` may hold the grid keys (:data:`lookout.bev.grid.GRID_KEYS`) and ``use_camera``,
    ``camera_alone``, ``recentre_margin_m``, ``min_valid_share`` (0..1), ``stale_s`` (> 0).
    """
    data = {} if data is None else data
    if not isinstance(data, Mapping):
        raise ConfigError(source, prefix.rstrip("."), f"expected a mapping, got {data!r}")
    own = {"use_camera", "recentre_margin_m", "min_valid_share", "stale_s", "camera_alone",
           "max_echoes_per_bearing"}
    reject_unknown(data, set(GRID_KEYS) | own, source, prefix)
    grid = grid_config({k: v for k, v in data.items() if k not in own}, source, prefix)
    kw = {}
    for key in ("use_camera", "camera_alone"):
        if key in data:
            if not isinstance(data[key], bool):
                raise ConfigError(source, f"{prefix}{key}", f"expected true or false, got {data[key]!r}")
            kw[key] = data[key]
    if "recentre_margin_m" in data:
        v = as_float(data["recentre_margin_m"], f"{prefix}recentre_margin_m", source, min_value=0.0)
        if v >= grid.size_m / 2:
            raise ConfigError(source, f"{prefix}recentre_margin_m",
                              f"expected less than half the grid (size_m / 2 = {grid.size_m / 2:g}), got {v:g}")
        kw["recentre_margin_m"] = v
    if "min_valid_share" in data:
        kw["min_valid_share"] = as_float(data["min_valid_share"], f"{prefix}min_valid_share", source,
                                         min_value=0.0, max_value=1.0)
    if "max_echoes_per_bearing" in data:
        kw["max_echoes_per_bearing"] = as_float(data["max_echoes_per_bearing"], f"{prefix}max_echoes_per_bearing",
                                                source, positive=True)
    if "stale_s" in data:
        kw["stale_s"] = as_float(data["stale_s"], f"{prefix}stale_s", source, positive=True)
    return BevConfig(grid=grid, sensors=sensor_suite_config(sensors, source, sensors_prefix, sensor_extra_keys), **kw)


class BevPerception:
    """Range sensors + camera -> occupancy grid, as a block (see the module docstring).

    Parameters
    ----------
    config : BevConfig
    hull : HullShape
    centre_n : array_like, shape (2,)
        Where the grid starts (the vessel's position).
    obstacles : ObstacleMap, optional
        The scene geometry the simulated sensors ray-cast; needed unless ``sensors`` is given.
    sensors : list of RangeSensor, optional
        Sensors to use instead of the simulated ones of ``config.sensors`` (e.g. replays).
    seed : int
        Seed of the simulated sensors (LiDAR ``seed``, radar ``seed + 1``).
    """

    def __init__(self, config: BevConfig, hull: HullShape, centre_n, obstacles: ObstacleMap | None = None,
                 sensors: list | None = None, seed: int = 0):
        self.config = config
        self.hull = hull
        self.grid = OccupancyGrid(config.grid, centre_n)
        if sensors is None:
            if obstacles is None:
                raise ConfigError("BevPerception", "obstacles", "simulated sensors need the scene's obstacles")
            sensors = []
            if config.sensors.lidar is not None:
                sensors.append(SimulatedLidar(config.sensors.lidar, obstacles, seed))
            if config.sensors.radar is not None:
                sensors.append(SimulatedRadar(config.sensors.radar, obstacles, seed + 1))
        for s in sensors:
            if not isinstance(s, RangeSensor):
                raise ConfigError("BevPerception", "sensors", f"expected RangeSensor objects, got {type(s).__name__}")
        self.sensors = list(sensors)
        self.reset()

    def reset(self) -> None:
        self._next = {s.name: -math.inf for s in self.sensors}
        self._last_ok = {s.name: -math.inf for s in self.sensors}
        self._last_ok["camera"] = -math.inf
        self._last_scan_t: dict = {}
        self._degraded: dict = {}
        self.scans_fused = {s.name: 0 for s in self.sensors}
        self.frames_fused = 0

    def _health_event(self, t, name, ok, reason, events):
        if not ok and name not in self._degraded:
            self._degraded[name] = reason
            events.append({"event": "sensor_degraded", "t_s": float(t), "sensor": name, "reason": reason})
        elif ok and name in self._degraded:
            del self._degraded[name]
            events.append({"event": "sensor_recovered", "t_s": float(t), "sensor": name})

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Fuse what is due at ``t``.

        ``inputs``: ``x`` (state [N, E, psi, ...]) or ``pose``; optionally ``image`` (H, W, 3) uint8,
        ``water_mask`` (H, W) bool and ``camera`` (:class:`~lookout.camera.Camera`) of a camera frame.

        Returns
        -------
        dict
            ``updated`` (bool), ``scans`` (list of the scans taken, fused or not), ``events``
            (``sensor_degraded`` / ``sensor_recovered``), ``trust`` (:class:`SensorTrust`), ``trusted``
            (bool: ``not trust.station_keeping_only``), ``degraded`` (dict sensor -> reason).
        """
        pose = np.asarray(inputs["pose"] if "pose" in inputs else inputs["x"], float)[:3]
        g = self.grid
        events, scans = [], []
        g.ensure_inside(pose[:2], self.config.recentre_margin_m)
        updated = False
        for s in self.sensors:
            if t + 1e-9 < self._next[s.name]:
                continue
            period = 1.0 / s.rate_hz if s.rate_hz > 0 else 0.0      # a replay of one scan: look every step
            self._next[s.name] = (t if math.isinf(self._next[s.name]) else self._next[s.name]) + period
            try:
                scan = s.scan(t, pose)
            except LookupError as exc:          # a replay before its first scan
                self._health_event(t, s.name, False, str(exc), events)
                continue
            if scan.t_s == self._last_scan_t.get(s.name):
                continue                        # a replay's latest scan again: its evidence counts once
            self._last_scan_t[s.name] = scan.t_s
            scans.append(scan)
            ok, reason = scan_health(scan, self.config.min_valid_share, self.config.max_echoes_per_bearing)
            self._health_event(t, s.name, ok, reason, events)
            if ok:
                g.update_scan(scan)
                self._last_ok[s.name] = min(t, scan.t_s)      # a recorded scan is as old as its measurement
                self.scans_fused[s.name] += 1
                updated = True
        if self.config.use_camera and inputs.get("water_mask") is not None and inputs.get("camera") is not None:
            image = inputs.get("image")
            fh = frame_health(image) if image is not None else None
            ok = fh is None or fh.usable
            self._health_event(t, "camera", ok, "" if ok else f"camera: {fh.reason}", events)
            if ok:
                g.update_camera(inputs["water_mask"], inputs["camera"], pose)
                self._last_ok["camera"] = t
                self.frames_fused += 1
                updated = True
        if updated:
            g.update_own_hull(self.hull.outline_world(pose))
        trust = self.trust(t)
        return {"updated": updated, "scans": scans, "events": events, "trusted": not trust.station_keeping_only,
                "trust": trust, "degraded": dict(self._degraded)}

    def trust(self, t: float) -> SensorTrust:
        """The :class:`SensorTrust` verdict at ``t`` (module docstring)."""
        stale_s = self.config.stale_s
        names = [s.name for s in self.sensors] + (["camera"] if self.config.use_camera else [])
        fresh = tuple(n for n in names if n not in self._degraded and t - self._last_ok.get(n, -math.inf) <= stale_s)
        stale = tuple(n for n in names if n not in self._degraded and n not in fresh)
        ranged = any(n != "camera" for n in fresh)
        usable = ranged or ("camera" in fresh and self.config.camera_alone)
        return SensorTrust(t_s=float(t), trusted=fresh, degraded=dict(self._degraded), stale=stale,
                           range_trusted=ranged, station_keeping_only=not usable)

    def trusted(self, t: float) -> bool:
        """The grid may be used for gating at ``t`` (``not trust(t).station_keeping_only``)."""
        return not self.trust(t).station_keeping_only
