"""The vessel: hull dynamics, thruster dynamics and the plant core.

:class:`Vessel` is the hull alone (generalised force in, state out).
:class:`Plant` is the block the closed loop and the FMUs step: thrust and
azimuth commands in, state and achieved thrusts out.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .angles import wrap_angle, wrap_upper
from .config import as_array
from .dynamics import (actuator_step, hull_derivatives, hull_vector, hull_wind_derivatives, rk4, rk4_scalar,
                       thruster_wrench)
from .params import VesselParams, milliampere

__all__ = ["Vessel", "Plant", "PlantState", "casadi_plant_step"]

_cos, _sin = math.cos, math.sin


def _wrench_loop(f, alpha, arms) -> tuple:
    """:func:`~vessel_model.dynamics.thruster_wrench` on lists of floats (thrusts, azimuths, ``(x, y)`` arms)
    as ``(X, Y, N)``: per axis the sum over the thrusters in their order, from 0.0."""
    X = Y = N = 0.0
    for fi, ai, (lx, ly) in zip(f, alpha, arms):
        c, s = _cos(ai), _sin(ai)
        X += c * fi
        Y += s * fi
        N += (lx * s - ly * c) * fi
    return X, Y, N


def _wrench4(f, alpha, arms) -> tuple:
    """:func:`_wrench_loop` written out for four thrusters (the same operations in the same order: each axis
    summed from 0.0, thruster by thruster)."""
    f0, f1, f2, f3 = f
    q0, q1, q2, q3 = alpha
    (a0, b0), (a1, b1), (a2, b2), (a3, b3) = arms
    c0, s0, c1, s1 = _cos(q0), _sin(q0), _cos(q1), _sin(q1)
    c2, s2, c3, s3 = _cos(q2), _sin(q2), _cos(q3), _sin(q3)
    return (0.0 + c0 * f0 + c1 * f1 + c2 * f2 + c3 * f3,
            0.0 + s0 * f0 + s1 * f1 + s2 * f2 + s3 * f3,
            0.0 + (a0 * s0 - b0 * c0) * f0 + (a1 * s1 - b1 * c1) * f1 + (a2 * s2 - b2 * c2) * f2
            + (a3 * s3 - b3 * c3) * f3)


def _state(x) -> np.ndarray:
    return as_array(x, "x", (6,))


class Vessel:
    """3-DOF hull model of one vessel.

    Parameters
    ----------
    params : VesselParams, optional
        Parameter set; the default is :func:`~vessel_model.milliampere`.
    current : array_like, shape (2,), optional
        Default water velocity in {n} [m/s] (north, east); zero if omitted.
    """

    def __init__(self, params: VesselParams | None = None, current=None):
        self.params = params if params is not None else milliampere()
        self.p = hull_vector(self.params.hull)
        self._p = tuple(self.p.tolist())  # fast scalar access in the math path
        self.current = np.zeros(2) if current is None else as_array(current, "current", (2,))
        wp = self.params.wind
        self.w = None if wp is None else wp.vector()
        self._w = None if wp is None else tuple(self.w.tolist())
        self._casadi = None

    def derivatives(self, x, tau, current=None) -> np.ndarray:
        """State derivative, shape (6,), for state ``x`` = [N, E, psi, u, v, r] and
        generalised force ``tau`` = [X, Y, N] [N, N, N m]."""
        vc = self.current if current is None else current
        return np.array(hull_derivatives(tuple(map(float, x)), tuple(map(float, tau)),
                                         tuple(map(float, vc)), self._p))

    def step(self, x, tau, dt, current=None, wind=None) -> np.ndarray:
        """One RK4 step of length ``dt`` [s] with ``tau`` held; psi wrapped to [-pi, pi).

        ``wind`` (optional): (speed [m/s], from_rad [rad]) held over the step;
        its load (:func:`vessel_model.wind.wind_load`) is added to ``tau``
        at every RK4 stage. Needs the ``wind`` section of the parameters.
        """
        vc = self.current if current is None else current
        if wind is not None and float(wind[0]) != 0.0:
            if self._w is None:
                raise ValueError(f"wind given but the vessel parameters ({self.params.source}) have no "
                                 "'wind' section (projected areas and coefficients)")
            x_next = np.array(rk4_scalar(hull_wind_derivatives, tuple(map(float, x)), float(dt),
                                         tuple(map(float, tau)), tuple(map(float, vc)), self._p,
                                         (float(wind[0]), float(wind[1])), self._w))
            x_next[2] = wrap_angle(x_next[2])
            return x_next
        x_next = np.array(rk4_scalar(hull_derivatives, tuple(map(float, x)), float(dt),
                                     tuple(map(float, tau)), tuple(map(float, vc)), self._p))
        x_next[2] = wrap_angle(x_next[2])
        return x_next

    def casadi_function(self):
        """CasADi ``Function('f', [x(6), tau(3), current(2), p(22)], [x_dot(6)])``."""
        if self._casadi is None:
            import casadi as ca
            x = ca.SX.sym("x", 6)
            tau = ca.SX.sym("tau", 3)
            vc = ca.SX.sym("current", 2)
            p = ca.SX.sym("p", 22)
            self._casadi = ca.Function("vessel_f", [x, tau, vc, p],
                                       [hull_derivatives(x, tau, vc, p, ops=ca)],
                                       ["x", "tau", "current", "p"], ["x_dot"])
        return self._casadi

    def linearize(self, x0, tau0, current=None):
        """Jacobians (A, B) of the hull dynamics at (x0, tau0), shapes (6, 6) and (6, 3)."""
        import casadi as ca
        f = self.casadi_function()
        x = ca.SX.sym("x", 6)
        tau = ca.SX.sym("tau", 3)
        vc = self.current if current is None else np.asarray(current, dtype=float)
        expr = f(x, tau, vc, self.p)
        jac = ca.Function("vessel_jacobians", [x, tau], [ca.jacobian(expr, x), ca.jacobian(expr, tau)])
        A, B = jac(_state(x0), as_array(tau0, "tau0", (3,)))
        return np.array(A), np.array(B)

    def steady_surge_speed(self, X: float) -> float:
        """Steady surge speed [m/s] under a pure surge force X [N] (solves X = d11(u) u)."""
        # with w = |u|: |X| = (-Xu - Xuu w - Xuuu w^2) w for either sign of X
        h = self.params.hull
        if X == 0.0:
            return 0.0
        roots = np.roots([-h.Xuuu, -h.Xuu, -h.Xu, -abs(X)])
        real = [r.real for r in roots if abs(r.imag) < 1e-9 and r.real >= 0]
        return float(np.sign(X) * min(real))


@dataclass
class PlantState:
    """Plant state: hull state ``x`` (6,), thrusts ``f`` (n,) [N], azimuths ``alpha`` (n,) [rad]."""

    x: np.ndarray
    f: np.ndarray
    alpha: np.ndarray

    def copy(self) -> "PlantState":
        return PlantState(self.x.copy(), self.f.copy(), self.alpha.copy())


class Plant:
    """Hull + thrusters: the pure core behind the closed loop and the plant FMUs.

    ``step(t, dt, inputs)`` takes ``inputs = {"f_cmd": (n,), "alpha_cmd": (n,)}``
    and optionally ``"current": (2,)`` (water velocity in {n} [m/s]) and
    ``"wind": (2,)`` (speed [m/s], compass direction it comes from [rad];
    needs ``params.wind``), both held over the step. Per step:
    the actuators move first (:func:`~vessel_model.dynamics.actuator_step`),
    then the hull is integrated with RK4 over ``n_sub`` sub-steps holding the
    achieved wrench.

    Parameters
    ----------
    backend : {"casadi", "numpy"}
        ``"casadi"`` (default) runs :func:`casadi_plant_step` through CasADi's
        zero-copy buffer interface (about 10x faster per call); ``"numpy"``
        runs the same equations on Python floats. Both evaluate the functions
        of :mod:`vessel_model.dynamics` and agree to round-off.
    compiled : {"auto", "on", "off"}
        With the ``casadi`` backend: run the step as machine code
        (:mod:`vessel_model.compiled`, the same numbers), when a C compiler is
        there (``"auto"``; the reason otherwise in :attr:`compiled_note`),
        or an error (``"on"``), or never (``"off"``).
    """

    def __init__(self, params: VesselParams | None = None, x0=None, current=None,
                 alpha0=None, n_sub: int = 1, backend: str = "casadi", compiled: str = "auto"):
        if backend not in ("casadi", "numpy"):
            raise ValueError(f"unrecognized backend {backend!r}; expected 'casadi' or 'numpy'")
        if compiled not in ("auto", "on", "off"):
            raise ValueError(f"compiled: expected 'auto', 'on' or 'off', got {compiled!r}")
        self.compiled = compiled
        self.compiled_note = "off (numpy backend)"
        self.vessel = Vessel(params, current)
        self.params = self.vessel.params
        tp = self.params.thrusters
        n = tp.n
        self.n_sub = int(n_sub)
        if self.n_sub < 1:
            raise ValueError(f"n_sub must be >= 1, got {n_sub}")
        self.backend = backend
        self.state = PlantState(
            x=np.zeros(6) if x0 is None else _state(x0).copy(),
            f=np.zeros(n),
            alpha=np.zeros(n) if alpha0 is None else as_array(alpha0, "alpha0", (n,)).copy(),
        )
        self._positions = tp.positions
        self._arms = tuple((float(px), float(py)) for px, py in np.asarray(tp.positions, dtype=float))
        self._wrench_sum = _wrench4 if n == 4 else _wrench_loop  # (f, alpha, arms) -> (X, Y, N)
        self._act = (tp.thrust_time_constant_s, tp.azimuth_rate_max_rad_s,
                     tp.thrust_curve_min_n, tp.thrust_curve_max_n)
        self._tau = thruster_wrench(self.state.f, self.state.alpha, self._positions)
        if backend == "casadi":
            self._setup_casadi(n)

    def _setup_casadi(self, n: int) -> None:
        self._has_wind = self.params.wind is not None
        fun, self.compiled_note = _plant_step_function(self.params, self.n_sub, self._has_wind, self.compiled)
        self._fun = fun  # keep the Function alive for the buffer
        self._buf, self._trigger = fun.buffer()
        self._in = [np.zeros(6), np.zeros(n), np.zeros(n), np.zeros(n), np.zeros(n),
                    self.vessel.current.copy(), self.vessel.p.copy(), np.zeros(1)]
        if self._has_wind:
            self._in.append(np.zeros(2))
        self._res = [np.zeros(6), np.zeros(n), np.zeros(n)]
        self._tau_buf = np.zeros(3)
        for i, a in enumerate(self._in):
            self._buf.set_arg(i, memoryview(a))
        # the step's buffers by name (the per-step path reads attributes, not list items)
        (self._x_in, self._f_in, self._alpha_in, self._f_cmd_in, self._alpha_cmd_in, self._current_in, _,
         self._dt_in) = self._in[:8]
        self._wind_in = self._in[8] if self._has_wind else None
        for i, a in enumerate(self._res):
            self._buf.set_res(i, memoryview(a))

    def outputs(self) -> dict:
        """Current outputs: ``x`` (6,), ``f`` (n,) [N], ``alpha`` (n,) [rad], ``tau`` (3,) achieved wrench."""
        return {"x": self.state.x.copy(), "f": self.state.f.copy(),
                "alpha": self.state.alpha.copy(), "tau": self._tau.copy()}

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Advance the plant by ``dt`` [s]; returns :meth:`outputs` after the step."""
        s = self.state
        current = inputs.get("current")
        wind = inputs.get("wind")
        if wind is not None and self.vessel.w is None and float(wind[0]) != 0.0:
            raise ValueError(f"wind given but the vessel parameters ({self.params.source}) have no "
                             "'wind' section (projected areas and coefficients)")
        if self.backend == "casadi":
            # (``a[...] = b`` is ``a[:] = b`` for these 1-d buffers, the same check of b's shape, at half the cost)
            self._x_in[...] = s.x
            self._f_in[...] = s.f
            self._alpha_in[...] = s.alpha
            self._f_cmd_in[...] = inputs["f_cmd"]
            self._alpha_cmd_in[...] = inputs["alpha_cmd"]
            self._current_in[...] = self.vessel.current if current is None else current
            self._dt_in[0] = dt
            if self._has_wind:
                self._wind_in[...] = 0.0 if wind is None else wind
            self._trigger()
            x, f, alpha = self._res
            xs = x.copy()
            xs[2] = wrap_angle(xs.item(2))
            s.x, s.f, s.alpha = xs, f.copy(), alpha.copy()
            tau = self._tau = self._tau_buf  # the achieved wrench, written in place (outputs() copies it)
            tau[0], tau[1], tau[2] = self._wrench_sum(f.tolist(), alpha.tolist(), self._arms)
            return self.outputs()
        s.f, s.alpha = actuator_step(s.f, s.alpha, np.asarray(inputs["f_cmd"], dtype=float),
                                     np.asarray(inputs["alpha_cmd"], dtype=float), dt, *self._act)
        tau = self._tau = thruster_wrench(s.f, s.alpha, self._positions)
        h = dt / self.n_sub
        for _ in range(self.n_sub):
            s.x = self.vessel.step(s.x, tau, h, current, wind)
        return self.outputs()


