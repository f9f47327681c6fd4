"""The azimuth allocation problem as CasADi functions (linearised-azimuth formulation).

Linearised-azimuth formulation: one QP per linearisation, ``n_iter`` of them
unrolled inside one CasADi ``Function`` that is built once. Decision
variables, scaled::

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
thruster can still learn which way to turn. Later linearisations expand
exactly around the previous iterate, inside a shrinking trust region on ``d``,
and add the convex part of the Lagrangian's curvature in ``d`` (from the
previous QP's equality multipliers), so a saturated thruster does not overshoot.

Anticipation and spread (DP). The pull reference is not the demand now but
the demand predicted ``lookahead_s`` ahead, ``tau_p = tau + T_p rate``, with
``rate`` the demand rate through a first-order filter (``rate_filter_s``);
and each thruster's reference force is biased in orientation (not in thrust)
by ``(a beta0 + min(a, 1) k |u_i|) e_i``, ``u = B_ext^+ tau_p``, ``e_i`` a
fixed spread direction (by default 2.0 rad from the radial direction: the
fore pair biased aft and outward, the aft pair forward and outward, diagonal
pairs opposite, a pattern with no net wrench) and
``a = min(a_max, A / activity_ref_n_s)`` the demand activity (``A`` the norm of
the demand rate through a slower filter, ``activity_filter_s``, held with a
decay of ``activity_hold_s``; the slow filter lets demand noise that averages
out count little and a sustained change of the demand fully). A quiet demand
(a = 0) gives the power-optimal aligned orientation of before; a lively one
keeps the four force directions spread, so the next change of the demand is
mostly a change of thrust magnitudes, which is instantaneous, instead of a
rate-limited turn. Idle thrusters (previous thrust under ``idle_thrust
f_max``) get an extra pull weight ``idle_pull_weight``, so they keep turning
towards that reference instead of freezing where the pull of the old form,
proportional to ``|u_i|^2``, vanished. All of it is inside the compiled step:
the memory (previous demand, filtered rate, activity, slow rate; :data:`MEMORY_START`
when there is none yet) enters through ``r`` and its update leaves through
``out``; a host copies one into the other after every valid step.

Bounds: thrust per mode (:func:`allocation.core.mode_limits`), azimuth change
per step from the rate limit and sectors (:meth:`QPProblem.prep`, described in
:mod:`allocation.core`).
"""

import casadi as ca
import numpy as np

from vessel_model.angles import wrap_sym
from vessel_model.dynamics import thrust_matrix

from .core import RATE_MARGIN, extended_thrust_matrix
from .options import N_MEMORY, AllocatorOptions

__all__ = ["QPProblem"]


