"""Thrust allocation for four azimuth thrusters as a QP solved through CasADi's ``conic``.

Linearised-azimuth formulation (one QP per linearisation, iterated a fixed
number of times inside one CasADi ``Function``). Decision variables, scaled::

    z = [f_hat (n), d (n), s_plus (3), s_minus (3)]
    f = f_max * f_hat                 thrust [N]
    alpha = alpha0 + d                azimuth [rad], alpha0 = previous command
    s = S (s_plus - s_minus)          slack [N, N, N m], S = diag(f_max, f_max, f_max * l_ref)

Around the linearisation point (alpha_k, f_k) the wrench is

    tau(alpha, f) ~= B(alpha_k) f + dB/dalpha(alpha_k) diag(f_k) (d - d_k)

so the equality constraint is ``B_k f + D_k d + s = tau_d + D_k d_k``. The
cost is

    w_f |f_hat|^2 + w_d |d|^2 + sum_i w_p,i (d_i - d_ref,i)^2
        + q1 1'(s_plus + s_minus) + q2 (|s_plus|^2 + |s_minus|^2)

The L1 part of the slack cost is an exact penalty: the slack is exactly zero
whenever the wrench is reachable. The pull term (DP only) draws each azimuth
towards the direction of the power-optimal extended-thrust solution
``u = B_ext^+ tau_d``; at a fixed point with inactive bounds this is the same
optimum the linearised QP converges to, and it breaks the saddle of a
thruster pointing exactly away from where it is needed. Where the previous
thrust is zero the linearisation uses ``f_floor`` (with the mode's sign) so a
thruster can still learn which way to turn.

Bounds: thrust per mode (:func:`allocation.core.mode_limits`), azimuth change
per step from the rate limit and sectors (:func:`allocation.core.azimuth_step_bounds`).
"""
from __future__ import annotations

import enum
import logging
from dataclasses import dataclass, fields

import casadi as ca
import numpy as np

from vessel_model.angles import wrap_angle
from vessel_model.dynamics import thrust_matrix

from .core import (AllocationMode, AllocationResult, azimuth_step_bounds, check_tau, exact_wrench,
                   mode_limits, parse_mode)

__all__ = ["AzimuthAllocator", "AllocatorOptions", "Formulation", "SOLVER_PREFERENCE",
           "pick_conic_plugin"]

log = logging.getLogger(__name__)

#: Conic plugins in order of preference (fastest reliable first, measured with
#: ``benchmarks/bench_allocation.py``). ``daqp`` is a dual active-set solver for
#: small dense strictly convex QPs, which is exactly this problem.
SOLVER_PREFERENCE = ("daqp", "qpoases", "qrqp", "proxqp", "osqp", "highs")

_PLUGIN_OPTIONS = {
    "daqp": {},
    "qpoases": {"printLevel": "none", "sparse": False},
    "qrqp": {"print_iter": False, "print_header": False, "print_info": False},
    "proxqp": {},
    "osqp": {"osqp": {"verbose": False, "eps_abs": 1e-9, "eps_rel": 1e-9, "max_iter": 20000}},
    "highs": {"highs": {"output_flag": False}},
}


class Formulation(str, enum.Enum):
    """QP formulation of the allocation problem."""

    LINEARISED = "linearised"  #: thrust and azimuth change, azimuths linearised


def _parse_formulation(value) -> Formulation:
    if isinstance(value, Formulation):
        return value
    if isinstance(value, str):
        v = value.lower().replace("linearized", "linearised").replace("-", "_")
        for member in Formulation:
            if v in (member.value, member.value + "_azimuth"):
                return member
    accepted = ", ".join(repr(m.value) for m in Formulation)
    raise ValueError(f"unknown allocation formulation {value!r}; expected one of {accepted}")


def pick_conic_plugin(preferred: str = "auto") -> str:
    """Name of the conic plugin to use: ``preferred`` if given and available,
    otherwise the first available entry of :data:`SOLVER_PREFERENCE`.

    Raises
    ------
    ValueError
        When ``preferred`` names a plugin this CasADi build does not have.
    """
    if preferred != "auto":
        if preferred not in _PLUGIN_OPTIONS or not ca.has_conic(preferred):
            usable = [p for p in SOLVER_PREFERENCE if ca.has_conic(p)]
            raise ValueError(f"solver {preferred!r} is not available; expected 'auto' or one of {usable}")
        return preferred
    for name in SOLVER_PREFERENCE:
        if ca.has_conic(name):
            return name
    raise RuntimeError("no usable conic plugin in this CasADi build")  # pragma: no cover


