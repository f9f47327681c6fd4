"""Extended-thrust formulation of the azimuth allocation QP (``formulation="extended"``).

Each thruster's force is a 2-vector ``u_i = (f cos beta_i, f sin beta_i)`` in
{b}, where ``beta_i = alpha_i`` for forward thrust and ``alpha_i + pi`` for a
reversed thruster (the fore pair in transit). The wrench is then linear and
exact, ``tau = B_ext u``, so one QP per step suffices (no linearisation).
Scaled variables ``z = [u / f_max (2n), s_plus (3), s_minus (3)]``::

    min  w_f |u/f_max|^2 + TURN_GAIN w_d sum_i (m_i' u_i / f_max)^2 + slack terms (as linearised)
    s.t. S^-1 B_ext u + s_plus - s_minus = S^-1 tau_d
         l_i' u_i >= 0,  h_i' u_i >= 0                  direction inside the wedge
         mag_lo cos(w_i) <= c_i' u_i <= mag_hi cos(w_i)  magnitude
         s_plus, s_minus >= 0

The wedge is the set of directions ``beta0_i + [d_lo, d_hi]`` reachable this
step (rate limit and sector, exactly the bounds of the linearised form);
``l_i``, ``h_i`` are its inward edge normals, ``c_i`` its centre direction,
``w_i`` its half-width, ``m_i`` the normal of the previous direction (so
``(m_i' u_i)^2 ~ f^2 dalpha^2`` penalises turning). ``cos(w_i)`` makes the
magnitude bound safe: ``|u_i| <= mag_hi`` everywhere in the wedge. The wedge is
convex because ``rate * dt <= pi / 4`` (checked at construction).

A thruster with (almost) no force has no direction in the QP. In DP it turns
towards the direction of the minimum-norm solution ``B_ext^+ tau_d`` by the
step the linearised form's pull and azimuth penalty alone would take,
``w_p d_ref / (w_p + w_d)``, within the step bounds. That costs no wrench and
keeps the thruster ready.
"""
from __future__ import annotations

import casadi as ca
import numpy as np

from vessel_model.dynamics import thrust_matrix

from vessel_model.angles import wrap_sym

__all__ = ["ExtendedQPProblem"]

#: Scaled force below which a thruster counts as idle (its QP direction is meaningless).
_IDLE = 1e-6

#: Factor on ``azimuth_weight`` for the cross-direction force penalty
#: ``(m' u / f_max)^2 ~ (f/f_max)^2 dalpha^2``: that term is small for small
#: thrusts, so without the factor the azimuths chase a noisy DP demand (replay of
#: the ``dp_hold`` demand: 1 -> 5 % of steps missed, 30 -> 1.6 %, 300 ill-conditioned).
TURN_GAIN = 30.0


