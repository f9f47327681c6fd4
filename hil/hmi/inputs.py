"""Operator inputs behind one interface, and the gate that judges them.

Every source implements ``read(t, x) -> JoystickSample | None``: the latest
human wrench demand it has at loop time ``t`` [s] with the vessel state ``x``
(6,) (only the operator model looks at ``x``). ``None`` means the source has
nothing (silent). Sources:

- :class:`ScriptedProfile`: segments of constant (optionally ramped) wrench,
  plus ``lost`` and ``nan`` segments for testing the bad-input rules.
- :class:`DockingOperator`: a simple human model that, from a scripted time,
  steers the vessel toward a dock point and lets go when it is there.
- :class:`hil.hmi.udp.UdpJoystick` and :class:`hil.hmi.joystick.PygameJoystick`:
  real inputs.

:class:`JoystickGate` turns a sample into ``(active, tau_h)``: a missing,
stale (older than the timeout), non-finite or sub-threshold sample is
hands-off, with ``tau_h`` zero; each change of the reason is logged once as a
warning (bad input) or info (release), never raised.
"""
from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from typing import Optional, Protocol

import numpy as np

from vessel_model.angles import wrap_angle
from vessel_model.config import ConfigError, as_array, as_float, reject_unknown, require

__all__ = [
    "JoystickSample",
    "OperatorInput",
    "JoystickGate",
    "GateStatus",
    "ProfileSegment",
    "ScriptedProfile",
    "DockingOperator",
    "NullInput",
]

log = logging.getLogger("hil.hmi")

_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)


@dataclass(frozen=True)
class JoystickSample:
    """One human demand.

    Attributes
    ----------
    t_stamp : float
        Loop time at which the sample was taken or received [s].
    tau_h : tuple of 3 floats
        Wrench demand [X, Y, N] in {b} [N, N, N m] (may hold NaN from a bad source).
    source : str
        Name of the input that produced it.
    """

    t_stamp: float
    tau_h: tuple
    source: str = "operator"


class OperatorInput(Protocol):
    """A source of human demands."""

    def read(self, t: float, x) -> Optional[JoystickSample]:
        ...


class NullInput:
    """No operator (never any demand)."""

    def read(self, t, x):
        return None


class GateStatus:
    """Reasons for the gate's verdict (strings, as logged)."""

    ACTIVE = "active"
    RELEASED = "released"   # finite, fresh, below threshold
    SILENT = "silent"       # no sample at all
    STALE = "stale"         # last sample older than the timeout
    INVALID = "invalid"     # NaN or inf in the sample

    BAD = (SILENT, STALE, INVALID)


class JoystickGate:
    """Judge each sample: fresh, finite and above threshold -> active.

    Parameters
    ----------
    blend : OverrideBlend
        Provides the threshold test (``is_active``) and the timeout.
    """

    def __init__(self, blend):
        self._blend = blend
        self.timeout = float(blend.config.joystick_timeout_s)
        self.status = GateStatus.SILENT
        self.warnings = 0
        self._ever = False

    def step(self, t: float, sample: Optional[JoystickSample]) -> tuple[bool, np.ndarray, str]:
        """Return ``(active, tau_h, status)`` at loop time ``t`` [s].

        ``tau_h`` is the sample's wrench (3,) when active and zeros otherwise.
        """
        if sample is None:
            status = GateStatus.STALE if self._ever else GateStatus.SILENT
            tau = None
        else:
            tau = sample.tau_h
            finite = len(tau) == 3 and math.isfinite(float(tau[0])) and math.isfinite(float(tau[1])) \
                and math.isfinite(float(tau[2]))
            if not finite:
                status = GateStatus.INVALID
            elif t - sample.t_stamp > self.timeout + 1e-9:
                status = GateStatus.STALE
            elif self._blend.is_active(tau):
                status = GateStatus.ACTIVE
            else:
                status = GateStatus.RELEASED
        if status != self.status:
            self._report(t, status, sample)
            self.status = status
        if status == GateStatus.ACTIVE:
            self._ever = True
            return True, np.array(tau, dtype=float), status
        return False, np.zeros(3), status

    def _report(self, t, status, sample):
        if status in (GateStatus.STALE, GateStatus.INVALID) or (
                status == GateStatus.SILENT and self.status == GateStatus.ACTIVE):
            self.warnings += 1
            src = sample.source if sample is not None else "joystick"
            log.warning("t=%.2f s: %s input %s: counted as hands-off", t, src, status)
        else:
            log.info("t=%.2f s: joystick %s", t, status)


