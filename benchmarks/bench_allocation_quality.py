"""Benchmark: allocation quality against the horizon optimum (the best rate-limited azimuths allow).

Every online formulation allocates the same wrench histories step by step
(20 Hz, from its start state). The **horizon optimum** solves one nonlinear
program over the whole history with CasADi + IPOPT: all thrusts and azimuths
of all steps at once, the same thrust, rate and sector limits, knowing the
future demand. It minimises, in the allocator's scaled units, the exact-penalty
slack ``q1 |s|_1 + q2 |s|^2`` first and the power ``sum (f/f_max)^1.5`` second
(so it is the least-shortfall plan, and among those about the least power).
IPOPT finds a local optimum of a non-convex problem, so it is started
several times and the least-cost solution kept: from the trajectories of the
``--starts`` online formulations with the least mean shortfall (azimuths
unwrapped), and from "preview" plans, the default and the plain allocator
fed the demand ``--preview`` seconds ahead (plans that turn before the
demand changes, as the optimum does). It is never worse than any of those runs in its own cost.

The optimum is one NLP over the **whole history** (every step of it at
once). Only as a fallback, stated in the output's ``method``, is it solved in
overlapping windows: when ``--window N`` is given, or when no start of the
whole-history NLP ends in an IPOPT success (then windows of 1000 steps,
overlap 200). In windows each window commits its first ``window - overlap``
steps, the next starts from the committed state and also from the previous
window's own plan; the output names the start that won each window.

Histories (``dt = 0.05 s``; all from alpha = 0, f = 0 unless said):

- ``smooth``: X = 200 sin(k/400), Y = 120 cos(k/550), N = 150 sin(k/700);
- ``fast``: the same 10x faster (k/40, k/55, k/70);
- ``ar1``: AR(1) demand, phi = 0.98, stationary std 80 N, 50 N, 60 N m (seeded);
- ``steps``: a new feasible wrench every 5 s, held (seeded; each met by the
  pseudo-inverse within the thrust bounds);
- ``dp_hold``: the demand ``tau_d`` of the shipped ``scenarios/dp_hold.yaml``
  closed loop (with the default allocator), replayed open loop from its
  initial azimuths;
- ``demo``: the same for the demo (``scenarios/demo_harbour.yaml``: transit,
  DP hold, fallback path, override), with its allocation modes.

Figures per formulation and history: ``met`` fraction (a step is met when
``|tau_d - B(alpha) f| <= max(0.5 N, 1e-3 |tau_d|)``, Euclidean over X, Y, N),
``met_after_100`` (steps from 100 on), mean and max shortfall
``|tau_d - B(alpha) f|`` and the ratio of the mean to the optimum's, mean power
``sum_i |f_i|^1.5`` and its ratio to the optimum's, limit violations
recomputed from the outputs (thrust outside the mode's bounds by > 1e-6 N,
azimuth step > rate dt (1 + 1e-6), transit azimuth outside its sector once the
walk-in has ended), and the time per ``allocate`` call (thread CPU time;
median, p99, and the ratio to the baseline formulation ``linearised_v1`` timed in
the same run, the figure to compare on a shared machine).

    .venv/bin/python benchmarks/bench_allocation_quality.py [--histories smooth,fast,...]
        [--steps 3000] [--window N] [--overlap 200] [--starts 2] [--preview 1]
        [--no-optimum] [--closed-loop]

``--closed-loop`` adds the closed-loop effect: ``dp_hold``, ``los_transit``
and the demo run with the old and the new default linearised formulation (position/heading RMS, cross-track RMS,
infeasible steps, shortfall). Prints one JSON object on stdout.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from allocation import V1_OPTIONS, AllocationMode, AzimuthAllocator, PseudoInverseAllocator  # noqa: E402
from allocation.core import mode_limits  # noqa: E402
from vessel_model import milliampere, wrap_angle  # noqa: E402

DT = 0.05

#: Online formulations compared: name -> AzimuthAllocator keywords. ``linearised_v1``
#: is the baseline of the timing ratios.
FORMULATIONS = {
    "linearised_v1": V1_OPTIONS,
    "linearised": {},
    "linearised_no_spread": {"spread_n": 0.0, "spread_gain": 0.0},
    # the default of 2026-12-24: no demand-step strategy, idle pull weight 1
    "linearised_no_step": {"step_threshold": 0.0, "step_pull_gain": 0.0, "idle_pull_weight": 1.0},
    "extended_v1": dict(V1_OPTIONS, formulation="extended"),
    "extended": {"formulation": "extended"},
}
BASELINE = "linearised_v1"
#: Allocators fed the demand ``--preview`` seconds ahead as starts of the horizon optimum
#: (the plain one's aligned plans and the default's spread ones reach different local optima).
PREVIEW_FROM = ("linearised", "linearised_v1")
#: Formulations run in the closed loop with ``--closed-loop`` (old and new default).
CLOSED_LOOP = ("linearised_v1", "linearised")

ALL_HISTORIES = ("smooth", "fast", "ar1", "steps", "dp_hold", "demo")


# ----------------------------------------------------------------------------- histories
class History:
    """A wrench demand: ``tau`` (K, 3) [N, N, N m], per-step mode (K,) of
    'dp'/'transit', and the start command ``alpha0`` (n,) rad."""

    def __init__(self, name, tau, modes=None, alpha0=None, n=4, note=""):
        self.name = name
        self.tau = np.asarray(tau, dtype=float)
        self.modes = np.array(["dp"] * len(self.tau) if modes is None else list(modes), dtype=object)
        self.alpha0 = np.zeros(n) if alpha0 is None else np.asarray(alpha0, dtype=float)
        self.note = note


def smooth(K, speed=1.0):
    k = np.arange(K) * speed
    return np.column_stack([200 * np.sin(k / 400), 120 * np.cos(k / 550), 150 * np.sin(k / 700)])


def ar1(K, seed):
    rng = np.random.default_rng(seed)
    phi = 0.98
    std = np.array([80.0, 50.0, 60.0])
    e = rng.normal(size=(K, 3)) * std * np.sqrt(1 - phi * phi)
    tau = np.zeros((K, 3))
    for k in range(1, K):
        tau[k] = phi * tau[k - 1] + e[k]
    return tau


def steps_history(K, seed, params):
    """A new wrench every 100 steps (5 s), drawn until the pseudo-inverse meets it unsaturated."""
    rng = np.random.default_rng(seed)
    pinv = PseudoInverseAllocator(params)
    tau = np.zeros((K, 3))
    scale = np.array([250.0, 180.0, 300.0])
    cur = np.zeros(3)
    for k in range(K):
        if k % 100 == 0:
            while True:
                cand = rng.normal(size=3) * scale
                if pinv.allocate(cand).feasible and np.linalg.norm(cand) > 50.0:
                    cur = cand
                    break
        tau[k] = cur
    return tau


@contextlib.contextmanager
def _quiet():
    """Progress bars and banners to /dev/null (stdout carries only the JSON object)."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "w") as null:
        os.dup2(null.fileno(), 1)
        try:
            yield
        finally:
            sys.stdout.flush()
            os.dup2(saved, 1)
            os.close(saved)