@dataclass(frozen=True)
class AllocatorOptions:
    """Tuning of :class:`AzimuthAllocator` (weights are on scaled variables).

    Attributes
    ----------
    formulation : Formulation or str
        ``"linearised"`` (the only one so far).
    solver : str
        Conic plugin, or ``"auto"`` for the first available in :data:`SOLVER_PREFERENCE`.
    n_iter : int
        Linearisations per call (>= 1). Two make the achieved wrench match
        the linearised one to a second-order small error while azimuths turn.
    thrust_weight : float
        ``w_f``, weight on ``(f / f_max)^2`` (power).
    azimuth_weight : float
        ``w_d``, weight on the azimuth change per step [1/rad^2].
    pull_weight : float
        ``w_p`` scale of the DP pull towards the extended-thrust direction,
        multiplied per thruster by ``min(|u_i| / f_max, 1)^2``.
    slack_l1 : float
        ``q1``, exact-penalty weight on the scaled slack.
    slack_l2 : float
        ``q2``, quadratic weight on the scaled slack (shares an unreachable
        wrench between the degrees of freedom).
    slack_dof_weights : tuple of 3 floats
        Relative importance of X, Y, N when the wrench is out of reach.
    linearisation_floor : float
        ``f_floor / f_max``: thrust magnitude used to linearise a thruster whose
        previous thrust is smaller.
    dp_sectors : sequence of n [lo, hi] rows in rad (or None), or None
        Allowed azimuth intervals in DP mode; None = free.
    """

    formulation: Formulation | str = Formulation.LINEARISED
    solver: str = "auto"
    n_iter: int = 2
    thrust_weight: float = 1.0
    azimuth_weight: float = 0.1
    pull_weight: float = 0.5
    slack_l1: float = 1.0e3
    slack_l2: float = 1.0e2
    slack_dof_weights: tuple = (1.0, 1.0, 1.0)
    linearisation_floor: float = 0.1
    dp_sectors: object = None

    def __post_init__(self):
        object.__setattr__(self, "formulation", _parse_formulation(self.formulation))
        if int(self.n_iter) != self.n_iter or self.n_iter < 1:
            raise ValueError(f"n_iter: expected an integer >= 1, got {self.n_iter!r}")
        for name in ("thrust_weight", "slack_l1", "slack_l2", "linearisation_floor"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f"{name}: expected a positive finite number, got {getattr(self, name)!r}")
        for name in ("azimuth_weight", "pull_weight"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) >= 0):
                raise ValueError(f"{name}: expected a finite number >= 0, got {getattr(self, name)!r}")
        w = np.asarray(self.slack_dof_weights, dtype=float)
        if w.shape != (3,) or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError(f"slack_dof_weights: expected 3 positive numbers, got {self.slack_dof_weights!r}")
        object.__setattr__(self, "slack_dof_weights", tuple(w.tolist()))


