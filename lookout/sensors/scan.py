"""Range scans and the one sensor interface: simulated LiDAR and radar, and replay of recorded scans.

Every range sensor is a :class:`RangeSensor`: ``scan(t, pose) -> Scan``. The
simulated ones ray-cast the scene's obstacles (:class:`~lookout.sensors.raycast.RayCaster`)
from the sensor's mount at the vessel pose; :class:`ReplaySensor` returns the
recorded scan of time ``t`` from a file written by :func:`write_scans` (JSON
Lines, one scan per line), so recorded data replaces the simulation without
a change downstream.

A :class:`Scan` holds one range per ray (the first return) with two kinds of
"nothing": ``inf`` = no return within the maximum range (the ray saw open
water), ``nan`` = the return was lost or flagged invalid by the sensor (no
information: a dropout). A radar sweep adds its echoes (every range bin with
an echo, target or sea clutter) as a sparse polar image. Randomness (range
noise, dropout, clutter) comes from one ``numpy.random.Generator`` per sensor,
seeded at construction: the same seed and poses give the same scans.
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path

import numpy as np

from vessel_model.config import ConfigError, as_array, parse_json, read_text
from vessel_model.files import atomic_write_text

from ..geometry.obstacles import ObstacleMap
from .config import LidarConfig, MountPose, RadarConfig, config_to_dict
from .raycast import RayCaster

__all__ = ["SensorKind", "Scan", "RangeSensor", "SimulatedLidar", "SimulatedRadar", "ReplaySensor",
           "write_scans", "read_scans", "sensor_origin"]


class SensorKind(str, Enum):
    LIDAR = "lidar"
    RADAR = "radar"


@dataclass(frozen=True, eq=False)
class Scan:
    """One LiDAR scan or radar sweep.

    Attributes
    ----------
    kind : SensorKind
    t_s : float
        Time of the scan [s].
    pose : ndarray, shape (3,)
        Vessel pose [N, E, psi] at the scan [m, m, rad].
    origin_n : ndarray, shape (2,)
        Sensor position in {n} [m].
    theta0_rad : float
        Angle in {n} of the first ray [rad] (from north towards east).
    dtheta_rad : float
        Angle between rays [rad]; ray k points at ``theta0_rad + k dtheta_rad``.
    ranges_m : ndarray, shape (n,)
        First return per ray [m]; ``inf``: no return within ``max_range_m``; ``nan``: invalid.
    max_range_m, min_range_m : float
        Range limits of the sensor [m]; nothing is known closer than ``min_range_m``.
    range_bin_m : float
        Range resolution [m] (radar; 0 for the LiDAR).
    echo_ray : ndarray, shape (k,), int
        Radar: ray index of every echo (target or clutter); empty for the LiDAR.
    echo_range_m : ndarray, shape (k,)
        Radar: range of every echo (a bin centre) [m].
    sensor : str
        The sensor's name (for logs).
    range_noise_m : float
        1-sigma range noise of the returns [m] (the grid keeps free space 3 sigma short of a return).
    """

    kind: SensorKind
    t_s: float
    pose: np.ndarray
    origin_n: np.ndarray
    theta0_rad: float
    dtheta_rad: float
    ranges_m: np.ndarray
    max_range_m: float
    min_range_m: float
    range_bin_m: float = 0.0
    echo_ray: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    echo_range_m: np.ndarray = field(default_factory=lambda: np.zeros(0))
    sensor: str = ""
    range_noise_m: float = 0.0

    @property
    def n(self) -> int:
        return len(self.ranges_m)

    @property
    def angles_rad(self) -> np.ndarray:
        """World angle (n,) of every ray [rad]."""
        return self.theta0_rad + np.arange(self.n) * self.dtheta_rad

    @property
    def full_circle(self) -> bool:
        return self.n * self.dtheta_rad >= 2 * math.pi - 1e-9

    def points_n(self) -> np.ndarray:
        """World positions (m, 2) [m] of the finite returns."""
        ok = np.isfinite(self.ranges_m)
        a = self.angles_rad[ok]
        r = self.ranges_m[ok]
        return np.column_stack([self.origin_n[0] + r * np.cos(a), self.origin_n[1] + r * np.sin(a)])

    def valid_share(self) -> float:
        """Share of rays with a valid measurement (a return or a clear "no return")."""
        return float(np.count_nonzero(~np.isnan(self.ranges_m))) / max(self.n, 1)

    def to_dict(self) -> dict:
        r = [None if math.isnan(v) else ("inf" if math.isinf(v) else round(v, 4)) for v in self.ranges_m.tolist()]
        return {"kind": self.kind.value, "sensor": self.sensor, "t_s": self.t_s,
                "pose": [round(float(v), 6) for v in self.pose],
                "origin_n": [round(float(v), 6) for v in self.origin_n],
                "theta0_rad": self.theta0_rad, "dtheta_rad": self.dtheta_rad, "ranges_m": r,
                "max_range_m": self.max_range_m, "min_range_m": self.min_range_m, "range_bin_m": self.range_bin_m,
                "echo_ray": self.echo_ray.tolist(), "echo_range_m": np.round(self.echo_range_m, 4).tolist(),
                "range_noise_m": self.range_noise_m}

    @classmethod
    def from_dict(cls, d: dict, source="<memory>", index: int = 0) -> "Scan":
        key = f"scans[{index}]"
        if not isinstance(d, dict):
            raise ConfigError(source, key, f"expected an object, got {type(d).__name__}")
        need = ("kind", "t_s", "pose", "origin_n", "theta0_rad", "dtheta_rad", "ranges_m", "max_range_m", "min_range_m")
        for k in need:
            if k not in d:
                raise ConfigError(source, f"{key}.{k}", "missing required field")
        try:
            kind = SensorKind(d["kind"])
        except ValueError:
            raise ConfigError(source, f"{key}.kind", f"expected 'lidar' or 'radar', got {d['kind']!r}") from None
        raw = d["ranges_m"]
        if not isinstance(raw, list):
            raise ConfigError(source, f"{key}.ranges_m", "expected a list of ranges (numbers, 'inf' or null)")
        ranges = np.array([np.nan if v is None else (np.inf if v == "inf" else v) for v in raw], dtype=float)
        if np.any(ranges[np.isfinite(ranges)] < 0):
            raise ConfigError(source, f"{key}.ranges_m", "expected ranges >= 0")
        dth = float(d["dtheta_rad"])
        if not dth > 0:
            raise ConfigError(source, f"{key}.dtheta_rad", f"expected a positive ray spacing, got {dth!r}")
        er = as_array(d.get("echo_ray", []), f"{key}.echo_ray", (None,), source).astype(np.intp)
        erm = as_array(d.get("echo_range_m", []), f"{key}.echo_range_m", (len(er),), source)
        return cls(kind=kind, t_s=float(d["t_s"]), pose=as_array(d["pose"], f"{key}.pose", (3,), source),
                   origin_n=as_array(d["origin_n"], f"{key}.origin_n", (2,), source), theta0_rad=float(d["theta0_rad"]),
                   dtheta_rad=dth, ranges_m=ranges, max_range_m=float(d["max_range_m"]),
                   min_range_m=float(d["min_range_m"]), range_bin_m=float(d.get("range_bin_m", 0.0)),
                   echo_ray=er, echo_range_m=erm, sensor=str(d.get("sensor", "")),
                   range_noise_m=float(d.get("range_noise_m", 0.0)))


def sensor_origin(mount: MountPose, pose) -> tuple[np.ndarray, float]:
    """Sensor position in {n} [m] and the world angle of its x axis [rad] at vessel ``pose``."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    o = np.array([pose[0] + c * mount.x_m - s * mount.y_m, pose[1] + s * mount.x_m + c * mount.y_m])
    return o, float(pose[2]) + mount.yaw


