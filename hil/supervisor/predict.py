"""Predicted tracks for dynamics-aware candidates: a reduced model fitted to the closed loop.

What the vessel does after a frame (the supervisor's orders, :mod:`hil.supervisor`):

phase A, 0 <= t < t_d (the decision in flight, t_d = the decision latency)
    the current order: station keeping at the alert pose (first decision:
    the DP reference starts from the motion, so the vessel brakes, overshoots
    and is pulled back), or the current fallback path (a re-decision);
phase B, t >= t_d
    the new choice: LOS on the leg anchor -> endpoint at the fallback speed,
    then station keeping at the endpoint (the motion controller switches by
    itself when the leg is finished); or station keeping at the anchor with a
    new heading (id 0, turn-to-look primitives).

The reduced model is a planar point mass with a first-order,
acceleration-limited velocity response to a desired velocity from the same
guidance laws (shape (n, 2) arrays, vectorised over candidates)::

    hold at s:      v_d = sat(k_hold (s - p), U_hold)
    path wa -> wb:  v_d = U unit(wa + (s_along + Delta) u - p)      (LOS lookahead Delta)
    after the leg:  v_d = sat(k_end (wb - p), U)                    (glide onto the endpoint)
    v' = sat((v_d - v) / T, a_max)       (T, a_max per mode: hold, path)
    psi' = sat(k_psi wrap(psi_d - psi), r_max)   psi_d = course of v_d on a path, the station heading in a hold

with the anchor of phase B = p(t_d) (the predicted turn-in point). The
parameters (:data:`FITTED`) were fitted by least squares to closed-loop runs
of :func:`hil.fallback.execute.run_fallback` (speeds 1-2 kn, latencies
2-30 s, legs -35..35 deg, 12-30 m), see ``benchmarks/bench_fallback_prediction.py``,
which also measures the prediction error of the executed choice against the
closed loop (target: <= 1.0 m RMS).

:class:`TrackPredictor` is what :func:`lookout.candidates.generate_candidates`
takes (``lookout`` never imports ``hil``): ``anchor_body_m`` and
``predict(endpoints_body_m) -> lookout.candidates.PredictedTracks``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from lookout.candidates import PredictedTracks

__all__ = ["ReducedModel", "FITTED", "TrackPredictor", "simulate_phase", "HOLD", "PATH"]

HOLD = "hold"
PATH = "path"


@dataclass(frozen=True)
class ReducedModel:
    """Parameters of the reduced track model (module docstring), SI units.

    Attributes
    ----------
    t_hold_s, a_hold_m_s2, k_hold_per_s, u_hold_m_s : float
        Velocity time constant, acceleration limit, position gain and speed limit in station keeping.
    t_path_s, a_path_m_s2 : float
        Velocity time constant and acceleration limit on a path.
    k_end_per_s : float
        Gain of the glide onto the endpoint after the leg.
    lookahead_m : float
        LOS lookahead Delta (the motion controller's design value).
    acceptance_radius_m : float
        Acceptance radius of a fallback leg (halved on legs shorter than twice it).
    k_psi_per_s, r_max_rad_s : float
        Heading gain and turn-rate limit.
    dt_s : float
        Integration step of the prediction [s] (1 s: the fitted RMS is the same as with 0.5 s).
    dt_leg_s : float
        Integration step (and sample spacing) of the candidates' legs [s]
        (2 s: RMS 0.48 m mean, 0.87 m worst over the fit set, against 0.45 / 0.87 at 1 s).
    """

    t_hold_s: float = 3.417
    a_hold_m_s2: float = 0.457
    k_hold_per_s: float = 0.0665
    u_hold_m_s: float = 0.5
    t_path_s: float = 2.755
    a_path_m_s2: float = 0.054
    k_end_per_s: float = 0.0791
    lookahead_m: float = 10.0
    acceptance_radius_m: float = 7.5
    k_psi_per_s: float = 3.0
    r_max_rad_s: float = math.radians(2.98)
    dt_s: float = 1.0
    dt_leg_s: float = 2.0

    def replace(self, **kw) -> "ReducedModel":
        import dataclasses
        return dataclasses.replace(self, **kw)


#: The parameters fitted to the closed loop (benchmarks/bench_fallback_prediction.py --fit).
FITTED = ReducedModel()


def _sat(vec, limit):
    """Scale rows of ``vec`` (n, 2) to norm <= ``limit`` (scalar or (n,))."""
    n = np.hypot(vec[:, 0], vec[:, 1])
    s = np.minimum(1.0, np.asarray(limit) / np.maximum(n, 1e-12))
    return vec * s[:, None]


def _step_constants(model, mode, dt, steps, record_every):
    """The reduced model's velocity-lag gain and acceleration step for ``mode``, and the recorded times."""
    gain = 1.0 - math.exp(-dt / (model.t_hold_s if mode == HOLD else model.t_path_s))
    a_max = (model.a_hold_m_s2 if mode == HOLD else model.a_path_m_s2) * dt
    m = steps // record_every + 1
    return gain, a_max, m, np.arange(m) * dt * record_every


def simulate_phase(model: ReducedModel, p, v, psi, mode: str, duration_s: float, *, station=None, heading=None,
                   wa=None, wb=None, speed_m_s: float = 0.5144, finished=None, record_every: int = 1,
                   with_heading: bool = True, dt_s: float | None = None, velocities: bool = False):
    """Integrate the reduced model for ``duration_s`` on one order, vectorised over n tracks.

    Parameters
    ----------
    model : ReducedModel
    p, v : ndarray, shape (n, 2)
        Position [m] and velocity over ground [m/s] in the prediction frame.
    psi : ndarray, shape (n,)
        Heading [rad].
    mode : str
        :data:`HOLD` (``station`` (n, 2), ``heading`` (n,)) or :data:`PATH` (``wa``, ``wb`` (n, 2), ``speed_m_s``).
    duration_s : float
    finished : ndarray of bool, shape (n,), optional
        Legs already finished (path mode).
    record_every : int
        Record every this many steps.
    with_heading : bool
        Integrate the heading (False: it stays ``psi``; positions do not depend on it).
    dt_s : float, optional
        Integration step [s]; default ``model.dt_s``.
    velocities : bool
        Also return the recorded velocities, shape (n, m, 2), as a fifth item.

    Returns
    -------
    ts : ndarray, shape (m,)   times of the records from the phase start (the start included) [s]
    ps : ndarray, shape (n, m, 2)
    psis : ndarray, shape (n, m)
    state : tuple (p, v, psi, finished) at the end
    """
    dt = model.dt_s if dt_s is None else float(dt_s)
    steps = int(round(duration_s / dt))
    if len(p) == 1:
        return _simulate_one(model, p, v, psi, mode, dt, steps, station=station, heading=heading, wa=wa, wb=wb,
                             speed_m_s=speed_m_s, finished=finished, record_every=record_every,
                             with_heading=with_heading, velocities=velocities)
    px, py = np.array(p[:, 0], dtype=float), np.array(p[:, 1], dtype=float)
    vx, vy = np.array(v[:, 0], dtype=float), np.array(v[:, 1], dtype=float)
    psi = np.array(psi, dtype=float)
    n = len(px)
    fin = np.zeros(n, dtype=bool) if finished is None else np.array(finished, dtype=bool)
    if mode == PATH:
        wa, wb = np.asarray(wa, dtype=float), np.asarray(wb, dtype=float)
        ax, ay, bx, by = wa[:, 0], wa[:, 1], wb[:, 0], wb[:, 1]
        L = np.hypot(bx - ax, by - ay)
        ux, uy = (bx - ax) / np.maximum(L, 1e-9), (by - ay) / np.maximum(L, 1e-9)
        R2 = np.minimum(model.acceptance_radius_m, 0.5 * L) ** 2
        chi_leg = np.arctan2(uy, ux)
        U = float(speed_m_s)
        k_end = model.k_end_per_s
        delta = model.lookahead_m
    elif mode == HOLD:
        station = np.asarray(station, dtype=float)
        sx, sy = station[:, 0], station[:, 1]
        heading = np.asarray(heading, dtype=float)
        k_h, u_h = model.k_hold_per_s, model.u_hold_m_s
    else:
        raise ValueError(f"mode: expected {HOLD!r} or {PATH!r}, got {mode!r}")
    gain, a_max, m, ts = _step_constants(model, mode, dt, steps, record_every)
    ps = np.empty((n, m, 2))
    psis = np.empty((n, m))
    ps[:, 0, 0], ps[:, 0, 1], psis[:, 0] = px, py, psi
    vs = np.empty((n, m, 2)) if velocities else None
    if velocities:
        vs[:, 0, 0], vs[:, 0, 1] = vx, vy
    r_step = model.r_max_rad_s * dt
    j = 1
    for k in range(1, steps + 1):
        if mode == HOLD:
            dx, dy = k_h * (sx - px), k_h * (sy - py)
            sc = np.minimum(1.0, u_h / np.maximum(np.hypot(dx, dy), 1e-12))
            vdx, vdy = dx * sc, dy * sc
            psi_d = heading
        else:
            ex, ey = bx - px, by - py
            s_al = (px - ax) * ux + (py - ay) * uy
            fin |= (ex * ex + ey * ey < R2) | (s_al >= L)
            lx = ax + (s_al + delta) * ux - px
            ly = ay + (s_al + delta) * uy - py
            sc = U / np.maximum(np.hypot(lx, ly), 1e-9)
            lx, ly = lx * sc, ly * sc
            gx, gy = k_end * ex, k_end * ey
            sc = np.minimum(1.0, U / np.maximum(np.hypot(gx, gy), 1e-12))
            vdx = np.where(fin, gx * sc, lx)
            vdy = np.where(fin, gy * sc, ly)
            psi_d = np.where(fin, chi_leg, np.arctan2(ly, lx)) if with_heading else None
        dvx, dvy = gain * (vdx - vx), gain * (vdy - vy)
        sc = np.minimum(1.0, a_max / np.maximum(np.hypot(dvx, dvy), 1e-12))
        vx, vy = vx + dvx * sc, vy + dvy * sc
        px, py = px + vx * dt, py + vy * dt
        if with_heading:
            err = np.mod(psi_d - psi + math.pi, 2.0 * math.pi) - math.pi
            psi = psi + np.clip(model.k_psi_per_s * err * dt, -r_step, r_step)
        if k % record_every == 0:
            ps[:, j, 0], ps[:, j, 1], psis[:, j] = px, py, psi
            if velocities:
                vs[:, j, 0], vs[:, j, 1] = vx, vy
            j += 1
    state = (np.column_stack([px, py]), np.column_stack([vx, vy]), psi, fin)
    if velocities:
        return ts, ps, psis, state, vs
    return ts, ps, psis, state


def _simulate_one(model: ReducedModel, p, v, psi, mode: str, dt: float, steps: int, *, station=None, heading=None,
                  wa=None, wb=None, speed_m_s: float = 0.5144, finished=None, record_every: int = 1,
                  with_heading: bool = True, velocities: bool = False):
    """:func:`simulate_phase` for one track (n = 1) in Python floats: the same steps, operation by operation.

    Phase A, station keeping and the turn-to-look hold are single tracks; on
    them numpy's per-call overhead is most of the cost (about 20 us a step,
    against 2-3 us here). Results agree with the vectorised loop to rounding
    (``math.hypot`` and ``numpy.hypot`` may differ in the last bit; tested).
    """
    hypot = math.hypot
    px, py = float(p[0][0]), float(p[0][1])
    vx, vy = float(v[0][0]), float(v[0][1])
    ps0 = float(np.asarray(psi, dtype=float).reshape(-1)[0])
    fin = False if finished is None else bool(np.asarray(finished).reshape(-1)[0])
    if mode == PATH:
        ax, ay = (float(c) for c in np.asarray(wa, dtype=float).reshape(-1, 2)[0])
        bx, by = (float(c) for c in np.asarray(wb, dtype=float).reshape(-1, 2)[0])
        L = hypot(bx - ax, by - ay)
        ux, uy = (bx - ax) / max(L, 1e-9), (by - ay) / max(L, 1e-9)
        R2 = min(model.acceptance_radius_m, 0.5 * L) ** 2
        chi_leg = math.atan2(uy, ux)
        U = float(speed_m_s)
        k_end = model.k_end_per_s
        delta = model.lookahead_m
    elif mode == HOLD:
        sx, sy = (float(c) for c in np.asarray(station, dtype=float).reshape(-1, 2)[0])
        hd = float(np.asarray(heading, dtype=float).reshape(-1)[0])
        k_h, u_h = model.k_hold_per_s, model.u_hold_m_s
    else:
        raise ValueError(f"mode: expected {HOLD!r} or {PATH!r}, got {mode!r}")
    gain, a_max, m, ts = _step_constants(model, mode, dt, steps, record_every)
    rec_p, rec_psi, rec_v = [(px, py)], [ps0], [(vx, vy)]
    r_step = model.r_max_rad_s * dt
    k_psi = model.k_psi_per_s
    two_pi, pi = 2.0 * math.pi, math.pi
    psi_c = ps0
    for k in range(1, steps + 1):
        if mode == HOLD:
            dx, dy = k_h * (sx - px), k_h * (sy - py)
            sc = min(1.0, u_h / max(hypot(dx, dy), 1e-12))
            vdx, vdy = dx * sc, dy * sc
            psi_d = hd
        else:
            ex, ey = bx - px, by - py
            s_al = (px - ax) * ux + (py - ay) * uy
            fin = fin or (ex * ex + ey * ey < R2) or (s_al >= L)
            if fin:
                gx, gy = k_end * ex, k_end * ey
                sc = min(1.0, U / max(hypot(gx, gy), 1e-12))
                vdx, vdy = gx * sc, gy * sc
                psi_d = chi_leg
            else:
                lx = ax + (s_al + delta) * ux - px
                ly = ay + (s_al + delta) * uy - py
                sc = U / max(hypot(lx, ly), 1e-9)
                vdx, vdy = lx * sc, ly * sc
                psi_d = math.atan2(vdy, vdx)
        dvx, dvy = gain * (vdx - vx), gain * (vdy - vy)
        sc = min(1.0, a_max / max(hypot(dvx, dvy), 1e-12))
        vx, vy = vx + dvx * sc, vy + dvy * sc
        px, py = px + vx * dt, py + vy * dt
        if with_heading:
            err = (psi_d - psi_c + pi) % two_pi - pi
            psi_c = psi_c + min(max(k_psi * err * dt, -r_step), r_step)
        if k % record_every == 0:
            rec_p.append((px, py))
            rec_psi.append(psi_c)
            if velocities:
                rec_v.append((vx, vy))
    ps = np.array(rec_p, dtype=float)[None]
    psis = np.array(rec_psi, dtype=float)[None]
    state = (np.array([[px, py]]), np.array([[vx, vy]]), np.array([psi_c]), np.array([fin]))
    if velocities:
        return ts, ps, psis, state, np.array(rec_v, dtype=float)[None]
    return ts, ps, psis, state


class TrackPredictor:
    """Predicted tracks from the state at a frame (the interface of :func:`lookout.candidates.generate_candidates`).

    Every position is in {b} of the frame pose (the vessel at the origin,
    heading 0); times are from the frame.

    Parameters
    ----------
    velocity_body_m_s : array_like, shape (2,)
        [u, v] at the frame [m/s].
    latency_s : float
        Time until the decision arrives (phase A) [s].
    phase_a : dict, optional
        The order during phase A: ``{"mode": "hold", "station": (x, y), "heading": psi}``
        (default: hold at the frame pose, the first decision) or
        ``{"mode": "path", "wa": (x, y), "wb": (x, y), "speed_m_s": U}``.
    speed_m_s : float
        Fallback speed of the new leg [m/s].
    horizon_s : float
        Predict at least this long after the frame [s]; legs get the time to
        reach their endpoint (1.3 L / U + 15 s after t_d) on top.
    model : ReducedModel
    turn_lookahead : dict, optional
        ``{"delay_s": s}``: the look-ahead of a turn primitive's track (module
        :mod:`hil.supervisor.predict`, :meth:`turn_tracks`); None: no primitives.
    """

    def __init__(self, velocity_body_m_s, latency_s: float, phase_a=None, speed_m_s: float = 0.5144,
                 horizon_s: float = 60.0, model: ReducedModel = FITTED):
        self.model = model
        self.latency_s = float(latency_s)
        self.speed_m_s = float(speed_m_s)
        self.horizon_s = float(horizon_s)
        v0 = np.asarray(velocity_body_m_s, dtype=float).reshape(1, 2)
        self.phase_a = dict(phase_a or {"mode": HOLD, "station": (0.0, 0.0), "heading": 0.0})
        kw = dict(self.phase_a)
        mode = kw.pop("mode")
        if mode == HOLD:
            kw = {"station": np.asarray(kw["station"], dtype=float).reshape(1, 2),
                  "heading": np.array([float(kw.get("heading", 0.0))])}
        else:
            kw = {"wa": np.asarray(kw["wa"], dtype=float).reshape(1, 2),
                  "wb": np.asarray(kw["wb"], dtype=float).reshape(1, 2),
                  "speed_m_s": float(kw.get("speed_m_s", speed_m_s)),
                  "finished": np.array([bool(kw.get("finished", False))])}
        ta, pa, psia, st = simulate_phase(model, np.zeros((1, 2)), v0, np.zeros(1), mode, self.latency_s, **kw)
        self._a = (ta, pa[0], psia[0])
        self._state = st
        self.anchor_body_m = st[0][0].copy()
        self.anchor_heading_rad = float(st[2][0])

    # the phase-A track is shared; phase B starts from its final state
    def _phase_b(self, mode, n, duration, **kw):
        p, v, psi, _ = self._state
        return simulate_phase(self.model, np.repeat(p, n, 0), np.repeat(v, n, 0), np.repeat(psi, n, 0), mode,
                              duration, **kw)

    def _join(self, tb, pb, psib):
        ta, pa, psia = self._a
        n = pb.shape[0]
        t = np.concatenate([ta, ta[-1] + tb[1:]])
        pos = np.concatenate([np.repeat(pa[None], n, 0), pb[:, 1:]], axis=1)
        hd = np.concatenate([np.repeat(psia[None], n, 0), psib[:, 1:]], axis=1)
        return t, pos, hd

    def predict(self, endpoints_body_m) -> PredictedTracks:
        """Tracks of legs anchor -> endpoint (and of station keeping at the anchor), see the class notes."""
        ends = np.asarray(endpoints_body_m, dtype=float).reshape(-1, 2)
        n = len(ends)
        L = np.hypot(*(ends - self.anchor_body_m).T) if n else np.zeros(0)
        dur_b = max(self.horizon_s - self.latency_s, (1.3 * float(L.max()) / self.speed_m_s + 15.0) if n else 0.0,
                    10.0)
        dur_b = self.model.dt_s * math.ceil(dur_b / self.model.dt_s)
        h = self.model.dt_leg_s
        dur_b = h * math.ceil(dur_b / h)
        tb, pb, psib = self._phase_b(PATH, n, dur_b, wa=np.repeat(self.anchor_body_m[None], n, 0), wb=ends,
                                     speed_m_s=self.speed_m_s, with_heading=False, dt_s=h)[:3]
        # id 0: station keeping at the frame pose with the frame heading (the supervisor's station point)
        ts, ps_sk, psi_sk = self._phase_b(HOLD, 1, dur_b, station=np.zeros((1, 2)), heading=np.zeros(1), dt_s=h)[:3]
        t, pos, hd = self._join(tb, pb, psib)
        _, sk, _ = self._join(ts, ps_sk, psi_sk)
        return PredictedTracks(t_s=t, tracks_body_m=pos, headings_rad=hd, station_body_m=sk[0],
                               anchor_body_m=self.anchor_body_m.copy(), t_anchor_s=self.latency_s)

    def turn_tracks(self, heading_changes_rad, lookahead_delay_s: float, lead_rad: float = 0.0):
        """Tracks of turn-to-look primitives and of their look-ahead.

        A primitive holds the frame pose (the station point of id 0) and
        turns to the frame heading plus ``dpsi``. Its *look-ahead* track (what
        the oracle scores it by) holds while the turn lasts (``|dpsi| /
        r_max``) and ``lookahead_delay_s`` more (a frame period and the decision
        latency), then leaves at the fallback speed toward the outer edge of the
        new camera fan, bearing ``dpsi + sign(dpsi) lead_rad`` from the frame
        heading: the water the turn brings into view that the frame did not
        see, which a re-decision can then choose. Returns ``(t, tracks (m, T,
        2), headings (m, T), lookahead (m, T, 2))``.
        """
        dps = np.asarray(heading_changes_rad, dtype=float).reshape(-1)
        m = len(dps)
        dt = self.model.dt_s
        dur = dt * math.ceil(max(self.horizon_s - self.latency_s, 10.0) / dt)
        st = np.zeros((1, 2))
        # the hold is the same for every primitive (the heading does not move the point): simulate it once
        tb, pb1, _, _, vb1 = self._phase_b(HOLD, 1, dur, station=st, heading=np.zeros(1), with_heading=False,
                                           velocities=True)
        psib = np.clip(dps[:, None], -self.model.r_max_rad_s * tb[None, :], self.model.r_max_rad_s * tb[None, :])
        pb = np.repeat(pb1, m, 0)
        t, pos, hd = self._join(tb, pb, psib)
        # look-ahead: hold while turning (|dpsi| / r_max) and for lookahead_delay_s more (a frame and the
        # decision latency), then a straight leg toward the outer edge of the new fan (all legs in one call)
        look = np.repeat(pb1, m, 0).copy()
        if m:
            wait = lookahead_delay_s + np.abs(dps) / self.model.r_max_rad_s
            k = np.minimum(np.ceil(wait / dt).astype(int), len(tb) - 1)
            p0, v0 = pb1[0, k], vb1[0, k]
            head = dps + np.sign(dps) * float(lead_rad)
            far = p0 + 200.0 * np.column_stack([np.cos(head), np.sin(head)])
            rest = self.model.dt_leg_s * math.ceil(max(dur - float(tb[k].min()), dt) / self.model.dt_leg_s)
            t2, p2, _, _ = simulate_phase(self.model, p0, v0, np.zeros(m), PATH, rest, wa=p0, wb=far,
                                          speed_m_s=self.speed_m_s, dt_s=self.model.dt_leg_s, with_heading=False)
            for i in range(m):
                after = tb > tb[k[i]]
                tl = tb[k[i]] + t2
                look[i, after, 0] = np.interp(tb[after], tl, p2[i, :, 0])
                look[i, after, 1] = np.interp(tb[after], tl, p2[i, :, 1])
        _, look_full, _ = self._join(tb, look, psib)
        return t, pos, hd, look_full
