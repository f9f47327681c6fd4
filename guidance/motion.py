"""The motion controller: one block that follows a path or holds a station.

:class:`MotionController` is the pure core between navigation and thrust
allocation. It owns an LOS follower with heading and surge-speed autopilots
(mode :attr:`MotionMode.PATH_FOLLOWING`, allocated in ``"transit"`` mode) and a
DP controller (mode :attr:`MotionMode.STATION_KEEPING`, allocated in ``"dp"``
mode). It only ever sees the navigation *estimate* (eta_hat, nu_hat).

Mode logic
----------
- ``set_path(path)`` starts path following on ``path`` (never modified);
  the heading and speed references start from the current estimate.
- ``set_station(point_n, heading)`` starts station keeping at a world point.
- When the LOS follower reports the path finished (the last waypoint's
  acceptance circle entered or the normal of the last leg end passed), the
  controller switches by itself to station keeping at the **last waypoint**
  with the **course of the last leg** as heading; the DP reference model
  starts from the current estimate, so the vessel glides onto the point.
- Before either is called, the first ``step`` holds station at the pose it
  is given (a vessel without orders keeps its position).
- **DP hand-over**: a path ordered while station keeping (e.g. a fallback
  leg after the hold at the alert pose) is followed with ``"dp"`` (free
  azimuth) allocation while the leg speed is at most
  ``dp_handover_speed_ratio`` times the anomaly speed: LOS + heading and
  speed autopilots as in transit, plus a PD cross-track force along the path
  normal (sway authority), no crab compensation and no virtual-rudder surge
  floor. The first faster leg ends it (transit allocation from then on). A
  path ordered first (or from path following) is followed in transit, as
  before. Why: leaving DP straight into transit, the azimuths first swing
  into their sectors (up to pi / rate = 6.3 s) with little wrench, the
  vessel turns late and slides (docs/guidance.md).

- **Operator authority** (input ``authority``, an :class:`Authority`, from
  the override blend; default ``AUTONOMY``): while the operator has any
  authority every integral is held (the blend discards all or part of the
  wrench, so integrating would wind up); the step where ``OVERRIDDEN`` ends
  (the phase-out starts) is the hand-back, :meth:`MotionController.hand_back`:
  references re-seeded from the estimate, integrals as held, and a slow leg
  recovered with the DP hand-over (docs/hil.md, "Hand-back without a bump").
  On a faster leg (transit speed) the path is recovered the same way, with
  ``"dp"`` allocation and the sway loop, until the vessel is back on the
  path (cross-track, its rate, the heading off the leg and the turn rate
  inside their bands for ``recovery_hold_s``); then transit allocation
  resumes (the *transit recovery*, docs/guidance.md). Without the input the
  controller behaves exactly as before.

Heading in path following: LOS gives a desired course chi_d; with
``crab_compensation`` the heading command is ``psi_d = chi_d - g beta_hat``,
with the estimated sideslip ``beta_hat = atan2(v_hat, u_hat)`` (limited to
``crab_max_rad``, used only above ``crab_min_speed_m_s``) and the gain
g = ``crab_gain`` (0.7) up to the anomaly speed U_a, ``0.7 U_a / U_d`` on a
faster leg (``crab_gain_schedule``), so a current across the leg or the
outward slide after a turn does not leave a standing cross-track error.

Sway in transit, on legs faster than the DP hand-over threshold
(``transit_sway``): a PD force on the cross-track error along the path
normal, within what the virtual rudder gives beside the yaw moment,
``|F| <= transit_sway_share tan(h) (X - |N| / k)`` (h the sector
half-width, k :func:`transit_steer_ratio`). Why both: at 2 kn the hull is
directionally unstable (sway-yaw pole +0.14 1/s) and its sway damping is
small (time constant about 50 s), so the heading alone turns the course
slowly and the unscheduled crab feedback made the course loop unstable
(a +-20 deg, +-1.1 m limit cycle on a straight leg); with the schedule and
the sway loop its slowest mode is -0.066 +- 0.044j 1/s (docs/guidance.md).

Surge in path following: the speed controller's force, but never less than
``steer_margin * |N| / k`` (:func:`transit_steer_ratio`): the virtual rudder
steers only while it pushes.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

import numpy as np

from vessel_model import VesselParams, wrap_angle
from vessel_model.config import as_array, as_float

from .controllers import (DPController, DPDesign, HeadingController, LoopDesign, ReferenceDesign,
                          SurgeSpeedController, floats3, pid_gains, wrench_capacity)
from .los import LOSGuidance
from .path import DEFAULT_ACCEPTANCE_RADIUS_M, DEFAULT_LOOKAHEAD_M, Path

__all__ = ["MotionMode", "Authority", "MotionDesign", "MotionController", "transit_steer_ratio"]


class MotionMode(Enum):
    """What the motion controller is doing."""

    PATH_FOLLOWING = "path_following"
    STATION_KEEPING = "station_keeping"


class Authority(Enum):
    """Who commands the vessel, as the motion controller is told by the override blend.

    ``AUTONOMY``: the autonomy alone (alpha = 0, hands off). ``OVERRIDDEN``:
    the operator has authority (joystick active, or alpha held after a
    release): the blend discards all or part of the autonomy's wrench, so its
    integrals are held. ``HANDBACK``: the phase-out, the autonomy's weight
    growing back to 1; integrals still held. The step where ``OVERRIDDEN``
    ends is the hand-back: references re-seeded from the estimate.
    """

    AUTONOMY = "autonomy"
    OVERRIDDEN = "overridden"
    HANDBACK = "handback"


#: Allocation mode string per motion mode (the allocator's ``mode`` argument).
ALLOC_MODE = {MotionMode.PATH_FOLLOWING: "transit", MotionMode.STATION_KEEPING: "dp"}
_TRANSIT = ALLOC_MODE[MotionMode.PATH_FOLLOWING]
_DP = ALLOC_MODE[MotionMode.STATION_KEEPING]
_PATH_FOLLOWING, _STATION_KEEPING = MotionMode.PATH_FOLLOWING, MotionMode.STATION_KEEPING
_AUTONOMY, _OVERRIDDEN = Authority.AUTONOMY, Authority.OVERRIDDEN
_NAN3 = np.full(3, np.nan)          # copied into the outputs that have no value (a fresh array per step)


@dataclass(frozen=True)
class MotionDesign:
    """Tuning of :class:`MotionController` (defaults documented in docs/guidance.md).

    Attributes
    ----------
    lookahead_m, acceptance_radius_m : float
        LOS lookahead Delta and acceptance radius R [m] (paper: 10 m, 7.5 m).
        LOS switches waypoints at each :class:`guidance.Path`'s own radius;
        ``acceptance_radius_m`` is the radius for paths built from bare
        waypoints (e.g. the MotionControl FMU's path inputs).
    heading : LoopDesign
        Heading loop (bandwidth [rad/s], damping).
    heading_reference : ReferenceDesign
        Heading reference model; ``rate_max`` is the turn-rate limit [rad/s].
    surge : LoopDesign
        Surge-speed loop.
    speed_accel_max : float
        Rate limit of the speed reference [m/s^2].
    dp : DPDesign
        Station-keeping controller.
    crab_compensation : bool
        Subtract the estimated sideslip from the LOS course.
    crab_min_speed_m_s, crab_max_rad : float
        Speed below which no sideslip is estimated [m/s]; sideslip limit [rad].
    crab_filter_s : float
        Time constant of the low-pass filter on the sideslip estimate [s].
    crab_gain : float
        Share of the (filtered) sideslip subtracted from the LOS course.
        Below 1 on purpose: the hull slides outwards in a turn (v/r of about
        -4 m/(rad) at 2 kn), so full compensation feeds the turn back into
        the heading command and the course loop weaves (see docs/guidance.md).
    sway_damping_n_s_m : float
        Optional sway force -k v asked of the virtual rudder [N s/m] (off by
        default: transit allocation has little sway authority).
    steer_margin : float
        Surge force kept per moment, relative to :func:`transit_steer_ratio`.
    transit_min_surge_n : float
        Smallest surge force commanded while path following [N].
    dp_handover : bool
        A path ordered while station keeping is followed with DP (free
        azimuth) allocation while its commanded speed is low (see
        ``dp_handover_speed_ratio``): the azimuths are not first swung from
        their DP angles into the transit sectors (up to pi / rate = 6.3 s
        without wrench), and a cross-track loop uses the sway authority.
    dp_handover_speed_ratio : float
        The DP hand-over lasts while the leg speed U_d is at most this ratio
        times the vessel's anomaly speed (``params.speeds.anomaly_m_s``); the
        first faster leg ends it for good (transit allocation from then on).
    dp_handover_sway : LoopDesign
        Cross-track loop of the DP hand-over (PD on the cross-track error
        with the sway mass and damping; the integral share is not used).
    handback_recovery : bool
        After an operator hands back (see :class:`Authority`) on a leg no
        faster than the DP hand-over threshold, follow the path with the DP
        hand-over: the blend has kept the azimuths free during the override,
        and the sway loop closes the cross-track error the operator left
        without turning the bow across the path.
    crab_gain_schedule : bool
        On a leg faster than the anomaly speed U_a use the crab gain
        ``crab_gain * U_a / U_d`` (U_d the leg speed): the sideslip of the
        hull's outward slide grows with speed, and the full gain made the
        course loop at 2 kn unstable.
    transit_sway : LoopDesign or None
        Cross-track PD force in transit on legs faster than the DP hand-over
        threshold (gains by pole placement on m22 and -Yv, as the hand-over;
        the integral share is not used); None: off.
    transit_sway_share : float
        Share of the virtual rudder's lateral force beside the yaw moment,
        ``tan(h) (X - |N| / k)``, the transit sway force may take.
    transit_recovery : bool
        After a hand-back on a leg faster than the DP hand-over threshold,
        recover the path with ``"dp"`` allocation (LOS heading, speed
        autopilot, the hand-over's sway loop) until the vessel is back on the
        path, then resume transit allocation.
    recovery_band_m, recovery_rate_band_m_s : float
        The transit recovery ends when |e| [m] and |e_dot| [m/s] ...
    recovery_heading_band_rad, recovery_yaw_rate_band_rad_s : float
        ... the heading off the leg course [rad] and the turn rate [rad/s] ...
    recovery_hold_s : float
        ... have stayed inside these bands for this long [s] (each through a first-order low-pass
        of ``recovery_filter_s`` [s], against the estimate's noise).
    recovery_timeout_s : float
        The transit recovery ends after this long [s] in any case (transit
        allocation is the configuration at speed).
    """

    lookahead_m: float = DEFAULT_LOOKAHEAD_M
    acceptance_radius_m: float = DEFAULT_ACCEPTANCE_RADIUS_M
    heading: LoopDesign = LoopDesign(0.2)
    heading_reference: ReferenceDesign = ReferenceDesign(1.0, 1.0, rate_max=math.radians(8.0),
                                                        accel_max=math.radians(4.0))
    surge: LoopDesign = LoopDesign(0.12)
    speed_accel_max: float = 0.05
    dp: DPDesign = field(default_factory=DPDesign)
    crab_compensation: bool = True
    crab_min_speed_m_s: float = 0.2
    crab_max_rad: float = math.radians(20.0)
    crab_filter_s: float = 0.0
    crab_gain: float = 0.7
    sway_damping_n_s_m: float = 0.0
    steer_margin: float = 1.2
    transit_min_surge_n: float = 20.0
    dp_handover: bool = True
    dp_handover_speed_ratio: float = 1.2
    dp_handover_sway: LoopDesign = LoopDesign(0.2)
    handback_recovery: bool = True
    crab_gain_schedule: bool = True
    transit_sway: LoopDesign | None = LoopDesign(0.1)
    transit_sway_share: float = 0.8
    transit_sway_integral_share: float = 0.3
    transit_recovery: bool = True
    recovery_band_m: float = 0.05
    recovery_rate_band_m_s: float = 0.02
    recovery_heading_band_rad: float = math.radians(1.0)
    recovery_yaw_rate_band_rad_s: float = math.radians(0.5)
    recovery_hold_s: float = 5.0
    recovery_filter_s: float = 2.0
    recovery_timeout_s: float = 120.0


def transit_steer_ratio(params: VesselParams) -> float:
    """Yaw moment the virtual rudder gives per newton of surge force [N m / N].

    In transit every thruster pushes forward within +-h of its transit angle,
    so yaw comes from the lateral components (lever |x|, share tan h) and
    from port/starboard thrust differences (lever |y|):
    ``k = mean|x_i| tan h + mean|y_i|`` (1.28 m for milliAmpere1). Steering
    needs surge thrust: the path-following surge command is kept at or above
    ``steer_margin * |N| / k`` (and ``transit_min_surge_n``), so the heading
    loop never asks for a moment the allocator cannot give.
    """
    tp = params.thrusters
    pos = tp.positions
    return float(np.mean(np.abs(pos[:, 0])) * math.tan(tp.transit_sector_half_width_rad)
                 + np.mean(np.abs(pos[:, 1])))


class MotionController:
    """Path following (LOS) and station keeping (DP) on the navigation estimate.

    Parameters
    ----------
    params : VesselParams
        Vessel parameters (all gains are derived from them).
    dt : float
        Control step [s].
    design : MotionDesign, optional
        Tuning; the defaults meet the targets of issue 2.

    Notes
    -----
    ``step(t, dt, {"eta": eta_hat (3,), "nu": nu_hat (3,)})`` (optionally
    ``"wind"``: the measured wind (speed [m/s], from [rad]) for the DP wind
    feed-forward, :attr:`DPDesign.wind_feedforward`) returns a dict with
    ``tau`` (3,) [N, N, N m] in {b}, ``alloc_mode`` (``"transit"`` | ``"dp"``),
    ``mode`` (:class:`MotionMode`), ``psi_d`` desired heading [rad] (LOS course
    minus sideslip, or the DP set-point heading), ``psi_ref`` reference-model
    heading [rad], ``U_d`` commanded speed [m/s] (0 in DP), ``cross_track_m``
    [m] (NaN in DP), ``wp_index`` (waypoint approached; 0 without a path),
    ``waypoints_reached``, ``finished`` (path done), ``station`` (3,) the DP
    set-point [N, E, psi] (NaN while path following) and ``eta_ref`` (3,) the
    reference pose (DP) [m, m, rad].
    """

    def __init__(self, params: VesselParams, dt: float = 0.05, design: MotionDesign | None = None):
        self.params = params
        self.dt = as_float(dt, "dt", positive=True)
        self.design = design if design is not None else MotionDesign()
        d = self.design
        self.steer_ratio = transit_steer_ratio(params)
        self.speed = SurgeSpeedController(params, d.surge, accel_max=d.speed_accel_max)
        self.heading = HeadingController(params, d.heading, d.heading_reference,
                                         moment_limit=self.steer_ratio * self.speed.limit / d.steer_margin)
        self.dp = DPController(params, dt, d.dp)
        h = params.hull
        self.handover_speed_max = d.dp_handover_speed_ratio * params.speeds.anomaly_m_s
        self.handover_kp, _, self.handover_kd = pid_gains(h.m22, -h.Yv, d.dp_handover_sway)
        self.handover_force_max = float(d.dp.wrench_share * wrench_capacity(params)[1])
        self.transit_sway_kp = self.transit_sway_ki = self.transit_sway_kd = 0.0
        self.transit_lateral_ratio = math.tan(params.thrusters.transit_sector_half_width_rad)
        self.transit_sway_z_max = 0.0
        if d.transit_sway is not None:
            self.transit_sway_kp, self.transit_sway_ki, self.transit_sway_kd = pid_gains(h.m22, -h.Yv, d.transit_sway)
            if self.transit_sway_ki > 0:
                # the integral's force stays within integral_share of the lateral force at the surge limit
                self.transit_sway_z_max = (d.transit_sway_integral_share * d.transit_sway_share
                                           * self.transit_lateral_ratio * self.speed.limit / self.transit_sway_ki)
        self._sway_z = 0.0           # integral of the cross-track error in transit [m s]
        self._handover = False
        self._recovery = None        # transit recovery: [t_start, seconds inside the bands, filtered figures]
        self.recoveries: list[tuple[float, float]] = []   # (start, end) [s] of every finished transit recovery
        self.mode: MotionMode | None = None
        self.path: Path | None = None
        self.los: LOSGuidance | None = None
        self._reset_autopilots = False
        self._last_los: dict | None = None
        self._station = (None, None)    # (DP set-point tuple, the same as an array)
        self._beta = 0.0
        self.authority = Authority.AUTONOMY
        self._integrate = True
        self._reseed = False         # re-seed the autopilots (integrals kept) at the next path step
        self.handbacks: list[float] = []

    # --- orders -------------------------------------------------------------
    def set_path(self, path: Path) -> None:
        """Follow ``path`` (LOS) from now on, switching waypoints at the path's own acceptance radius."""
        if not isinstance(path, Path):
            raise TypeError(f"path: expected a guidance.Path, got {type(path).__name__}")
        # DP hand-over: leaving station keeping (or while the operator has had authority, when the
        # blend kept the azimuths free), the azimuths stay free (module notes).
        self._handover = bool(self.design.dp_handover and (self.mode is MotionMode.STATION_KEEPING
                                                           or self.authority is not Authority.AUTONOMY))
        self._reseed = False
        self._recovery = None
        self._sway_z = 0.0
        self.path = path
        self.los = LOSGuidance(path, self.design.lookahead_m, path.acceptance_radius)
        self._ang = [float(a) for a in path.leg_angles]      # leg courses [rad] as floats for the step
        self.mode = MotionMode.PATH_FOLLOWING
        self._reset_autopilots = True
        self._last_los = None

    def set_station(self, point_n, heading: float, eta=None, nu=None) -> None:
        """Hold ``point_n`` (2,) [north, east] in {n} at ``heading`` [rad].

        ``eta``/``nu`` (optional): current estimate, to start the DP
        reference there at once; otherwise it starts at the next ``step``.
        """
        p = as_array(point_n, "point_n", (2,))
        self.dp.set_setpoint(p, heading, eta, nu)
        self.mode = MotionMode.STATION_KEEPING

    def hand_back(self, t: float, eta, nu) -> None:
        """The operator hands back: re-seed the references from the estimate ``eta``, ``nu``.

        Path following: the heading reference starts at the current heading
        and turn rate, the speed reference at the current surge speed, the
        sideslip filter at zero; the integrals keep the value they had when
        the operator took over (they were held since), so a bias learnt
        before (current) is not lost and nothing wound up is released. On a
        slow leg (DP hand-over speed) the path is recovered with the DP
        hand-over (``handback_recovery``), on a faster one with the transit
        recovery (``transit_recovery``). Station keeping: the DP
        reference restarts at the current pose and velocity (integrals
        kept) and glides back to the set-point. Called by :meth:`step` when
        the ``authority`` input leaves ``OVERRIDDEN``.
        """
        self.handbacks.append(float(t))
        if self.mode is MotionMode.PATH_FOLLOWING:
            self._reseed = True
            # on a slow leg the DP hand-over (the first faster leg ends it, in _follow); on a faster leg the
            # transit recovery (it ends once the vessel is back on the path)
            self._handover = self._handover or bool(self.design.handback_recovery and self.design.dp_handover)
            self._recovery = [float(t), 0.0, None] if self.design.transit_recovery else None
        elif self.mode is MotionMode.STATION_KEEPING:
            self.dp.reset_reference(eta, nu, keep_integral=True)

    # --- core -----------------------------------------------------------------
    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """One control step on the estimate; see the class notes for the outputs."""
        eta = inputs["eta"]
        nu = inputs["nu"]
        auth = inputs.get("authority", _AUTONOMY)
        if not isinstance(auth, Authority):
            raise TypeError(f"authority: expected a guidance.motion.Authority, got {auth!r}")
        if self.mode is None:
            self.set_station(eta[:2], float(eta[2]))
        if self.authority is _OVERRIDDEN and auth is not _OVERRIDDEN:
            self.hand_back(t, eta, nu)
        self.authority = auth
        self._integrate = auth is _AUTONOMY
        eta = floats3(eta)
        nu = floats3(nu)
        if self.mode is _PATH_FOLLOWING:
            out = self._follow(t, dt, eta, nu)
            if out is not None:
                return out
            # Path finished: hold the last waypoint with the last leg's course.
            self.set_station(self.path.end, float(self.path.leg_angles[-1]), eta, nu)
        return self._hold(t, dt, eta, nu, inputs.get("wind"))

    def _follow(self, t, dt, eta, nu):
        """Path following; ``eta``, ``nu``: lists of 3 floats. None once the path is finished."""
        d = self.design
        psi = eta[2]
        u, v, r = nu
        if self._reset_autopilots:
            self.heading.reset(psi, r)
            self.speed.reset(u)
            self._beta = 0.0
            self._reset_autopilots = False
        if self._reseed:
            self.heading.reset(psi, r, keep_integral=True)
            self.speed.reset(u, keep_integral=True)
            self._beta = 0.0
            self._reseed = False
        g = self.los.step(t, dt, {"eta": eta})
        self._last_los = g
        if g["finished"]:
            return None
        if self._handover and g["U_d"] > self.handover_speed_max:
            self._handover = False
        if self._handover:
            return self._follow_dp(dt, g, psi, u, v, r)
        if self._recovery is not None and not self._recovered(t, dt, g, psi, u, v, r):
            return self._follow_dp(dt, g, psi, u, v, r)
        beta = 0.0
        if d.crab_compensation and u > d.crab_min_speed_m_s:
            beta = min(max(math.atan2(v, u), -d.crab_max_rad), d.crab_max_rad)
        # Low-pass: compensate the steady crab (current), not the skid of a turn.
        k = 1.0 if d.crab_filter_s <= dt else dt / d.crab_filter_s
        self._beta += k * (beta - self._beta)
        U_d = g["U_d"]
        gain = d.crab_gain
        if d.crab_gain_schedule and U_d > self.params.speeds.anomaly_m_s:
            gain *= self.params.speeds.anomaly_m_s / U_d      # the slide's sideslip grows with speed
        psi_d = wrap_angle(g["psi_d"] - gain * self._beta)
        n_cmd, psi_r, _ = self.heading.step(psi_d, psi, r, dt, self._integrate)
        x_cmd, _ = self.speed.step(U_d, u, dt, self._integrate)
        # Virtual rudder: no surge thrust, no steering (see transit_steer_ratio).
        x_cmd = max(x_cmd, d.steer_margin * abs(n_cmd) / self.steer_ratio, d.transit_min_surge_n)
        nan3 = _NAN3.copy()
        y_cmd = -d.sway_damping_n_s_m * v
        if d.transit_sway is not None and U_d > self.handover_speed_max:
            # cross-track PD along the path normal, F = -(Kp e + Kd e_dot), within the virtual rudder's
            # lateral force beside the moment: |F| <= share tan(h) (X - |N| / k)
            dpsi = psi - self._ang[g["wp_index"] - 1]
            sd, cd = math.sin(dpsi), math.cos(dpsi)
            e = g["cross_track_m"]
            f_pd = -(self.transit_sway_kp * e + self.transit_sway_kd * (u * sd + v * cd))
            f = f_pd - self.transit_sway_ki * self._sway_z
            lim = d.transit_sway_share * self.transit_lateral_ratio * max(x_cmd - abs(n_cmd) / self.steer_ratio, 0.0)
            sat = min(max(f, -lim), lim)
            if self._integrate and (sat == f or (f > 0) == (e > 0)):    # integrate unless it deepens saturation
                zl = self.transit_sway_z_max
                self._sway_z = min(max(self._sway_z + dt * e, -zl), zl)
            y_cmd += sat * cd
        return {"tau": np.array((x_cmd, y_cmd, n_cmd)), "alloc_mode": _TRANSIT,
                "mode": _PATH_FOLLOWING, "psi_d": psi_d, "psi_ref": psi_r,
                "U_d": g["U_d"], "cross_track_m": g["cross_track_m"], "wp_index": g["wp_index"],
                "waypoints_reached": g["waypoints_reached"], "finished": False,
                "station": nan3, "eta_ref": nan3}

    def _recovered(self, t, dt, g, psi, u, v, r) -> bool:
        """Transit recovery: True (and the recovery over) once the vessel is back on the path.

        Back on the path: the cross-track error e, its rate e_dot, the heading off the leg course
        psi - pi_k and the turn rate r, each through a first-order low-pass of ``recovery_filter_s``
        (the estimate's noise: GNSS 0.05 m gives e_dot and r a noise of about 0.03 m/s and 0.2 deg/s),
        inside ``recovery_band_m``, ``recovery_rate_band_m_s``, ``recovery_heading_band_rad`` and
        ``recovery_yaw_rate_band_rad_s`` for ``recovery_hold_s`` without a break; or
        ``recovery_timeout_s`` after the hand-back. The heading reference is then re-seeded at the
        vessel (integral kept) and the transit sway integral takes over the recovery's standing sway
        force, so transit starts without a step in the command.
        """
        d = self.design
        rec = self._recovery
        dpsi = wrap_angle(psi - self._ang[g["wp_index"] - 1])
        e_dot = u * math.sin(dpsi) + v * math.cos(dpsi)
        x = (g["cross_track_m"], e_dot, dpsi, r)
        if rec[2] is None:
            rec[2] = list(x)
        k = 1.0 if d.recovery_filter_s <= dt else dt / d.recovery_filter_s
        fx = rec[2]
        for i in range(4):
            fx[i] += k * (x[i] - fx[i])
        inside = (abs(fx[0]) <= d.recovery_band_m and abs(fx[1]) <= d.recovery_rate_band_m_s
                  and abs(fx[2]) <= d.recovery_heading_band_rad and abs(fx[3]) <= d.recovery_yaw_rate_band_rad_s)
        rec[1] = rec[1] + dt if inside else 0.0
        if rec[1] < d.recovery_hold_s - 1e-9 and t - rec[0] < d.recovery_timeout_s:
            return False
        self.recoveries.append((rec[0], float(t)))
        self._recovery = None
        self.heading.reset(psi, r, keep_integral=True)
        self._beta = 0.0
        if self.transit_sway_ki > 0:
            # bumpless: the transit sway force starts at the recovery's (on the filtered e, e_dot):
            # -(Kp e + Kd e_dot) - Ki z = -(Kp_rec e + Kd_rec e_dot); the integral keeps a standing part
            # (a current across the leg)
            zl = self.transit_sway_z_max
            z = ((self.handover_kp - self.transit_sway_kp) * fx[0]
                 + (self.handover_kd - self.transit_sway_kd) * fx[1]) / self.transit_sway_ki
            self._sway_z = min(max(z, -zl), zl)
        return True

    def _follow_dp(self, dt, g, psi, u, v, r):
        """Path following with DP (free-azimuth) allocation: the DP hand-over.

        Heading autopilot on the LOS course (no crab compensation: the sway
        loop removes the slide), surge-speed autopilot without the virtual
        rudder's surge floor, and a PD force along the path normal,
        ``F = -(Kp e + Kd e_dot)``, given in {b}.
        """
        psi_d = g["psi_d"]
        n_cmd, psi_r, _ = self.heading.step(psi_d, psi, r, dt, self._integrate)
        x_cmd, _ = self.speed.step(g["U_d"], u, dt, self._integrate)
        dpsi = psi - self._ang[g["wp_index"] - 1]
        sd, cd = math.sin(dpsi), math.cos(dpsi)
        e_dot = u * sd + v * cd                     # rate of the cross-track error [m/s]
        f = -(self.handover_kp * g["cross_track_m"] + self.handover_kd * e_dot)
        f = min(max(f, -self.handover_force_max), self.handover_force_max)
        nan3 = _NAN3.copy()
        return {"tau": np.array((x_cmd + f * sd, f * cd, n_cmd)),
                "alloc_mode": _DP,
                "mode": _PATH_FOLLOWING, "psi_d": psi_d, "psi_ref": psi_r,
                "U_d": g["U_d"], "cross_track_m": g["cross_track_m"], "wp_index": g["wp_index"],
                "waypoints_reached": g["waypoints_reached"], "finished": False,
                "station": nan3, "eta_ref": nan3}

    def _hold(self, t, dt, eta, nu, wind=None):
        """Station keeping; ``eta``, ``nu``: lists of 3 floats."""
        dp = self.dp
        if dp.setpoint is None:
            raise RuntimeError("DPController.step called before set_setpoint")
        tau, eta_ref, _, _ = dp._step(dt, eta, nu, self._integrate, wind)
        sp = dp.setpoint
        if self._station[0] is not sp:        # the set-point as an array, copied out per step
            self._station = (sp, np.array(sp))
        g = self._last_los
        return {"tau": np.array(tau), "alloc_mode": _DP,
                "mode": _STATION_KEEPING,
                "psi_d": sp[2], "psi_ref": eta_ref[2], "U_d": 0.0,
                "cross_track_m": math.nan,
                "wp_index": 0 if g is None else g["wp_index"],
                "waypoints_reached": 0 if g is None else g["waypoints_reached"],
                "finished": bool(g is not None and g["finished"]),
                "station": self._station[1].copy(), "eta_ref": np.array(eta_ref)}