class QPData:
    """Symbolic QP data of one linearisation, shared by the conic path and the SLSQP baseline.

    Parameter vector ``p`` (length :attr:`n_p`)::

        tau_hat (3)  scaled desired wrench S^-1 tau_d
        alpha0  (n)  previous azimuth command [rad]
        f0      (n)  previous thrust command [N]
        sign    (n)  +1 forward / -1 reversed thrust range
        w_pull  (n)  pull weights
        d_ref   (n)  pull targets relative to alpha0 [rad]
    """

    def __init__(self, positions: np.ndarray, f_max: float, opts: AllocatorOptions):
        self.positions = np.asarray(positions, dtype=float)
        self.n = n = self.positions.shape[0]
        self.nz = 2 * n + 6
        self.n_p = 3 + 5 * n
        self.f_max = float(f_max)
        l_ref = float(np.max(np.linalg.norm(self.positions, axis=1)))
        self.scale = np.array([f_max, f_max, f_max * l_ref])  # S
        self.opts = opts
        self.f_floor = opts.linearisation_floor * f_max
        q = np.asarray(opts.slack_dof_weights)
        self.h_const = np.concatenate([np.full(n, 2.0 * opts.thrust_weight),
                                       np.full(n, 2.0 * opts.azimuth_weight),
                                       np.tile(2.0 * opts.slack_l2 * q, 2)])
        self.g_slack = np.tile(opts.slack_l1 * q, 2)

    def split(self, p):
        n = self.n
        return (p[0:3], p[3:3 + n], p[3 + n:3 + 2 * n], p[3 + 2 * n:3 + 3 * n],
                p[3 + 3 * n:3 + 4 * n], p[3 + 4 * n:3 + 5 * n])

    def build(self, p, z_k, first: bool):
        """QP of one linearisation: ``min 0.5 z'diag(h)z + g'z  s.t.  A z = b`` (+ bounds).

        Parameters
        ----------
        p : casadi.MX or SX, shape (n_p,)
        z_k : casadi expression, shape (nz,)
            Previous iterate (ignored for the thrust when ``first``: then the
            previous command ``f0`` is the linearisation thrust).

        Returns
        -------
        h (nz,), g (nz,), A (3, nz), b (3,)
        """
        n = self.n
        tau_hat, alpha0, f0, sign, w_pull, d_ref = self.split(p)
        d_k = z_k[n:2 * n]
        f_k = f0 if first else self.f_max * z_k[0:n]
        f_lin = sign * ca.fmax(ca.fabs(f_k), self.f_floor)
        alpha_k = alpha0 + d_k
        alpha_sym = ca.MX.sym("a", n) if isinstance(p, ca.MX) else ca.SX.sym("a", n)
        B_sym = thrust_matrix(alpha_sym, self.positions, ca)
        # dB/dalpha diag(f_lin): column i only depends on alpha_i
        D_sym = ca.jacobian(ca.mtimes(B_sym, f_lin), alpha_sym)
        B_k = ca.substitute(B_sym, alpha_sym, alpha_k)
        D_k = ca.substitute(D_sym, alpha_sym, alpha_k)
        s_inv = ca.DM(1.0 / self.scale)
        A = ca.horzcat(ca.diag(s_inv) @ B_k * self.f_max, ca.diag(s_inv) @ D_k,
                       ca.DM.eye(3), -ca.DM.eye(3))
        b = tau_hat + ca.diag(s_inv) @ (D_k @ d_k)
        h = ca.vertcat(ca.DM(self.h_const[:n]), ca.DM(self.h_const[n:2 * n]) + 2.0 * w_pull,
                       ca.DM(self.h_const[2 * n:]))
        g = ca.vertcat(ca.DM.zeros(n), -2.0 * w_pull * d_ref, ca.DM(self.g_slack))
        return h, g, A, b

    def function(self) -> ca.Function:
        """``qp_data(p, z_k, first) -> (h, g, A, b)`` as numeric CasADi Functions (first, later)."""
        p = ca.MX.sym("p", self.n_p)
        z = ca.MX.sym("z", self.nz)
        out = []
        for first in (True, False):
            h, g, A, b = self.build(p, z, first)
            out.append(ca.Function("qp_data_first" if first else "qp_data", [p, z], [h, g, A, b],
                                   ["p", "z_k"], ["h", "g", "A", "b"]))
        return out