@dataclass(frozen=True)
class ProfileSegment:
    """One scripted segment: from ``start_s`` to ``end_s`` [s].

    ``signal`` is ``"wrench"`` (demand ``tau_h`` [N, N, N m], ramped linearly
    over ``ramp_s`` at both ends), ``"lost"`` (no sample: the link is down) or
    ``"nan"`` (the source delivers NaN).
    """

    start_s: float
    end_s: float
    tau_h: tuple = (0.0, 0.0, 0.0)
    ramp_s: float = 0.0
    signal: str = "wrench"


class ScriptedProfile:
    """Piecewise human demand from the scenario.

    Outside every segment the stick is centred (a zero wrench, fresh: the
    operator's hands are off but the link is up). Segments must not overlap.

    Parameters
    ----------
    segments : sequence of ProfileSegment
    name : str
    """

    def __init__(self, segments, name: str = "scripted"):
        self.segments = tuple(sorted(segments, key=lambda s: s.start_s))
        for a, b in zip(self.segments, self.segments[1:]):
            if b.start_s < a.end_s:
                raise ValueError(f"profile segments overlap at t = {b.start_s} s")
        self.name = name

    @classmethod
    def from_list(cls, items, source=None, prefix: str = "operator.segments") -> "ScriptedProfile":
        """Build from YAML items ``{start_s, end_s, tau_h: [X, Y, N], ramp_s?, signal?}``."""
        if not isinstance(items, (list, tuple)):
            raise ConfigError(source, prefix, f"expected a list of segments, got {items!r}")
        segs = []
        for i, item in enumerate(items):
            key = f"{prefix}[{i}]"
            if not isinstance(item, dict):
                raise ConfigError(source, key, f"expected a mapping, got {item!r}")
            reject_unknown(item, ("start_s", "end_s", "tau_h", "ramp_s", "signal"), source, key + ".")
            start = as_float(require(item, "start_s", source, key + "."), key + ".start_s", source, min_value=0.0)
            end = as_float(require(item, "end_s", source, key + "."), key + ".end_s", source)
            if end <= start:
                raise ConfigError(source, key + ".end_s", f"expected a time after start_s = {start}, got {end}")
            signal = item.get("signal", "wrench")
            if signal not in ("wrench", "lost", "nan"):
                raise ConfigError(source, key + ".signal", f"expected one of wrench, lost, nan; got {signal!r}")
            tau = tuple(as_array(item.get("tau_h", [0, 0, 0]), key + ".tau_h", (3,), source))
            ramp = as_float(item.get("ramp_s", 0.0), key + ".ramp_s", source, min_value=0.0)
            segs.append(ProfileSegment(start, end, tau, ramp, signal))
        try:
            return cls(segs)
        except ValueError as exc:
            raise ConfigError(source, prefix, str(exc)) from None

    def demand(self, t: float):
        """Wrench (3,) at ``t`` [s], ``None`` if the link is lost, NaNs if it delivers NaN."""
        for s in self.segments:
            if s.start_s <= t < s.end_s:
                if s.signal == "lost":
                    return None
                if s.signal == "nan":
                    return (math.nan, math.nan, math.nan)
                w = 1.0
                if s.ramp_s > 0.0:
                    w = min(1.0, (t - s.start_s) / s.ramp_s, (s.end_s - t) / s.ramp_s)
                return tuple(w * v for v in s.tau_h)
        return (0.0, 0.0, 0.0)

    def read(self, t, x=None):
        tau = self.demand(t)
        return None if tau is None else JoystickSample(float(t), tau, self.name)


