"""Motion controllers: reference models, heading and surge-speed autopilots, DP.

All gains come from the vessel's parameter object by pole placement on the
linear part of the model, never typed in twice.

Pole placement (Fossen 2021, ch. 15.3). For one degree of freedom
``m x_dd + d x_d = tau`` and the PID law
``tau = -Kp e - Kd e_d - Ki int(e)`` with closed-loop natural frequency
omega_n and relative damping zeta:

    Kp = m omega_n^2,     Kd = 2 zeta omega_n m - d,     Ki = (omega_n / 10) Kp.

The closed-loop bandwidth omega_b (the -3 dB frequency of the PD part) relates
to omega_n by

    omega_n = omega_b / sqrt(1 - 2 zeta^2 + sqrt(4 zeta^4 - 4 zeta^2 + 2)),

i.e. omega_n = 1.554 omega_b for zeta = 1. The speed loop (first order,
``m u_d + d u = X``) uses the PI law ``Kp = 2 zeta omega_n m - d``,
``Ki = m omega_n^2``. The DP controller applies the same rules with the full
mass matrix M and the linear damping matrix D_L:
``Kp = M Omega^2``, ``Kd = 2 M Z Omega - D_L``, which makes the linearised
closed loop ``M (e_dd + 2 Z Omega e_d + Omega^2 e) = 0`` exactly.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vessel_model import VesselParams, wrap_angle
from vessel_model.config import as_array, as_float
from vessel_model.dynamics import hull_derivatives, hull_vector

__all__ = ["LoopDesign", "ReferenceDesign", "natural_frequency", "pid_gains", "pi_speed_gains",
           "linear_damping", "wrench_capacity", "ReferenceModel3", "HeadingController",
           "SurgeSpeedController", "DPController", "DPDesign"]


def natural_frequency(bandwidth: float, damping: float) -> float:
    """Natural frequency omega_n [rad/s] of a 2nd-order loop with bandwidth omega_b [rad/s]."""
    z2 = damping * damping
    return bandwidth / math.sqrt(1.0 - 2.0 * z2 + math.sqrt(4.0 * z2 * z2 - 4.0 * z2 + 2.0))


@dataclass(frozen=True)
class LoopDesign:
    """Closed-loop specification of one degree of freedom.

    Attributes
    ----------
    bandwidth_rad_s : float
        Closed-loop bandwidth omega_b [rad/s].
    damping : float
        Relative damping zeta [-].
    integral_ratio : float
        Ki = integral_ratio * omega_n * Kp (Fossen's rule of thumb: 0.1).
    """

    bandwidth_rad_s: float
    damping: float = 1.0
    integral_ratio: float = 0.1

    def __post_init__(self):
        as_float(self.bandwidth_rad_s, "bandwidth_rad_s", positive=True)
        as_float(self.damping, "damping", positive=True)
        as_float(self.integral_ratio, "integral_ratio", min_value=0.0)

    @property
    def omega_n(self) -> float:
        """Natural frequency [rad/s]."""
        return natural_frequency(self.bandwidth_rad_s, self.damping)


@dataclass(frozen=True)
class ReferenceDesign:
    """Third-order reference model (low-pass cascade with saturations).

    Attributes
    ----------
    omega_rad_s : float
        Natural frequency [rad/s].
    damping : float
        Relative damping [-].
    rate_max : float
        Saturation of the reference velocity [m/s or rad/s].
    accel_max : float
        Saturation of the reference acceleration [m/s^2 or rad/s^2].
    """

    omega_rad_s: float
    damping: float = 1.0
    rate_max: float = math.inf
    accel_max: float = math.inf


def pid_gains(m: float, d: float, design: LoopDesign) -> tuple[float, float, float]:
    """PID gains (Kp, Ki, Kd) for ``m x_dd + d x_d = tau`` by pole placement."""
    w = design.omega_n
    kp = m * w * w
    kd = max(2.0 * design.damping * w * m - d, 0.0)
    ki = design.integral_ratio * w * kp
    return kp, ki, kd


def pi_speed_gains(m: float, d: float, design: LoopDesign) -> tuple[float, float]:
    """PI gains (Kp, Ki) for the first-order speed loop ``m u_d + d u = X``."""
    w = design.omega_n
    return max(2.0 * design.damping * w * m - d, 0.0), m * w * w


def linear_damping(params: VesselParams) -> np.ndarray:
    """Linear damping matrix D_L, shape (3, 3), from the hull parameters.

    ``D_L = [[-Xu, 0, 0], [0, -Yv, -Yr], [0, -Nv, -Nr]]`` (the model's D(nu) at
    nu = 0; checked against ``Vessel.linearize`` in the tests).
    """
    h = params.hull
    return np.array([[-h.Xu, 0.0, 0.0], [0.0, -h.Yv, -h.Yr], [0.0, -h.Nv, -h.Nr]])


def wrench_capacity(params: VesselParams) -> np.ndarray:
    """Largest |X|, |Y| [N] and |N| [N m] the thrusters can give alone, shape (3,).

    Each thruster at its allocation bound ``thrust_max_n``, all aligned with
    the axis (for the moment: perpendicular to its lever arm).
    """
    tp = params.thrusters
    fmax = tp.thrust_max_n
    arms = np.hypot(tp.positions[:, 0], tp.positions[:, 1])
    return np.array([tp.n * fmax, tp.n * fmax, fmax * float(arms.sum())])


class ReferenceModel3:
    """Third-order reference model for one channel (scalar, plain floats).

    ``x_ddd = w^3 (r - x) - (2 z + 1) w^2 x_d - (2 z + 1) w x_dd``, the cascade
    of a first-order and a critically/under-damped second-order low-pass
    filter (Fossen 2021, eq. 12.11), integrated with semi-implicit Euler, with
    the rate and acceleration saturated. For an angle channel (``angle=True``)
    the error ``r - x`` is wrapped so the reference turns the short way.
    """

    def __init__(self, design: ReferenceDesign, angle: bool = False):
        self._w = float(design.omega_rad_s)
        self._z = float(design.damping)
        self._gains()
        self.rate_max = float(design.rate_max)
        self.accel_max = float(design.accel_max)
        self.angle = angle
        self.x = 0.0
        self.v = 0.0
        self.a = 0.0

    def _gains(self) -> None:
        # the jerk's coefficients, grouped as in w * w * w * err - (2 z + 1) * w * w * v - (2 z + 1) * w * a
        w, z = self._w, self._z
        self._k = (w * w * w, (2 * z + 1) * w * w, (2 * z + 1) * w)

    @property
    def w(self) -> float:
        """Natural frequency [rad/s]."""
        return self._w

    @w.setter
    def w(self, value: float) -> None:
        self._w = float(value)
        self._gains()

    @property
    def z(self) -> float:
        """Relative damping [-]."""
        return self._z

    @z.setter
    def z(self, value: float) -> None:
        self._z = float(value)
        self._gains()

    def reset(self, x: float, v: float = 0.0, a: float = 0.0) -> None:
        """Start the reference at position ``x``, rate ``v`` and acceleration ``a``."""
        self.x, self.v, self.a = float(x), float(v), float(a)
        if self.angle:
            self.x = wrap_angle(self.x)

    def step(self, r: float, dt: float) -> tuple[float, float, float]:
        """Advance by ``dt`` towards target ``r``; returns (x, x_d, x_dd)."""
        k3, k2, k1 = self._k
        err = r - self.x
        if self.angle:
            err = wrap_angle(err)
        a = self.a
        a = a + dt * (k3 * err - k2 * self.v - k1 * a)
        # min(max(a, -lim), lim), spelled out (same comparisons, so the same result)
        lim = self.accel_max
        if -lim > a:
            a = -lim
        if lim < a:
            a = lim
        v = self.v + dt * a
        lim = self.rate_max
        if v > lim or v < -lim:
            v = min(max(v, -lim), lim)
            a = 0.0 if (v > 0) == (a > 0) else a
        x = self.x + dt * v
        if self.angle:
            x = wrap_angle(x)
        self.x, self.v, self.a = x, v, a
        return x, v, a


_F64 = np.dtype(np.float64)


def floats3(a):
    """The first three entries of ``a`` as Python floats (a float64 vector of 3 in one call)."""
    if type(a) is np.ndarray and a.dtype is _F64 and a.shape == (3,):
        return a.tolist()
    return [float(a[0]), float(a[1]), float(a[2])]


def _clamp(x: float, lim: float) -> float:
    return min(max(x, -lim), lim)


class HeadingController:
    """Heading autopilot: reference model + PID with model feedforward.

    ``N = m33 r_r_dot + d33 r_r - Kp e_psi - Kd (r - r_r) - Ki int(e_psi)``
    with e_psi = wrap(psi - psi_r). Integral anti-windup: the integral is
    clamped so its share of the moment stays within ``integral_share`` of the
    moment capacity, and it stops integrating while the output saturates.

    Parameters
    ----------
    params : VesselParams
        Source of m33, d33 = -Nr and the moment capacity.
    design : LoopDesign
        Closed-loop yaw specification.
    reference : ReferenceDesign
        Heading reference model (rate_max = turn-rate limit [rad/s]).
    moment_limit : float, optional
        Saturation of the commanded moment [N m]; default: 0.5 x the
        :func:`wrench_capacity` moment (transit allocation gives less than DP).
    """

    def __init__(self, params: VesselParams, design: LoopDesign, reference: ReferenceDesign,
                 moment_limit: float | None = None, integral_share: float = 0.3):
        h = params.hull
        self.m = h.m33
        self.d = -h.Nr
        self.kp, self.ki, self.kd = pid_gains(self.m, self.d, design)
        self.limit = float(moment_limit) if moment_limit is not None else 0.5 * float(wrench_capacity(params)[2])
        self.z_max = integral_share * self.limit / self.ki if self.ki > 0 else 0.0
        self.ref = ReferenceModel3(reference, angle=True)
        self.z = 0.0

    def reset(self, psi: float, r: float = 0.0, keep_integral: bool = False) -> None:
        """Start the reference at the current heading [rad] and turn rate [rad/s].

        ``keep_integral``: keep the integral state (a bias learnt before, e.g.
        a steady yaw moment of a current) instead of zeroing it; used to
        re-seed the loop when the autonomy takes command back.
        """
        self.ref.reset(psi, r)
        if not keep_integral:
            self.z = 0.0

    def step(self, psi_cmd: float, psi: float, r: float, dt: float,
             integrate: bool = True) -> tuple[float, float, float]:
        """Moment N [N m] towards ``psi_cmd``; returns (N, psi_r, r_r).

        ``integrate=False`` holds the integral (the moment is not applied as
        computed, e.g. while an operator has authority: no wind-up).
        """
        psi_r, r_r, a_r = self.ref.step(psi_cmd, dt)
        e = wrap_angle(psi - psi_r)
        de = r - r_r
        u_ff = self.m * a_r + self.d * r_r
        n_cmd = u_ff - self.kp * e - self.kd * de - self.ki * self.z
        lim = self.limit                        # _clamp(n_cmd, lim) spelled out
        sat = -lim if -lim > n_cmd else n_cmd
        if lim < sat:
            sat = lim
        if integrate and (sat == n_cmd or (n_cmd > 0) == (e > 0)):   # integrate unless it deepens saturation
            self.z = _clamp(self.z + dt * e, self.z_max)
        return sat, psi_r, r_r


class SurgeSpeedController:
    """Surge speed controller: rate-limited speed reference, model feedforward, PI.

    ``X = m11 u_r_dot + d11(u_r) u_r + Kp (u_r - u) + Ki int(u_r - u)`` where
    the steady term d11(u_r) u_r is evaluated with the model's own
    :func:`~vessel_model.dynamics.hull_derivatives` (pure surge, no current),
    so it always matches the plant's damping.

    Parameters
    ----------
    params : VesselParams
    design : LoopDesign
        Speed-loop specification (first order).
    accel_max : float
        Rate limit of the speed reference [m/s^2].
    force_limit : float, optional
        Saturation of the commanded surge force [N]; default half the
        :func:`wrench_capacity` X.
    """

    def __init__(self, params: VesselParams, design: LoopDesign, accel_max: float = 0.05,
                 force_limit: float | None = None, integral_share: float = 0.3):
        h = params.hull
        self.m = h.m11
        self.d = -h.Xu
        self.p = tuple(hull_vector(h).tolist())
        self.kp, self.ki = pi_speed_gains(self.m, self.d, design)
        self.accel_max = float(accel_max)
        self.limit = float(force_limit) if force_limit is not None else 0.5 * float(wrench_capacity(params)[0])
        self.z_max = integral_share * self.limit / self.ki if self.ki > 0 else 0.0
        self.u_r = 0.0
        self.z = 0.0
        self._steady = None        # (u, m, p, force) of the last steady_force

    def reset(self, u: float, keep_integral: bool = False) -> None:
        """Start the speed reference at the current surge speed [m/s] (``keep_integral`` as for the heading)."""
        self.u_r = float(u)
        if not keep_integral:
            self.z = 0.0

    def steady_force(self, u: float) -> float:
        """Surge force [N] that holds speed ``u`` [m/s] in calm water: d11(u) u."""
        last = self._steady
        # the last value again for the same (non-zero: the sign of a zero matters) speed and model; the
        # speed reference stays constant along a leg
        if last is not None and u == last[0] and u != 0.0 and self.m is last[1] and self.p is last[2]:
            return last[3]
        xd = hull_derivatives((0.0, 0.0, 0.0, u, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0), self.p)
        f = -self.m * float(xd[3])
        self._steady = (u, self.m, self.p, f)
        return f

    def step(self, u_cmd: float, u: float, dt: float, integrate: bool = True) -> tuple[float, float]:
        """Surge force X [N] towards speed ``u_cmd`` [m/s]; returns (X, u_r) (``integrate`` as for the heading)."""
        lim = self.accel_max * dt               # du = _clamp(u_cmd - u_r, lim) spelled out
        du = u_cmd - self.u_r
        du = -lim if -lim > du else du
        if lim < du:
            du = lim
        self.u_r += du
        a_r = du / dt if dt > 0 else 0.0
        e = self.u_r - u
        x_cmd = self.m * a_r + self.steady_force(self.u_r) + self.kp * e + self.ki * self.z
        lim = self.limit
        sat = -lim if -lim > x_cmd else x_cmd
        if lim < sat:
            sat = lim
        if integrate and (sat == x_cmd or (x_cmd > 0) != (e > 0)):
            self.z = _clamp(self.z + dt * e, self.z_max)
        return sat, self.u_r


@dataclass(frozen=True)
class DPDesign:
    """Specification of the DP controller.

    Attributes
    ----------
    surge, sway, yaw : LoopDesign
        Closed-loop specification per body axis.
    reference : ReferenceDesign
        Position reference model (rate_max [m/s], accel_max [m/s^2]).
    heading_reference : ReferenceDesign
        Heading reference model (rate_max [rad/s], accel_max [rad/s^2]).
    wrench_share : float
        Commanded wrench saturation as a share of :func:`wrench_capacity`.
    integral_share : float
        Largest share of the saturation the integral may hold (anti-windup).
    wind_feedforward : bool
        Add the wind wrench estimated from the measured wind to the command:
        ``tau_ff = -wind_load(psi_hat, u_hat, v_hat, V_meas, from_meas)``
        (:func:`vessel_model.wind.wind_load`, the model the plant uses,
        with ``params.wind``), before the saturation. Needs ``"wind"`` in
        the step inputs; without it nothing is added.
    """

    surge: LoopDesign = LoopDesign(0.15)
    sway: LoopDesign = LoopDesign(0.15)
    yaw: LoopDesign = LoopDesign(0.2)
    reference: ReferenceDesign = ReferenceDesign(0.2, 1.0, rate_max=0.4, accel_max=0.05)
    heading_reference: ReferenceDesign = ReferenceDesign(0.25, 1.0, rate_max=math.radians(6.0),
                                                        accel_max=math.radians(1.0))
    wrench_share: float = 0.8
    integral_share: float = 0.3
    wind_feedforward: bool = False

    def with_bandwidth(self, bandwidth_rad_s: float) -> "DPDesign":
        """The same design with every axis at closed-loop bandwidth ``bandwidth_rad_s``."""
        import dataclasses
        b = as_float(bandwidth_rad_s, "bandwidth", positive=True)
        return dataclasses.replace(self, surge=dataclasses.replace(self.surge, bandwidth_rad_s=b),
                                   sway=dataclasses.replace(self.sway, bandwidth_rad_s=b),
                                   yaw=dataclasses.replace(self.yaw, bandwidth_rad_s=b))


class DPController:
    """Dynamic positioning: 3rd-order reference model + body-frame PID with feedforward.

    With the reference (eta_r, eta_r_dot, eta_r_ddot) in {n}, the errors in {b}
    are ``e = [R(psi)^T (p - p_r), wrap(psi - psi_r)]``,
    ``e_d = nu - nu_r`` with ``nu_r = [R(psi)^T p_r_dot, psi_r_dot]``, and

        tau = M nu_r_dot + D_L nu_r - Kp e - Kd e_d - Ki z,    z_dot = e,

    with Kp, Kd, Ki from :func:`pid_gains` generalised to M and D_L (module
    docstring). The wrench is clamped to ``wrench_share`` x
    :func:`wrench_capacity`; a saturated axis stops integrating when its
    error would deepen the saturation, and the integral's contribution is
    limited to ``integral_share`` of the clamp (anti-windup).

    Parameters
    ----------
    params : VesselParams
    dt : float
        Control step [s] (only the default for ``step``).
    design : DPDesign, optional
    """

    def __init__(self, params: VesselParams, dt: float = 0.05, design: DPDesign | None = None):
        self.params = params
        self.dt = as_float(dt, "dt", positive=True)
        self.design = design if design is not None else DPDesign()
        d = self.design
        M = params.M
        DL = linear_damping(params)
        wn = np.array([d.surge.omega_n, d.sway.omega_n, d.yaw.omega_n])
        zeta = np.array([d.surge.damping, d.sway.damping, d.yaw.damping])
        ratio = np.array([d.surge.integral_ratio, d.sway.integral_ratio, d.yaw.integral_ratio])
        self.Kp = M @ np.diag(wn ** 2)
        self.Kd = 2.0 * M @ np.diag(zeta * wn) - DL
        self.Ki = self.Kp @ np.diag(ratio * wn)
        self.M, self.DL = M, DL
        self.tau_max = d.wrench_share * wrench_capacity(params)
        ki_diag = np.diag(self.Ki)
        self.z_max = np.where(ki_diag > 0, d.integral_share * self.tau_max / np.maximum(ki_diag, 1e-12), 0.0)
        for a in (self.M, self.DL, self.Kp, self.Kd, self.Ki, self.tau_max, self.z_max):
            a.setflags(write=False)       # the step runs on float copies of these (below)
        # per axis i: the rows i of M, D_L, Kp, Kd, Ki as one tuple of floats; and (tau_max, z_max)
        mats = [a.tolist() for a in (self.M, self.DL, self.Kp, self.Kd, self.Ki)]
        self._rows = tuple(tuple(x for m in mats for x in m[i]) for i in range(3))
        self._lims = (tuple(self.tau_max.tolist()), tuple(self.z_max.tolist()))
        self.ref = [ReferenceModel3(d.reference), ReferenceModel3(d.reference),
                    ReferenceModel3(d.heading_reference, angle=True)]
        self._z = [0.0, 0.0, 0.0]
        self.setpoint = None       # (north, east, psi)
        self._needs_reset = True
        self._w = None
        if d.wind_feedforward:
            if params.wind is None:
                raise ValueError(f"wind_feedforward: the vessel parameters ({params.source}) have no 'wind' "
                                 "section to estimate the wind wrench from")
            self._w = tuple(params.wind.vector().tolist())

    def set_setpoint(self, point_n, heading: float, eta=None, nu=None) -> None:
        """Hold ``point_n`` [north, east] [m] in {n} at ``heading`` [rad].

        If the current estimates ``eta`` (3,) and ``nu`` (3,) are given, the
        reference model starts there (no jump in the command); otherwise it
        starts at the first pose seen by :meth:`step`.
        """
        p = as_array(point_n, "point_n", (2,))
        self.setpoint = (float(p[0]), float(p[1]), wrap_angle(as_float(heading, "heading")))
        if eta is not None:
            self.reset_reference(eta, nu)
        else:
            self._needs_reset = True

    def reset_reference(self, eta, nu=None, keep_integral: bool = False) -> None:
        """Start the reference model at pose ``eta`` (3,) with body velocity ``nu`` (3,).

        ``keep_integral``: keep the integral state (re-seeding when the
        autonomy takes command back) instead of zeroing it.
        """
        eta = np.asarray(eta, dtype=float)
        nu = np.zeros(3) if nu is None else np.asarray(nu, dtype=float)
        c, s = math.cos(eta[2]), math.sin(eta[2])
        n_dot = c * nu[0] - s * nu[1]
        e_dot = s * nu[0] + c * nu[1]
        self.ref[0].reset(eta[0], n_dot)
        self.ref[1].reset(eta[1], e_dot)
        self.ref[2].reset(eta[2], nu[2])
        if not keep_integral:
            self._z = [0.0, 0.0, 0.0]
        self._needs_reset = False

    @property
    def z(self) -> np.ndarray:
        """The integral state (3,) [m s, m s, rad s] (a copy)."""
        return np.array(self._z)

    @z.setter
    def z(self, value) -> None:
        self._z = [float(v) for v in as_array(value, "z", (3,))]

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """One DP step.

        Parameters
        ----------
        inputs : dict
            ``"eta"`` (3,) estimated pose in {n} [m, m, rad], ``"nu"`` (3,)
            estimated body velocity [m/s, m/s, rad/s]; optional
            ``"integrate"`` (bool, default True): False holds the integral
            (the wrench is not applied as computed: no wind-up); optional
            ``"wind"`` (2,) measured wind (speed [m/s], compass direction it
            comes from [rad]), used by the wind feed-forward.

        Returns
        -------
        dict
            ``tau`` (3,) [N, N, N m] in {b}; ``eta_ref`` (3,) reference pose;
            ``error_b`` (3,) body-frame pose error [m, m, rad]; ``tau_ff``
            (3,) the wind feed-forward in ``tau`` (zeros when off).
        """
        if self.setpoint is None:
            raise RuntimeError("DPController.step called before set_setpoint")
        sat, eta_ref, e, tau_ff = self._step(dt, floats3(inputs["eta"]), floats3(inputs["nu"]),
                                             bool(inputs.get("integrate", True)), inputs.get("wind"))
        return {"tau": np.array(sat), "eta_ref": np.array(eta_ref), "error_b": np.array(e),
                "tau_ff": np.array(tau_ff)}

    def _step(self, dt: float, eta, nu, integrate: bool, wind):
        """:meth:`step` on floats: ``eta``, ``nu`` sequences of 3 Python floats; returns the tuples
        (tau, eta_ref, error_b, tau_ff). The caller checks that the set-point is set."""
        if self._needs_reset:
            self.reset_reference(eta, nu)
        sp = self.setpoint
        ref_n, ref_e, ref_psi = self.ref
        nr, nr_d, nr_dd = ref_n.step(sp[0], dt)
        er, er_d, er_dd = ref_e.step(sp[1], dt)
        pr, pr_d, pr_dd = ref_psi.step(sp[2], dt)
        pn, pe, psi = eta
        c, s = math.cos(psi), math.sin(psi)
        dn, de = pn - nr, pe - er
        e0, e1, e2 = c * dn + s * de, -s * dn + c * de, wrap_angle(psi - pr)
        b0, b1, b2 = c * nr_d + s * er_d, -s * nr_d + c * er_d, pr_d                  # nu_r
        a0, a1, a2 = c * nr_dd + s * er_dd, -s * nr_dd + c * er_dd, pr_dd             # nu_r_dot
        u, v, r = nu
        d0, d1, d2 = u - b0, v - b1, r - b2                                            # e_d
        z = self._z
        z0, z1, z2 = z
        # tau = M nu_r_dot + D_L nu_r - Kp e - Kd e_d - Ki z, row by row (each product summed left to right)
        row0, row1, row2 = self._rows
        m0, m1, m2, l0, l1, l2, p0, p1, p2, k0, k1, k2, i0, i1, i2 = row0
        t0 = ((m0 * a0 + m1 * a1 + m2 * a2) + (l0 * b0 + l1 * b1 + l2 * b2) - (p0 * e0 + p1 * e1 + p2 * e2)
              - (k0 * d0 + k1 * d1 + k2 * d2) - (i0 * z0 + i1 * z1 + i2 * z2))
        m0, m1, m2, l0, l1, l2, p0, p1, p2, k0, k1, k2, i0, i1, i2 = row1
        t1 = ((m0 * a0 + m1 * a1 + m2 * a2) + (l0 * b0 + l1 * b1 + l2 * b2) - (p0 * e0 + p1 * e1 + p2 * e2)
              - (k0 * d0 + k1 * d1 + k2 * d2) - (i0 * z0 + i1 * z1 + i2 * z2))
        m0, m1, m2, l0, l1, l2, p0, p1, p2, k0, k1, k2, i0, i1, i2 = row2
        t2 = ((m0 * a0 + m1 * a1 + m2 * a2) + (l0 * b0 + l1 * b1 + l2 * b2) - (p0 * e0 + p1 * e1 + p2 * e2)
              - (k0 * d0 + k1 * d1 + k2 * d2) - (i0 * z0 + i1 * z1 + i2 * z2))
        tau_ff = (0.0, 0.0, 0.0)
        if self._w is not None and wind is not None:
            from vessel_model.wind import wind_load
            w = wind_load(psi, u, v, float(wind[0]), float(wind[1]), self._w)
            tau_ff = (-float(w[0]), -float(w[1]), -float(w[2]))
            t0, t1, t2 = t0 + tau_ff[0], t1 + tau_ff[1], t2 + tau_ff[2]
        # saturation min(max(tau, -tau_max), tau_max) and anti-windup: integrate an axis unless it
        # saturates and its error pushes further; the integral stays within +-z_max (same comparisons
        # as min/max, spelled out)
        (lim0, lim1, lim2), (zl0, zl1, zl2) = self._lims
        s0 = -lim0 if -lim0 > t0 else t0
        if lim0 < s0:
            s0 = lim0
        s1 = -lim1 if -lim1 > t1 else t1
        if lim1 < s1:
            s1 = lim1
        s2 = -lim2 if -lim2 > t2 else t2
        if lim2 < s2:
            s2 = lim2
        if integrate and (s0 == t0 or (t0 > 0) == (e0 > 0)):
            z0 = z0 + dt * e0
        if integrate and (s1 == t1 or (t1 > 0) == (e1 > 0)):
            z1 = z1 + dt * e1
        if integrate and (s2 == t2 or (t2 > 0) == (e2 > 0)):
            z2 = z2 + dt * e2
        z0 = -zl0 if -zl0 > z0 else z0
        z[0] = zl0 if zl0 < z0 else z0
        z1 = -zl1 if -zl1 > z1 else z1
        z[1] = zl1 if zl1 < z1 else z1
        z2 = -zl2 if -zl2 > z2 else z2
        z[2] = zl2 if zl2 < z2 else z2
        return (s0, s1, s2), (nr, er, pr), (e0, e1, e2), tau_ff
