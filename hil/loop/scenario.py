"""Closed-loop scenarios: a strict YAML format and its frozen dataclass.

A scenario says how long to simulate, at which steps, from which initial
state, in which current, with which sensors and what the motion controller
is told to do. Example (``scenarios/dp_hold.yaml``)::

    name: dp_hold
    description: free text (optional)
    duration_s: 180.0
    dt_s: 0.05               # control step [s] (20 Hz); > 0
    plant_substeps: 1        # RK4 sub-steps of the plant per control step; >= 1
    vessel: null             # optional vessel parameter file (relative to this file)
    seed: 7                  # seeds the sensor noise
    initial:                 # true initial state
      north_m: 5.0
      east_m: 5.0
      heading_deg: 20.0
      u_m_s: 0.0             # optional, default 0 (also v_m_s, r_deg_s)
      azimuth_deg: [...]     # optional (4 values); default: the transit angles
    current:                 # optional; direction the water comes FROM
      speed_m_s: 0.2
      from_deg: 90.0         # 0 = from north, 90 = from east
    wind:                    # optional; needs the vessel's wind section
      speed_m_s: 8.0         # mean wind speed (the spectrum's 1-hour mean at 10 m)
      from_deg: 45.0         # compass direction the wind comes FROM
      gust:                  # optional; constant wind without it
        spectrum: norsok     # norsok | harris | davenport
        seed: 3
      ramp_s: 0.0            # optional, 0..duration_s: the wind rises linearly from 0 over the first ramp_s seconds
    sensors:                 # optional; noise-free by default
      gnss_rate_hz: 5.0
      gnss_noise_std_m: 0.05
      compass_rate_hz: 10.0
      compass_noise_std_deg: 0.2
    control:
      mode: dp               # dp | path
      setpoint: {north_m: 0.0, east_m: 0.0, heading_deg: 0.0}      # mode dp
      wind_feedforward: false  # optional (both modes): measured wind -> DP wind feed-forward
      # dp_design:           # optional (either mode): DP loop specs over the shipped design
      #   surge: {bandwidth_rad_s: 0.15, damping: 1.0, integral_ratio: 0.1}   # also sway, yaw
      # mode path instead:
      # waypoints: [[0, 0], [60, 0], ...]   # [north, east] in {n} [m]
      # speed_kn: 2.0                       # one number, or one per leg
      # acceptance_radius_m: 7.5            # optional
      # lookahead_m: 10.0                   # optional

Loading is strict: an unknown key, a missing field, a NaN, a non-positive
step, or a waypoint leg not longer than the acceptance radius raises
:class:`~vessel_model.config.ConfigError` naming the file and the key.

Extending the format
--------------------
A tool that adds its own top-level sections (e.g. the human-in-the-loop demo
with ``alert``, ``operator``, ``blend``, ``scene``, ``selector``) loads the
YAML mapping itself, pops its own keys, and passes the rest here::

    data = load_yaml(path)
    mine = {k: data.pop(k) for k in ("alert", "operator") if k in data}
    scenario = Scenario.from_dict(data, source=path)

so every key is still checked by exactly one owner.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum
from pathlib import Path as FilePath

import numpy as np

from guidance.controllers import DPDesign
from guidance.navigation import SensorConfig
from guidance.path import DEFAULT_ACCEPTANCE_RADIUS_M, DEFAULT_LOOKAHEAD_M, Path
from vessel_model import KNOT, VesselParams, load_params, milliampere
from vessel_model.config import (
    ConfigError,
    as_array,
    as_float,
    as_int,
    load_yaml,
    reject_unknown,
    require,
)
from vessel_model.gust import SPECTRA, GustSeries, WindField
from vessel_model.limits import MAX_DT_S, MAX_POSITION_M, check_steps, max_speed_m_s

__all__ = ["Scenario", "ControlMode", "InitialState", "CurrentConfig", "WindConfig", "GustConfig",
           "ControlConfig"]

TOP_KEYS = ("name", "description", "duration_s", "dt_s", "plant_substeps", "vessel", "seed",
            "initial", "current", "wind", "sensors", "control")


class ControlMode(Enum):
    """What the motion controller is told at t = 0."""

    PATH = "path"
    DP = "dp"


@dataclass(frozen=True)
class InitialState:
    """True initial state of the vessel.

    ``north_m``, ``east_m`` [m] in {n}; ``heading_deg`` [deg]; ``u_m_s``,
    ``v_m_s`` [m/s]; ``r_deg_s`` [deg/s]; ``azimuth_deg`` (n,) [deg] or None
    (the transit angles of the vessel parameters).
    """

    north_m: float
    east_m: float
    heading_deg: float
    u_m_s: float = 0.0
    v_m_s: float = 0.0
    r_deg_s: float = 0.0
    azimuth_deg: tuple | None = None

    @property
    def x(self) -> np.ndarray:
        """State [N, E, psi, u, v, r], shape (6,) [m, m, rad, m/s, m/s, rad/s]."""
        return np.array([self.north_m, self.east_m, math.radians(self.heading_deg),
                         self.u_m_s, self.v_m_s, math.radians(self.r_deg_s)])


@dataclass(frozen=True)
class CurrentConfig:
    """Uniform, constant ocean current.

    ``speed_m_s`` [m/s] >= 0; ``from_deg`` [deg]: the compass direction the
    water comes from (90 = from the east, so the water moves west).
    """

    speed_m_s: float = 0.0
    from_deg: float = 0.0

    @property
    def velocity_n(self) -> np.ndarray:
        """Water velocity in {n} [north, east] [m/s], shape (2,)."""
        a = math.radians(self.from_deg)
        return np.array([-self.speed_m_s * math.cos(a), -self.speed_m_s * math.sin(a)])


@dataclass(frozen=True)
class GustConfig:
    """Gusts on the mean wind: ``spectrum`` (``norsok`` | ``harris`` | ``davenport``), ``seed``."""

    spectrum: str = "norsok"
    seed: int = 0


@dataclass(frozen=True)
class WindConfig:
    """Uniform wind.

    ``speed_m_s`` [m/s] >= 0: mean speed; ``from_deg`` [deg]: compass
    direction the wind comes from; ``gust``: optional :class:`GustConfig`;
    ``ramp_s`` [s] in [0, duration_s]: the wind (mean and gust) rises linearly from zero
    over the first ``ramp_s`` seconds (0: from the start). ``from_deg`` (here and in the
    current) is taken in [-360, 360].
    """

    speed_m_s: float = 0.0
    from_deg: float = 0.0
    gust: GustConfig | None = None
    ramp_s: float = 0.0

    def wind_field(self):
        """The :class:`vessel_model.gust.WindField` of this configuration."""
        g = None
        if self.gust is not None:
            g = GustSeries(self.speed_m_s, self.gust.spectrum, self.gust.seed)
        return WindField(self.speed_m_s, math.radians(self.from_deg), g, self.ramp_s)


@dataclass(frozen=True)
class ControlConfig:
    """The order given to the motion controller.

    Mode ``path``: ``waypoints`` (n, 2) [m] in {n}, ``speeds_m_s`` (n-1,) (from
    ``speed_kn`` at the edge), ``acceptance_radius_m``, ``lookahead_m``.
    Mode ``dp``: ``setpoint`` (north [m], east [m], heading [rad]).
    ``wind_feedforward``: the DP controller adds the estimated wind wrench
    from the measured wind (both modes; it acts while station keeping).
    ``dp_design`` (either mode): a :class:`guidance.controllers.DPDesign` for the
    station-keeping loops, or None for the shipped design.
    """

    mode: ControlMode
    path: Path | None = None
    lookahead_m: float = DEFAULT_LOOKAHEAD_M
    setpoint: tuple | None = None
    wind_feedforward: bool = False
    dp_design: object | None = None


def _parse_initial(d, src, n_thr) -> InitialState:
    key = "initial"
    if not isinstance(d, dict):
        raise ConfigError(src, key, f"expected a mapping, got {d!r}")
    reject_unknown(d, InitialState.__dataclass_fields__, src, "initial.")
    kw = {k: as_float(require(d, k, src, "initial."), f"initial.{k}", src)
          for k in ("north_m", "east_m", "heading_deg")}
    for k in ("u_m_s", "v_m_s", "r_deg_s"):
        if k in d:
            kw[k] = as_float(d[k], f"initial.{k}", src)
    if d.get("azimuth_deg") is not None:
        kw["azimuth_deg"] = tuple(as_array(d["azimuth_deg"], "initial.azimuth_deg", (n_thr,), src).tolist())
    return InitialState(**kw)


def _parse_current(d, src) -> CurrentConfig:
    if d is None:
        return CurrentConfig()
    if not isinstance(d, dict):
        raise ConfigError(src, "current", f"expected a mapping, got {d!r}")
    reject_unknown(d, ("speed_m_s", "from_deg"), src, "current.")
    return CurrentConfig(
        speed_m_s=as_float(d.get("speed_m_s", 0.0), "current.speed_m_s", src, min_value=0.0),
        from_deg=as_float(d.get("from_deg", 0.0), "current.from_deg", src, min_value=-DIRECTION_LIMIT_DEG,
                          max_value=DIRECTION_LIMIT_DEG))


#: Compass directions (``from_deg``) are taken in [-360, 360] deg: a wider value is a typing slip, not an angle.
DIRECTION_LIMIT_DEG = 360.0


def _parse_wind(d, src, params, duration_s: float | None = None) -> WindConfig | None:
    if d is None:
        return None
    if not isinstance(d, dict):
        raise ConfigError(src, "wind", f"expected a mapping, got {d!r}")
    reject_unknown(d, ("speed_m_s", "from_deg", "gust", "ramp_s"), src, "wind.")
    ramp = as_float(d.get("ramp_s", 0.0), "wind.ramp_s", src, min_value=0.0)
    if duration_s is not None and ramp > duration_s:
        raise ConfigError(src, "wind.ramp_s", f"expected a ramp no longer than the run (duration_s = {duration_s:g} s), "
                                              f"got {ramp:g} s")
    speed = as_float(require(d, "speed_m_s", src, "wind."), "wind.speed_m_s", src, min_value=0.0,
                     max_value=60.0)
    from_deg = as_float(require(d, "from_deg", src, "wind."), "wind.from_deg", src, min_value=-DIRECTION_LIMIT_DEG,
                        max_value=DIRECTION_LIMIT_DEG)
    gust = None
    g = d.get("gust")
    if g is not None:
        if not isinstance(g, dict):
            raise ConfigError(src, "wind.gust", f"expected a mapping with spectrum and seed, got {g!r}")
        reject_unknown(g, ("spectrum", "seed"), src, "wind.gust.")
        spec = g.get("spectrum", "norsok")
        if spec not in SPECTRA:
            raise ConfigError(src, "wind.gust.spectrum", f"expected one of {sorted(SPECTRA)}, got {spec!r}")
        seed = g.get("seed", 0)
        as_int(seed, "wind.gust.seed", src)
        gust = GustConfig(spectrum=spec, seed=seed)
    if params.wind is None:
        raise ConfigError(src, "wind", f"the vessel parameters ({params.source}) have no 'wind' section "
                                       "(projected areas and coefficients); expected one to simulate wind")
    return WindConfig(speed_m_s=speed, from_deg=from_deg, gust=gust, ramp_s=ramp)


def _parse_sensors(d, src) -> SensorConfig:
    if d is None:
        return SensorConfig()
    if not isinstance(d, dict):
        raise ConfigError(src, "sensors", f"expected a mapping, got {d!r}")
    fields = SensorConfig.__dataclass_fields__
    reject_unknown(d, fields, src, "sensors.")
    kw = {}
    for k, v in d.items():
        if k.endswith("_rate_hz"):
            kw[k] = as_float(v, f"sensors.{k}", src, positive=True)
        else:
            kw[k] = as_float(v, f"sensors.{k}", src, min_value=0.0)
    return SensorConfig(**kw)


_DP_KEYS = ("mode", "setpoint", "wind_feedforward", "dp_design")
_PATH_KEYS = ("mode", "waypoints", "speed_kn", "acceptance_radius_m", "lookahead_m", "wind_feedforward",
              "dp_design")


def _parse_feedforward(d, src) -> bool:
    ff = d.get("wind_feedforward", False)
    if not isinstance(ff, bool):
        raise ConfigError(src, "control.wind_feedforward", f"expected true or false, got {ff!r}")
    return ff


_LOOP_KEYS = ("bandwidth_rad_s", "damping", "integral_ratio")


def _parse_dp_design(d, src):
    """``control.dp_design``: per-axis loop specs ``{surge|sway|yaw: {bandwidth_rad_s, damping, integral_ratio}}``
    over the shipped :class:`guidance.controllers.DPDesign` (keys left out keep its values)."""
    import dataclasses

    if d is None:
        return None
    if not isinstance(d, dict):
        raise ConfigError(src, "control.dp_design", f"expected a mapping of surge/sway/yaw loops, got {d!r}")
    reject_unknown(d, ("surge", "sway", "yaw"), src, "control.dp_design.")
    design = DPDesign()
    for axis, spec in d.items():
        key = f"control.dp_design.{axis}"
        if not isinstance(spec, dict):
            raise ConfigError(src, key, f"expected a mapping with {list(_LOOP_KEYS)}, got {spec!r}")
        reject_unknown(spec, _LOOP_KEYS, src, key + ".")
        kw = {k: as_float(v, f"{key}.{k}", src, **({"min_value": 0.0} if k == "integral_ratio" else
                                                   {"positive": True})) for k, v in spec.items()}
        design = dataclasses.replace(design, **{axis: dataclasses.replace(getattr(design, axis), **kw)})
    return design


def _parse_control(d, src) -> ControlConfig:
    if not isinstance(d, dict):
        raise ConfigError(src, "control", f"expected a mapping, got {d!r}")
    raw = require(d, "mode", src, "control.")
    try:
        mode = ControlMode(raw)
    except ValueError:
        raise ConfigError(src, "control.mode", f"expected one of {[m.value for m in ControlMode]}, got {raw!r}") from None
    if mode is ControlMode.DP:
        reject_unknown(d, _DP_KEYS, src, "control.")
        sp = require(d, "setpoint", src, "control.")
        if not isinstance(sp, dict):
            raise ConfigError(src, "control.setpoint", f"expected a mapping, got {sp!r}")
        reject_unknown(sp, ("north_m", "east_m", "heading_deg"), src, "control.setpoint.")
        vals = [as_float(require(sp, k, src, "control.setpoint."), f"control.setpoint.{k}", src)
                for k in ("north_m", "east_m", "heading_deg")]
        return ControlConfig(mode=mode, setpoint=(vals[0], vals[1], math.radians(vals[2])),
                             wind_feedforward=_parse_feedforward(d, src),
                             dp_design=_parse_dp_design(d.get("dp_design"), src))
    reject_unknown(d, _PATH_KEYS, src, "control.")
    wp = require(d, "waypoints", src, "control.")
    spd = require(d, "speed_kn", src, "control.")
    if isinstance(spd, (list, tuple)):
        speeds = as_array(spd, "control.speed_kn", (None,), src) * KNOT
    else:
        speeds = as_float(spd, "control.speed_kn", src, positive=True) * KNOT
    R = as_float(d.get("acceptance_radius_m", DEFAULT_ACCEPTANCE_RADIUS_M), "control.acceptance_radius_m",
                 src, positive=True)
    L = as_float(d.get("lookahead_m", DEFAULT_LOOKAHEAD_M), "control.lookahead_m", src, positive=True)
    if isinstance(spd, (list, tuple)):
        # Per-leg speeds: check the count here so the error names speed_kn.
        n_wp = len(wp) if isinstance(wp, (list, tuple)) else 0
        if n_wp >= 2 and len(spd) != n_wp - 1:
            raise ConfigError(src, "control.speed_kn",
                              f"expected one speed per leg ({n_wp - 1}), got {len(spd)}")
        for i, s in enumerate(speeds):
            if s <= 0:
                raise ConfigError(src, f"control.speed_kn[{i}]", f"expected a positive speed, got {spd[i]!r}")
    path = Path(wp, speeds, acceptance_radius=R, source=src, key="control.waypoints")
    return ControlConfig(mode=mode, path=path, lookahead_m=L, wind_feedforward=_parse_feedforward(d, src),
                         dp_design=_parse_dp_design(d.get("dp_design"), src))


def _check_step(duration: float, dt: float, n_sub: int, params: VesselParams, src) -> None:
    """The step ranges of :mod:`vessel_model.limits`: dt <= 0.5 s, dividing the duration, RK4 sub-step, step count."""
    if dt > MAX_DT_S:
        raise ConfigError(src, "dt_s", f"expected a control step <= {MAX_DT_S} s (2 Hz; the LOS and DP loops "
                                       f"are designed for 20 Hz), got {dt:g}")
    t_thr = params.thrusters.thrust_time_constant_s
    if dt / n_sub > 2.0 * t_thr:
        need = math.ceil(dt / (2.0 * t_thr))
        raise ConfigError(src, "plant_substeps", f"the plant step dt_s / plant_substeps = {dt / n_sub:g} s is longer "
                                                 f"than twice the thrust time constant ({t_thr:g} s); expected "
                                                 f"plant_substeps >= {need}")
    check_steps(duration, dt, src)


def _check_physical(initial: InitialState, current: CurrentConfig, control: ControlConfig,
                    params: VesselParams, src) -> None:
    """Speeds, current and positions within what the vessel can do (:mod:`vessel_model.limits`)."""
    u_max = max_speed_m_s(params)
    lim = f"{u_max:.2f} m/s ({u_max / KNOT:.1f} kn), the surge speed at which every thruster at its bound " \
          "balances the hull's damping"
    for k in ("u_m_s", "v_m_s"):
        if abs(getattr(initial, k)) > u_max:
            raise ConfigError(src, f"initial.{k}", f"expected |{k}| <= {lim}; got {getattr(initial, k):g}")
    if abs(initial.r_deg_s) > 30.0:
        raise ConfigError(src, "initial.r_deg_s", f"expected |r| <= 30 deg/s, got {initial.r_deg_s:g}")
    if current.speed_m_s > u_max:
        raise ConfigError(src, "current.speed_m_s", f"expected a current <= {lim} (the vessel could not hold "
                                                    f"against it); got {current.speed_m_s:g}")
    points = [("initial", (initial.north_m, initial.east_m))]
    if control.setpoint is not None:
        points.append(("control.setpoint", control.setpoint[:2]))
    if control.path is not None:
        points += [(f"control.waypoints[{i}]", p) for i, p in enumerate(np.asarray(control.path.waypoints))]
        for i, spd in enumerate(np.atleast_1d(control.path.speeds_m_s)):
            if spd > u_max:
                raise ConfigError(src, "control.speed_kn", f"expected a speed <= {lim}; got {spd / KNOT:g} kn")
    for key, (n, e) in points:
        if abs(n) > MAX_POSITION_M or abs(e) > MAX_POSITION_M:
            raise ConfigError(src, key, f"expected |north|, |east| <= {MAX_POSITION_M:g} m (a harbour-scale "
                                        f"world frame), got [{n:g}, {e:g}]")


@dataclass(frozen=True)
class Scenario:
    """A closed-loop scenario (see the module docstring for the YAML format).

    Attributes
    ----------
    name : str
    duration_s : float
        Simulated time [s] > 0.
    dt_s : float
        Control step [s] > 0 (default 0.05 s, 20 Hz).
    plant_substeps : int
        RK4 sub-steps of the plant per control step (>= 1).
    vessel_file : str or None
        Vessel parameter file (resolved path), None for milliAmpere1.
    seed : int
        Seed of every random source of the run.
    initial : InitialState
    current : CurrentConfig
    wind : WindConfig or None
        None: no wind (the plant runs without a wind load).
    sensors : SensorConfig
    control : ControlConfig
    description : str
    source : str
        File the scenario came from.
    """

    name: str
    duration_s: float
    initial: InitialState
    control: ControlConfig
    dt_s: float = 0.05
    plant_substeps: int = 1
    vessel_file: str | None = None
    seed: int = 0
    current: CurrentConfig = field(default_factory=CurrentConfig)
    wind: WindConfig | None = None
    sensors: SensorConfig = field(default_factory=SensorConfig)
    description: str = ""
    source: str = "<memory>"

    # --- loading -----------------------------------------------------------
    @classmethod
    def from_yaml(cls, path) -> "Scenario":
        """Load and check a scenario file (raises ConfigError naming file and key)."""
        return cls.from_dict(load_yaml(path), source=path)

    @classmethod
    def from_dict(cls, data, source=None) -> "Scenario":
        """Build a scenario from a mapping (e.g. what is left after popping extra sections).

        Relative ``vessel`` paths are resolved against the directory of ``source``.
        """
        src = "<input>" if source is None else str(source)
        if not isinstance(data, dict):
            raise ConfigError(src, None, f"expected a mapping at the top level, got {type(data).__name__}")
        reject_unknown(data, TOP_KEYS, src)
        name = require(data, "name", src)
        if not isinstance(name, str) or not name:
            raise ConfigError(src, "name", f"expected a non-empty string, got {name!r}")
        desc = data.get("description", "")
        if not isinstance(desc, str):
            raise ConfigError(src, "description", f"expected a string, got {desc!r}")
        duration = as_float(require(data, "duration_s", src), "duration_s", src, positive=True)
        dt = as_float(data.get("dt_s", 0.05), "dt_s", src, positive=True)
        if dt > duration:
            raise ConfigError(src, "dt_s", f"expected a step no longer than duration_s ({duration}), got {dt}")
        n_sub = data.get("plant_substeps", 1)
        as_int(n_sub, "plant_substeps", src, min_value=1)
        seed = data.get("seed", 0)
        as_int(seed, "seed", src)
        vessel_file = data.get("vessel")
        params = milliampere()
        if vessel_file is not None:
            if not isinstance(vessel_file, str):
                raise ConfigError(src, "vessel", f"expected a file name, got {vessel_file!r}")
            vp = FilePath(vessel_file)
            if not vp.is_absolute() and source is not None:
                vp = FilePath(source).parent / vp
            if not vp.is_file():
                raise ConfigError(src, "vessel", f"vessel parameter file {vp} not found")
            params = load_params(vp)
            vessel_file = str(vp)
        _check_step(duration, dt, n_sub, params, src)
        initial = _parse_initial(require(data, "initial", src), src, params.thrusters.n)
        current = _parse_current(data.get("current"), src)
        wind = _parse_wind(data.get("wind"), src, params, duration)
        sensors = _parse_sensors(data.get("sensors"), src)
        control = _parse_control(require(data, "control", src), src)
        if control.wind_feedforward and params.wind is None:
            raise ConfigError(src, "control.wind_feedforward",
                              f"the vessel parameters ({params.source}) have no 'wind' section; "
                              "expected one for the wind feed-forward")
        _check_physical(initial, current, control, params, src)
        return cls(name=name, description=desc, duration_s=duration, dt_s=dt, plant_substeps=n_sub,
                   vessel_file=vessel_file, seed=seed, initial=initial, current=current, wind=wind,
                   sensors=sensors, control=control, source=src)

    # --- derived ----------------------------------------------------------
    @property
    def n_steps(self) -> int:
        """Number of control steps (rows of the log)."""
        return int(math.floor(self.duration_s / self.dt_s + 1e-9))

    def params(self) -> VesselParams:
        """The vessel parameters of this scenario (milliAmpere1 unless ``vessel`` is set)."""
        return milliampere() if self.vessel_file is None else load_params(self.vessel_file)

    @property
    def path(self) -> Path | None:
        """The voyage plan (mode path) or None."""
        return self.control.path

    @property
    def is_dp(self) -> bool:
        return self.control.mode is ControlMode.DP