class ExtendedQPProblem:
    """The extended-thrust QP as CasADi SX Functions, on top of a
    :class:`~allocation.qp.QPProblem` whose ``prep`` supplies the bounds and the pull.

    ``data(p, lbz, ubz) -> (H, g, A, lba, uba)`` and
    ``post(r, p, lbz, ubz, z) -> out`` (the same ``out`` layout as the linearised form).
    """

    def __init__(self, base):
        self.base = base
        self.n = n = base.n
        self.nz = 2 * n + 6
        self.n_rows = 3 + 3 * n
        self.n_out = base.n_out
        self.f_max = base.f_max
        self.scale = base.scale
        self.positions = base.positions
        opts = base.opts
        q = np.asarray(opts.slack_dof_weights)
        self.h_slack = np.tile(2.0 * opts.slack_l2 * q, 2)
        self.turn_gain = TURN_GAIN
        self.g_slack = np.tile(opts.slack_l1 * q, 2)
        B_ext = np.zeros((3, 2 * n))
        lx, ly = self.positions[:, 0], self.positions[:, 1]
        B_ext[0, 0::2] = 1.0
        B_ext[1, 1::2] = 1.0
        B_ext[2, 0::2] = -ly
        B_ext[2, 1::2] = lx
        self.B_ext = B_ext
        blocks = [ca.Sparsity.dense(2, 2)] * n + [ca.Sparsity.diag(6)]
        self.h_sparsity = ca.diagcat(*blocks)
        a = ca.DM.zeros(self.n_rows, self.nz)
        a[0:3, 0:2 * n] = 1.0
        a[0:3, 2 * n:] = ca.horzcat(ca.DM.eye(3), -ca.DM.eye(3))
        for i in range(n):
            a[3 + 3 * i:3 + 3 * i + 3, 2 * i:2 * i + 2] = 1.0
        self.a_sparsity = ca.sparsify(a).sparsity()
        self._build()

    def _geometry(self, p, lbz, ubz):
        """Per thruster: previous force direction beta0, wedge [beta0 + d_lo, beta0 + d_hi], sign."""
        n = self.n
        alpha0, sign = p[3:3 + n], p[3 + 2 * n:3 + 3 * n]
        beta0 = alpha0 + ca.if_else(sign < 0, np.pi, 0.0)
        return beta0, lbz[n:2 * n], ubz[n:2 * n], sign

    def _data(self, p, lbz, ubz):
        n, opts = self.n, self.base.opts
        tau_hat = p[0:3]
        beta0, d_lo, d_hi, sign = self._geometry(p, lbz, ubz)
        f_lo, f_hi = lbz[0:n] * self.f_max, ubz[0:n] * self.f_max
        mag_hi = ca.if_else(sign < 0, -f_lo, f_hi) / self.f_max
        mag_lo = ca.if_else(sign < 0, -f_hi, f_lo) / self.f_max
        s_inv = np.diag(1.0 / self.scale)
        h_blocks, rows, lba, uba = [], [], [], []
        eq = ca.horzcat(ca.DM(s_inv @ self.B_ext * self.f_max), ca.DM.eye(3), -ca.DM.eye(3))
        for i in range(n):
            m = ca.vertcat(-ca.sin(beta0[i]), ca.cos(beta0[i]))  # normal of the previous direction
            h_blocks.append(2.0 * opts.thrust_weight * ca.DM.eye(2)
                            + 2.0 * opts.azimuth_weight * self.turn_gain * ca.mtimes(m, m.T))
            lo, hi = beta0[i] + d_lo[i], beta0[i] + d_hi[i]
            mid, half = 0.5 * (lo + hi), 0.5 * (hi - lo)
            n_lo = ca.horzcat(-ca.sin(lo), ca.cos(lo))      # inward normal of the lower edge
            n_hi = ca.horzcat(ca.sin(hi), -ca.cos(hi))      # inward normal of the upper edge
            c = ca.horzcat(ca.cos(mid), ca.sin(mid))
            for vec, lo_b, hi_b in ((n_lo, 0.0, ca.inf), (n_hi, 0.0, ca.inf),
                                    (c, mag_lo[i] * ca.cos(half), mag_hi[i] * ca.cos(half))):
                row = ca.SX.zeros(1, self.nz)
                row[0, 2 * i:2 * i + 2] = vec
                rows.append(row)
                lba.append(lo_b)
                uba.append(hi_b)
        H = ca.diagcat(*h_blocks, ca.diag(ca.DM(self.h_slack)))
        g = ca.vertcat(ca.DM.zeros(2 * n), ca.DM(self.g_slack))
        A = ca.vertcat(eq, *rows)
        lba = ca.vertcat(tau_hat, *lba)
        uba = ca.vertcat(tau_hat, *uba)
        return ca.project(H, self.h_sparsity), g, ca.project(A, self.a_sparsity), lba, uba

    def _post(self, r, p, lbz, ubz, z):
        n = self.n
        beta0, d_lo, d_hi, sign = self._geometry(p, lbz, ubz)
        alpha0 = p[3:3 + n]
        w_pull, d_ref = p[3 + 3 * n:3 + 4 * n], p[3 + 4 * n:3 + 5 * n]
        ux, uy = z[0:2 * n:2], z[1:2 * n:2]
        mag = ca.sqrt(ux * ux + uy * uy)
        idle = mag < _IDLE
        d_qp = ca.atan2(ca.sin(ca.atan2(uy, ux) - beta0), ca.cos(ca.atan2(uy, ux) - beta0))
        # idle thruster: the step the linearised form's pull and azimuth penalty would take alone
        d_idle = w_pull * d_ref / (w_pull + self.base.opts.azimuth_weight + 1e-12)
        d = ca.if_else(idle, d_idle, d_qp)
        # the QP keeps u inside the wedge up to solver tolerance: report how far, then clip
        active = ca.if_else(idle, 0.0, 1.0)
        viol_d = ca.mmax(ca.vertcat((d_lo - d) * active, (d - d_hi) * active))
        d = ca.fmin(ca.fmax(d, d_lo), d_hi)
        f_raw = sign * mag * self.f_max
        f_lo, f_hi = lbz[0:n] * self.f_max, ubz[0:n] * self.f_max
        viol_f = ca.mmax(ca.vertcat(f_lo - f_raw, f_raw - f_hi)) / self.f_max
        f = ca.fmin(ca.fmax(f_raw, f_lo), f_hi)
        alpha = wrap_sym(alpha0 + d)
        tau = ca.mtimes(thrust_matrix(alpha, self.positions, ca), f)
        return ca.vertcat(f, alpha, tau, ca.fmax(viol_d, viol_f))

    def _build(self):
        base = self.base
        r = ca.SX.sym("r", base.n_raw)
        p = ca.SX.sym("p", base.n_p)
        lbz = ca.SX.sym("lbz", base.nz)
        ubz = ca.SX.sym("ubz", base.nz)
        z = ca.SX.sym("z", self.nz)
        self.data = ca.Function("alloc_ext_qp", [p, lbz, ubz], list(self._data(p, lbz, ubz)),
                                ["p", "lbz", "ubz"], ["H", "g", "A", "lba", "uba"])
        self.post = ca.Function("alloc_ext_post", [r, p, lbz, ubz, z], [self._post(r, p, lbz, ubz, z)],
                                ["r", "p", "lbz", "ubz", "z"], ["out"])

    def step_function(self, conic_factory) -> ca.Function:
        """``r -> out`` with one conic solve; ``conic_factory(h_sparsity, a_sparsity)`` makes the solver."""
        base = self.base
        conic = conic_factory(self.h_sparsity, self.a_sparsity)
        r = ca.MX.sym("r", base.n_raw)
        p, lbz, ubz, memory = base.prep(r)
        H, g, A, lba, uba = self.data(p, lbz, ubz)
        lbx = ca.vertcat(-ca.DM.inf(2 * self.n), ca.DM.zeros(6))
        sol = conic(h=H, g=g, a=A, lba=lba, uba=uba, lbx=lbx, ubx=ca.DM.inf(self.nz))
        self.conic = conic
        out = ca.vertcat(self.post(r, p, lbz, ubz, sol["x"]), memory)
        return ca.Function("azimuth_allocation_extended", [r], [out],
                           ["r"], ["out"])
