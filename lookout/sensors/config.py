"""Range-sensor configurations: frozen dataclasses parsed from a YAML mapping with documented ranges.

A scenario or vessel file holds them under ``sensors``::

    sensors:
      lidar: {resolution_deg: 0.4, max_range_m: 100, noise_std_m: 0.03, dropout_prob: 0.02,
              mount: {x_m: 0.0, y_m: 0.0, yaw_deg: 0.0}}
      radar: {bearing_resolution_deg: 1.0, range_bin_m: 1.5, max_range_m: 400, min_range_m: 5,
              clutter_prob: 0.02, clutter_range_m: 40}

Every key is optional (defaults below); unknown keys, values out of range
and wrong types raise :class:`~vessel_model.config.ConfigError` naming the
file, the key and the range expected. ``enabled: false`` keeps a sensor's
settings but leaves it out.

LiDAR (a 2-D model of the returns of a multi-beam scanner projected on the water plane)

======================= ========= =============== ==========================================
key                     default   range           meaning
======================= ========= =============== ==========================================
``fov_deg``             360       (0, 360]        horizontal field of view, centred ahead of the mount
``resolution_deg``      0.4       (0, 10]         angle between rays
``max_range_m``         100       (0, 1000]       returns beyond are "no return"
``min_range_m``         0.5       [0, max_range)  returns closer are dropped (own structure)
``noise_std_m``         0.03      [0, 5]          Gaussian range noise (1 sigma)
``dropout_prob``        0.02      [0, 1]          chance that a ray's return is lost (flagged invalid)
``rate_hz``             10        (0, 100]        scans per second
``mount``               0, 0, 0   x, y in [-50, 50] m; yaw in [-180, 180] deg: pose of the sensor in {b}
``enabled``             true                      false: no LiDAR
======================= ========= =============== ==========================================

X-band radar (one sweep = all bearings at the pose of the sweep)

=========================== ========= =============== ==========================================
key                         default   range           meaning
=========================== ========= =============== ==========================================
``bearing_resolution_deg``  1.0       (0, 10]         angle between bearings (about the beam width)
``range_bin_m``             1.5       (0, 50]         range resolution: echoes are reported at bin centres
``max_range_m``             400       (0, 20000]      instrumented range
``min_range_m``             5         [0, max_range)  blind zone around the antenna
``clutter_prob``            0.02      [0, 1]          sea-clutter echo probability per bin next to the antenna
``clutter_range_m``         40        (0, 5000]       e-folding range of the clutter probability
``bearing_noise_std_deg``   0.2       [0, 5]          Gaussian bearing jitter of echoes
``rate_hz``                 0.8       (0, 5]          sweeps per second (antenna turns)
``mount``                   0, 0, 0                   as for the LiDAR
``enabled``                 true                      false: no radar
=========================== ========= =============== ==========================================
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping

from vessel_model.config import ConfigError, as_float, reject_unknown

__all__ = ["MountPose", "LidarConfig", "RadarConfig", "SensorSuiteConfig", "lidar_config", "radar_config",
           "sensor_suite_config", "config_to_dict"]


@dataclass(frozen=True)
class MountPose:
    """Sensor pose in {b}: position ``x_m`` (forward), ``y_m`` (starboard) [m] and ``yaw`` [rad] of its x axis."""

    x_m: float = 0.0
    y_m: float = 0.0
    yaw: float = 0.0


@dataclass(frozen=True)
class LidarConfig:
    """2-D LiDAR (table in the module docstring; SI units and radians inside)."""

    fov: float = 2 * math.pi
    resolution: float = math.radians(0.4)
    max_range_m: float = 100.0
    min_range_m: float = 0.5
    noise_std_m: float = 0.03
    dropout_prob: float = 0.02
    rate_hz: float = 10.0
    mount: MountPose = field(default_factory=MountPose)
    enabled: bool = True

    @property
    def n_rays(self) -> int:
        """Rays per scan: ``round(fov / resolution)``, the angle between them adjusted to fill the fov."""
        return max(1, int(round(self.fov / self.resolution)))


@dataclass(frozen=True)
class RadarConfig:
    """X-band radar (table in the module docstring; SI units and radians inside)."""

    bearing_resolution: float = math.radians(1.0)
    range_bin_m: float = 1.5
    max_range_m: float = 400.0
    min_range_m: float = 5.0
    clutter_prob: float = 0.02
    clutter_range_m: float = 40.0
    bearing_noise_std: float = math.radians(0.2)
    rate_hz: float = 0.8
    mount: MountPose = field(default_factory=MountPose)
    enabled: bool = True

    @property
    def n_bearings(self) -> int:
        return max(1, int(round(2 * math.pi / self.bearing_resolution)))


@dataclass(frozen=True)
class SensorSuiteConfig:
    """The range sensors of a vessel: each None when absent or ``enabled: false``."""

    lidar: LidarConfig | None = field(default_factory=LidarConfig)
    radar: RadarConfig | None = field(default_factory=RadarConfig)


# key: (field, lower, lower_open, upper, upper_open, degrees)
_LIDAR_KEYS = {
    "fov_deg": ("fov", 0.0, True, 360.0, False, True),
    "resolution_deg": ("resolution", 0.0, True, 10.0, False, True),
    "max_range_m": ("max_range_m", 0.0, True, 1000.0, False, False),
    "min_range_m": ("min_range_m", 0.0, False, None, False, False),
    "noise_std_m": ("noise_std_m", 0.0, False, 5.0, False, False),
    "dropout_prob": ("dropout_prob", 0.0, False, 1.0, False, False),
    "rate_hz": ("rate_hz", 0.0, True, 100.0, False, False),
}
_RADAR_KEYS = {
    "bearing_resolution_deg": ("bearing_resolution", 0.0, True, 10.0, False, True),
    "range_bin_m": ("range_bin_m", 0.0, True, 50.0, False, False),
    "max_range_m": ("max_range_m", 0.0, True, 20000.0, False, False),
    "min_range_m": ("min_range_m", 0.0, False, None, False, False),
    "clutter_prob": ("clutter_prob", 0.0, False, 1.0, False, False),
    "clutter_range_m": ("clutter_range_m", 0.0, True, 5000.0, False, False),
    "bearing_noise_std_deg": ("bearing_noise_std", 0.0, False, 5.0, False, True),
    "rate_hz": ("rate_hz", 0.0, True, 5.0, False, False),
}


def _range_text(lo, lo_open, hi, hi_open) -> str:
    left = "(" if lo_open else "["
    right = ")" if hi_open else "]"
    return f"{left}{lo:g}, {'inf' if hi is None else format(hi, 'g')}{right}"


def _number(m, key, spec, source, prefix):
    name, lo, lo_open, hi, hi_open, _ = spec
    v = as_float(m[key], f"{prefix}{key}", source)
    bad = (v <= lo if lo_open else v < lo) or (hi is not None and (v >= hi if hi_open else v > hi))
    if bad:
        raise ConfigError(source, f"{prefix}{key}", f"expected a number in {_range_text(lo, lo_open, hi, hi_open)}, "
                                                    f"got {m[key]!r}")
    return v


def _mount(m, source, prefix) -> MountPose:
    if not isinstance(m, Mapping):
        raise ConfigError(source, prefix.rstrip("."), f"expected a mapping {{x_m, y_m, yaw_deg}}, got {m!r}")
    reject_unknown(m, {"x_m", "y_m", "yaw_deg"}, source, prefix)
    out = {}
    for key, lim in (("x_m", 50.0), ("y_m", 50.0), ("yaw_deg", 180.0)):
        if key in m:
            v = as_float(m[key], f"{prefix}{key}", source)
            if abs(v) > lim:
                raise ConfigError(source, f"{prefix}{key}", f"expected a number in [-{lim:g}, {lim:g}], got {m[key]!r}")
            out[key] = v
    return MountPose(out.get("x_m", 0.0), out.get("y_m", 0.0), math.radians(out.get("yaw_deg", 0.0)))


def _parse(cls, keys, data, source, prefix):
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(source, prefix.rstrip("."), f"expected a mapping, got {data!r}")
    reject_unknown(data, set(keys) | {"mount", "enabled"}, source, prefix)
    kw = {}
    for key, spec in keys.items():
        if key in data:
            v = _number(data, key, spec, source, prefix)
            kw[spec[0]] = math.radians(v) if spec[5] else v
    if "mount" in data:
        kw["mount"] = _mount(data["mount"], source, f"{prefix}mount.")
    if "enabled" in data:
        if not isinstance(data["enabled"], bool):
            raise ConfigError(source, f"{prefix}enabled", f"expected true or false, got {data['enabled']!r}")
        kw["enabled"] = data["enabled"]
    cfg = cls(**kw)
    if cfg.min_range_m >= cfg.max_range_m:
        raise ConfigError(source, f"{prefix}min_range_m", f"expected min_range_m below max_range_m = "
                                                          f"{cfg.max_range_m:g}, got {cfg.min_range_m:g}")
    return cfg


def lidar_config(data: Mapping | None, source=None, prefix: str = "sensors.lidar.") -> LidarConfig:
    """A :class:`LidarConfig` from a mapping (keys in the module docstring)."""
    return _parse(LidarConfig, _LIDAR_KEYS, data, source, prefix)


def radar_config(data: Mapping | None, source=None, prefix: str = "sensors.radar.") -> RadarConfig:
    """A :class:`RadarConfig` from a mapping (keys in the module docstring)."""
    cfg = _parse(RadarConfig, _RADAR_KEYS, data, source, prefix)
    if cfg.range_bin_m >= cfg.max_range_m:
        raise ConfigError(source, f"{prefix}range_bin_m", f"expected a range bin shorter than max_range_m = "
                                                          f"{cfg.max_range_m:g}, got {cfg.range_bin_m:g}")
    return cfg


def sensor_suite_config(data: Mapping | None, source=None, prefix: str = "sensors.",
                        extra_keys=()) -> SensorSuiteConfig:
    """The ``lidar`` and ``radar`` entries of a ``sensors`` mapping (both default when the mapping is absent).

    ``extra_keys``: other keys the caller's ``sensors`` mapping may hold (its navigation sensors), passed over.
    A sensor given as ``null`` is absent; one with ``enabled: false`` too.
    """
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(source, prefix.rstrip("."), f"expected a mapping, got {data!r}")
    reject_unknown(data, {"lidar", "radar", *extra_keys}, source, prefix)
    lidar = None if ("lidar" in data and data["lidar"] is None) else lidar_config(data.get("lidar"), source,
                                                                                  f"{prefix}lidar.")
    radar = None if ("radar" in data and data["radar"] is None) else radar_config(data.get("radar"), source,
                                                                                  f"{prefix}radar.")
    return SensorSuiteConfig(lidar=lidar if lidar is not None and lidar.enabled else None,
                             radar=radar if radar is not None and radar.enabled else None)


def config_to_dict(cfg) -> dict:
    """The YAML keys of a LiDAR or radar config (degrees where a key says so), for logs and round trips."""
    keys = _LIDAR_KEYS if isinstance(cfg, LidarConfig) else _RADAR_KEYS
    out = {}
    for key, spec in keys.items():
        v = getattr(cfg, spec[0])
        out[key] = round(math.degrees(v), 9) if spec[5] else v
    out["mount"] = {"x_m": cfg.mount.x_m, "y_m": cfg.mount.y_m, "yaw_deg": round(math.degrees(cfg.mount.yaw), 9)}
    out["enabled"] = cfg.enabled
    return out

