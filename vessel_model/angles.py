"""Angle helpers. Every angle wrap in the project goes through :func:`wrap_angle`."""
from __future__ import annotations

import math

import casadi as ca
import numpy as np

_PI = math.pi
_TWO_PI = 2.0 * math.pi

__all__ = ["wrap_angle", "wrap_sym", "wrap_upper"]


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
    # (a + pi) mod 2 pi can round up to 2 pi for a just below -pi: fold that onto -pi
    if type(angle) is float:
        # Python's x % 2 pi is x itself for 0 <= x < 2 pi (fmod is exact there, and a zero
        # becomes +0.0 either way), so the modulo runs only outside that range: same bits.
        x = angle + _PI
        out = (x if 0.0 <= x < _TWO_PI else x % _TWO_PI) - _PI
        return out - _TWO_PI if out >= _PI else out
    if isinstance(angle, (float, int)):
        out = (float(angle) + math.pi) % _TWO_PI - math.pi
        return out - _TWO_PI if out >= math.pi else out
    wrapped = np.mod(np.asarray(angle, dtype=float) + np.pi, 2.0 * np.pi) - np.pi
    wrapped = np.where(wrapped >= np.pi, wrapped - 2.0 * np.pi, wrapped)
    if np.ndim(wrapped) == 0:
        return float(wrapped)
    return wrapped


def wrap_sym(x):
    """CasADi twin of :func:`vessel_model.angles.wrap_angle` (same formula, to [-pi, pi)),
    with the rounding at the ends folded back so the result is never +pi or below -pi."""
    w = x - 2.0 * np.pi * ca.floor((x + np.pi) / (2.0 * np.pi))
    w = ca.if_else(w >= np.pi, w - 2.0 * np.pi, w)
    return ca.if_else(w < -np.pi, w + 2.0 * np.pi, w)


def wrap_upper(x, ops=np):
    """Wrap to (-pi, pi], the range of ``atan2(sin x, cos x)``, by the same kind of formula as
    :func:`wrap_angle` (``ops``: ``np`` for floats and arrays, ``casadi`` for symbols).

    The plant's azimuths and heading use this range. It is ``x`` itself, bit for bit, for ``x`` in
    (-math.pi, math.pi] (``atan2(sin x, cos x)`` is within an ulp of it); ``-math.pi`` itself, which lies
    just above the true -pi, maps to ``+math.pi`` (atan2 keeps it), the same angle. It costs no
    transcendental call (code generation has no modulo: ``ceil``)."""
    if ops is np:
        a = np.asarray(x, dtype=float)
        w = a - _TWO_PI * np.ceil((a - _PI) / _TWO_PI)
        w = np.where(w > _PI, w - _TWO_PI, w)
        w = np.where(w <= -_PI, w + _TWO_PI, w)
        return float(w) if np.ndim(w) == 0 else w
    w = x - _TWO_PI * ops.ceil((x - _PI) / _TWO_PI)
    w = ops.if_else(w > _PI, w - _TWO_PI, w)
    return ops.if_else(w <= -_PI, w + _TWO_PI, w)
