"""A real joystick through pygame (optional extra: ``pip install -e '.[joystick]'``).

Axes are read as deflections in [-1, 1] and scaled by the blend's full-scale
wrench: by default axis 1 (stick forward is negative in SDL) -> surge,
axis 0 -> sway, axis 3 (or 2) -> yaw. The SDL device is picked with the usual
SDL environment (``SDL_JOYSTICK_DEVICE`` etc.); headless machines and tests
use ``SDL_VIDEODRIVER=dummy``.

A missing device, a device that disappears (unplugged), or NaN axes give no
sample (``None``) and a logged warning: the gate counts that as hands-off.
"""
from __future__ import annotations

import logging
import math
import os
from typing import Optional

import numpy as np

from hil.hmi.inputs import JoystickSample

__all__ = ["PygameJoystick", "JoystickUnavailable"]

log = logging.getLogger("hil.hmi")


class JoystickUnavailable(RuntimeError):
    """pygame is not installed."""


class PygameJoystick:
    """Joystick source over pygame.

    Parameters
    ----------
    full_scale : array_like, shape (3,)
        Wrench of a full deflection [N, N, N m].
    device_index : int
        SDL joystick index.
    axes : tuple of 3 ints
        Axis numbers for surge, sway and yaw.
    signs : tuple of 3 floats
        Sign per axis (SDL reports stick-forward as negative).
    """

    def __init__(self, full_scale, device_index: int = 0, axes=(1, 0, 3), signs=(-1.0, 1.0, 1.0)):
        os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
        try:
            import pygame
        except ImportError:
            raise JoystickUnavailable(
                "pygame is not installed; install the optional extra: pip install -e '.[joystick]'") from None
        self._pg = pygame
        self.full_scale = np.asarray(full_scale, dtype=float)
        self.device_index = int(device_index)
        self.axes = tuple(int(a) for a in axes)
        self.signs = tuple(float(s) for s in signs)
        pygame.display.init()  # the event queue needs the video subsystem (dummy driver is fine)
        pygame.joystick.init()
        self._stick = None
        self.warnings = 0
        self._warned = False
        self._connect()

    @property
    def connected(self) -> bool:
        return self._stick is not None

    def _connect(self):
        pg = self._pg
        if pg.joystick.get_count() > self.device_index:
            self._stick = pg.joystick.Joystick(self.device_index)
            self._stick.init()
            self._warned = False
            log.info("joystick %d connected: %s", self.device_index, self._stick.get_name())
        else:
            self._stick = None

    def _warn(self, t, what):
        if not self._warned:
            self.warnings += 1
            log.warning("t=%.2f s: joystick %s: counted as hands-off", t, what)
            self._warned = True

    def read(self, t: float, x=None) -> Optional[JoystickSample]:
        pg = self._pg
        try:
            for ev in pg.event.get((pg.JOYDEVICEADDED, pg.JOYDEVICEREMOVED)):
                if ev.type == pg.JOYDEVICEREMOVED:
                    self._stick = None
                elif ev.type == pg.JOYDEVICEADDED and self._stick is None:
                    self._connect()
            pg.event.pump()
        except pg.error as exc:
            self._warn(t, f"event error {exc}")
            return None
        if self._stick is None:
            self._warn(t, f"device {self.device_index} not present")
            return None
        try:
            n = self._stick.get_numaxes()
            raw = [self._stick.get_axis(a) if a < n else math.nan for a in self.axes]
        except pg.error as exc:
            self._stick = None
            self._warn(t, f"lost ({exc})")
            return None
        vals = [s * v for s, v in zip(self.signs, raw)]
        if not all(math.isfinite(v) for v in vals):
            self._warn(t, "reports invalid axes")
            return None
        self._warned = False
        tau = tuple(v * float(f) for v, f in zip(vals, self.full_scale))
        return JoystickSample(float(t), tau, f"pygame:{self.device_index}")

    def close(self) -> None:
        self._pg.joystick.quit()
