"""Baselines for the azimuth allocator: the classic pseudo-inverse and SLSQP on the same QP.

:class:`PseudoInverseAllocator` is the textbook allocation: the minimum-norm
extended-thrust solution ``u = B_ext^+ tau`` (DP) or ``f = B(alpha_t)^+ tau``
at the fixed transit angles, then each thrust saturated to its bounds. It
ignores the azimuth rate limit and gives up power optimality once a thruster
saturates.

:class:`SLSQPAllocator` solves exactly the problem of
:class:`~allocation.qp.AzimuthAllocator` (the same CasADi functions build the
bounds and QP data) with ``scipy.optimize.minimize(method="SLSQP")`` instead
of the conic plugin. It exists for the benchmark and the cross-check.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import Bounds, minimize

from vessel_model.angles import wrap_angle
from vessel_model.config import as_array
from vessel_model.dynamics import thrust_matrix

from .core import AllocationMode, AllocationResult, check_tau, extended_thrust_matrix, mode_limits, parse_mode
from .qp import AzimuthAllocator

__all__ = ["PseudoInverseAllocator", "SLSQPAllocator"]

#: Upper bound on each scaled slack variable for SLSQP (a wrench of 1000 f_max).
_SLACK_UB = 1.0e3


class PseudoInverseAllocator:
    """Pseudo-inverse allocation with saturation (no rate limit, no optimisation).

    Parameters
    ----------
    params : VesselParams
        Thruster positions and limits come from ``params.thrusters``.
    feasibility_tol : float, optional
        Tolerance on ``tau_d - tau`` for ``feasible`` [N, N m].

    Notes
    -----
    DP: ``u = B_ext^+ tau_d`` (minimum sum of squared thrusts over all
    azimuths), ``alpha_i = atan2(u_y,i, u_x,i)``, ``f_i = |u_i|`` clipped to
    [thrust_min_n, thrust_max_n]; a thruster asked for (almost) nothing keeps
    its previous angle. Transit: azimuths fixed at ``transit_angles_rad``,
    ``f = B(alpha_t)^+ tau_d`` clipped to the transit bounds (fore pair reversed).
    """

    def __init__(self, params, feasibility_tol: float = 1e-3):
        th = params.thrusters
        self.params = params
        self.n = th.n
        self.positions = th.positions
        self.feasibility_tol = float(feasibility_tol)
        self._B_ext_pinv = np.linalg.pinv(extended_thrust_matrix(self.positions))
        self._limits = {m: mode_limits(th, m) for m in AllocationMode}
        self._transit_alpha = wrap_angle(np.asarray(th.transit_angles_rad, dtype=float))
        self._B_transit_pinv = np.linalg.pinv(thrust_matrix(self._transit_alpha, self.positions))
        self.reset()

    def reset(self, alpha=None, f=None) -> None:
        """Forget the previous command (azimuths [rad], thrusts [N]; default zeros)."""
        self.alpha = np.zeros(self.n) if alpha is None else wrap_angle(as_array(alpha, "alpha", (self.n,)))
        self.f = np.zeros(self.n) if f is None else as_array(f, "f", (self.n,))

    def allocate(self, tau, mode="dp", dt=None) -> AllocationResult:
        """Allocate ``tau`` [X N, Y N, N N m] in {b}; ``dt`` is accepted and ignored."""
        tau = check_tau(tau)
        mode = parse_mode(mode)
        lim = self._limits[mode]
        if mode is AllocationMode.DP:
            u = self._B_ext_pinv @ tau
            fx, fy = u[0::2], u[1::2]
            mag = np.hypot(fx, fy)
            alpha = np.where(mag > 1e-9, np.arctan2(fy, fx), self.alpha)
            f = np.clip(mag, lim.f_lo, lim.f_hi)
        else:
            alpha = self._transit_alpha.copy()
            f = np.clip(self._B_transit_pinv @ tau, lim.f_lo, lim.f_hi)
        alpha = wrap_angle(alpha)
        achieved = thrust_matrix(alpha, self.positions) @ f
        slack = tau - achieved
        self.f, self.alpha = f, alpha
        return AllocationResult(f=f, alpha=alpha, tau=achieved, slack=slack,
                                feasible=bool(np.linalg.norm(slack) <= self.feasibility_tol), ok=True)


class SLSQPAllocator(AzimuthAllocator):
    """:class:`~allocation.qp.AzimuthAllocator`'s problem solved by scipy's SLSQP.

    Same constructor, options, state, modes and result. Each linearisation's
    QP ``min 0.5 z' diag(h) z + g'z  s.t.  A z = b, lb <= z <= ub`` goes to
    ``scipy.optimize.minimize(method="SLSQP")`` with analytic gradients.
    """

    def __init__(self, params, dt: float, ftol: float = 1e-14, maxiter: int = 500, **options):
        if str(options.get("formulation", "linearised")).lower().startswith("ext") or \
                getattr(options.get("formulation"), "value", "") == "extended":
            raise ValueError("SLSQPAllocator: expected formulation 'linearised' (the only one it solves)")
        self._ftol = float(ftol)
        self._maxiter = int(maxiter)
        super().__init__(params, dt, **options)
        self.plugin = "scipy-slsqp"

    def _build(self):
        """Nothing to compile: each call evaluates the CasADi QP data and runs SLSQP."""
        self.last_success = True

    def _solve_one(self, h, g, A, b, lb, ub, z0):
        # SLSQP needs help: scale the cost to O(1) (the exact-penalty slack weight
        # dominates it, or the largest curvature, e.g. the pull after a demand step)
        # and give the slacks a finite (never active) upper bound.
        c = 1.0 / max(self.options.slack_l1, float(np.max(h)))
        ub = np.minimum(ub, _SLACK_UB)
        res = minimize(lambda z: c * (0.5 * z @ (h * z) + g @ z), np.clip(z0, lb, ub),
                       jac=lambda z: c * (h * z + g), method="SLSQP",
                       bounds=Bounds(lb, ub),
                       constraints=[{"type": "eq", "fun": lambda z: A @ z - b, "jac": lambda z: A}],
                       options={"ftol": self._ftol, "maxiter": self._maxiter})
        self.last_success = self.last_success and bool(res.success)
        z = res.x
        # equality multipliers from the KKT conditions on the free variables, in CasADi's
        # sign (H z + g + A' lam + lam_x = 0), for the next linearisation's curvature
        free = (z > lb + 1e-9) & (z < ub - 1e-9)
        lam = np.linalg.lstsq(A[:, free].T, -(h * z + g)[free], rcond=None)[0]
        return z, lam

    def _qp(self) -> np.ndarray:
        q, n = self.problem, self.n
        p, lbz, ubz, memory = (np.asarray(v).ravel() for v in q.prep(self._raw))
        step = self._raw[self._lay["step"]]
        z = np.zeros(q.nz)
        lam = np.zeros(3)
        self.last_success = True
        for k in range(self.options.n_iter):
            h, g, A, b = (np.asarray(v) for v in (q.data0(p) if k == 0 else q.data(p, z, lam)))
            h, g, b = h.ravel(), g.ravel(), b.ravel()
            lb, ub = lbz.copy(), ubz.copy()
            if k > 0:
                rho = step * self.options.trust_region ** k
                lb[n:2 * n] = np.maximum(lbz[n:2 * n], z[n:2 * n] - rho)
                ub[n:2 * n] = np.minimum(ubz[n:2 * n], z[n:2 * n] + rho)
            z_raw, lam = self._solve_one(h, g, A, b, lb, ub, z)
            z = np.clip(z_raw, lbz, ubz)
        return np.concatenate([np.asarray(q.post(self._raw, z_raw, lbz, ubz)).ravel(), memory])
