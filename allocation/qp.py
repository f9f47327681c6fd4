"""The azimuth allocator: the compiled allocation step, its state and its result path.

:class:`AzimuthAllocator` builds the step once (the bounds, ``n_iter`` conic
solves of :class:`allocation.problem.QPProblem`, or the one solve of
:class:`allocation.extended.ExtendedQPProblem`, and the exact achieved
wrench, as one CasADi ``Function``, compiled to machine code where it can
be) and calls it through CasADi's buffer interface on preallocated arrays.
It keeps the previous command and the demand memory as its state and turns
a failed solve into the last valid command. The formulation is described in
:mod:`allocation.problem`, the options in :mod:`allocation.options`.
"""
from __future__ import annotations

import logging
import math
import pickle
import struct
from dataclasses import fields

import casadi as ca
import numpy as np

from vessel_model.angles import wrap_angle
from vessel_model.config import as_array

from .core import (
    AllocationMode,
    AllocationResult,
    check_tau,
    exact_wrench,
    mode_limits,
    parse_mode,
)
from .extended import ExtendedQPProblem
from .options import (
    MEMORY_START,
    N_MEMORY,
    PLUGIN_OPTIONS,
    SOLVER_PREFERENCE,
    V1_OPTIONS,
    AllocatorOptions,
    Formulation,
    pick_conic_plugin,
)
from .problem import QPProblem

__all__ = [
    "BOUND_TOL",
    "MEMORY_START",
    "N_MEMORY",
    "SOLVER_PREFERENCE",
    "V1_OPTIONS",
    "AllocatorOptions",
    "AzimuthAllocator",
    "Formulation",
    "QPProblem",
    "pick_conic_plugin",
    "release_shared_steps",
]

log = logging.getLogger(__name__)

#: Largest bound violation (scaled thrust, rad) accepted from a solver before
#: clipping; anything larger is treated as a failed solve.
BOUND_TOL = 1e-4

#: Three float64 as bytes (the slack of a result: a read-only array on them costs a third of a copy
#: made read-only through its flags).
_PACK3 = struct.Struct("3d").pack