_STEP_FUNCTIONS: dict = {}


def _plant_step_function(params: VesselParams, n_sub: int, wind: bool, compiled: str = "off"):
    """``(Function, note)``: :func:`casadi_plant_step`, built once per process for each set of its constants.

    The hull parameters are an input of the Function; what it holds as constants is the thruster set-up,
    the wind coefficients and ``n_sub``: those are the key. Building the graph costs some 30 ms, more
    than simulating a minute. The cache keeps the Function serialised (0.4 ms to load) and the path of
    its compiled library (``compiled`` not ``"off"``, :mod:`vessel_model.compiled`), not CasADi objects,
    so none outlives the plants into the interpreter's exit (an FMU's embedded interpreter finalises
    late, and freeing a Function then crashes it).
    """
    import casadi as ca

    tp = params.thrusters
    key = (int(n_sub), bool(wind), np.asarray(tp.positions, dtype=float).tobytes(),
           float(tp.thrust_time_constant_s), float(tp.azimuth_rate_max_rad_s), float(tp.thrust_curve_min_n),
           float(tp.thrust_curve_max_n),
           np.asarray(params.wind.vector(), dtype=float).tobytes() if (wind and params.wind is not None) else b"")
    entry = _STEP_FUNCTIONS.get(key)
    if entry is None:
        fun = casadi_plant_step(params, n_sub, wind=wind)
        entry = _STEP_FUNCTIONS[key] = {"text": fun.serialize(), "library": None, "why": None}
        while len(_STEP_FUNCTIONS) > 16:
            _STEP_FUNCTIONS.pop(next(iter(_STEP_FUNCTIONS)))
    else:
        fun = None
    if compiled != "off":
        from .compiled import CompileError, compiled_library, load
        try:
            if entry["library"] is None and entry["why"] is None:
                fun = fun if fun is not None else ca.Function.deserialize(entry["text"])
                entry["library"] = str(compiled_library(fun, daqp=False))
            if entry["library"] is not None:
                return load("plant_step", entry["library"]), "compiled"
        except CompileError as exc:
            entry["why"] = f"not compiled: {exc}"
        if compiled == "on":
            raise ValueError(f"compiled='on': {entry['why']}")
        note = entry["why"]
    else:
        note = "off (option compiled='off')"
    return (fun if fun is not None else ca.Function.deserialize(entry["text"])), note