class QPProblem:
    """The allocation problem as CasADi SX Functions, shared by the conic path and the baselines.

    Three numeric Functions:

    ``prep(r) -> (p, lbz, ubz)``
        From the raw step data ``r`` (layout :meth:`raw_layout`) to the QP
        parameters ``p`` and the variable bounds (rate limit, sectors, thrust);
        a fourth output ``memory`` (:data:`N_MEMORY`) is the updated demand memory (this
        demand (3), filtered demand rate (3), activity (1), demand rate through the
        activity filter (3)).
    ``data0(p) -> (h, g, A, b)`` and ``data(p, z_k, lam_k) -> (h, g, A, b)``
        QP of the first linearisation (around the previous command) and of a
        later one (around the iterate ``z_k``, with the curvature of the
        Lagrangian from the equality multipliers ``lam_k`` of the previous QP,
        CasADi's sign: ``H z + g + A' lam_a + lam_x = 0``):
        ``min 0.5 z' diag(h) z + g'z  s.t.  A z = b, lbz <= z <= ubz``.
    ``post(r, z, lbz, ubz) -> out``
        Command from a solution: ``out = [f (n), alpha (n), tau (3), bound
        violation (1)]`` with tau = B(alpha) f exact (no linearisation) and
        the solution clipped into its bounds. The compiled step appends the
        demand memory: ``[..., memory (N_MEMORY)]``.
    """

    def __init__(self, thrusters, opts: AllocatorOptions):
        self.positions = thrusters.positions
        self.n = n = thrusters.n
        self.nz = 2 * n + 6
        self.n_p = 3 + 5 * n + 2
        self.n_raw = 3 + 2 * n + 1 + 6 * n + 1 + N_MEMORY
        self.n_out = 2 * n + 4 + N_MEMORY
        self.rate_max = float(thrusters.azimuth_rate_max_rad_s)
        self.f_max = f_max = float(thrusters.thrust_max_n)
        l_ref = float(np.max(np.linalg.norm(self.positions, axis=1)))
        self.scale = np.array([f_max, f_max, f_max * l_ref])  # S
        self.opts = opts
        self.f_floor = opts.linearisation_floor * f_max
        q = np.asarray(opts.slack_dof_weights)
        # constant Hessian diagonal of the azimuth changes (n) and the slacks (6); the thrust part is the QP
        # parameter w_f (dp_thrust_weight in DP)
        self.h_const = np.concatenate([np.full(n, 2.0 * opts.azimuth_weight),
                                       np.tile(2.0 * opts.slack_l2 * q, 2)])
        self.g_slack = np.tile(opts.slack_l1 * q, 2)
        self.B_ext_pinv = np.linalg.pinv(extended_thrust_matrix(self.positions))
        # spread pattern: unit vectors from the centre through each thruster, turned by
        # +-spread_angle alternately (diagonal pairs turned the same way)
        rad = np.arctan2(self.positions[:, 1], self.positions[:, 0])
        turn = opts.spread_angle_rad * np.where(np.arange(n) % 2 == 0, 1.0, -1.0)
        self.spread = np.column_stack([np.cos(rad + turn), np.sin(rad + turn)]).ravel()
        self._build()

    # raw layout ---------------------------------------------------------------
    def raw_layout(self) -> dict:
        """Slices of the raw vector ``r``: tau [N, N, N m], alpha0 [rad], f0 [N],
        step [rad], then the mode block (f_lo, f_hi [N], sector centre, half-width [rad],
        free flag, thrust sign, pull flag), then the demand memory: previous demand
        tau_prev [N, N, N m], filtered demand rate [N/s, N/s, N m/s], activity (1)
        (negative: no memory yet, :data:`MEMORY_START`), the demand rate through the
        activity filter ``activity_rate`` [N/s, N/s, N m/s], the demand-step level ``step_level``
        (see ``AllocatorOptions.step_threshold``). ``memory`` spans all five; in
        the step's output it is ``out[memory_out]``."""
        n = self.n
        return {"tau": slice(0, 3), "alpha0": slice(3, 3 + n), "f0": slice(3 + n, 3 + 2 * n),
                "step": 3 + 2 * n, "mode": slice(4 + 2 * n, 4 + 8 * n + 1),
                "tau_prev": slice(5 + 8 * n, 8 + 8 * n), "rate": slice(8 + 8 * n, 11 + 8 * n),
                "activity": 11 + 8 * n, "activity_rate": slice(12 + 8 * n, 15 + 8 * n), "step_level": 15 + 8 * n,
                "memory": slice(5 + 8 * n, 5 + 8 * n + N_MEMORY),
                "memory_out": slice(2 * n + 4, 2 * n + 4 + N_MEMORY)}

    @staticmethod
    def mode_block(lim, pull: bool) -> np.ndarray:
        """Mode block of ``r`` for :class:`~allocation.core.ModeLimits` ``lim``."""
        free = (lim.sector_half_width >= np.pi).astype(float)
        return np.concatenate([lim.f_lo, lim.f_hi, lim.sector_centre, lim.sector_half_width,
                               free, lim.sign, [1.0 if pull else 0.0]])

    # symbolic pieces ----------------------------------------------------------
    def _prep(self, r):
        n, f_max = self.n, self.f_max
        tau, alpha0, f0 = r[0:3], r[3:3 + n], r[3 + n:3 + 2 * n]
        step = r[3 + 2 * n] * RATE_MARGIN
        m = 4 + 2 * n
        f_lo, f_hi = r[m:m + n], r[m + n:m + 2 * n]
        centre, half = r[m + 2 * n:m + 3 * n], r[m + 3 * n:m + 4 * n]
        free, sign, pull = r[m + 4 * n:m + 5 * n], r[m + 5 * n:m + 6 * n], r[m + 6 * n]
        # azimuth change bounds: rate limit and sector (see allocation.core)
        delta = wrap_sym(alpha0 - centre)
        lo = ca.if_else(free, -step, ca.fmax(-step, -half - delta))
        hi = ca.if_else(free, step, ca.fmin(step, half - delta))
        walk = ca.fmin(ca.fmax(-delta, -step), step)
        outside = lo > hi
        lo, hi = ca.if_else(outside, walk, lo), ca.if_else(outside, walk, hi)
        # demand rate, low-pass filtered: rate <- rate + dt / (T_f + dt) ((tau - tau_prev) / dt - rate)
        dt = r[3 + 2 * n] / self.rate_max
        tau_prev, rate0, act0 = r[5 + 8 * n:8 + 8 * n], r[8 + 8 * n:11 + 8 * n], r[11 + 8 * n]
        rate_a0 = r[12 + 8 * n:15 + 8 * n]
        jump0 = r[15 + 8 * n]
        fresh = act0 < 0.0  # no memory yet: zero rate
        # a fresh allocator starts from zero thrust: its first demand is a step from zero
        step_change = ca.norm_2((tau - ca.if_else(fresh, ca.DM.zeros(3), tau_prev)) / ca.DM(self.scale))
        tau_prev = ca.if_else(fresh, tau, tau_prev)
        rate0 = ca.if_else(fresh, ca.DM.zeros(3), rate0)
        rate_a0 = ca.if_else(fresh, ca.DM.zeros(3), rate_a0)
        raw_rate = (tau - tau_prev) / dt
        # demand step: a scaled change above step_threshold within one call sets the level to 1; it decays
        # over step_hold_s (a fresh allocator has none)
        jump = jump0 * ca.exp(-dt / self.opts.step_hold_s)
        if self.opts.step_threshold > 0:
            big = step_change > self.opts.step_threshold
            jump = ca.if_else(big, 1.0, jump)
        boost = 1.0 + self.opts.step_pull_gain * jump
        rate = rate0 + dt / (self.opts.rate_filter_s + dt) * (raw_rate - rate0)
        tau_ref = tau + self.opts.lookahead_s * rate
        # demand activity: the norm of the demand rate through a slower filter (noise that
        # averages out counts little, a sustained turn of the demand fully), with a peak hold
        # decaying over activity_hold_s
        rate_a = rate_a0 + dt / (self.opts.activity_filter_s + dt) * (raw_rate - rate_a0)
        act = ca.fmax(ca.norm_2(rate_a), ca.fmax(act0, 0.0) * ca.exp(-dt / self.opts.activity_hold_s))
        active = ca.fmin(self.opts.activity_max, act / self.opts.activity_ref_n_s)
        # DP pull towards the extended-thrust (minimum-norm) direction of the predicted demand
        u0 = ca.mtimes(ca.DM(self.B_ext_pinv), tau_ref)
        m0 = ca.sqrt(u0[0::2] ** 2 + u0[1::2] ** 2)
        spread = active * self.opts.spread_n + ca.fmin(active, 1.0) * self.opts.spread_gain * m0
        u = u0 + ca.vertcat(*[ca.vertcat(spread[i], spread[i]) for i in range(n)]) * ca.DM(self.spread)
        fx, fy = u[0::2], u[1::2]
        mag = ca.sqrt(fx * fx + fy * fy)
        idle = ca.fmax(0.0, 1.0 - ca.fabs(f0) / (self.opts.idle_thrust * f_max))
        w_pull = pull * boost * (self.opts.pull_weight * ca.fmin(mag / f_max, 1.0) ** 2
                                 + self.opts.idle_pull_weight * idle * ca.fmin(mag / (0.02 * f_max), 1.0))
        d_ref = wrap_sym(ca.atan2(fy, fx) - alpha0)
        w_f = self.opts.thrust_weight
        if self.opts.dp_thrust_weight is not None:
            w_f = ca.if_else(pull, self.opts.dp_thrust_weight, self.opts.thrust_weight)
        p = ca.vertcat(tau / ca.DM(self.scale), alpha0, f0, sign, w_pull, d_ref, w_f, pull)
        lbz = ca.vertcat(f_lo / f_max, lo, ca.DM.zeros(6))
        ubz = ca.vertcat(f_hi / f_max, hi, ca.DM.inf(6))
        return p, lbz, ubz, ca.vertcat(tau, rate, act, rate_a, jump)

    def _data(self, p, z_k, lam, first: bool):
        n = self.n
        tau_hat, alpha0, f0 = p[0:3], p[3:3 + n], p[3 + n:3 + 2 * n]
        sign, w_pull, d_ref = p[3 + 2 * n:3 + 3 * n], p[3 + 3 * n:3 + 4 * n], p[3 + 4 * n:3 + 5 * n]
        d_k = ca.SX.zeros(n) if first else z_k[n:2 * n]
        f_k = f0 if first else self.f_max * z_k[0:n]
        # first linearisation: a floor on |f| so an idle thruster still sees which way to turn;
        # later ones: the exact Taylor expansion around the iterate
        f_lin = sign * ca.fmax(ca.fabs(f_k), self.f_floor) if first else f_k
        alpha_k = alpha0 + d_k
        B_k = thrust_matrix(alpha_k, self.positions, ca)
        # D_k = dB/dalpha(alpha_k) diag(f_lin): column i depends on alpha_i only
        a = ca.SX.sym("a", n)
        D_k = ca.substitute(ca.jacobian(ca.mtimes(thrust_matrix(a, self.positions, ca), f_lin), a),
                            a, alpha_k)
        s_inv = ca.diag(ca.DM(1.0 / self.scale))
        A = ca.horzcat(ca.mtimes(s_inv, B_k) * self.f_max, ca.mtimes(s_inv, D_k),
                       ca.DM.eye(3), -ca.DM.eye(3))
        b = tau_hat + ca.mtimes(s_inv, ca.mtimes(D_k, d_k))
        h_d = ca.DM(self.h_const[:n]) + 2.0 * w_pull
        g_d = -2.0 * w_pull * d_ref
        if not first:
            # SQP curvature: Hessian of lam' S^-1 B(alpha) f in d_i is -lam' S^-1 b_i(alpha_k) f_i
            # (b_i column i of B); keep its convex part, centred at the iterate d_k. Without it a
            # saturated thruster overshoots the azimuth where its force is largest and chatters.
            curv = ca.fmax(0.0, -ca.mtimes(lam.T, ca.mtimes(s_inv, B_k)).T * f_k)
            h_d = h_d + curv
            g_d = g_d - curv * d_k
        # thrust (power) weight: w_f (f/f_max)^2, or with thrust_power q < 2 the weight of each thruster scaled by
        # max(|f0|/f_max, floor)^(q - 2), so that at a fixed point the cost is w_f sum |f/f_max|^q (an iteratively
        # reweighted quadratic: shaft power grows as thrust^1.5)
        w_thr = 2.0 * p[3 + 5 * n] * ca.DM.ones(n)
        if self.opts.thrust_power != 2.0:
            # DP only (the pull flag): transit keeps the plain quadratic
            rel = ca.fmax(ca.fabs(f0) / self.f_max, self.opts.thrust_power_floor)
            w_thr = w_thr * ca.if_else(p[3 + 5 * n + 1], rel ** (self.opts.thrust_power - 2.0), 1.0)
        h = ca.vertcat(w_thr, h_d, ca.DM(self.h_const[n:]))
        g = ca.vertcat(ca.DM.zeros(n), g_d, ca.DM(self.g_slack))
        return h, g, ca.densify(A), b

    def _post(self, r, z_raw, lbz, ubz):
        n = self.n
        alpha0 = r[3:3 + n]
        viol = ca.mmax(ca.vertcat(lbz[:2 * n] - z_raw[:2 * n], z_raw[:2 * n] - ubz[:2 * n]))
        z = ca.fmin(ca.fmax(z_raw, lbz), ubz)
        f = self.f_max * z[0:n]
        alpha = wrap_sym(alpha0 + z[n:2 * n])
        tau = ca.mtimes(thrust_matrix(alpha, self.positions, ca), f)
        return ca.vertcat(f, alpha, tau, viol)

    def _build(self):
        r = ca.SX.sym("r", self.n_raw)
        p = ca.SX.sym("p", self.n_p)
        z = ca.SX.sym("z", self.nz)
        lbz = ca.SX.sym("lbz", self.nz)
        ubz = ca.SX.sym("ubz", self.nz)
        self.prep = ca.Function("alloc_prep", [r], list(self._prep(r)), ["r"], ["p", "lbz", "ubz", "memory"])
        lam = ca.SX.sym("lam", 3)
        self.data0 = ca.Function("alloc_qp0", [p], list(self._data(p, z, lam, True)), ["p"],
                                 ["h", "g", "A", "b"])
        self.data = ca.Function("alloc_qp", [p, z, lam], list(self._data(p, z, lam, False)),
                                ["p", "z_k", "lam_k"], ["h", "g", "A", "b"])
        self.post = ca.Function("alloc_post", [r, z, lbz, ubz], [self._post(r, z, lbz, ubz)],
                                ["r", "z", "lbz", "ubz"], ["out"])