class RangeSensor:
    """The interface: ``scan(t, pose) -> Scan``; ``rate_hz`` says how often a scan is due."""

    kind: SensorKind
    rate_hz: float
    name: str

    def scan(self, t: float, pose) -> Scan:  # pragma: no cover - interface
        raise NotImplementedError


class SimulatedLidar(RangeSensor):
    """A 2-D LiDAR ray-casting the scene (first return, Gaussian range noise, seeded dropout).

    Parameters
    ----------
    config : LidarConfig
    obstacles : ObstacleMap
    seed : int
        Seed of the sensor's random generator.
    """

    kind = SensorKind.LIDAR

    def __init__(self, config: LidarConfig, obstacles: ObstacleMap, seed: int = 0, name: str = "lidar"):
        self.config = config
        self.caster = RayCaster(obstacles)
        self.rng = np.random.default_rng(seed)
        self.rate_hz = config.rate_hz
        self.name = name
        self._n = config.n_rays
        self._dtheta = config.fov / self._n
        # rays centred on the mount's x axis; a full circle starts straight ahead
        self._first = 0.0 if config.fov >= 2 * math.pi - 1e-9 else -config.fov / 2 + self._dtheta / 2

    def scan(self, t: float, pose) -> Scan:
        cfg = self.config
        pose = np.asarray(pose, float)
        o, heading = sensor_origin(cfg.mount, pose)
        theta0 = heading + self._first
        r, _ = self.caster.cast(o, theta0, self._dtheta, self._n, cfg.max_range_m)
        hit = np.isfinite(r)
        if cfg.noise_std_m > 0:
            r[hit] = np.maximum(r[hit] + self.rng.normal(0.0, cfg.noise_std_m, int(hit.sum())), 0.0)
        r[hit & (r < cfg.min_range_m)] = np.nan       # too close to measure (the sensor's own structure)
        r[hit & (r > cfg.max_range_m)] = np.inf
        if cfg.dropout_prob > 0:
            r[self.rng.random(self._n) < cfg.dropout_prob] = np.nan
        return Scan(SensorKind.LIDAR, float(t), pose.copy(), o, theta0, self._dtheta, r, cfg.max_range_m,
                    cfg.min_range_m, 0.0, sensor=self.name, range_noise_m=cfg.noise_std_m)


