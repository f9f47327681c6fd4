"""The shared-control arbiter: joystick gate + override blend + modes + events.

One pure core that the closed loop calls once per control step, between the
autonomy's wrench and the allocator:

inputs
    ``tau_m`` (3,) autonomy wrench [N, N, N m]; ``sample`` the operator's
    :class:`~hil.hmi.inputs.JoystickSample` or None; ``alert_active`` bool.
    Instead of ``sample``, ``gated`` may carry the result of
    ``self.gate.step(t, sample)`` already taken this step (a loop that needs
    the joystick activity before the autonomy runs).
outputs
    ``tau_d`` (3,) arbitrated wrench; ``tau_h`` (3,) the gated human wrench
    (zero when not active); ``alpha``; ``joystick_active``; ``mode``
    (:class:`~hil.hmi.modes.Mode`); ``phase`` (:class:`BlendPhase`);
    ``gate_status`` (str).

It also records the override episode as events (``override_started``,
``retouch``, ``full_override``, ``released``, ``autonomy_resumed``) and the
mode transitions with their causes. ``released`` is the release that led to
a phase-out (a hands-off longer than T); shorter lifts of the hand inside the
hold are not releases (the schedule holds alpha through them).
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from guidance.motion import Authority
from hil.hmi.blend import BlendConfig, BlendPhase, OverrideBlend
from hil.hmi.inputs import GateStatus, JoystickGate
from hil.hmi.modes import Mode, ModeLog

__all__ = ["Arbiter"]


class Arbiter:
    """Gate, blend and mode logic for one vessel.

    Parameters
    ----------
    config : BlendConfig, optional
    params : VesselParams, optional
        For the default joystick full scale.
    initial_mode : Mode
    """

    def __init__(self, config: BlendConfig | None = None, params=None, initial_mode: Mode = Mode.AUTONOMY):
        self.blend = OverrideBlend(config, params)
        self.gate = JoystickGate(self.blend)
        self.modes = ModeLog(initial_mode)
        self.events: list[dict] = []
        self._episode = False        # an override episode is open
        self._full = False           # full override reached in this episode
        self._released = False       # phase-out started in this episode
        self._prev_active = False
        self._release_t: Optional[float] = None
        self.overridden = False      # the operator has intervened at least once

    @property
    def config(self) -> BlendConfig:
        return self.blend.config

    @property
    def full_scale(self) -> np.ndarray:
        return self.blend.full_scale

    def _event(self, t, name, **extra):
        self.events.append({"t": float(t), "event": name, **extra})

    @property
    def operator_released(self) -> bool:
        """True when no override episode is open (hands off and autonomy fully back)."""
        return not self._episode

    def authority(self, t: float, active: bool):
        """Who commands at ``t`` given the gated joystick activity (a preview: no state changes).

        Returns a :class:`guidance.motion.Authority` for the motion controller,
        which runs before the blend in a control step: ``AUTONOMY`` in the
        blend's AUTONOMY phase, ``HANDBACK`` in its PHASE_OUT, ``OVERRIDDEN``
        otherwise (phase-in, full override, hold after a release).
        """
        phase = self.blend.schedule.phase(t, bool(active))
        if phase is BlendPhase.AUTONOMY:
            return Authority.AUTONOMY
        if phase is BlendPhase.PHASE_OUT:
            return Authority.HANDBACK
        return Authority.OVERRIDDEN

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        gated = inputs.get("gated")
        if gated is None:
            gated = self.gate.step(t, inputs.get("sample"))
        active, tau_h, status = gated
        out = self.blend.step(t, dt, {"tau_m": inputs["tau_m"], "tau_h": tau_h, "joystick_active": active})
        alpha, phase = out["alpha"], out["phase"]
        # --- episode events
        if active and not self._prev_active:
            if self._episode:
                self._event(t, "retouch", alpha=alpha)
                self._released = False
            else:
                self._episode = True
                self._full = self._released = False
                self.overridden = True
                self._event(t, "override_started", alpha=alpha)
        if not active and self._prev_active:
            self._release_t = t
        if self._episode and not self._full and alpha >= 1.0:
            self._full = True
            self._event(t, "full_override")
        if self._episode and phase is BlendPhase.PHASE_OUT and not self._released:
            self._released = True
            why = "hands off" if status == GateStatus.RELEASED else f"joystick {status}"
            self._event(self._release_t if self._release_t is not None else t, "released", cause=why,
                        phase_out_start_s=float(t))
        if self._episode and self._released and alpha <= 0.0 and not active:
            self._episode = False
            self._event(t, "autonomy_resumed")
        self._prev_active = active
        # --- modes
        cause = None
        if not active and status in GateStatus.BAD and self.modes.mode in (Mode.SHARED, Mode.MANUAL):
            cause = f"joystick {status}: counted as hands-off"
        mode = self.modes.update(t, bool(inputs.get("alert_active", False)), alpha, active, cause)
        out["tau_h"] = tau_h
        out["joystick_active"] = active
        out["mode"] = mode
        out["gate_status"] = status
        return out