#: Compiled allocation steps by (thrusters, options, dt), shared by the allocators of one process.
_BUILT: dict = {}
#: Key of the mode block of a DP demand that is not station keeping (see ``AzimuthAllocator.allocate``).
_FOLLOW = "follow"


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
    ``memory_out``, ``out[2n+4:2n+15]``), copied back after every valid step;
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

    #: ``allocate`` takes ``follow`` (hil.loop sets it, :func:`hil.loop.closed_loop.dp_follow`).
    follow_aware = True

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
        # DP limits for the operator's joystick and DP path following (pull flag 2: follow_idle_pull_weight)
        self._mode_block[_FOLLOW] = QPProblem.mode_block(self._limits[AllocationMode.DP], 2)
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
        opts = dict(PLUGIN_OPTIONS[self.plugin])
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
        z = lam = z_raw = z_before = lam_before = None
        step = self._relinearise()
        for k in range(self.options.n_iter):
            if k == 0:
                h, g, A, b = q.data0(p)
                sol = self._conic(h=ca.diag(h), g=g, a=A, lba=b, uba=b, lbx=lbz, ubx=ubz)
                # the next linearisation starts from the iterate clipped into the bounds, so its
                # trust region always intersects them; the raw last iterate goes to ``post``,
                # which reports any bound violation (a failed solve)
                z_raw, lam = sol["x"], sol["lam_a"]
                z = ca.fmin(ca.fmax(z_raw, lbz), ubz)
                continue
            rho = r[self._lay["step"]] * self.options.trust_region ** k
            if k < 2 or self.options.converged_tol <= 0.0:
                z_next, lam_next, z_raw_next = step(p, lbz, ubz, z, lam, z_raw, rho)
            else:
                # the last two iterates and their multipliers (which set the next QP's curvature) agree: the
                # iteration has converged, later ones would move it by round-off (short-circuit: the skipped QPs
                # are not solved)
                moved = ca.fmax(ca.mmax(ca.fabs(z - z_before)),
                                ca.mmax(ca.fabs(lam - lam_before)) / (1.0 + ca.mmax(ca.fabs(lam))))
                done = moved <= self.options.converged_tol
                z_next, lam_next, z_raw_next = self._hold_or_step(step)(done, p, lbz, ubz, z, lam, z_raw, rho)
            z_before, lam_before, z, lam, z_raw = z, lam, z_next, lam_next, z_raw_next
        self._solve_fn = ca.Function("azimuth_allocation", [r], [ca.vertcat(q.post(r, z_raw, lbz, ubz), memory)],
                                     ["r"], ["out"])
        self._compile()
        self._attach_buffers()

    def _relinearise(self) -> ca.Function:
        """One later linearisation as a Function ``(p, lbz, ubz, z, lam, z_raw, rho) -> (z, lam, z_raw)``: the QP
        around the (clipped) iterate ``z`` with the previous equality multipliers ``lam``, inside the trust
        region ``|d - d_k| <= rho`` (shrinking per linearisation); ``z_raw`` (the raw previous solution) only
        so that holding the iterate has the same signature."""
        q, n = self.problem, self.n
        p, z, z_raw = ca.MX.sym("p", q.n_p), ca.MX.sym("z", q.nz), ca.MX.sym("z_raw", q.nz)
        lbz, ubz = ca.MX.sym("lbz", q.nz), ca.MX.sym("ubz", q.nz)
        lam, rho = ca.MX.sym("lam", 3), ca.MX.sym("rho")
        h, g, A, b = q.data(p, z, lam)
        lb = ca.vertcat(lbz[:n], ca.fmax(lbz[n:2 * n], z[n:2 * n] - rho), lbz[2 * n:])
        ub = ca.vertcat(ubz[:n], ca.fmin(ubz[n:2 * n], z[n:2 * n] + rho), ubz[2 * n:])
        sol = self._conic(h=ca.diag(h), g=g, a=A, lba=b, uba=b, lbx=lb, ubx=ub)
        z_new = ca.fmin(ca.fmax(sol["x"], lbz), ubz)
        return ca.Function("alloc_relinearise", [p, lbz, ubz, z, lam, z_raw, rho], [z_new, sol["lam_a"], sol["x"]],
                           ["p", "lbz", "ubz", "z", "lam", "z_raw", "rho"], ["z_next", "lam_next", "z_raw_next"])

    @staticmethod
    def _hold_or_step(step: ca.Function) -> ca.Function:
        """``(done, *inputs of step) -> step's outputs``: with ``done`` the iterate as it is, else ``step``
        (a CasADi switch: only the branch taken is evaluated, in the generated C too)."""
        ins = [ca.MX.sym(step.name_in(i), step.sparsity_in(i)) for i in range(step.n_in())]
        hold = ca.Function("alloc_hold", ins, [ins[3], ins[4], ins[5]], step.name_in(), step.name_out())
        return ca.Function.if_else("alloc_hold_or_relinearise", hold, step)   # done ? hold : step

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
    def mode_block(self, mode, follow: bool = False) -> np.ndarray:
        """A copy of the mode block of ``r`` that :meth:`allocate` uses for ``mode`` and ``follow``
        (a native host generates its constants from it)."""
        mode = parse_mode(mode)
        return self._mode_block[_FOLLOW if follow and mode is AllocationMode.DP else mode].copy()

    def allocate(self, tau, mode="dp", dt=None, follow: bool = False) -> AllocationResult:
        """Allocate a desired wrench to thrusts and azimuths, one control step.

        Parameters
        ----------
        tau : array_like, shape (3,)
            Desired wrench [X N, Y N, N N m] in {b}.
        mode : AllocationMode or {"dp", "transit"}
            DP (free azimuths) or transit (virtual rudder, fore pair reversed).
        dt : float, optional
            Step [s] for the rate limit; default the ``dt`` given at construction.
        follow : bool
            ``tau`` is a DP demand but not autonomous station keeping (the operator's
            joystick, path following with DP allocation): the idle pull takes
            ``follow_idle_pull_weight`` instead of ``idle_pull_weight``. Ignored in transit.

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
        block = _FOLLOW if follow and mode is AllocationMode.DP else mode
        self._v_tau[...] = tau
        self._v_alpha0[...] = self.alpha
        self._v_f0[...] = self.f
        if dt is not None and dt == self.dt:
            dt = None
        if (block, dt) == self._raw_key:  # step and mode block already in place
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
        raw[lay["mode"]] = self._mode_block[block]
        self._raw_key = (block, None if dt == self.dt else dt)  # dt is a validated float here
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