class SimulatedRadar(RangeSensor):
    """An X-band radar sweep: first target echo per bearing quantised to range bins, a blind zone, sea clutter.

    Sea clutter: a Poisson number of echoes per sweep, at bearings drawn uniformly and ranges drawn
    from ``min_range_m`` plus an exponential of scale ``clutter_range_m``, so that the echo
    probability per bin at range r is about ``clutter_prob exp(-(r - min_range) / clutter_range_m)``.
    Clutter echoes do not hide what lies behind them; a target echo does (radar shadow).
    """

    kind = SensorKind.RADAR

    def __init__(self, config: RadarConfig, obstacles: ObstacleMap, seed: int = 0, name: str = "radar"):
        self.config = config
        self.caster = RayCaster(obstacles)
        self.rng = np.random.default_rng(seed)
        self.rate_hz = config.rate_hz
        self.name = name
        self._n = config.n_bearings
        self._dtheta = 2 * math.pi / self._n
        # expected clutter echoes per sweep: n bearings x sum over bins of p0 exp(-r / L) ~ n p0 L / bin
        self._clutter_mean = self._n * config.clutter_prob * config.clutter_range_m / config.range_bin_m

    def scan(self, t: float, pose) -> Scan:
        cfg = self.config
        pose = np.asarray(pose, float)
        o, heading = sensor_origin(cfg.mount, pose)
        n, dth, b = self._n, self._dtheta, cfg.range_bin_m
        if cfg.bearing_noise_std > 0:
            theta0 = heading + float(self.rng.normal(0.0, cfg.bearing_noise_std))
        else:
            theta0 = heading
        r, _ = self.caster.cast(o, theta0, dth, n, cfg.max_range_m)
        target = np.isfinite(r) & (r >= cfg.min_range_m)
        first = np.full(n, np.inf)
        first[target] = (np.floor(r[target] / b) + 0.5) * b
        echo_ray = [np.flatnonzero(target)]
        echo_r = [first[target]]
        k = int(self.rng.poisson(self._clutter_mean)) if self._clutter_mean > 0 else 0
        if k:
            cr = cfg.min_range_m + self.rng.exponential(cfg.clutter_range_m, k)
            ci = self.rng.integers(0, n, k)
            cr = (np.floor(cr / b) + 0.5) * b
            keep = (cr < cfg.max_range_m) & (cr < first[ci])          # echoes behind a target are in its shadow
            echo_ray.append(ci[keep])
            echo_r.append(cr[keep])
            np.minimum.at(first, ci[keep], cr[keep])
        # inside the blind zone nothing is known: a target there hides the bearing (first = nan)
        blind = np.isfinite(r) & (r < cfg.min_range_m)
        first[blind] = np.nan
        return Scan(SensorKind.RADAR, float(t), pose.copy(), o, theta0, dth, first, cfg.max_range_m,
                    cfg.min_range_m, b, np.concatenate(echo_ray).astype(np.intp), np.concatenate(echo_r),
                    sensor=self.name)


