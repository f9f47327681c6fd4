"""Tuning tools: linear models of the plant and the DP loop with python-control.

The hull is linearised with CasADi (exact Jacobians of the one model in
:mod:`vessel_model.dynamics`), turned into a python-control state-space
model, and closed with the DP controller's PID gains per axis to report
gain/phase margins, bandwidth and step responses.

Model used for the DP loop (per body axis i, about rest, small heading
error, so the rotation R(psi) is the identity):

    plant      P_i(s) = 1 / (s (m_i s + d_i))     (position per force)
               from the linearised M^-1 and D_L of the 3-DOF model, with
               the first-order thruster lag 1 / (T s + 1) in series
    controller C_i(s) = Kp + Ki / s + Kd s / (T_f s + 1)
    closed loop T_i(s) = P_i (Kp + Ki / s) / (1 + P_i C_i)
               (the derivative acts on the measured velocity, not on the
               error, as in :class:`guidance.DPController`)

Margins are those of the loop L_i = C_i P_i broken at the plant input.

The full 6-state MIMO linear model (``hull_statespace``) is also returned
for inspection.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vessel_model import Vessel, VesselParams

from .controllers import DPController, DPDesign

__all__ = ["linearize_hull", "hull_statespace", "dp_axis_loops", "DPLoopReport", "analyse_dp", "transit_course_modes",
           "AXES"]

AXES = ("surge", "sway", "yaw")


def linearize_hull(vessel: Vessel, x0, tau0, current=None):
    """Jacobians (A, B) of the hull dynamics at (x0, tau0), shapes (6, 6), (6, 3).

    A thin alias of :meth:`vessel_model.Vessel.linearize` (CasADi Jacobians of
    :meth:`vessel_model.Vessel.casadi_function`), kept for the tuning API.
    """
    return vessel.linearize(x0, tau0, current)


def hull_statespace(params: VesselParams, x0=None, tau0=None):
    """python-control ``StateSpace`` of the hull linearised at (x0, tau0) (default: rest).

    States x = [N, E, psi, u, v, r], inputs tau = [X, Y, N], outputs eta = [N, E, psi].
    """
    import control
    vessel = Vessel(params)
    x0 = np.zeros(6) if x0 is None else np.asarray(x0, dtype=float)
    tau0 = np.zeros(3) if tau0 is None else np.asarray(tau0, dtype=float)
    A, B = linearize_hull(vessel, x0, tau0)
    C = np.hstack([np.eye(3), np.zeros((3, 3))])
    return control.ss(A, B, C, np.zeros((3, 3)), inputs=["X", "Y", "N"],
                      outputs=["north", "east", "psi"],
                      states=["north", "east", "psi", "u", "v", "r"])


def dp_axis_loops(params: VesselParams, design: DPDesign | None = None, derivative_filter_s: float = 0.5):
    """Per-axis plant, controller and loop transfer functions of the DP loop.

    Returns
    -------
    dict
        axis -> {"plant", "controller", "loop", "closed"} python-control
        ``TransferFunction`` objects (position per force; force per position
        error; L = C P; T = L / (1 + L)).
    """
    import control
    ss = hull_statespace(params)
    A = np.asarray(ss.A)
    B = np.asarray(ss.B)
    dp = DPController(params, design=design)
    T = params.thrusters.thrust_time_constant_s
    s = control.tf("s")
    out = {}
    for i, axis in enumerate(AXES):
        # Decoupled axis from the linearised model: nu_i' = A[3+i,3+i] nu_i + B[3+i,i] tau_i.
        a = A[3 + i, 3 + i]
        b = B[3 + i, i]
        plant = b / (s * (s - a)) / (T * s + 1)
        kp, ki, kd = dp.Kp[i, i], dp.Ki[i, i], dp.Kd[i, i]
        ctrl = kp + ki / s + kd * s / (derivative_filter_s * s + 1)
        loop = control.minreal(ctrl * plant, verbose=False)
        # The DP law differentiates the measurement, not the error (tau = ... - Kd (nu - nu_r)
        # with nu_r = 0 for a set-point step): T = P (Kp + Ki/s) / (1 + P C).
        closed = control.minreal(control.feedback(plant, ctrl) * (kp + ki / s), verbose=False)
        out[axis] = {"plant": plant, "controller": ctrl, "loop": loop,
                     "closed": closed, "gains": (kp, ki, kd)}
    return out


@dataclass(frozen=True)
class DPLoopReport:
    """Margins and step-response figures of one DP axis."""

    axis: str
    kp: float
    ki: float
    kd: float
    gain_margin_db: float
    phase_margin_deg: float
    crossover_rad_s: float
    bandwidth_rad_s: float
    rise_time_s: float
    settling_time_s: float
    overshoot_percent: float
    stable: bool

    def as_dict(self) -> dict:
        import dataclasses
        d = dataclasses.asdict(self)
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()}


def analyse_dp(params: VesselParams, design: DPDesign | None = None, t_final: float = 120.0):
    """Margins, bandwidth and step responses of each DP axis.

    Returns
    -------
    reports : list of DPLoopReport
    loops : dict
        As :func:`dp_axis_loops`, plus ``"step"`` (t, y) and ``"bode"``
        (omega, mag, phase) per axis for plotting.
    """
    import control
    loops = dp_axis_loops(params, design)
    reports = []
    # long enough for the slowest axis to settle (a 0.02 rad/s loop needs ~ 1000 s)
    slowest = min(getattr(design or DPDesign(), ax).bandwidth_rad_s for ax in ("surge", "sway", "yaw"))
    t_final = max(float(t_final), 40.0 / slowest)
    t = np.linspace(0.0, t_final, 2001)
    w = np.logspace(-3, 1, 400)
    for axis, lp in loops.items():
        gm, pm, wg, wc = control.margin(lp["loop"])
        closed = lp["closed"]
        stable = bool(np.all(np.real(control.poles(closed)) < 0))
        resp = control.step_response(closed, T=t)
        info = control.step_info(closed, T=t)
        try:
            bw = float(control.bandwidth(closed))
        except Exception:   # noqa: BLE001 - python-control raises for non-finite bandwidth
            bw = float("nan")
        mag, phase, omega = control.frequency_response(lp["loop"], w).magnitude.squeeze(), \
            control.frequency_response(lp["loop"], w).phase.squeeze(), w
        lp["step"] = (np.asarray(resp.time), np.asarray(resp.outputs).squeeze())
        lp["bode"] = (omega, np.asarray(mag), np.asarray(phase))
        kp, ki, kd = lp["gains"]
        reports.append(DPLoopReport(
            axis=axis, kp=float(kp), ki=float(ki), kd=float(kd),
            gain_margin_db=float(20 * np.log10(gm)) if np.isfinite(gm) and gm > 0 else float("inf"),
            phase_margin_deg=float(pm), crossover_rad_s=float(wc), bandwidth_rad_s=bw,
            rise_time_s=float(info["RiseTime"]), settling_time_s=float(info["SettlingTime"]),
            overshoot_percent=float(info["Overshoot"]), stable=stable))
    return reports, loops


def transit_course_modes(params: VesselParams, speed_m_s: float, design=None, dt: float = 0.05) -> np.ndarray:
    """Closed-loop modes [1/s] of straight-leg path following in transit at ``speed_m_s``, slowest first.

    The loop of :class:`guidance.MotionController` on a straight leg, linearised about the leg (course
    0, cross-track e = 0, surge ``speed_m_s`` held by the steady force): the sway-yaw part of the hull
    linearised with CasADi (:meth:`vessel_model.Vessel.linearize`), the thruster lag, the heading
    reference model (no saturation), the heading PID, LOS ``chi_d = -e / Delta``, the crab term
    ``-g v / U`` (g with ``crab_gain_schedule`` at the leg speed ``U``) and, on legs faster than the DP
    hand-over threshold, the transit sway PID (no saturation). States: e, psi, v, r, the reference
    (psi_r, r_r, a_r), the heading integral, the moment after the thruster lag and, with the sway
    loop, the sway force after the lag and the cross-track integral.

    Parameters
    ----------
    params : VesselParams
    speed_m_s : float
        Leg speed U [m/s] (> 0).
    design : MotionDesign, optional
        Default: ``MotionDesign()``.
    dt : float
        Control step [s] (only to build the controller).

    Returns
    -------
    ndarray, shape (11,) (or (9,) without the sway loop), complex
        Eigenvalues of the linearised closed loop, sorted by decreasing real part.
    """
    from vessel_model.config import as_float

    from .motion import MotionController, MotionDesign

    U = as_float(speed_m_s, "speed_m_s", positive=True)
    mc = MotionController(params, dt, design if design is not None else MotionDesign())
    d = mc.design
    A, B = Vessel(params).linearize(np.array([0.0, 0.0, 0.0, U, 0.0, 0.0]),
                                    np.array([mc.speed.steady_force(U), 0.0, 0.0]))
    a, bn, by = A[np.ix_([4, 5], [4, 5])], B[[4, 5], 2], B[[4, 5], 1]
    h = mc.heading
    ref = h.ref
    k3, k2, k1 = ref._k
    g = d.crab_gain if d.crab_compensation else 0.0
    if d.crab_gain_schedule and U > params.speeds.anomaly_m_s:
        g *= params.speeds.anomaly_m_s / U
    sway = d.transit_sway is not None and U > mc.handover_speed_max
    kpy, kiy, kdy = ((mc.transit_sway_kp, mc.transit_sway_ki, mc.transit_sway_kd) if sway else (0.0, 0.0, 0.0))
    T = params.thrusters.thrust_time_constant_s
    E, PSI, V, R, XR, VR, AR, ZI, NA, YA, ZE = range(11)
    M = np.zeros((11, 11))
    M[E, PSI], M[E, V] = U, 1.0                       # e_dot = U psi + v
    M[PSI, R] = 1.0
    M[V, [V, R]] = a[0]
    M[R, [V, R]] = a[1]
    M[V, NA], M[R, NA] = bn
    M[V, YA], M[R, YA] = by
    cmd = np.zeros(11)
    cmd[E], cmd[V] = -1.0 / d.lookahead_m, -g / U     # psi_d = -e / Delta - g v / U
    M[XR, VR], M[VR, AR] = 1.0, 1.0
    M[AR] = k3 * cmd
    M[AR, XR] -= k3
    M[AR, VR] -= k2
    M[AR, AR] -= k1
    M[ZI, PSI], M[ZI, XR] = 1.0, -1.0                 # heading integral of psi - psi_r
    n_cmd = np.zeros(11)                              # N = m a_r + d r_r - Kp (psi - psi_r) - Kd (r - r_r) - Ki z
    n_cmd[AR] += h.m
    n_cmd[VR] += h.d + h.kd
    n_cmd[PSI] -= h.kp
    n_cmd[XR] += h.kp
    n_cmd[R] -= h.kd
    n_cmd[ZI] -= h.ki
    M[NA] = n_cmd / T
    M[NA, NA] -= 1.0 / T
    y_cmd = np.zeros(11)                              # Y = -(Kp e + Kd e_dot) - Ki int(e)
    y_cmd[E], y_cmd[PSI], y_cmd[V], y_cmd[ZE] = -kpy, -kdy * U, -kdy, -kiy
    M[YA] = y_cmd / T
    M[YA, YA] -= 1.0 / T
    M[ZE, E] = 1.0
    if not sway:                                      # no sway loop: its force and integral are not states
        M = M[:YA, :YA]
    ev = np.linalg.eigvals(M)
    return ev[np.argsort(-ev.real, kind="stable")]