def _log_history(name, log, alpha0, n):
    tau = np.column_stack([log["tau_d_x"], log["tau_d_y"], log["tau_d_n"]])
    modes = np.where(log["alloc_mode"] > 0.5, "dp", "transit")
    return History(name, tau, modes, alpha0, n, note="tau_d of the closed loop with the default allocator, "
                                                   "replayed open loop")


def replay_dp_hold(params):
    from hil.loop.closed_loop import ClosedLoop
    from hil.loop.scenario import Scenario
    scen = Scenario.from_yaml(ROOT / "scenarios" / "dp_hold.yaml")
    loop = ClosedLoop(scen)
    alpha0 = loop.allocator.alpha.copy()
    with _quiet():
        loop.run(progress=False)
    return _log_history("dp_hold", loop.log, alpha0, params.thrusters.n)


def replay_demo(params):
    from hil import loop as loop_mod
    from hil.studies import demo as demo_mod
    setup = loop_mod.load_demo(ROOT / "scenarios" / "demo_harbour.yaml")
    captured = {}
    orig = loop_mod.HmiClosedLoop.run

    def run(self, *a, **k):
        captured["alpha0"] = self.allocator.alpha.copy()
        out = orig(self, *a, **k)
        captured["log"] = self.log
        return out

    with tempfile.TemporaryDirectory() as tmp, _quiet():
        loop_mod.HmiClosedLoop.run = run
        try:
            demo_mod.run_demo(setup, tmp, progress=False, frames=False)
        finally:
            loop_mod.HmiClosedLoop.run = orig
    return _log_history("demo", captured["log"], captured["alpha0"], params.thrusters.n)


