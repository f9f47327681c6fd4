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

Dynamics-aware candidates (:mod:`lookout.candidates`, model ``dynamics``)
carry their predicted track instead: positions ``x(t_k)`` at times ``t_k``
from the frame, braking and turn-in included, and the set carries the
predicted track of station keeping. For them :func:`maneuver_positions`
interpolates the track (holding its last point), and the relief is
``|x(H) - h| - |x(0) - h|`` with x(0) the vessel's position at the frame:
the quantity the closed loop measures. :func:`maneuver_positions`,
:func:`maneuver_relief` and :func:`candidate_standoffs` take a candidate set
and serve both models (the oracle and the risk-relief metric use them).
"""
from __future__ import annotations

import numpy as np

__all__ = ["anomaly_speed_m_s", "position_along", "standoff", "separation_change",
           "min_standoff", "track_position", "maneuver_positions", "maneuver_relief", "candidate_standoffs",
           "maneuver_start_s"]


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


def track_position(track_t_s, track_xy, t) -> np.ndarray:
    """Position on a timed track at times ``t`` (linear between samples, the last point after the end).

    Parameters
    ----------
    track_t_s : array_like, shape (N,)
        Increasing sample times [s].
    track_xy : array_like, shape (N, 2)
        Positions [m].
    t : float or array_like, shape (T,)
        Times [s].

    Returns
    -------
    ndarray, shape (2,) or (T, 2)
    """
    tt = np.asarray(track_t_s, dtype=float)
    xy = _points(track_xy, "track_xy").reshape(-1, 2)
    if tt.ndim != 1 or tt.size != len(xy) or tt.size == 0:
        raise ValueError(f"track_t_s: expected one time per track point ({len(xy)}), got shape {tt.shape}")
    q = _times(t)
    out = np.stack([np.interp(q, tt, xy[:, 0]), np.interp(q, tt, xy[:, 1])], axis=-1)
    return out


def maneuver_positions(candidates, choice_id: int, t, speed_m_s: float | None = None) -> np.ndarray:
    """Where maneuver ``choice_id`` of a candidate set puts the vessel at times ``t`` [m], shape (T, 2).

    Straight candidates (the paper): from the anchor at t = 0 toward the
    endpoint at ``speed_m_s``, stop there; id 0 stays at the anchor.
    Dynamics-aware candidates and primitives: their predicted track; id 0 the
    set's ``station_track_body_m`` (the anchor if the set has none).
    """
    from .candidate_set import STATION_KEEPING_ID

    tt = np.atleast_1d(_times(t))
    cid = int(choice_id)
    if cid == STATION_KEEPING_ID:
        if candidates.station_track_body_m is not None:
            return track_position(candidates.station_track_t_s, candidates.station_track_body_m, tt)
        if candidates.K:
            a = candidates.candidates[0].anchor
        else:
            a = np.asarray(candidates.params.get("anchor_body_m", (4.0, 0.0)), dtype=float).reshape(2)
        return np.broadcast_to(a, (tt.size, 2)).copy()
    c = candidates.get(cid)
    if c.track_t_s is not None:
        return track_position(c.track_t_s, c.polyline_body_m, tt)
    return position_along(c.anchor, c.endpoint_body_m, tt, speed_m_s)


def maneuver_relief(candidates, choice_id: int, hazard, t, speed_m_s: float | None = None) -> np.ndarray:
    """Delta d(t) = |x(t) - h| - |x(0) - h| of one maneuver [m], shape (T,) (:func:`maneuver_positions`)."""
    h = _points(hazard, "hazard").reshape(2)
    tt = np.atleast_1d(_times(t))
    x = maneuver_positions(candidates, choice_id, np.concatenate([[0.0], tt]), speed_m_s)
    d = np.hypot(x[:, 0] - h[0], x[:, 1] - h[1])
    return d[1:] - d[0]


def maneuver_start_s(candidates) -> float:
    """When a set's maneuvers start, from its frame [s]: the decision's arrival.

    The paper's straight set starts every maneuver at the frame (0: the
    kinematic model has no decision latency); a dynamics-aware set at its
    predicted turn-in time ``params["t_anchor_s"]`` (the decision latency:
    until then every choice, station keeping included, follows the same
    track). A horizon "H seconds of maneuver" is ``maneuver_start_s + H``
    seconds after the frame for both models.
    """
    t = (candidates.params or {}).get("t_anchor_s")
    return 0.0 if t is None else max(0.0, float(t))


def candidate_standoffs(candidates, hazards, horizon: float, speed_m_s: float | None = None) -> dict:
    """``{id: min_j |x_id(H) - h_j|}`` for 0 and every candidate of the set [m].

    The straight set goes through :func:`min_standoff` (one broadcast call);
    a dynamics-aware set through the predicted tracks.
    """
    hz = _points(hazards, "hazards").reshape(-1, 2)
    if hz.shape[0] == 0:
        raise ValueError("hazards: expected at least one hazard point")
    ids = [0] + list(candidates.ids)
    tracked = candidates.station_track_body_m is not None or any(c.track_t_s is not None for c in candidates)
    if not tracked:
        anchors = [c.anchor for c in candidates]
        anchor0 = anchors[0] if anchors else np.zeros(2)
        starts = np.array([anchor0] + anchors)
        ends = np.array([anchor0] + [c.endpoint_body_m for c in candidates])
        return dict(zip(ids, min_standoff(starts, ends, hz, horizon, speed_m_s).tolist()))
    out = {}
    for cid in ids:
        x = maneuver_positions(candidates, cid, float(horizon), speed_m_s)[0]
        out[cid] = float(np.min(np.hypot(hz[:, 0] - x[0], hz[:, 1] - x[1])))
    return out
