"""Override blend and alpha schedule, in wrench space upstream of allocation.

The arbitrated wrench is

    tau_d = (1 - a) tau_m + (0.5 + 0.5 a) tau_h            (1)

with ``tau_m`` the autonomy command, ``tau_h`` the human (joystick) demand and
``a`` (alpha) in [0, 1] the override factor. The schedule of ``a`` is

    da/dt = +1/T   while the joystick is active (|tau_h| > tau_h_min, fresh)
    da/dt =  0     while inactive and t - t_c <  T   (hold after release)
    da/dt = -1/T   while inactive and t - t_c >= T   (phase out)

clamped to [0, 1], where ``t_c`` is the time of the last release (the last
crossing of the threshold from above). When the joystick is *not* active the
human term of (1) is zero: the ``(0.5 + 0.5 a) tau_h`` term is evaluated with
``tau_h = 0``. A stale, silent, NaN or lost input therefore counts as hands-off
and autonomy returns through hold and phase-out, never through a jump of
``a``.

Discretisation: the rate is held constant over a step (zero-order hold). The
outputs of ``step(t, dt, ...)`` use ``a(t)``; the state is then advanced to
``a(t + dt)`` with the rate chosen from the input at ``t``. Hence at the first
active sample ``a`` is still the value it had, the human weight is at least
0.5, ``a`` reaches 1 exactly ``T`` after the first touch, phase-out starts
exactly ``T`` after the release and ``a`` is back at 0 after ``2 T``.

Activity is judged on the stick deflection, i.e. the wrench normalised by a
full-scale wrench ``[X_fs, Y_fs, N_fs]``: ``|tau_h / full_scale|_2 > tau_h_min``.
The default full scale is half of what the thrusters can give in each axis
alone (read from :class:`vessel_model.params.VesselParams`).
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Optional

import numpy as np

from guidance.controllers import wrench_capacity
from vessel_model.config import from_mapping
from vessel_model.limits import TRANSITION_TIME_RANGE_S
from vessel_model.params import VesselParams, milliampere

__all__ = [
    "BlendConfig",
    "BlendPhase",
    "AlphaSchedule",
    "OverrideBlend",
    "blend_wrench",
    "joystick_full_scale",
]

_EPS = 1e-9


@dataclass(frozen=True)
class BlendConfig:
    """Parameters of the override blend.

    Attributes
    ----------
    transition_time_s : float
        T [s]: phase-in time (0 -> 1), hold time after release and phase-out
        time (1 -> 0).
    threshold : float
        tau_h_min as a stick deflection: the joystick is active when the norm
        of ``tau_h / full_scale`` exceeds it [-], in (0, 1).
    joystick_timeout_s : float
        A sample older than this [s] is stale and counts as hands-off.
    full_scale_x_n, full_scale_y_n, full_scale_n_nm : float or None
        Wrench of a full stick deflection [N, N, N m]; None takes
        :func:`joystick_full_scale` of the vessel.
    """

    transition_time_s: float = 3.0
    threshold: float = 0.05
    joystick_timeout_s: float = 0.5
    full_scale_x_n: Optional[float] = None
    full_scale_y_n: Optional[float] = None
    full_scale_n_nm: Optional[float] = None

    def __post_init__(self):
        if not (self.transition_time_s > 0.0 and math.isfinite(self.transition_time_s)):
            raise ValueError(f"transition_time_s: expected a positive number, got {self.transition_time_s!r}")
        lo, hi = TRANSITION_TIME_RANGE_S
        if not lo <= self.transition_time_s <= hi:
            raise ValueError(f"transition_time_s: expected {lo:g}..{hi:g} s, got {self.transition_time_s!r}")
        if not (0.0 < self.threshold < 1.0):
            raise ValueError(f"threshold: expected a stick deflection in (0, 1), got {self.threshold!r}")
        if not (self.joystick_timeout_s > 0.0 and math.isfinite(self.joystick_timeout_s)):
            raise ValueError(f"joystick_timeout_s: expected a positive number, got {self.joystick_timeout_s!r}")
        for name in ("full_scale_x_n", "full_scale_y_n", "full_scale_n_nm"):
            value = getattr(self, name)
            if value is not None and not (value > 0.0 and math.isfinite(value)):
                raise ValueError(f"{name}: expected a positive number or null, got {value!r}")

    @classmethod
    def from_dict(cls, data, source=None, prefix: str = "") -> "BlendConfig":
        """Build from a mapping (unknown keys rejected, errors name ``source``)."""
        return from_mapping(cls, data or {}, source=source, prefix=prefix)

    def full_scale(self, params: VesselParams | None = None) -> np.ndarray:
        """Full-scale joystick wrench, shape (3,) [N, N, N m]."""
        default = joystick_full_scale(params)
        given = (self.full_scale_x_n, self.full_scale_y_n, self.full_scale_n_nm)
        return np.array([d if g is None else g for g, d in zip(given, default)], dtype=float)


def joystick_full_scale(params: VesselParams | None = None) -> np.ndarray:
    """Default wrench of a full joystick deflection, shape (3,) [N, N, N m].

    Half of :func:`guidance.controllers.wrench_capacity` (the largest wrench
    the thrusters give in each axis alone: surge and sway ``n f_max``, yaw
    ``f_max sum_i |r_i|``). Half, so that a full deflection stays inside what
    the allocator can deliver while it also steers.
    """
    return 0.5 * np.asarray(wrench_capacity(params or milliampere()), dtype=float)


class BlendPhase(enum.Enum):
    """Where the alpha schedule is (the phases of the override figure)."""

    AUTONOMY = "autonomy"            # a = 0, hands off
    PHASE_IN = "phase_in"            # active, a < 1
    FULL_OVERRIDE = "full_override"  # active, a = 1
    HOLD = "hold"                    # hands off, t - t_c < T (a held)
    PHASE_OUT = "phase_out"          # hands off, a falling


def blend_wrench(alpha: float, tau_m, tau_h, active: bool) -> np.ndarray:
    """Equation (1): ``tau_d = (1 - a) tau_m + (0.5 + 0.5 a) tau_h``.

    Parameters
    ----------
    alpha : float
        Override factor in [0, 1].
    tau_m, tau_h : array_like, shape (3,)
        Autonomy and human wrench [X, Y, N] in {b} [N, N, N m].
    active : bool
        Whether the joystick is active; when not, ``tau_h`` is taken as zero.

    Returns
    -------
    ndarray, shape (3,)
        Arbitrated wrench [N, N, N m].
    """
    tau_m = np.asarray(tau_m, dtype=float)
    if not active:
        return (1.0 - alpha) * tau_m
    return (1.0 - alpha) * tau_m + (0.5 + 0.5 * alpha) * np.asarray(tau_h, dtype=float)


class AlphaSchedule:
    """The alpha schedule as a pure core (see the module docstring).

    Parameters
    ----------
    transition_time_s : float
        T [s].
    alpha0 : float
        Initial alpha in [0, 1].
    """

    def __init__(self, transition_time_s: float, alpha0: float = 0.0):
        if not (transition_time_s > 0.0 and math.isfinite(transition_time_s)):
            raise ValueError(f"transition_time_s: expected a positive number, got {transition_time_s!r}")
        if not (0.0 <= alpha0 <= 1.0):
            raise ValueError(f"alpha0: expected a number in [0, 1], got {alpha0!r}")
        self.T = float(transition_time_s)
        self.rate = 1.0 / self.T
        self.alpha = float(alpha0)
        self.was_active = False
        self.t_release: Optional[float] = None  # t_c, the last release

    def phase(self, t: float, active: bool) -> BlendPhase:
        """Phase at time ``t`` [s] with the given activity (does not change state)."""
        if active:
            return BlendPhase.FULL_OVERRIDE if self.alpha >= 1.0 else BlendPhase.PHASE_IN
        if self.alpha <= 0.0:
            return BlendPhase.AUTONOMY
        t_c = t if self.was_active else self.t_release
        if t_c is not None and t - t_c < self.T - _EPS * max(1.0, self.T):
            return BlendPhase.HOLD
        return BlendPhase.PHASE_OUT

    def _phase_step(self, t: float, dt: float, active: bool):
        """``(phase(t, active), step(t, dt, active))`` in one call (the blend's per-step path).

        The same decisions as the two methods in that order: the hold test of
        :meth:`phase` (on ``t_c``) and of :meth:`step` (on ``t_release``, which
        :meth:`step` first sets to ``t`` at a falling crossing) are one test.
        """
        alpha_t = self.alpha
        if active:
            phase = _FULL_OVERRIDE if alpha_t >= 1.0 else _PHASE_IN
            rate = self.rate
        else:
            if self.was_active:
                self.t_release = t  # falling crossing: t_c
            t_c = self.t_release
            T = self.T
            held = t_c is not None and t - t_c < T - _EPS * max(1.0, T)
            if alpha_t <= 0.0:
                phase = _AUTONOMY
            else:
                phase = _HOLD if held else _PHASE_OUT
            rate = 0.0 if held else -self.rate
        self.was_active = active
        a = alpha_t + rate * dt
        # snap accumulated rounding so that exactly T/dt steps reach the ends
        if a >= 1.0 - _EPS:
            a = 1.0
        elif a <= _EPS:
            a = 0.0
        self.alpha = a
        return phase, alpha_t

    def step(self, t: float, dt: float, active: bool) -> float:
        """Return alpha(t) and advance the state to t + dt.

        Parameters
        ----------
        t : float
            Time of this sample [s].
        dt : float
            Step length to the next sample [s], > 0.
        active : bool
            Joystick activity at ``t`` (already gated for freshness and NaN).

        Returns
        -------
        float
            alpha(t), the value the blend uses at this sample.
        """
        return self._phase_step(t, dt, active)[1]


_AUTONOMY = BlendPhase.AUTONOMY
_PHASE_IN = BlendPhase.PHASE_IN
_FULL_OVERRIDE = BlendPhase.FULL_OVERRIDE
_HOLD = BlendPhase.HOLD
_PHASE_OUT = BlendPhase.PHASE_OUT
_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)


class OverrideBlend:
    """Blend core: gated joystick + autonomy wrench -> arbitrated wrench.

    ``step(t, dt, inputs) -> outputs`` with

    inputs
        ``tau_m`` (3,) autonomy wrench [N, N, N m]; ``tau_h`` (3,) human wrench
        [N, N, N m] (ignored unless active); ``joystick_active`` bool (already
        gated for freshness, NaN and threshold, see :func:`is_active`).
    outputs
        ``tau_d`` (3,) arbitrated wrench; ``alpha``; ``human_weight``
        (0.5 + 0.5 a when active, else 0); ``autonomy_weight`` (1 - a);
        ``phase`` (:class:`BlendPhase`).

    Parameters
    ----------
    config : BlendConfig
    params : VesselParams, optional
        For the default full-scale wrench.
    """

    def __init__(self, config: BlendConfig | None = None, params: VesselParams | None = None):
        self.config = config or BlendConfig()
        self.full_scale = self.config.full_scale(params)
        self._inv_fs = tuple(1.0 / v for v in self.full_scale)
        self.schedule = AlphaSchedule(self.config.transition_time_s)

    @property
    def alpha(self) -> float:
        """Current alpha (the value the next ``step`` will use)."""
        return self.schedule.alpha

    def deflection(self, tau_h) -> float:
        """Stick deflection ``|tau_h / full_scale|_2`` [-]; NaN if ``tau_h`` is not finite."""
        x, y, n = float(tau_h[0]), float(tau_h[1]), float(tau_h[2])
        s = self._inv_fs
        return math.sqrt((x * s[0]) ** 2 + (y * s[1]) ** 2 + (n * s[2]) ** 2)

    def is_active(self, tau_h) -> bool:
        """True when ``tau_h`` is finite and its deflection exceeds the threshold."""
        d = self.deflection(tau_h)
        return d > self.config.threshold  # NaN compares False: hands-off

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        active = bool(inputs["joystick_active"])
        tm = inputs["tau_m"]
        if type(tm) is _NDARRAY and tm.dtype is _F64:
            tm = tm.tolist()   # Python floats: the same double arithmetic as numpy's float64 scalars, faster
        phase, a = self.schedule._phase_step(t, dt, active)
        wm = 1.0 - a
        if active:
            th = inputs["tau_h"]
            if type(th) is _NDARRAY and th.dtype is _F64:
                th = th.tolist()
            wh = 0.5 + 0.5 * a
            tau_d = np.array((wm * tm[0] + wh * th[0], wm * tm[1] + wh * th[1], wm * tm[2] + wh * th[2]))
        else:
            wh = 0.0
            tau_d = np.array((wm * tm[0], wm * tm[1], wm * tm[2]))
        return {"tau_d": tau_d, "alpha": a, "human_weight": wh, "autonomy_weight": wm, "phase": phase}