@dataclass
class DockingOperator:
    """A simple operator who takes over and steers toward a dock point.

    From ``start_s`` the operator deflects the stick: surge/sway demand is a
    proportional law on the body-frame velocity error toward a desired
    approach velocity (``approach_speed_m_s`` far out, slowing linearly inside
    ``slow_radius_m``) plus a learned cruise deflection
    (``cruise_deflection`` at the approach speed, proportional to the desired
    surge speed: what a person holds to keep way on), yaw demand points the
    bow at the dock while farther than ``slow_radius_m`` with yaw-rate
    damping. The stick is saturated at ``max_deflection``. The operator lets
    go (centred stick) for good once within ``release_radius_m``, or once
    inside ``slow_radius_m`` and slower than ``release_speed_m_s``, or at
    ``release_s`` at the latest.

    Attributes
    ----------
    dock : ndarray, shape (2,)
        Target point [N, E] in {n} [m].
    full_scale : ndarray, shape (3,)
        Full-deflection wrench [N, N, N m] (from the blend).
    """

    dock: np.ndarray
    full_scale: np.ndarray
    start_s: float
    release_s: float = math.inf
    approach_speed_m_s: float = 0.6
    slow_radius_m: float = 10.0
    release_radius_m: float = 4.0
    release_speed_m_s: float = 0.25
    velocity_gain: float = 1.5      # stick per (m/s) of velocity error
    heading_gain: float = 0.8       # stick per rad of heading error
    yaw_rate_gain: float = 4.0      # stick per (rad/s)
    cruise_deflection: float = 0.15  # surge stick held at the approach speed
    max_deflection: float = 0.6
    name: str = "operator-model"
    released_at: Optional[float] = field(default=None, init=False)

    def demand(self, t: float, x) -> tuple:
        """Wrench demand (3,) [N, N, N m] at ``t`` [s] for the state ``x`` (6,)."""
        if t < self.start_s or self.released_at is not None:
            return (0.0, 0.0, 0.0)
        if type(x) is _NDARRAY and x.dtype is _F64 and x.ndim == 1:
            N, E, psi, u, v, r = x.tolist()    # the same floats as float(c) for each c
        else:
            N, E, psi, u, v, r = (float(c) for c in x)
        d_n = float(self.dock[0]) - N
        d_e = float(self.dock[1]) - E
        dist = math.hypot(d_n, d_e)
        speed = math.hypot(u, v)
        if t >= self.release_s or dist < self.release_radius_m or (
                dist < self.slow_radius_m and speed < self.release_speed_m_s):
            self.released_at = float(t)
            return (0.0, 0.0, 0.0)
        c, s = math.cos(psi), math.sin(psi)
        # direction to the dock in {b}
        ex, ey = (c * d_n + s * d_e), (-s * d_n + c * d_e)
        u_ref = self.approach_speed_m_s * min(1.0, dist / self.slow_radius_m)
        if dist > 1e-6:
            vx_ref, vy_ref = u_ref * ex / dist, u_ref * ey / dist
        else:
            vx_ref = vy_ref = 0.0
        ff = self.cruise_deflection * u_ref / max(self.approach_speed_m_s, 1e-6)
        sx = ff * (ex / dist if dist > 1e-6 else 0.0) + self.velocity_gain * (vx_ref - u)
        sy = self.velocity_gain * (vy_ref - v)
        if dist > self.slow_radius_m:
            e_psi = wrap_angle(math.atan2(d_e, d_n) - psi)
        else:
            e_psi = 0.0
        sn = self.heading_gain * e_psi - self.yaw_rate_gain * r
        m = self.max_deflection
        stick = [max(-m, min(m, sx)), max(-m, min(m, sy)), max(-m, min(m, sn))]
        fs = self.full_scale
        return (stick[0] * float(fs[0]), stick[1] * float(fs[1]), stick[2] * float(fs[2]))

    def read(self, t, x):
        return JoystickSample(float(t), self.demand(t, x), self.name)
