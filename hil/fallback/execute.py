"""Run one frozen fallback choice through the closed loop and measure its relief.

The paper scores a fallback kinematically (:mod:`lookout.risk`): start at
rest at the candidate's anchor, move straight at 1 kn. Here the same choice
is executed by the project's own loop, the one the demo runs
(:class:`hil.loop.HmiClosedLoop`: Fossen plant, sensors, navigation filter,
LOS / DP motion controller, CasADi allocation, the supervisor's orders and
the override arbiter with nobody at the joystick):

1. run-in: the vessel transits straight ahead at the initial speed U0 on a
   voyage plan for ``run_in_s`` (the autopilots and thrusters settle);
2. at ``t_alert`` the supervisor takes its frame (here: the frozen candidate
   set given, with the fixed choice) and orders station keeping at the alert
   pose while the decision is "in flight";
3. at ``t_alert + latency`` the choice arrives and is executed exactly as in
   the demo (:meth:`hil.supervisor.Supervisor.step`).

Everything is expressed in the body frame of the pose at the alert: the
candidate set's {b} coordinates and the hazard point are placed in the world
with the true pose the supervisor saw at the alert, so a dataset scene's
world pose does not matter (the plant sees no obstacle).

Relief (:func:`relief_from_track`), for the vessel reference point (the
body origin {b}, the point the plant integrates and the navigation
estimates; the camera sits at ``r_cb`` from it)::

    d(t)       = min_j |p(t) - h_j|
    Delta d_H  = d(t_alert + H) - d(t_alert)      (> 0: farther from the hazard)

``plant="kinematic"`` replaces the plant, navigation, guidance and
allocation by a kinematic point mass that moves at the constant fallback
speed along the ordered path from where it is (and stands still on a
station order); the supervisor and the measurement are the same. With the
candidates anchored at the body origin and no latency it reproduces the
paper's formula exactly (the analytic check of the tests).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from hil.hmi import Arbiter, Mode
from hil.loop import HmiClosedLoop
from hil.loop.closed_loop import ClosedLoopError
from hil.loop.scenario import Scenario
from hil.supervisor import Perception, Supervisor, SupervisorConfig
from lookout.camera import body_to_world, world_to_body
from lookout.selector import Decision, freeze
from vessel_model import KNOT
from vessel_model.params import milliampere

__all__ = ["FallbackRun", "run_fallback", "relief_from_track", "closed_loop_relief", "HORIZONS_S",
           "RUN_IN_S"]

#: Horizons of the relief tables [s] (the paper's).
HORIZONS_S = (10.0, 30.0, 60.0)
#: Straight transit before the alert so the autopilots and thrusters are settled [s].
RUN_IN_S = 10.0


def relief_from_track(t_s, distance_m, horizons_s=HORIZONS_S, t_end_s: float | None = None) -> dict:
    """``{H: d(H) - d(0)}`` from a distance history, NaN where ``H`` lies beyond ``t_end_s`` or the data.

    Parameters
    ----------
    t_s : array_like, shape (n,)
        Time since the alert [s], increasing, starting at 0.
    distance_m : array_like, shape (n,)
        Distance from the hazard at those times [m].
    horizons_s : sequence of float
        Horizons H [s].
    t_end_s : float, optional
        Last valid time (e.g. the operator took over) [s]; default the last sample.
    """
    t = np.asarray(t_s, dtype=float)
    d = np.asarray(distance_m, dtype=float)
    end = float(t[-1]) if t_end_s is None else min(float(t_end_s), float(t[-1]))
    d0 = float(np.interp(0.0, t, d))
    return {float(H): (float(np.interp(H, t, d)) - d0 if H <= end + 1e-9 else math.nan) for H in horizons_s}


@dataclass(frozen=True)
class FallbackRun:
    """One executed fallback.

    Attributes
    ----------
    t_s : ndarray, shape (n,)
        Time since the alert [s].
    track_n : ndarray, shape (n, 2)
        True position of the vessel reference point in {n} [m].
    psi_rad : ndarray, shape (n,)
        True heading [rad].
    pose_at_alert : ndarray, shape (3,)
        True pose at the alert [N, E, psi].
    hazards_n : ndarray, shape (J, 2)
        Hazard points in {n} [m].
    distance_m : ndarray, shape (n,)
        min_j |p(t) - h_j| [m].
    relief_m : dict
        ``{H: Delta d_H}`` [m] (:func:`relief_from_track`).
    min_distance_m : float
        Smallest distance over [t_alert, t_alert + max H] [m].
    events : list of dict
        The supervisor's events.
    complete : bool
        False when the loop stopped early (then ``error`` says why).
    """

    t_s: np.ndarray
    track_n: np.ndarray
    psi_rad: np.ndarray
    pose_at_alert: np.ndarray
    hazards_n: np.ndarray
    distance_m: np.ndarray
    relief_m: dict
    min_distance_m: float
    events: list = field(default_factory=list)
    complete: bool = True
    error: str | None = None

    def track_body(self) -> np.ndarray:
        """Track in {b} of the pose at the alert, shape (n, 2) [m]."""
        return world_to_body(self.track_n, self.pose_at_alert)


class _FrameRender:
    """The part of a scene render the supervisor's alert event reads (hazard points)."""

    def __init__(self, hazards_body_m, pose):
        self.hazards = [{"kind": "hazard", "position_body": np.asarray(h, dtype=float),
                         "position_n": body_to_world(h, pose)[0]} for h in hazards_body_m]
        self.image = np.zeros((1, 1, 3), dtype=np.uint8)


