"""3-DOF Fossen model of the hull and the azimuth thrusters, written once.

Every function here takes an ``ops`` namespace (``numpy`` or ``casadi``) so the
same lines evaluate fast on numpy arrays and build CasADi expressions for
Jacobians, code generation (the native FMU) and python-control linear models.

Model (Fossen 2021, ch. 6, 3-DOF manoeuvring model with irrotational current)::

    eta_dot = R(psi) nu
    M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r = tau,   nu_r = nu - R(psi)^T v_c
    (v_c constant in {n}  =>  nu_dot = nu_r_dot)

with eta = [N, E, psi], nu = [u, v, r], tau = [X, Y, N] and C, D as in
ARCHITECTURE.md. Thruster i at (x_i, y_i) in {b} with thrust f_i and azimuth
a_i (0 = pointing ahead, positive towards starboard) gives

    tau = sum_i f_i [cos a_i, sin a_i, x_i sin a_i - y_i cos a_i].

The hull parameter vector ``p`` has the layout :data:`HULL_PARAM_NAMES`.
"""
from __future__ import annotations

import math

import numpy as np

from .angles import wrap_upper
from .wind import wind_load

__all__ = ["HULL_PARAM_NAMES", "hull_vector", "hull_derivatives", "hull_wind_derivatives", "thrust_matrix",
           "thruster_wrench", "actuator_step", "rk4", "rk4_scalar"]

HULL_PARAM_NAMES = (
    "m11", "m22", "m23", "m32", "m33",
    "Xu", "Xuu", "Xuuu",
    "Yv", "Yvv", "Yvvv", "Yr", "Yrv", "Yvr", "Yrr",
    "Nv", "Nvv", "Nrv", "Nr", "Nvr", "Nrr", "Nrrr",
)


def hull_vector(hull) -> np.ndarray:
    """Flatten :class:`~vessel_model.params.HullParams` into ``p``, shape (22,)."""
    return np.array([getattr(hull, k) for k in HULL_PARAM_NAMES], dtype=float)


def _abs(ops, x):
    if ops is np:
        return np.abs(x)
    return ops.fabs(x)


def _vec(ops, *items):
    if ops is math:
        return tuple(items)
    if ops is np:
        return np.stack(np.broadcast_arrays(*items))
    return ops.vertcat(*items)


def hull_derivatives(x, tau, current, p, ops=math):
    """Time derivative of the hull state.

    Parameters
    ----------
    x : array, shape (6,)
        State [N, E, psi, u, v, r] [m, m, rad, m/s, m/s, rad/s]; eta in {n}, nu in {b}.
    tau : array, shape (3,)
        Generalised force [X, Y, N] in {b} [N, N, N m].
    current : array, shape (2,)
        Water velocity in {n} [m/s] (north, east components).
    p : array, shape (22,)
        Hull parameters in the order :data:`HULL_PARAM_NAMES`.
    ops : module
        ``math`` (fast path for one state of Python/numpy scalars; the
        default), ``numpy`` (element-wise over stacked states) or ``casadi``.

    Returns
    -------
    array, shape (6,)
        [N_dot, E_dot, psi_dot, u_dot, v_dot, r_dot] (a tuple of floats for
        ``ops=math``, an ndarray for numpy, an SX/MX column for casadi).
    """
    (m11, m22, m23, m32, m33, Xu, Xuu, Xuuu, Yv, Yvv, Yvvv, Yr, Yrv, Yvr, Yrr,
     Nv, Nvv, Nrv, Nr, Nvr, Nrr, Nrrr) = p if type(p) is tuple else [p[i] for i in range(22)]
    psi, u, v, r = x[2], x[3], x[4], x[5]
    c, s = ops.cos(psi), ops.sin(psi)
    # nu_r = nu - R(psi)^T v_c
    ur = u - (c * current[0] + s * current[1])
    vr = v - (-s * current[0] + c * current[1])
    if ops is math:
        au, av, ar = math.fabs(ur), math.fabs(vr), math.fabs(r)
    else:
        au, av, ar = _abs(ops, ur), _abs(ops, vr), _abs(ops, r)
    # D(nu_r) = D_L + D_NL
    d11 = -Xu - Xuu * au - Xuuu * ur * ur
    d22 = -Yv - Yvv * av - Yrv * ar - Yvvv * vr * vr
    d23 = -Yr - Yvr * av - Yrr * ar
    d32 = -Nv - Nvv * av - Nrv * ar
    d33 = -Nr - Nvr * av - Nrr * ar - Nrrr * r * r
    # C(nu_r): c13 = -m22 v - m23 r, c23 = m11 u, c31 = -c13, c32 = -c23
    c13 = -m22 * vr - m23 * r
    c23 = m11 * ur
    rhs0 = tau[0] - c13 * r - d11 * ur
    rhs1 = tau[1] - c23 * r - (d22 * vr + d23 * r)
    rhs2 = tau[2] - (-c13 * ur - c23 * vr) - (d32 * vr + d33 * r)
    # M^-1 for M = [[m11,0,0],[0,m22,m23],[0,m32,m33]] in closed form
    det = m22 * m33 - m23 * m32
    u_dot = rhs0 / m11
    v_dot = (m33 * rhs1 - m23 * rhs2) / det
    r_dot = (-m32 * rhs1 + m22 * rhs2) / det
    if ops is math:
        return (c * u - s * v, s * u + c * v, r, u_dot, v_dot, r_dot)
    return _vec(ops, c * u - s * v, s * u + c * v, r, u_dot, v_dot, r_dot)