class AzimuthAllocator:
    """Thrust allocation for the azimuth thrusters of :class:`~vessel_model.VesselParams`.

    Keeps the previous command (thrust and azimuth) as its state; every call
    moves the azimuths by at most ``azimuth_rate_max_rad_s * dt``.

    Parameters
    ----------
    params : VesselParams
        Vessel parameters; thruster positions and limits come from ``params.thrusters``.
    dt : float
        Control step [s] (the rate limit applies per step).
    **options
        Fields of :class:`AllocatorOptions`.

    Examples
    --------
    >>> from vessel_model import milliampere
    >>> alloc = AzimuthAllocator(milliampere(), 0.05)
    >>> f, alpha, tau = alloc.allocate([200.0, 0.0, 0.0])
    """

    def __init__(self, params, dt: float, **options):
        known = {f.name for f in fields(AllocatorOptions)}
        for key in options:
            if key not in known:
                raise TypeError(f"unrecognized keyword: {key}")
        dt = float(dt)
        if not (np.isfinite(dt) and dt > 0):
            raise ValueError(f"dt: expected a positive control step in s, got {dt!r}")
        self.params = params
        self.dt = dt
        self.options = AllocatorOptions(**options)
        th = params.thrusters
        self.n = th.n
        self.positions = th.positions
        self.f_max = float(th.thrust_max_n)
        self.rate_max = float(th.azimuth_rate_max_rad_s)
        self._limits = {m: mode_limits(th, m, self.options.dp_sectors if m is AllocationMode.DP else None)
                        for m in AllocationMode}
        self._qpd = QPData(self.positions, self.f_max, self.options)
        # Extended thrust: tau = B_ext u, u = [fx_1, fy_1, ..., fx_n, fy_n]
        lx, ly = self.positions[:, 0], self.positions[:, 1]
        B_ext = np.zeros((3, 2 * self.n))
        B_ext[0, 0::2] = 1.0
        B_ext[1, 1::2] = 1.0
        B_ext[2, 0::2] = -ly
        B_ext[2, 1::2] = lx
        self._B_ext_pinv = np.linalg.pinv(B_ext)
        self.plugin = pick_conic_plugin(self.options.solver)
        self._build()
        self.reset()

    # ------------------------------------------------------------------ build
    def _build(self):
        """Build the unrolled SQP (``n_iter`` conic solves) as one CasADi Function, once."""
        q = self._qpd
        n, nz = self.n, q.nz
        p = ca.MX.sym("p", q.n_p)
        lbz = ca.MX.sym("lbz", nz)
        ubz = ca.MX.sym("ubz", nz)
        h0, g0, A0, b0 = q.build(p, ca.MX.zeros(nz), True)
        a_sp = ca.Sparsity.dense(3, nz)
        opts = dict(_PLUGIN_OPTIONS[self.plugin])
        opts["error_on_fail"] = False
        self._conic = ca.conic("azimuth_qp", self.plugin, {"h": ca.Sparsity.diag(nz), "a": a_sp}, opts)
        z = ca.MX.zeros(nz)
        for k in range(self.options.n_iter):
            h, g, A, b = q.build(p, z, k == 0)
            sol = self._conic(h=ca.diag(h), g=g, a=ca.densify(A), lba=b, uba=b, lbx=lbz, ubx=ubz)
            z = sol["x"]
        self._solve_fn = ca.Function("azimuth_allocation", [p, lbz, ubz], [z], ["p", "lbz", "ubz"], ["z"])
        # Fast call path: CasADi's buffer interface on preallocated numpy arrays.
        self._p = np.zeros(q.n_p)
        self._lbz = np.zeros(nz)
        self._ubz = np.zeros(nz)
        self._z = np.zeros(nz)
        self._buf, self._trigger = self._solve_fn.buffer()
        self._buf.set_arg(0, memoryview(self._p))
        self._buf.set_arg(1, memoryview(self._lbz))
        self._buf.set_arg(2, memoryview(self._ubz))
        self._buf.set_res(0, memoryview(self._z))
        self._lbz[2 * n:] = 0.0
        self._ubz[2 * n:] = np.inf

    def _qp(self, p, lbz, ubz) -> np.ndarray:
        """Solve the (iterated) QP; returns z, shape (nz,). Replaced in tests to inject failures."""
        self._p[:] = p
        self._lbz[:] = lbz
        self._ubz[:] = ubz
        self._trigger()
        return self._z.copy()

    # ------------------------------------------------------------------ state
    def reset(self, alpha=None, f=None) -> None:
        """Forget the previous command: azimuths ``alpha`` [rad] (default 0) and thrusts ``f`` [N] (default 0)."""
        from vessel_model.config import as_array

        self.alpha = np.zeros(self.n) if alpha is None else wrap_angle(as_array(alpha, "alpha", (self.n,)))
        self.f = np.zeros(self.n) if f is None else as_array(f, "f", (self.n,)).copy()
        self.mode = None

    @property
    def state(self) -> dict:
        """Previous command ``{"f": (n,) N, "alpha": (n,) rad}`` (copies)."""
        return {"f": self.f.copy(), "alpha": self.alpha.copy()}

    def limits(self, mode="dp"):
        """The :class:`~allocation.core.ModeLimits` of ``mode``."""
        return self._limits[parse_mode(mode)]

    # ------------------------------------------------------------------ solve
    def _pull(self, tau, mode):
        n = self.n
        if mode is not AllocationMode.DP or self.options.pull_weight == 0.0:
            return np.zeros(n), np.zeros(n)
        u = self._B_ext_pinv @ tau
        fx, fy = u[0::2], u[1::2]
        mag = np.hypot(fx, fy)
        w = self.options.pull_weight * np.minimum(mag / self.f_max, 1.0) ** 2
        d_ref = wrap_angle(np.arctan2(fy, fx) - self.alpha)
        return w, d_ref

    def allocate(self, tau, mode="dp", dt=None) -> AllocationResult:
        """Allocate a desired wrench to thrusts and azimuths, one control step.

        Parameters
        ----------
        tau : array_like, shape (3,)
            Desired wrench [X N, Y N, N N m] in {b}.
        mode : AllocationMode or {"dp", "transit"}
            DP (free azimuths) or transit (virtual rudder, fore pair reversed).
        dt : float, optional
            Step [s] for the rate limit; default the ``dt`` given at construction.

        Returns
        -------
        AllocationResult
            Unpacks as ``f, alpha, tau``.
        """
        tau = check_tau(tau)
        mode = parse_mode(mode)
        step = self.rate_max * (self.dt if dt is None else float(dt))
        lim = self._limits[mode]
        n, q = self.n, self._qpd
        d_lo, d_hi = azimuth_step_bounds(self.alpha, lim, step)
        w_pull, d_ref = self._pull(tau, mode)
        p = np.concatenate([tau / q.scale, self.alpha, self.f, lim.sign, w_pull, d_ref])
        lbz = self._lbz_template(lim, d_lo)
        ubz = self._ubz_template(lim, d_hi)
        try:
            z = self._qp(p, lbz, ubz)
        except Exception as exc:  # a solver that raises is treated like one that fails
            return self._failure(mode, f"QP solver raised {type(exc).__name__}: {exc}")
        return self._accept(z, tau, mode, lbz, ubz)

    def _lbz_template(self, lim, d_lo):
        n = self.n
        out = np.zeros(self._qpd.nz)
        out[:n] = lim.f_lo / self.f_max
        out[n:2 * n] = d_lo
        return out

    def _ubz_template(self, lim, d_hi):
        n = self.n
        out = np.full(self._qpd.nz, np.inf)
        out[:n] = lim.f_hi / self.f_max
        out[n:2 * n] = d_hi
        return out

    def _accept(self, z, tau, mode, lbz, ubz) -> AllocationResult:
        n = self.n
        tol = 1e-6
        if z.shape != (self._qpd.nz,) or not np.isfinite(z).all():
            return self._failure(mode, "QP solver returned non-finite values")
        if np.any(z[:2 * n] < lbz[:2 * n] - tol) or np.any(z[:2 * n] > ubz[:2 * n] + tol):
            return self._failure(mode, "QP solver returned a point outside the bounds")
        z = np.clip(z, lbz, ubz)
        f = self.f_max * z[:n]
        alpha = wrap_angle(self.alpha + z[n:2 * n])
        s_pos, s_neg = z[2 * n:2 * n + 3], z[2 * n + 3:2 * n + 6]
        slack = self._qpd.scale * (s_pos - s_neg)
        achieved = exact_wrench(f, alpha, self.positions)
        feasible = bool(np.sum(s_pos + s_neg) <= 1e-7)
        self.f, self.alpha, self.mode = f, alpha, mode
        return AllocationResult(f=f, alpha=alpha, tau=achieved, slack=slack, feasible=feasible, ok=True)

    def _failure(self, mode, why: str) -> AllocationResult:
        log.warning("thrust allocation (%s): %s; repeating the last valid command", mode.value, why)
        achieved = exact_wrench(self.f, self.alpha, self.positions)
        return AllocationResult(f=self.f.copy(), alpha=self.alpha.copy(), tau=achieved,
                                slack=np.zeros(3), feasible=False, ok=False,
                                message=f"{why}; repeating the last valid command")

    # ------------------------------------------------------------------ core
    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Pure-core form: ``inputs = {"tau": (3,), "mode"?: "dp"|"transit"}``.

        Returns
        -------
        dict
            ``{"f_cmd": (n,) N, "alpha_cmd": (n,) rad, "tau": (3,), "slack": (3,),
            "feasible": bool, "ok": bool}``.
        """
        r = self.allocate(inputs["tau"], inputs.get("mode", AllocationMode.DP), dt=dt)
        return {"f_cmd": r.f, "alpha_cmd": r.alpha, "tau": r.tau, "slack": r.slack,
                "feasible": r.feasible, "ok": r.ok}
