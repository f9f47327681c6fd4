"""Thrust allocation for four azimuth thrusters as a QP solved through CasADi's ``conic``.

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
from __future__ import annotations

import enum
import logging
import math
import pickle
import struct
from dataclasses import dataclass, fields

import casadi as ca
import numpy as np

from vessel_model.angles import wrap_angle, wrap_sym
from vessel_model.config import as_array
from vessel_model.dynamics import thrust_matrix

from .extended import ExtendedQPProblem
from .core import (
    RATE_MARGIN,
    AllocationMode,
    AllocationResult,
    check_tau,
    exact_wrench,
    extended_thrust_matrix,
    mode_limits,
    parse_mode,
)

__all__ = [
    "SOLVER_PREFERENCE",
    "MEMORY_START",
    "N_MEMORY",
    "V1_OPTIONS",
    "AllocatorOptions",
    "AzimuthAllocator",
    "Formulation",
    "QPProblem",
    "pick_conic_plugin",
    "wrap_sym",
]

log = logging.getLogger(__name__)

#: Largest bound violation (scaled thrust, rad) accepted from a solver before
#: clipping; anything larger is treated as a failed solve.
BOUND_TOL = 1e-4

#: Three float64 as bytes (the slack of a result: a read-only array on them costs a third of a copy
#: made read-only through its flags).
_PACK3 = struct.Struct("3d").pack

#: Conic plugins in order of preference (fastest reliable first, measured with
#: ``benchmarks/bench_allocation.py``). ``daqp`` is a dual active-set solver for
#: small dense strictly convex QPs, which is exactly this problem. Left out on
#: purpose: ``qrqp`` (returned points far outside the bounds on about a third of a
#: benchmark sequence) and ``highs`` (far too slow per call for 20 Hz control).
SOLVER_PREFERENCE = ("daqp", "qpoases", "proxqp", "osqp")

_PLUGIN_OPTIONS = {
    "daqp": {},
    "qpoases": {"printLevel": "none", "sparse": False},
    "proxqp": {},
    "osqp": {"osqp": {"verbose": False, "eps_abs": 1e-9, "eps_rel": 1e-9, "max_iter": 20000}},
}


class Formulation(str, enum.Enum):
    """QP formulation of the allocation problem."""

    LINEARISED = "linearised"  #: thrust and azimuth change, azimuths linearised (iterated)
    EXTENDED = "extended"      #: force components per thruster, exact wrench, one QP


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
        ``"linearised"`` (default: thrust and azimuth change, iterated
        linearisation) or ``"extended"`` (force components per thruster, the
        wrench exact and linear, one QP per call; see :mod:`allocation.extended`).
        In the extended form ``n_iter``, ``trust_region`` and
        ``linearisation_floor`` are unused and ``azimuth_weight`` weighs the
        force component across the previous direction, ``(f/f_max)^2 sin^2(dalpha)``.
    solver : str
        Conic plugin, or ``"auto"`` for the first available in :data:`SOLVER_PREFERENCE`.
    n_iter : int
        Linearisations per call (>= 1). Later ones re-linearise around the
        previous iterate, so the achieved (exact) wrench matches the linearised
        one to a higher-order small error while azimuths turn.
    trust_region : float
        Linearisation k >= 1 may move each azimuth by at most
        ``trust_region**k * rate * dt`` from the previous iterate (in (0, 1]).
    feasibility_tol : float
        A wrench counts as met (``feasible``) when the Euclidean norm of
        ``tau_d - B(alpha) f`` is within this [N, N m].
    thrust_weight : float
        ``w_f``, weight on ``(f / f_max)^2`` (power); in transit, and in DP when
        ``dp_thrust_weight`` is None (the extended formulation uses it in both modes).
    dp_thrust_weight : float or None
        ``w_f`` of the linearised formulation in DP. The linearised QP knows how the
        wrench changes with the azimuths, so a heavier thrust weight turns them
        towards orientations that need less thrust (the spread's power cost).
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
    lookahead_s : float
        ``T_p`` [s]: the DP pull aims at the demand predicted this far ahead,
        ``tau + T_p * rate`` (``rate`` the filtered demand rate). 0 = the demand now.
    rate_filter_s : float
        Time constant [s] of the first-order filter on the demand rate.
    idle_pull_weight : float
        ``w_idle``: extra pull weight on an idle thruster (previous thrust below
        ``idle_thrust * f_max``), scaled by ``1 - |f0| / (idle_thrust f_max)``, so
        an idle thruster keeps turning towards its reference instead of freezing.
    idle_thrust : float
        Thrust below which a thruster counts as (partly) idle, as a fraction of f_max.
    spread_n : float
        ``beta0`` [N]: orientation bias. Each thruster's reference force gets
        ``(a beta0 + min(a, 1) k |u_i|) e_i`` added, ``e_i`` its spread direction,
        ``u_i`` its minimum-norm force, ``a`` in [0, activity_max] the demand
        activity. 0 = no spread.
    spread_gain : float
        ``k``, the part of the spread that grows with the thruster's own demand
        (not beyond a = 1: near the thrust limits it costs capacity).
    spread_angle_rad : float
        Spread directions: the direction from the hull centre through the
        thruster, turned by +spread_angle (thrusters 1, 3, ...) or -spread_angle
        (2, 4, ...); pi/2 is tangential; the default 2.0 biases the fore pair
        aft and the aft pair forward (both outward). Diagonal pairs are opposite,
        so the pattern has no net wrench for any angle.
    activity_ref_n_s : float
        Demand activity ``a = min(activity_max, A / activity_ref_n_s)``, ``A``
        the norm of the demand rate through the activity filter [N/s, N m/s
        mixed] with a peak hold.
    activity_hold_s : float
        Decay time [s] of that peak hold.
    activity_max : float
        Largest activity: a demand that jumps (far above ``activity_ref_n_s``)
        gets up to this multiple of the constant spread ``beta0``.
    activity_filter_s : float
        Time constant [s] of the first-order filter on the demand rate that
        gives the activity (slower than ``rate_filter_s``: noise averages out).
    compiled : {"auto", "on", "off"}
        Run the step as machine code (:mod:`vessel_model.compiled`: CasADi's C
        code of it, compiled once per machine; the same numbers at half the
        cost): ``"auto"`` when a C compiler and DAQP are there (otherwise the
        CasADi function, the reason in ``AzimuthAllocator.compiled_note``),
        ``"on"`` or an error, ``"off"`` never. The linearised formulation on
        the ``daqp`` solver only (other plugins generate no C).
    """

    formulation: Formulation | str = Formulation.LINEARISED
    solver: str = "auto"
    n_iter: int = 4
    trust_region: float = 0.25
    thrust_weight: float = 1.0
    dp_thrust_weight: float | None = 2.0
    azimuth_weight: float = 3.0
    pull_weight: float = 1.0
    slack_l1: float = 1.0e3
    slack_l2: float = 1.0e2
    slack_dof_weights: tuple = (1.0, 1.0, 1.0)
    linearisation_floor: float = 0.1
    feasibility_tol: float = 1e-3
    dp_sectors: object = None
    lookahead_s: float = 1.0
    rate_filter_s: float = 0.5
    idle_pull_weight: float = 1.0
    idle_thrust: float = 0.2
    spread_n: float = 80.0
    spread_gain: float = 0.5
    spread_angle_rad: float = 2.0
    activity_ref_n_s: float = 55.0
    activity_hold_s: float = 10.0
    activity_max: float = 2.0
    activity_filter_s: float = 3.0
    compiled: str = "auto"

    def __post_init__(self):
        object.__setattr__(self, "formulation", _parse_formulation(self.formulation))
        if self.compiled not in ("auto", "on", "off"):
            raise ValueError(f"compiled: expected 'auto', 'on' or 'off', got {self.compiled!r}")
        if int(self.n_iter) != self.n_iter or self.n_iter < 1:
            raise ValueError(f"n_iter: expected an integer >= 1, got {self.n_iter!r}")
        if not (0.0 < self.trust_region <= 1.0):
            raise ValueError(f"trust_region: expected a number in (0, 1], got {self.trust_region!r}")
        if self.dp_thrust_weight is not None and not (np.isfinite(self.dp_thrust_weight)
                                                      and self.dp_thrust_weight > 0):
            raise ValueError(f"dp_thrust_weight: expected a positive finite number or None, "
                             f"got {self.dp_thrust_weight!r}")
        for name in ("thrust_weight", "slack_l1", "slack_l2", "linearisation_floor", "feasibility_tol"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f"{name}: expected a positive finite number, got {getattr(self, name)!r}")
        for name in ("rate_filter_s", "idle_thrust", "activity_ref_n_s", "activity_hold_s", "activity_max",
                     "activity_filter_s"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                raise ValueError(f"{name}: expected a positive finite number, got {getattr(self, name)!r}")
        if not np.isfinite(self.spread_angle_rad):
            raise ValueError(f"spread_angle_rad: expected a finite angle in rad, got {self.spread_angle_rad!r}")
        for name in ("azimuth_weight", "pull_weight", "lookahead_s", "idle_pull_weight", "spread_n", "spread_gain"):
            if not (np.isfinite(getattr(self, name)) and getattr(self, name) >= 0):
                raise ValueError(f"{name}: expected a finite number >= 0, got {getattr(self, name)!r}")
        w = np.asarray(self.slack_dof_weights, dtype=float)
        if w.shape != (3,) or not np.all(np.isfinite(w)) or np.any(w <= 0):
            raise ValueError(f"slack_dof_weights: expected 3 positive numbers, got {self.slack_dof_weights!r}")
        object.__setattr__(self, "slack_dof_weights", tuple(w.tolist()))


#: Demand memory of a fresh allocator: no previous demand (activity < 0 marks it).
MEMORY_START = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0])
#: Length of the demand memory: previous demand (3), filtered rate (3), activity (1),
#: the rate through the activity filter (3).
N_MEMORY = len(MEMORY_START)