def hull_wind_derivatives(x, tau, current, p, wind, w, ops=math):
    """:func:`hull_derivatives` with the wind load added to ``tau``.

    ``wind`` = (speed [m/s], from_rad [rad], compass direction the wind
    comes from); ``w`` the wind parameter vector
    (:meth:`vessel_model.wind.WindParams.vector`). The load is
    :func:`vessel_model.wind.wind_load` at the state's heading and velocity.
    """
    tw = wind_load(x[2], x[3], x[4], wind[0], wind[1], w, ops)
    return hull_derivatives(x, (tau[0] + tw[0], tau[1] + tw[1], tau[2] + tw[2]), current, p, ops)


def thrust_matrix(alpha, positions, ops=np):
    """Thrust configuration matrix B(alpha), shape (3, n): tau = B(alpha) f.

    Parameters
    ----------
    alpha : array, shape (n,)
        Azimuth angles [rad], 0 = pointing ahead.
    positions : array, shape (n, 2)
        Thruster positions in {b} [m].
    """
    positions = np.asarray(positions, dtype=float)
    ca, sa = ops.cos(alpha), ops.sin(alpha)
    lx, ly = positions[:, 0], positions[:, 1]
    if ops is np:
        return np.vstack([ca, sa, lx * sa - ly * ca])
    return ops.horzcat(*[ops.vertcat(ca[i], sa[i], lx[i] * sa[i] - ly[i] * ca[i])
                         for i in range(positions.shape[0])])


def thruster_wrench(f, alpha, positions, ops=np):
    """Generalised force [X, Y, N] produced by thrusts ``f`` at azimuths ``alpha``."""
    B = thrust_matrix(alpha, positions, ops)
    return B @ f if ops is np else ops.mtimes(B, f)


def actuator_step(f, alpha, f_cmd, alpha_cmd, dt, time_constant, rate_max,
                  f_lo, f_hi, ops=np):
    """Advance the thruster states over ``dt``.

    Thrust: first-order lag ``f_dot = (sat(f_cmd) - f) / T`` integrated exactly
    (``f += (f_cmd - f) (1 - exp(-dt/T))``), with the command saturated to the
    thrust curve [f_lo, f_hi]. Azimuth: moves along the shorter way towards
    the command at no more than ``rate_max``.

    Returns
    -------
    f_next, alpha_next : arrays, shape (n,)
    """
    if ops is np:
        fc = np.clip(f_cmd, f_lo, f_hi)
        k = 1.0 - np.exp(-dt / time_constant)
        err = wrap_upper(alpha_cmd - alpha)
        step = np.clip(err, -rate_max * dt, rate_max * dt)
        a_next = alpha + step
        return f + (fc - f) * k, wrap_upper(a_next)
    fc = ops.fmin(ops.fmax(f_cmd, f_lo), f_hi)
    k = 1.0 - ops.exp(-dt / time_constant)
    err = wrap_upper(alpha_cmd - alpha, ops)
    step = ops.fmin(ops.fmax(err, -rate_max * dt), rate_max * dt)
    a_next = alpha + step
    return f + (fc - f) * k, wrap_upper(a_next, ops)


def rk4_scalar(fun, x, dt, *args):
    """:func:`rk4` on tuples of Python floats (``fun`` returns a tuple): the fast path for one state."""
    h2 = 0.5 * dt
    k1 = fun(x, *args)
    k2 = fun(tuple(a + h2 * b for a, b in zip(x, k1)), *args)
    k3 = fun(tuple(a + h2 * b for a, b in zip(x, k2)), *args)
    k4 = fun(tuple(a + dt * b for a, b in zip(x, k3)), *args)
    h6 = dt / 6.0
    return tuple(a + h6 * (b + 2.0 * c + 2.0 * d + e) for a, b, c, d, e in zip(x, k1, k2, k3, k4))


def rk4(fun, x, dt, *args):
    """One classical Runge-Kutta step of ``x_dot = fun(x, *args)`` (args held constant)."""
    k1 = fun(x, *args)
    k2 = fun(x + 0.5 * dt * k1, *args)
    k3 = fun(x + 0.5 * dt * k2, *args)
    k4 = fun(x + dt * k3, *args)
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