def make_histories(names, K, seed, params):
    out = []
    for name in names:
        if name == "smooth":
            out.append(History(name, smooth(K)))
        elif name == "fast":
            out.append(History(name, smooth(K, 10.0)))
        elif name == "ar1":
            out.append(History(name, ar1(K, seed)))
        elif name == "steps":
            out.append(History(name, steps_history(K, seed, params)))
        elif name == "dp_hold":
            out.append(replay_dp_hold(params))
        elif name == "demo":
            out.append(replay_demo(params))
        else:
            raise SystemExit(f"--histories: unknown history {name!r}; expected some of {', '.join(ALL_HISTORIES)}")
    return out


# ----------------------------------------------------------------------------- online runs
def run_online(alloc, hist):
    """Allocate ``hist`` step by step; returns f, alpha (K, n), thread CPU time per call [ns]."""
    alloc.reset(alpha=hist.alpha0)
    K, n = len(hist.tau), alloc.n
    F, A = np.zeros((K, n)), np.zeros((K, n))
    t = np.zeros(K)
    modes = [AllocationMode(m) for m in hist.modes]
    for k in range(K):
        c0 = time.thread_time_ns()
        r = alloc.allocate(hist.tau[k], modes[k])
        t[k] = time.thread_time_ns() - c0
        F[k], A[k] = r.f, r.alpha
    return F, A, t


# ----------------------------------------------------------------------------- limits
def sector_widths(hist, lims, rate_dt):
    """Per step and thruster the sector half-width the online allocator can be held to:
    the mode's, widened after each switch into transit by the rate-limited walk-in
    (pi - rate dt * steps since the switch), so a plan from any angle is admissible."""
    K = len(hist.tau)
    n = len(hist.alpha0)
    half = np.full((K, n), np.pi)
    centre = np.zeros((K, n))
    since = 0
    prev = None
    for k in range(K):
        m = hist.modes[k]
        since = 0 if m != prev else since + 1
        prev = m
        lim = lims[m]
        centre[k] = lim.sector_centre
        if np.all(lim.sector_half_width >= np.pi):
            continue
        walk = np.pi - rate_dt * since
        half[k] = np.maximum(lim.sector_half_width, walk)
    return centre, half


def violations(F, A, hist, params):
    th = params.thrusters
    lims = {m.value: mode_limits(th, m) for m in AllocationMode}
    rate_dt = th.azimuth_rate_max_rad_s * DT
    lo = np.array([lims[m].f_lo for m in hist.modes])
    hi = np.array([lims[m].f_hi for m in hist.modes])
    thrust = int(np.sum(np.any((F < lo - 1e-6) | (F > hi + 1e-6), axis=1)))
    prev = np.vstack([hist.alpha0[None, :], A[:-1]])
    rate = int(np.sum(np.any(np.abs(wrap_angle(A - prev)) > rate_dt * (1 + 1e-6) + 1e-12, axis=1)))
    centre, half = sector_widths(hist, lims, rate_dt)
    sector = int(np.sum(np.any(np.abs(wrap_angle(A - centre)) > half + 1e-6, axis=1)))
    return {"thrust": thrust, "rate": rate, "sector": sector}