#: Keywords that switch the anticipation, idle pull and orientation spread off and
#: restore the DP thrust weight and the three linearisations: the linearised formulation as it was before them (kept
#: for comparison, e.g. ``AzimuthAllocator(params, dt, **V1_OPTIONS)``).
V1_OPTIONS = {"lookahead_s": 0.0, "idle_pull_weight": 0.0, "spread_n": 0.0, "spread_gain": 0.0,
              "dp_thrust_weight": None, "n_iter": 3}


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
        self.n_p = 3 + 5 * n + 1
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
        activity filter ``activity_rate`` [N/s, N/s, N m/s]. ``memory`` spans all four; in
        the step's output it is ``out[memory_out]``."""
        n = self.n
        return {"tau": slice(0, 3), "alpha0": slice(3, 3 + n), "f0": slice(3 + n, 3 + 2 * n),
                "step": 3 + 2 * n, "mode": slice(4 + 2 * n, 4 + 8 * n + 1),
                "tau_prev": slice(5 + 8 * n, 8 + 8 * n), "rate": slice(8 + 8 * n, 11 + 8 * n),
                "activity": 11 + 8 * n, "activity_rate": slice(12 + 8 * n, 15 + 8 * n),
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
        fresh = act0 < 0.0  # no memory yet: zero rate
        tau_prev = ca.if_else(fresh, tau, tau_prev)
        rate0 = ca.if_else(fresh, ca.DM.zeros(3), rate0)
        rate_a0 = ca.if_else(fresh, ca.DM.zeros(3), rate_a0)
        raw_rate = (tau - tau_prev) / dt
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
        w_pull = pull * (self.opts.pull_weight * ca.fmin(mag / f_max, 1.0) ** 2
                         + self.opts.idle_pull_weight * idle * ca.fmin(mag / (0.02 * f_max), 1.0))
        d_ref = wrap_sym(ca.atan2(fy, fx) - alpha0)
        w_f = self.opts.thrust_weight
        if self.opts.dp_thrust_weight is not None:
            w_f = ca.if_else(pull, self.opts.dp_thrust_weight, self.opts.thrust_weight)
        p = ca.vertcat(tau / ca.DM(self.scale), alpha0, f0, sign, w_pull, d_ref, w_f)
        lbz = ca.vertcat(f_lo / f_max, lo, ca.DM.zeros(6))
        ubz = ca.vertcat(f_hi / f_max, hi, ca.DM.inf(6))
        return p, lbz, ubz, ca.vertcat(tau, rate, act, rate_a)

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
        h = ca.vertcat(2.0 * p[3 + 5 * n] * ca.DM.ones(n), h_d, ca.DM(self.h_const[n:]))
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


#: Compiled allocation steps by (thrusters, options, dt), shared by the allocators of one process.
_BUILT: dict = {}


def release_shared_steps() -> None:
    """Forget the allocation steps shared between allocators (the next allocator builds its own again).

    For hosts that must not have CasADi objects alive at interpreter exit (a Python FMU in a C host:
    ``hil.fmu.slaves``); allocators that exist keep theirs.
    """
    _BUILT.clear()


class AzimuthAllocator:
    """Thrust allocation for the azimuth thrusters of :class:`~vessel_model.VesselParams`.

    Keeps the previous command (thrust and azimuth) as its state, plus a
    demand memory for the DP anticipation and spread (module docstring): the
    previous demand (3), its filtered rate (3), the demand activity (1) and the
    rate through the activity filter (3).
    The memory is input to the compiled step (slice ``memory`` of
    :meth:`QPProblem.raw_layout`) and its update is output (slice
    ``memory_out``, ``out[2n+4:2n+14]``), copied back after every valid step;
    :meth:`reset` sets it to :data:`MEMORY_START` (the next call starts with a
    zero rate). Every call moves the azimuths by at most
    ``azimuth_rate_max_rad_s * dt``. The whole
    step (bounds, ``n_iter`` QP solves, the exact achieved wrench) is one
    CasADi ``Function`` built once and called through CasADi's buffer
    interface on preallocated arrays, so a call costs little more than the
    solves themselves.

    Parameters
    ----------
    params : VesselParams
        Vessel parameters; thruster positions and limits come from ``params.thrusters``.
    dt : float
        Control step [s] (the rate limit applies per step).
    **options
        Fields of :class:`AllocatorOptions` (unknown keywords raise ``TypeError``).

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
        self.rate_max = float(th.azimuth_rate_max_rad_s)
        self._limits = {m: mode_limits(th, m, self.options.dp_sectors if m is AllocationMode.DP else None)
                        for m in AllocationMode}
        key = pickle.dumps((th, self.options, dt))
        built = _BUILT.get(key)
        self.problem = QPProblem(th, self.options) if built is None else built["problem"]
        self._mode_block = {m: QPProblem.mode_block(self._limits[m], m is AllocationMode.DP)
                            for m in AllocationMode}
        self._tol2 = self.options.feasibility_tol ** 2
        self._raw_key = None  # (mode, dt) whose step and mode block are in self._raw
        self._raw = np.zeros(self.problem.n_raw)
        self._out = np.zeros(self.problem.n_out)
        self._lay = lay = self.problem.raw_layout()
        # per-call constants of allocate and _accept, looked up once: the views of the buffers the step reads
        # and writes (``view[...] = v`` costs half of ``raw[slice] = v``)
        self._s_memory_out = lay["memory_out"]
        self._v_tau, self._v_alpha0, self._v_f0 = self._raw[0:3], self._raw[lay["alpha0"]], self._raw[lay["f0"]]
        self._v_memory, self._v_memory_out = self._raw[lay["memory"]], self._out[lay["memory_out"]]
        self._out_shape = (self.problem.n_out,)
        if built is None:
            self._build()
            _BUILT[key] = {"problem": self.problem, "plugin": self.plugin, "_conic": self._conic,
                           "_solve_fn": self._solve_fn, "_step_fn": self._step_fn,
                           "compiled_note": self.compiled_note,
                           **({"extended": self.extended} if hasattr(self, "extended") else {})}
            while len(_BUILT) > 16:
                _BUILT.pop(next(iter(_BUILT)))
        else:
            # the same thrusters, options and step as an allocator built before in this process: its
            # compiled step is reused (building it costs some 15 ms); the buffers and the state are this one's
            for name, value in built.items():
                if name != "problem":
                    setattr(self, name, value)
            self._attach_buffers()
        self.reset()

    def _build(self):
        """Build the solver once: ``r -> out`` with ``n_iter`` conic solves inside."""
        self.plugin = pick_conic_plugin(self.options.solver)
        q = self.problem
        opts = dict(_PLUGIN_OPTIONS[self.plugin])
        opts["error_on_fail"] = False
        self._conic = ca.conic("azimuth_qp", self.plugin,
                               {"h": ca.Sparsity.diag(q.nz), "a": ca.Sparsity.dense(3, q.nz)}, opts)
        if self.options.formulation is Formulation.EXTENDED:
            if self.rate_max * self.dt > np.pi / 4:
                raise ValueError("formulation 'extended': expected azimuth_rate_max_rad_s * dt <= pi/4 "
                                 f"(a convex wedge), got {self.rate_max * self.dt:.3g} rad")

            def factory(h_sp, a_sp):
                return ca.conic("azimuth_qp_ext", self.plugin, {"h": h_sp, "a": a_sp}, opts)

            self.extended = ExtendedQPProblem(q)
            self._solve_fn = self._step_fn = self.extended.step_function(factory)
            self.compiled_note = "not compiled: the extended formulation runs as a CasADi function"
            if self.options.compiled == "on":
                raise ValueError(f"compiled='on': {self.compiled_note}")
            self._conic = self.extended.conic
            self._attach_buffers()
            return
        r = ca.MX.sym("r", q.n_raw)
        p, lbz, ubz, memory = q.prep(r)
        z = lam = z_raw = None
        for k in range(self.options.n_iter):
            h, g, A, b = q.data0(p) if k == 0 else q.data(p, z, lam)
            lb, ub = lbz, ubz
            if k > 0:
                # trust region around the previous iterate, shrinking per linearisation
                rho = r[self._lay["step"]] * self.options.trust_region ** k
                n = self.n
                lb = ca.vertcat(lbz[:n], ca.fmax(lbz[n:2 * n], z[n:2 * n] - rho), lbz[2 * n:])
                ub = ca.vertcat(ubz[:n], ca.fmin(ubz[n:2 * n], z[n:2 * n] + rho), ubz[2 * n:])
            sol = self._conic(h=ca.diag(h), g=g, a=A, lba=b, uba=b, lbx=lb, ubx=ub)
            # the next linearisation starts from the iterate clipped into the bounds, so its
            # trust region always intersects them; the raw last iterate goes to ``post``,
            # which reports any bound violation (a failed solve)
            z_raw, lam = sol["x"], sol["lam_a"]
            z = ca.fmin(ca.fmax(z_raw, lbz), ubz)
        self._solve_fn = ca.Function("azimuth_allocation", [r], [ca.vertcat(q.post(r, z_raw, lbz, ubz), memory)],
                                     ["r"], ["out"])
        self._compile()
        self._attach_buffers()

    def _compile(self):
        """``_step_fn``: the compiled ``_solve_fn`` (option ``compiled``), else ``_solve_fn`` itself."""
        self._step_fn, self.compiled_note = self._solve_fn, "off (option compiled='off')"
        if self.options.compiled == "off":
            return
        if self.plugin != "daqp":
            why = f"not compiled: the {self.plugin!r} solver generates no C (daqp does)"
        else:
            from vessel_model.compiled import CompileError, compile_step
            try:
                self._step_fn, self.compiled_note = compile_step(self._solve_fn), "compiled"
                return
            except CompileError as exc:
                why = f"not compiled: {exc}"
        if self.options.compiled == "on":
            raise ValueError(f"compiled='on': {why}")
        log.info("thrust allocation: %s; the CasADi function runs instead", why)
        self.compiled_note = why

    def _attach_buffers(self):
        """Fast call path: CasADi's buffer interface on the preallocated ``_raw`` and ``_out``."""
        self._buf, self._trigger = self._step_fn.buffer()
        self._buf.set_arg(0, memoryview(self._raw))
        self._buf.set_res(0, memoryview(self._out))
        self._ret = self._buf.ret

    def _qp(self) -> np.ndarray:
        """Run the compiled step on ``self._raw``; returns the ``out`` vector of
        :class:`QPProblem`. Tests replace it to inject a failing solver."""
        out = self._out
        out.fill(np.nan)
        self._trigger()
        flag = self._ret()
        if flag:                       # the compiled step reports a failed solve by its return flag
            raise RuntimeError(f"the allocation step returned flag {flag}")
        return out

    # ------------------------------------------------------------------ state
    def reset(self, alpha=None, f=None, memory=None) -> None:
        """Forget the previous command: azimuths ``alpha`` [rad] (default 0) and thrusts ``f`` [N] (default 0),
        and the demand memory (or set it: ``memory`` (N_MEMORY,) as in :attr:`state`)."""
        self.alpha = np.zeros(self.n) if alpha is None else wrap_angle(as_array(alpha, "alpha", (self.n,)))
        self.f = np.zeros(self.n) if f is None else as_array(f, "f", (self.n,))
        self.mode = None
        self._raw[self._lay["memory"]] = MEMORY_START if memory is None else as_array(memory, "memory", (N_MEMORY,))

    @property
    def state(self) -> dict:
        """Previous command ``{"f": (n,) N, "alpha": (n,) rad}`` and the demand memory
        ``"memory"``: previous demand (3), filtered rate (3), activity (1), activity-filter
        rate (3), or None before
        the first call (copies; ``reset(**state)`` restores all of it)."""
        mem = self._raw[self._lay["memory"]]
        return {"f": self.f.copy(), "alpha": self.alpha.copy(), "memory": None if mem[6] < 0 else mem.copy()}

    def limits(self, mode="dp"):
        """The :class:`~allocation.core.ModeLimits` of ``mode``."""
        return self._limits[parse_mode(mode)]

    # ------------------------------------------------------------------ solve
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

        Raises
        ------
        ValueError
            For a ``tau`` that is not 3 finite numbers or an unknown mode.
        """
        tau = check_tau(tau)
        mode = parse_mode(mode)
        self._v_tau[...] = tau
        self._v_alpha0[...] = self.alpha
        self._v_f0[...] = self.f
        if dt is not None and dt == self.dt:
            dt = None
        if (mode, dt) == self._raw_key:  # step and mode block already in place
            return self._solve_and_accept(mode)
        lay, raw = self._lay, self._raw
        if dt is None:
            dt = self.dt
        elif not (isinstance(dt, (int, float, np.floating)) and np.isfinite(dt) and dt > 0):
            raise ValueError(f"dt: expected a positive step in s, got {dt!r}")
        elif self.options.formulation is Formulation.EXTENDED and self.rate_max * dt > np.pi / 4:
            raise ValueError(f"dt: expected azimuth_rate_max_rad_s * dt <= pi/4 for the extended "
                             f"formulation, got dt = {dt!r} s")
        raw[lay["step"]] = self.rate_max * dt
        raw[lay["mode"]] = self._mode_block[mode]
        self._raw_key = (mode, None if dt == self.dt else dt)  # dt is a validated float here
        return self._solve_and_accept(mode)

    def _solve_and_accept(self, mode) -> AllocationResult:
        try:
            out = self._qp()
        except Exception as exc:  # a solver that raises is treated like one that fails
            return self._failure(mode, f"QP solver raised {type(exc).__name__}: {exc}")
        return self._accept(out, mode)

    def _accept(self, out, mode) -> AllocationResult:
        n = self.n
        if out is self._out:
            memory = self._v_memory_out
        else:                          # a step of a subclass (or a test's): check what it is
            if out.shape != self._out_shape:
                return self._failure(mode, "QP solver returned non-finite values")
            out = np.asarray(out, dtype=float)
            memory = out[self._s_memory_out]
        vals = out.tolist()
        if not math.isfinite(sum(vals)):
            return self._failure(mode, "QP solver returned non-finite values")
        viol = vals[2 * n + 3]
        if viol > BOUND_TOL:
            return self._failure(mode, f"QP solver returned a point {viol:.3g} outside the bounds")
        # one read-only copy (an array on bytes): f, alpha, tau are views of it, shared by the result and the state
        o = np.frombuffer(out.tobytes())
        f, alpha, tau = o[0:n], o[n:2 * n], o[2 * n:2 * n + 3]  # alpha wrapped to [-pi, pi) inside the step
        d0, d1, d2 = self._v_tau.tolist()
        s0, s1, s2 = d0 - vals[2 * n], d1 - vals[2 * n + 1], d2 - vals[2 * n + 2]  # tau_d - tau
        slack = np.frombuffer(_PACK3(s0, s1, s2))
        self.f, self.alpha, self.mode = f, alpha, mode
        self._v_memory[...] = memory
        # |tau_d - tau| (Euclidean) within the tolerance (the sum of squares in the order of slack @ slack)
        return AllocationResult._trusted(f, alpha, tau, slack, s0 * s0 + s1 * s1 + s2 * s2 <= self._tol2, True)

    def _failure(self, mode, why: str) -> AllocationResult:
        log.warning("thrust allocation (%s): %s; repeating the last valid command", mode.value, why)
        achieved = exact_wrench(self.f, self.alpha, self.positions)
        return AllocationResult(f=self.f, alpha=self.alpha, tau=achieved,
                                slack=self._raw[0:3] - achieved, feasible=False, ok=False,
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
