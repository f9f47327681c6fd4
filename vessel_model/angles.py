"""Angle helpers. Every angle wrap in the project goes through :func:`wrap_angle`."""
from __future__ import annotations

import math

import numpy as np

_TWO_PI = 2.0 * math.pi

__all__ = ["wrap_angle"]


def wrap_angle(angle):
    """Wrap an angle (or array of angles) to [-pi, pi).

    Parameters
    ----------
    angle : float or ndarray
        Angle(s) [rad].

    Returns
    -------
    float or ndarray
        Wrapped angle(s) [rad], same shape as the input.
    """
    if isinstance(angle, (float, int)):
        return (float(angle) + math.pi) % _TWO_PI - math.pi
    wrapped = np.mod(np.asarray(angle, dtype=float) + np.pi, 2.0 * np.pi) - np.pi
    if np.ndim(wrapped) == 0:
        return float(wrapped)
    return wrapped
