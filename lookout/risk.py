"""Short-horizon standoff geometry for straight fallback maneuvers.

One place for the geometry that both the ``oracle`` selector and the
risk-relief metric of the evaluation use. A maneuver starts at an anchor
``x_0`` (the bow anchor of a candidate), moves in a straight line toward
its endpoint ``p`` at a constant speed ``U`` and stops when it gets there;
station keeping is the maneuver whose endpoint is its anchor. For a
stationary hazard point ``h``::

    x(t)    = x_0 + min(U t, |p - x_0|) (p - x_0) / |p - x_0|
    d(t)    = |x(t) - h|                       (standoff)
    Delta d = |x(t) - h| - |x_0 - h|           (separation change, > 0 is relief)

All functions are plain numpy and broadcast: anchors, endpoints and hazards
carry their coordinate in the last axis (size 2) and any leading batch
shape; horizons are a 1-D array of times that becomes a trailing axis of the
result. Coordinates may be in any planar frame as long as all inputs share it
(the project uses {b} at the alert pose) [m].
"""
from __future__ import annotations

import numpy as np

__all__ = ["anomaly_speed_m_s", "position_along", "standoff", "separation_change",
           "min_standoff"]


def anomaly_speed_m_s() -> float:
    """The anomaly-mode speed of the default vessel (1 kn) [m/s], read from its parameters."""
    from vessel_model.params import milliampere

    return float(milliampere().speeds.anomaly_m_s)


def _points(value, name: str) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0 or arr.shape[-1] != 2:
        raise ValueError(f"{name}: expected points with a last axis of size 2, got shape {arr.shape}")
    return arr


def _times(value, name: str = "t") -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim > 1:
        raise ValueError(f"{name}: expected a scalar or a 1-D array of times [s], got shape {arr.shape}")
    if np.any(arr < 0.0) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: expected finite times >= 0 [s]")
    return arr


def position_along(anchor, endpoint, t, speed_m_s: float | None = None) -> np.ndarray:
    """Position on the straight line from ``anchor`` toward ``endpoint`` after time ``t``.

    Parameters
    ----------
    anchor : array_like, shape (..., 2)
        Start point x_0 [m].
    endpoint : array_like, shape (..., 2)
        End point p [m]; broadcast against ``anchor``. ``endpoint == anchor``
        is station keeping (the position never changes).
    t : float or array_like, shape (T,)
        Times since the start [s], >= 0.
    speed_m_s : float, optional
        Constant speed U [m/s]; default :func:`anomaly_speed_m_s` (1 kn).

    Returns
    -------
    ndarray, shape (..., 2) for a scalar ``t``, else (..., T, 2)
        x(t) = x_0 + min(U t, L) u with L = |p - x_0| and u the unit direction [m].
    """
    x0 = _points(anchor, "anchor")
    p = _points(endpoint, "endpoint")
    tt = _times(t)
    speed = anomaly_speed_m_s() if speed_m_s is None else float(speed_m_s)
    if not np.isfinite(speed) or speed < 0.0:
        raise ValueError(f"speed_m_s: expected a finite speed >= 0 [m/s], got {speed_m_s!r}")
    x0, p = np.broadcast_arrays(x0, p)
    delta = p - x0
    length = np.linalg.norm(delta, axis=-1, keepdims=True)            # (..., 1)
    unit = np.divide(delta, length, out=np.zeros_like(delta), where=length > 0.0)
    if tt.ndim == 0:
        travelled = np.minimum(speed * tt, length)                     # (..., 1)
        return x0 + travelled * unit
    travelled = np.minimum(speed * tt[:, None], length[..., None, :])  # (..., T, 1)
    return x0[..., None, :] + travelled * unit[..., None, :]


def standoff(anchor, endpoint, hazard, horizons, speed_m_s: float | None = None) -> np.ndarray:
    """Distance |x(H) - h| from a hazard after each horizon H.

    Parameters
    ----------
    anchor, endpoint : array_like, shape (..., 2)
        As in :func:`position_along` [m].
    hazard : array_like, shape (..., 2)
        Hazard point h, broadcast against the maneuvers [m].
    horizons : float or array_like, shape (T,)
        Horizons H [s].
    speed_m_s : float, optional
        Speed U [m/s]; default 1 kn.

    Returns
    -------
    ndarray, shape (...) for a scalar horizon, else (..., T)
        Standoff [m].
    """
    h = _points(hazard, "hazard")
    x = position_along(anchor, endpoint, horizons, speed_m_s)
    if np.ndim(horizons) == 0:
        return np.linalg.norm(x - h, axis=-1)
    return np.linalg.norm(x - h[..., None, :], axis=-1)


def separation_change(anchor, endpoint, hazard, horizons, speed_m_s: float | None = None) -> np.ndarray:
    """Risk relief Delta d_H = |x(H) - h| - |x_0 - h| (positive: farther from the hazard) [m].

    Shapes as in :func:`standoff`; station keeping (endpoint = anchor) gives 0.
    """
    x0 = _points(anchor, "anchor")
    h = _points(hazard, "hazard")
    d0 = np.linalg.norm(np.broadcast_to(x0, np.broadcast_shapes(x0.shape, h.shape)) - h, axis=-1)
    d = standoff(anchor, endpoint, hazard, horizons, speed_m_s)
    if np.ndim(horizons) == 0:
        return d - d0
    return d - d0[..., None]


def min_standoff(anchor, endpoints, hazards, horizon: float, speed_m_s: float | None = None) -> np.ndarray:
    """Smallest standoff over several hazards after one horizon, for several maneuvers.

    Parameters
    ----------
    anchor : array_like, shape (2,) or (M, 2)
        Start point(s) [m].
    endpoints : array_like, shape (M, 2)
        Maneuver endpoints [m].
    hazards : array_like, shape (J, 2)
        Hazard points, J >= 1 [m].
    horizon : float
        Horizon H [s].
    speed_m_s : float, optional
        Speed U [m/s]; default 1 kn.

    Returns
    -------
    ndarray, shape (M,)
        min_j |x_m(H) - h_j| [m].
    """
    p = _points(endpoints, "endpoints").reshape(-1, 2)
    hz = _points(hazards, "hazards").reshape(-1, 2)
    if hz.shape[0] == 0:
        raise ValueError("hazards: expected at least one hazard point")
    x0 = np.broadcast_to(_points(anchor, "anchor"), p.shape)
    d = standoff(x0[:, None, :], p[:, None, :], hz[None, :, :], float(horizon), speed_m_s)  # (M, J)
    return d.min(axis=1)