def quality(F, A, hist, params, opt=None):
    ach = _wrench(A, F, params.thrusters.positions)
    short = np.linalg.norm(hist.tau - ach, axis=1)
    tol = np.maximum(0.5, 1e-3 * np.linalg.norm(hist.tau, axis=1))
    met = short <= tol
    power = np.sum(np.abs(F) ** 1.5, axis=1)
    out = {"met": round(float(met.mean()), 4), "met_after_100": round(float(met[100:].mean()), 4),
           "mean_shortfall": round(float(short.mean()), 4), "max_shortfall": round(float(short.max()), 3),
           "mean_shortfall_after_100": round(float(short[100:].mean()), 4),
           "power_mean": round(float(power.mean()), 1)}
    if opt is not None:
        out["shortfall_ratio"] = (round(float(short.mean() / opt["mean_shortfall"]), 3)
                                  if opt["mean_shortfall"] > 1e-6 else None)
        out["power_ratio"] = round(float(power.mean() / opt["power_mean"]), 4)
    out["violations"] = violations(F, A, hist, params)
    return out, short


# ----------------------------------------------------------------------------- optimum
class HorizonNLP:
    """The whole-horizon allocation as one CasADi NLP over ``K`` steps, solved by IPOPT.

    Variables: azimuths ``a`` (n, K) unwrapped [rad], thrusts ``f`` (n, K) [N]
    (scaled by f_max), slack ``s+, s-`` (3, K) (scaled as the allocator's).
    ``B(a_k) f_k + S (s+_k - s-_k) = tau_k``; ``|a_k - a_(k-1)| <= rate dt``
    (``a_(-1)`` the start command, a parameter); mode thrust bounds;
    ``cos(a_k - c_k) >= cos(h_k)`` where a sector applies (``h_k < pi``).
    """

    def __init__(self, params, K, q1=1e3, q2=1e2, w_power=1.0):
        import casadi as ca
        th = params.thrusters
        self.n = n = th.n
        self.K = K
        self.fmax = fmax = float(th.thrust_max_n)
        self.positions = pos = th.positions
        l_ref = float(np.max(np.linalg.norm(pos, axis=1)))
        self.scale = np.array([fmax, fmax, fmax * l_ref])
        a = ca.SX.sym("a", n, K)
        fh = ca.SX.sym("f", n, K)
        sp = ca.SX.sym("sp", 3, K)
        sm = ca.SX.sym("sm", 3, K)
        tau = ca.SX.sym("tau", 3, K)
        cen = ca.SX.sym("c", n, K)
        a_init = ca.SX.sym("a0", n)
        lx, ly = pos[:, 0:1], pos[:, 1:2]
        c, s = ca.cos(a), ca.sin(a)
        f = fh * fmax
        X = ca.sum1(f * c)
        Y = ca.sum1(f * s)
        N = ca.sum1(f * (ca.repmat(ca.DM(lx), 1, K) * s - ca.repmat(ca.DM(ly), 1, K) * c))
        S = ca.DM(self.scale)
        eq = ca.vertcat(X, Y, N) + ca.repmat(S, 1, K) * (sp - sm) - tau
        da = ca.horzcat(a[:, 0] - a_init, a[:, 1:] - a[:, :-1])
        sec = ca.cos(a - cen)
        J = (q1 * ca.sum1(ca.sum2(sp + sm)) + q2 * ca.sum1(ca.sum2(sp * sp + sm * sm))
             + w_power * ca.sum1(ca.sum2((fh * fh + 1e-6) ** 0.75)))
        x = ca.vertcat(ca.vec(a), ca.vec(fh), ca.vec(sp), ca.vec(sm))
        g = ca.vertcat(ca.vec(eq), ca.vec(da), ca.vec(sec))
        p = ca.vertcat(ca.vec(tau), ca.vec(cen), a_init)
        self.solver = ca.nlpsol("horizon", "ipopt", {"x": x, "f": J, "g": g, "p": p},
                                {"ipopt": {"print_level": 0, "sb": "yes", "max_iter": 3000, "tol": 1e-8,
                                           "acceptable_tol": 1e-6, "mu_strategy": "adaptive"},
                                 "print_time": False})
        self.statuses: list[str] = []

    def solve(self, tau, lo, hi, centre, half, a_init, starts, rate_dt):
        """Best IPOPT solution over the given starts [(a (K, n) unwrapped, f (K, n))]:
        (cost, a, f, IPOPT status, index of the start)."""
        n, K = self.n, self.K
        lbg = np.concatenate([np.zeros(3 * K), np.full(n * K, -rate_dt * (1 - 1e-9)),
                              np.where(half.T.ravel(order="F") >= np.pi, -2.0,
                                       np.cos(np.minimum(half, np.pi)).T.ravel(order="F"))])
        ubg = np.concatenate([np.zeros(3 * K), np.full(n * K, rate_dt * (1 - 1e-9)), np.full(n * K, 2.0)])
        lbx = np.concatenate([np.full(n * K, -np.inf), (lo / self.fmax).T.ravel(order="F"), np.zeros(6 * K)])
        ubx = np.concatenate([np.full(n * K, np.inf), (hi / self.fmax).T.ravel(order="F"), np.full(6 * K, np.inf)])
        p = np.concatenate([tau.T.ravel(order="F"), centre.T.ravel(order="F"), a_init])
        best = None
        for i, (a0, f0) in enumerate(starts):
            ach = _wrench(a0, f0, self.positions)
            sl = (tau - ach) / self.scale
            x0 = np.concatenate([a0.T.ravel(order="F"), (f0 / self.fmax).T.ravel(order="F"),
                                 np.maximum(sl, 0).T.ravel(order="F"), np.maximum(-sl, 0).T.ravel(order="F")])
            sol = self.solver(x0=x0, p=p, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
            stats = self.solver.stats()
            xs = np.asarray(sol["x"]).ravel()
            a = xs[:n * K].reshape(K, n)
            f = np.clip(xs[n * K:2 * n * K].reshape(K, n) * self.fmax, lo, hi)
            J = float(sol["f"])
            ok = stats["return_status"] in IPOPT_SUCCESS
            self.statuses.append(stats["return_status"])
            # a failed solve (not converged, possibly infeasible) counts only when nothing succeeded
            if best is None or (ok, -J) > (best[5], -best[0]):
                best = (J, a, f, stats["return_status"], i, ok)
        return best[:5]


def _wrench(a, f, positions):
    """``B(a_k) f_k`` per row [N, N, N m]."""
    from vessel_model.dynamics import thrust_matrix
    return np.einsum("kij,kj->ki", np.stack([thrust_matrix(ak, positions) for ak in a]), f)


def _continued(plan, offset, L):
    """Rows ``offset:`` of ``plan``, the last one repeated up to ``L`` rows."""
    rest = plan[offset:offset + L]
    return np.vstack([rest, np.repeat(plan[-1:], L - len(rest), axis=0)])


def unwrap_start(A, alpha0):
    return np.unwrap(np.vstack([alpha0[None, :], A]), axis=0)[1:]


#: IPOPT statuses taken as a solved NLP.
IPOPT_SUCCESS = ("Solve_Succeeded", "Solved_To_Acceptable_Level")
#: Windows of the fallback when the whole-history NLP fails (steps, overlap).
FALLBACK_WINDOW = (1000, 200)


def horizon_optimum(hist, params, starts, window=None, overlap=200):
    """The optimum of ``hist``: one NLP over the whole history (``window`` None), falling back to
    overlapping windows of :data:`FALLBACK_WINDOW` when no start of it succeeds; with ``window``
    given, in windows of that many steps. Returns f, alpha (K, n), info (``info["method"]`` says which
    and why)."""
    K = len(hist.tau)
    if window is not None and window < K:
        F, A, info = windowed_optimum(hist, params, starts, window, overlap)
        info["method"] += " (--window given)"
        return F, A, info
    F, A, info = windowed_optimum(hist, params, starts, K, 0)
    if any(s in IPOPT_SUCCESS for s in info["ipopt_status"]):
        return F, A, info
    whole = info
    F, A, info = windowed_optimum(hist, params, starts, *FALLBACK_WINDOW)
    info["method"] += (f" (fallback: the whole-history NLP ended {', '.join(whole['ipopt_status'])} "
                       f"after {whole['wall_s']} s)")
    return F, A, info


def windowed_optimum(hist, params, starts, window, overlap):
    """The optimum of ``hist`` in overlapping windows (one window when ``window >= len(hist)``);
    returns f, alpha (K, n), info.

    ``starts`` is a dict name -> (alpha (K, n), f (K, n)) of whole-history plans; every
    window is solved from each of them (shifted to begin at the committed azimuth) and, after
    the first, from the previous window's own plan continued; the least-cost solution is
    committed. ``info["window_best"]`` names the start that won each window."""
    th = params.thrusters
    lims = {m.value: mode_limits(th, m) for m in AllocationMode}
    rate_dt = th.azimuth_rate_max_rad_s * DT
    K, n = len(hist.tau), th.n
    lo = np.array([lims[m].f_lo for m in hist.modes])
    hi = np.array([lims[m].f_hi for m in hist.modes])
    centre, half = sector_widths(hist, lims, rate_dt)
    names = list(starts)
    starts_u = [(unwrap_start(A, hist.alpha0), F) for A, F in starts.values()]
    W = min(window, K)
    nlps = {}
    F_opt, A_opt = np.zeros((K, n)), np.zeros((K, n))
    a_init = hist.alpha0.copy()
    k0 = 0
    winners = []
    t0 = time.perf_counter()
    windows = 0
    while k0 < K:
        k1 = min(k0 + W, K)
        L = k1 - k0
        if L not in nlps:
            nlps[L] = HorizonNLP(params, L)
        nlp = nlps[L]
        # shift each start so that it begins at the committed azimuth (same turns after it)
        sts = []
        for a_u, f in starts_u:
            seg = a_u[k0:k1]
            off = np.round((a_init - seg[0]) / (2 * np.pi)) * 2 * np.pi
            seg = seg + off
            sts.append((seg, f[k0:k1]))
        if windows > 0:  # also continue the previous window's own plan (held at its last step)
            sts.append((_continued(prev_a, k0 - prev_k0, L), _continued(prev_f, k0 - prev_k0, L)))
        J, a, f, status, won = nlp.solve(hist.tau[k0:k1], lo[k0:k1], hi[k0:k1], centre[k0:k1], half[k0:k1],
                                         a_init, sts, rate_dt)
        winners.append(names[won] if won < len(names) else "previous window")
        commit = L if k1 == K else L - overlap
        F_opt[k0:k0 + commit] = f[:commit]
        A_opt[k0:k0 + commit] = wrap_angle(a[:commit])
        a_init = a[commit - 1].copy()
        prev_a, prev_f, prev_k0 = a, f, k0
        k0 += commit
        windows += 1
    info = {"method": "whole history" if windows == 1 else f"{windows} overlapping windows of {W} steps "
            f"(overlap {overlap})",
            "ipopt_status": sorted({st for nlp in nlps.values() for st in nlp.statuses}),
            "wall_s": round(time.perf_counter() - t0, 1), "starts": names, "window_best": winners}
    return F_opt, A_opt, info


def preview_run(hist, params, lead_steps, options):
    """An allocator (``AzimuthAllocator`` keywords ``options``) fed the demand ``lead_steps``
    ahead (the last one held): a plan that turns before the demand changes, as a start for
    the optimum."""
    tau = np.vstack([hist.tau[lead_steps:], np.repeat(hist.tau[-1:], lead_steps, axis=0)])
    modes = np.concatenate([hist.modes[lead_steps:], np.repeat(hist.modes[-1:], lead_steps)])
    F, A, _ = run_online(AzimuthAllocator(params, DT, **options), History(hist.name, tau, modes, hist.alpha0))
    return A, F


# ----------------------------------------------------------------------------- closed loop
def closed_loop_effect(formulations):
    """dp_hold, los_transit and the demo with each formulation's allocator."""
    from hil import loop as loop_mod
    from hil.studies import demo as demo_mod
    from hil.loop.closed_loop import ClosedLoop
    from hil.loop.scenario import Scenario
    keep = ("dp_position_error_rms_m", "dp_heading_error_rms_deg", "cross_track_rms_m", "waypoints_reached",
            "allocation_infeasible_steps", "allocation_shortfall_max", "thrust_limit_violations",
            "azimuth_rate_violations", "allocation_failures", "path_finished_at_s")
    out = {}
    for name, kw in formulations.items():
        res = {}
        for scen_name in ("dp_hold", "los_transit"):
            scen = Scenario.from_yaml(ROOT / "scenarios" / f"{scen_name}.yaml")
            p = scen.params()
            alloc = AzimuthAllocator(p, scen.dt_s, **kw)
            loop = ClosedLoop(scen, allocator=alloc)
            alloc.reset(alpha=loop.plant.outputs()["alpha"])
            with _quiet():
                loop.run(progress=False)
            s = loop.summary()
            res[scen_name] = {k: s.get(k) for k in keep} | _shortfall(loop.log)
        setup = loop_mod.load_demo(ROOT / "scenarios" / "demo_harbour.yaml")
        orig_init = loop_mod.HmiClosedLoop.__init__

        def init(self, *a, _kw=kw, **k):
            orig_init(self, *a, **k)
            alpha0 = self.allocator.alpha.copy()
            self.allocator = AzimuthAllocator(self.params, self.dt, **_kw)
            self.allocator.reset(alpha=alpha0)

        with tempfile.TemporaryDirectory() as tmp, _quiet():
            loop_mod.HmiClosedLoop.__init__ = init
            try:
                s = demo_mod.run_demo(setup, tmp, progress=False, frames=False)
                import csv
                with open(Path(tmp) / "log.csv") as fh:
                    rows = list(csv.DictReader(fh))
            finally:
                loop_mod.HmiClosedLoop.__init__ = orig_init
        log = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
        res["demo"] = ({k: s.get(k) for k in keep + ("min_hazard_distance_m", "fallback_cross_track_rms_m",
                                                      "final_distance_to_dock_m", "complete")}
                       | _shortfall(log))
        out[name] = res
    return out


def _shortfall(log):
    short = np.sqrt(sum((log[f"tau_alloc_{a}"] - log[f"tau_d_{a}"]) ** 2 for a in "xyn"))
    return {"shortfall_mean": round(float(np.mean(short)), 4),
            "shortfall_p99": round(float(np.percentile(short, 99)), 3)}


# ----------------------------------------------------------------------------- main
def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--histories", default=",".join(ALL_HISTORIES),
                    help=f"comma-separated subset of {', '.join(ALL_HISTORIES)} (default: all)")
    ap.add_argument("--steps", type=int, default=3000, help="steps of the synthetic histories (default 3000)")
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--window", type=int, default=None,
                    help="solve the optimum in overlapping windows of this many steps (default: none, the whole "
                         "history as one NLP; windows of 1000 only as the fallback when that fails)")
    ap.add_argument("--overlap", type=int, default=200, help="overlap of the windows in steps (default 200)")
    ap.add_argument("--formulations", default=",".join(FORMULATIONS),
                    help=f"comma-separated subset of {', '.join(FORMULATIONS)}")
    ap.add_argument("--starts", type=int, default=2,
                    help="IPOPT starts from this many online runs, least mean shortfall first (default 2)")
    ap.add_argument("--preview", default="1",
                    help="and from the default and the plain allocator fed the demand this far ahead [s], "
                         "comma-separated (default 1; empty for none)")
    ap.add_argument("--no-optimum", action="store_true", help="skip the horizon optimum (ratios omitted)")
    ap.add_argument("--plans", type=Path, default=None, metavar="DIR",
                    help="keep the optimum's plans: DIR/<history>.npz (alpha, f) of an earlier run is one more "
                         "IPOPT start, and the plan found is written back (the optimum never gets worse from run "
                         "to run)")
    ap.add_argument("--closed-loop", action="store_true", help="also run dp_hold, los_transit and the demo")
    args = ap.parse_args(argv)
    if args.steps < 200:
        ap.error("--steps: expected at least 200")
    if args.window is not None and not (0 <= args.overlap < args.window):
        ap.error("--overlap: expected 0 <= overlap < window")
    try:
        previews = [float(v) for v in args.preview.split(",") if v.strip()]
    except ValueError:
        ap.error(f"--preview: expected comma-separated times in s, got {args.preview!r}")
    if any(not (0 < v <= 10) for v in previews):
        ap.error(f"--preview: expected times in (0, 10] s, got {args.preview!r}")
    if args.starts < 0 or (args.starts == 0 and not previews):
        ap.error("--starts: expected >= 1 (or >= 0 with --preview times)")
    forms = [f.strip() for f in args.formulations.split(",") if f.strip()]
    for f in forms:
        if f not in FORMULATIONS:
            ap.error(f"--formulations: unknown {f!r}; expected some of {', '.join(FORMULATIONS)}")
    if BASELINE not in forms:
        forms.insert(0, BASELINE)
    params = milliampere()
    hists = make_histories([h.strip() for h in args.histories.split(",") if h.strip()], args.steps, args.seed,
                           params)
    allocs = {f: AzimuthAllocator(params, DT, **FORMULATIONS[f]) for f in forms}
    result = {"benchmark": "allocation_quality", "dt_s": DT, "seed": args.seed,
              "met_rule": "|tau_d - tau| <= max(0.5 N, 1e-3 |tau_d|)",
              "timing": "thread CPU time per allocate call; time_ratio = median / median of "
                        f"'{BASELINE}' on the same history in the same run",
              "machine": {"cpus": os.cpu_count(),
                          "load_avg_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None},
              "formulations": {f: FORMULATIONS[f] for f in forms}, "histories": {}}
    for hist in hists:
        runs = {f: run_online(a, hist) for f, a in allocs.items()}
        entry = {"steps": len(hist.tau), "modes": sorted(set(hist.modes.tolist()))}
        if hist.note:
            entry["note"] = hist.note
        opt = None
        if not args.no_optimum:
            # IPOPT starts from the online runs with the least mean shortfall and from previews
            ranked = sorted(runs, key=lambda f: quality(runs[f][0], runs[f][1], hist, params)[0]["mean_shortfall"])
            starts = {f: (runs[f][1], runs[f][0]) for f in ranked[:args.starts]}
            for lead in previews:
                for f in PREVIEW_FROM:
                    starts[f"{f}, preview {lead:g} s"] = preview_run(hist, params, int(round(lead / DT)),
                                                                     FORMULATIONS[f])
            plan = None if args.plans is None else args.plans / f"{hist.name}_{len(hist.tau)}_{args.seed}.npz"
            if plan is not None and plan.exists():
                with np.load(plan) as z:
                    starts["earlier optimum (--plans)"] = (z["alpha"], z["f"])
            F_o, A_o, info = horizon_optimum(hist, params, starts, args.window, args.overlap)
            if plan is not None:
                plan.parent.mkdir(parents=True, exist_ok=True)
                np.savez(plan, alpha=A_o, f=F_o)
            opt, _ = quality(F_o, A_o, hist, params)
            opt.update(info)
            entry["optimum"] = opt
        base_med = float(np.median(runs[BASELINE][2]))
        for f, (F, A, t) in runs.items():
            q, _ = quality(F, A, hist, params, opt)
            q["median_us"] = round(float(np.median(t)) / 1e3, 2)
            q["p99_us"] = round(float(np.percentile(t, 99)) / 1e3, 2)
            q["time_ratio"] = round(float(np.median(t)) / base_med, 3)
            entry[f] = q
        result["histories"][hist.name] = entry
        print(f"{hist.name}: done", file=sys.stderr)
    if args.closed_loop:
        result["closed_loop"] = closed_loop_effect({f: FORMULATIONS[f] for f in forms if f in CLOSED_LOOP})
    json.dump(result, sys.stdout, indent=1)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