def _fixed_supervisor(voyage, candidates, decision, hazards_body_m, config, params):
    """A :class:`hil.supervisor.Supervisor` whose frame is the given candidate set and choice."""
    class FixedFrameSupervisor(Supervisor):
        pose_true_at_alert = None

        def perceive(self, t, pose_est, pose_true, nu=None, phase_a=None):
            self.pose_true_at_alert = np.array(pose_true, dtype=float)
            plan = freeze(candidates, pose_est, t_alert=t)
            render = _FrameRender(hazards_body_m, pose_true)
            return Perception(float(t), np.array(pose_est, dtype=float), render, None, candidates, None, plan,
                              decision, 0.0)

    return FixedFrameSupervisor(None, voyage, selector=None, selector_name=decision.selector, config=config,
                                params=params)


def _voyage_scenario(u0: float, run_in_s: float, duration_s: float, dt_s: float, current=None):
    u0 = float(u0)
    speed_kn = max(u0, 0.2) / KNOT
    start = -u0 * run_in_s
    data = {"name": "fallback_closed_loop", "duration_s": float(duration_s), "dt_s": float(dt_s), "seed": 0,
            "initial": {"north_m": start, "east_m": 0.0, "heading_deg": 0.0, "u_m_s": u0},
            "control": {"mode": "path", "waypoints": [[start, 0.0], [start + 1000.0, 0.0]], "speed_kn": speed_kn}}
    if current is not None:
        data["current"] = dict(current)
    return Scenario.from_dict(data, source="fallback closed loop")