def casadi_plant_step(params: VesselParams | None = None, n_sub: int = 1, wind: bool = False):
    """CasADi ``Function`` of one :class:`Plant` step, for code generation.

    Inputs: ``x`` (6), ``f`` (n), ``alpha`` (n), ``f_cmd`` (n), ``alpha_cmd`` (n),
    ``current`` (2), ``p`` (22 hull parameters), ``dt`` (1), and with
    ``wind=True`` a last input ``wind`` (2: speed [m/s], compass direction it
    comes from [rad]); its load (:func:`vessel_model.wind.wind_load`) uses
    the coefficients of ``params.wind`` as constants (required then). Last,
    so generated C called with a null pointer there (zeros) is the model
    without wind.
    Outputs: ``x_next`` (6), ``f_next`` (n), ``alpha_next`` (n).
    Heading and azimuths are wrapped to (-pi, pi] by
    :func:`~vessel_model.angles.wrap_upper` (the range of ``atan2(sin x, cos x)``,
    without its three transcendental calls); this equals
    :func:`~vessel_model.angles.wrap_angle` except at exactly +pi, and
    :class:`Plant` re-wraps the heading with ``wrap_angle``.
    """
    import casadi as ca

    params = params if params is not None else milliampere()
    tp = params.thrusters
    n = tp.n
    x = ca.SX.sym("x", 6)
    f = ca.SX.sym("f", n)
    alpha = ca.SX.sym("alpha", n)
    f_cmd = ca.SX.sym("f_cmd", n)
    a_cmd = ca.SX.sym("alpha_cmd", n)
    vc = ca.SX.sym("current", 2)
    p = ca.SX.sym("p", 22)
    dt = ca.SX.sym("dt")
    wind_in = ca.SX.sym("wind", 2)
    f1, a1 = actuator_step(f, alpha, f_cmd, a_cmd, dt, tp.thrust_time_constant_s,
                           tp.azimuth_rate_max_rad_s, tp.thrust_curve_min_n,
                           tp.thrust_curve_max_n, ops=ca)
    tau = thruster_wrench(f1, a1, tp.positions, ops=ca)
    xn = x
    h = dt / n_sub
    if wind and params.wind is None:
        raise ValueError(f"wind=True but the vessel parameters ({params.source}) have no 'wind' section")
    if not wind:
        def deriv(xx):
            return hull_derivatives(xx, tau, vc, p, ops=ca)
    else:
        w = ca.DM(params.wind.vector())

        def deriv(xx):
            return hull_wind_derivatives(xx, tau, vc, p, wind_in, w, ops=ca)
    for _ in range(n_sub):
        xn = rk4(deriv, xn, h)
    xn = ca.vertcat(xn[0], xn[1], wrap_upper(xn[2], ca), xn[3], xn[4], xn[5])
    ins = [x, f, alpha, f_cmd, a_cmd, vc, p, dt] + ([wind_in] if wind else [])
    names = ["x", "f", "alpha", "f_cmd", "alpha_cmd", "current", "p", "dt"] + (["wind"] if wind else [])
    return ca.Function("plant_step", ins, [xn, f1, a1], names, ["x_next", "f_next", "alpha_next"])