def write_scans(path, scans, config=None) -> None:
    """Record scans as JSON Lines: a header line (``{"sensor_log": 1, "config": ...}``), then one scan per line."""
    lines = [json.dumps({"sensor_log": 1, "config": None if config is None else config_to_dict(config)})]
    lines += [json.dumps(s.to_dict(), allow_nan=False) for s in scans]
    atomic_write_text(path, "\n".join(lines) + "\n")


def read_scans(path) -> list:
    """The scans of a file written by :func:`write_scans` (a :class:`ConfigError` names a bad line)."""
    path = Path(path)
    text = read_text(path, "a sensor log (JSON Lines written by write_scans)")
    lines = [ln for ln in text.splitlines() if ln.strip()]
    if not lines:
        raise ConfigError(path, None, "empty sensor log (expected a header line and one scan per line)")
    head = parse_json(lines[0], f"{path}:1")
    if not isinstance(head, dict) or head.get("sensor_log") != 1:
        raise ConfigError(path, "sensor_log", "expected a header line {\"sensor_log\": 1, ...} first")
    return [Scan.from_dict(parse_json(ln, f"{path}:{i + 2}"), f"{path}:{i + 2}", i) for i, ln in enumerate(lines[1:])]


class ReplaySensor(RangeSensor):
    """Recorded scans behind the sensor interface: ``scan(t, pose)`` is the latest scan with ``t_s <= t``.

    The recorded scan keeps its own pose (the pose argument is ignored); before the first scan,
    ``scan`` raises ``LookupError``.
    """

    def __init__(self, path, name: str | None = None):
        self.scans = read_scans(path)
        if not self.scans:
            raise ConfigError(path, None, "the sensor log holds no scans")
        self._t = np.array([s.t_s for s in self.scans])
        if np.any(np.diff(self._t) < 0):
            raise ConfigError(path, "t_s", "expected scans in time order")
        self.kind = self.scans[0].kind
        dt = np.diff(self._t)
        self.rate_hz = float(1.0 / np.median(dt)) if len(dt) and np.median(dt) > 0 else 0.0
        self.name = name or self.scans[0].sensor or self.kind.value

    def scan(self, t: float, pose=None) -> Scan:
        i = int(np.searchsorted(self._t, t, side="right")) - 1
        if i < 0:
            raise LookupError(f"no recorded scan at or before t = {t} s (the log starts at {self._t[0]} s)")
        return self.scans[i]