def run_fallback(candidates, choice_id: int, hazards_body_m, *, initial_speed_m_s: float = 2.0 * KNOT,
                 latency_s: float = 8.0, horizon_s: float = 60.0, dt_s: float = 0.05, run_in_s: float = RUN_IN_S,
                 supervisor_config=None, params=None, plant: str = "closed", selector: str = "fixed",
                 horizons_s=HORIZONS_S, current=None) -> FallbackRun:
    """Execute ``choice_id`` of a frozen candidate set from a moving start (module docstring).

    Parameters
    ----------
    candidates : lookout.CandidateSet
        The frame's candidates in {b} of the alert pose.
    choice_id : int
        0..K (0: station keeping at the alert pose).
    hazards_body_m : array_like, shape (J, 2) or (2,)
        Hazard points in {b} of the alert pose [m].
    initial_speed_m_s : float
        Surge speed U0 when the alert is raised [m/s] (default 2 kn).
    latency_s : float
        Decision latency in simulated time [s].
    horizon_s : float
        Simulated time after the alert [s].
    dt_s : float
        Control step [s].
    run_in_s : float
        Straight transit before the alert [s].
    supervisor_config : hil.supervisor.SupervisorConfig, optional
        Its ``latency_s`` is replaced by ``latency_s``.
    params : VesselParams, optional
    plant : str
        ``"closed"`` (the full closed loop) or ``"kinematic"`` (point mass at constant speed).
    selector : str
        Name written into the decision.
    horizons_s : sequence of float
    current : dict, optional
        ``{"speed_m_s", "from_deg"}`` of the scenario format.

    Raises
    ------
    ValueError
        An unknown ``plant``, a negative latency, or a choice that is not 0..K.
    """
    import dataclasses

    if plant not in ("closed", "kinematic"):
        raise ValueError(f"plant: expected 'closed' or 'kinematic', got {plant!r}")
    if not (latency_s >= 0.0 and math.isfinite(latency_s)):
        raise ValueError(f"latency_s: expected a finite number >= 0, got {latency_s!r}")
    cid = int(choice_id)
    if cid != 0 and cid not in candidates.ids:
        raise ValueError(f"choice_id: expected 0..{candidates.K}, got {choice_id!r}")
    hz_b = np.asarray(hazards_body_m, dtype=float).reshape(-1, 2)
    params = params or milliampere()
    cfg = dataclasses.replace(supervisor_config or SupervisorConfig(), latency_s=float(latency_s))
    decision = Decision(choice_id=cid, selector=str(selector), votes=(cid,))
    t_alert = float(run_in_s)
    duration = t_alert + float(horizon_s) + dt_s
    scen = _voyage_scenario(initial_speed_m_s, run_in_s, duration, dt_s, current)
    sup = _fixed_supervisor(scen.path, candidates, decision, hz_b, cfg, params)
    if plant == "closed":
        t, track, psi, err = _run_closed(scen, sup, t_alert, params)
    else:
        t, track, psi, err = _run_kinematic(scen, sup, t_alert, float(initial_speed_m_s))
    pose_a = sup.pose_true_at_alert if sup.pose_true_at_alert is not None else np.zeros(3)
    hz_n = body_to_world(hz_b, pose_a)
    k0 = int(np.searchsorted(t, t_alert - 1e-9))
    ts = t[k0:] - t_alert
    tr = track[k0:]
    dist = np.min(np.hypot(tr[:, None, 0] - hz_n[None, :, 0], tr[:, None, 1] - hz_n[None, :, 1]), axis=1)
    relief = relief_from_track(ts, dist, horizons_s)
    upto = ts <= max(horizons_s) + 1e-9
    return FallbackRun(ts, tr, psi[k0:], np.asarray(pose_a, dtype=float), hz_n, dist, relief,
                       float(dist[upto].min()), list(sup.events), err is None, err)


def _run_closed(scen, sup, t_alert, params):
    arb = Arbiter(None, params)
    loop = HmiClosedLoop(scen, arb, supervisor=sup, alert=lambda t, x=None: t >= t_alert - 1e-9, params=params)
    err = None
    try:
        loop.run(progress=False)
    except ClosedLoopError as exc:
        err = str(exc)
    log = loop.log
    return (np.asarray(log["t"], dtype=float), np.column_stack([log["north"], log["east"]]),
            np.asarray(log["psi"], dtype=float), err)


def _run_kinematic(scen, sup, t_alert, u0):
    """Point mass at constant speed: voyage at U0, still on a station order, the fallback speed on a path."""
    dt = scen.dt_s
    n = scen.n_steps
    p = np.array([scen.initial.north_m, scen.initial.east_m], dtype=float)
    psi = 0.0
    t_log, pos, hd = np.empty(n), np.empty((n, 2)), np.empty(n)
    path, leg, speed = scen.path, 1, u0
    for k in range(n):
        t = k * dt
        out = sup.step(t, dt, {"alert": t >= t_alert - 1e-9, "pose": np.r_[p, psi], "mode": Mode.AUTONOMY,
                               "joystick_active": False})
        if out["order_changed"]:
            path = out["path"]
            leg = 1
            speed = 0.0 if path is None else float(path.speeds_m_s[0])
        t_log[k], pos[k], hd[k] = t, p, psi
        # move dt at the order's speed toward the active waypoint, the rest of the step on the next leg
        step = speed * dt
        while path is not None and step > 0.0 and leg < len(path.waypoints):
            to = np.asarray(path.waypoints[leg], dtype=float) - p
            dist = float(np.hypot(*to))
            if dist > step:
                p = p + to / dist * step
                psi = math.atan2(to[1], to[0])
                step = 0.0
            else:
                p = p + to
                step -= dist
                leg += 1
    return t_log, pos, hd, None


def closed_loop_relief(candidates, choice_id: int, hazard_body_m, **kwargs) -> dict:
    """``{H: Delta d_H}`` of :func:`run_fallback` (same keyword arguments)."""
    return run_fallback(candidates, choice_id, hazard_body_m, **kwargs).relief_m
