"""Operating modes of the human-in-the-loop block and their transition log.

=========  ==================================================================
AUTONOMY   no alert; autonomy follows the voyage plan; alpha = 0, hands off
FALLBACK   alert active; autonomy holds station or follows the one frozen
           fallback path; alpha = 0, hands off
SHARED     authority shared: the joystick is active with alpha < 1, or the
           schedule is ramping (0 < alpha < 1)
MANUAL     alpha = 1: the operator has full authority (also while the
           schedule holds after a release)
=========  ==================================================================

The mode follows from three signals (:func:`classify`); every change is kept
with its time and cause in a :class:`ModeLog`.
"""
from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Optional

__all__ = ["Mode", "ModeTransition", "ModeLog", "classify"]


class Mode(enum.Enum):
    """Who commands the vessel."""

    AUTONOMY = "AUTONOMY"
    FALLBACK = "FALLBACK"
    SHARED = "SHARED"
    MANUAL = "MANUAL"


def classify(alert_active: bool, alpha: float, joystick_active: bool) -> Mode:
    """Mode from the alert flag, the override factor and the joystick activity."""
    if alpha >= 1.0:
        return Mode.MANUAL
    if alpha > 0.0 or joystick_active:
        return Mode.SHARED
    return Mode.FALLBACK if alert_active else Mode.AUTONOMY


@dataclass(frozen=True)
class ModeTransition:
    """One mode change: time [s], previous and new mode, and why."""

    t: float
    previous: Mode
    mode: Mode
    cause: str

    def to_dict(self) -> dict:
        return {"t": self.t, "from": self.previous.value, "to": self.mode.value, "cause": self.cause}


_DEFAULT_CAUSES = {
    (Mode.AUTONOMY, Mode.FALLBACK): "anomaly alert raised",
    (Mode.FALLBACK, Mode.AUTONOMY): "alert cleared",
    (Mode.AUTONOMY, Mode.SHARED): "joystick active: operator intervenes",
    (Mode.FALLBACK, Mode.SHARED): "joystick active: operator intervenes",
    (Mode.SHARED, Mode.MANUAL): "alpha reached 1: full override",
    (Mode.MANUAL, Mode.SHARED): "phase-out after release",
    (Mode.SHARED, Mode.AUTONOMY): "autonomy phased back in (alert clear)",
    (Mode.SHARED, Mode.FALLBACK): "autonomy phased back in (alert still active)",
}


class ModeLog:
    """Tracks the mode and records every transition with its cause.

    Parameters
    ----------
    initial : Mode
        Mode at the start.
    """

    def __init__(self, initial: Mode = Mode.AUTONOMY):
        self.mode = initial
        self.transitions: list[ModeTransition] = []

    def update(self, t: float, alert_active: bool, alpha: float, joystick_active: bool,
               cause: Optional[str] = None) -> Mode:
        """Classify the signals at time ``t`` [s]; log a transition if the mode changed.

        ``cause`` overrides the default cause text (e.g. "joystick signal lost").
        """
        mode = classify(alert_active, alpha, joystick_active)
        if mode is not self.mode:
            why = cause or _DEFAULT_CAUSES.get((self.mode, mode), f"{self.mode.value} -> {mode.value}")
            self.transitions.append(ModeTransition(float(t), self.mode, mode, why))
            self.mode = mode
        return mode

    def to_list(self) -> list[dict]:
        return [tr.to_dict() for tr in self.transitions]
