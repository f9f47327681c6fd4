"""Benchmark: thrust allocation solve time, CasADi conic QP vs scipy SLSQP vs pseudo-inverse.

The QP is timed in both formulations (linearised, the default; extended).

All three allocate the same seeded sequence of wrenches. SLSQP solves exactly
the QP of :class:`allocation.AzimuthAllocator` and is reset to the QP's state
before every call, so each timed call is the same problem. Prints one JSON
object (times in microseconds per ``allocate`` call, Python overhead included:
wall clock, and the CPU time of the calling thread, which a shared machine's
other load disturbs less).

    .venv/bin/python benchmarks/bench_allocation.py [--calls 2000] [--seed 7]
"""
from __future__ import annotations

import argparse
import contextlib
import json
import os
import platform
import sys
import time

import numpy as np

from allocation import SOLVER_PREFERENCE, AzimuthAllocator, PseudoInverseAllocator, SLSQPAllocator
from vessel_model import milliampere, wrap_angle

DT = 0.05


def wrench_sequence(n: int, seed: int) -> np.ndarray:
    """Seeded wrench demand [X N, Y N, N N m], shape (n, 3), shaped like a DP or
    path-following controller's output at 20 Hz: every 5 s a new random target
    (now and then beyond the thrust envelope), approached with a 1 s time
    constant, plus small per-step noise."""
    rng = np.random.default_rng(seed)
    scale = np.array([250.0, 250.0, 300.0])
    tau = np.zeros((n, 3))
    cur = np.zeros(3)
    target = np.zeros(3)
    for k in range(n):
        if k % 100 == 0:
            target = rng.normal(size=3) * scale
        cur = cur + DT / 1.0 * (target - cur) + rng.normal(size=3) * 0.02 * scale
        tau[k] = cur
    return tau


@contextlib.contextmanager
def stdout_to_stderr():
    """Send file descriptor 1 to stderr for a while (qpOASES prints a banner on
    stdout when it loads; the JSON object must stay alone on stdout)."""
    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        yield
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def _stats(times) -> dict:
    wall = np.asarray([w for w, _ in times], dtype=float) / 1e3
    cpu = np.asarray([c for _, c in times], dtype=float) / 1e3
    return {"median_us": round(float(np.median(wall)), 2), "p99_us": round(float(np.percentile(wall, 99)), 2),
            "mean_us": round(float(np.mean(wall)), 2),
            "cpu_median_us": round(float(np.median(cpu)), 2), "cpu_p99_us": round(float(np.percentile(cpu, 99)), 2)}


def time_allocator(alloc, taus, follow=None, warmup: int = 50):
    """Time ``alloc.allocate`` over ``taus`` (wall clock and this thread's CPU time, ns);
    if ``follow`` is given, reset to those states before each call."""
    for tau in taus[:warmup]:
        alloc.allocate(tau)
    alloc.reset()
    times, results = [], []
    for k, tau in enumerate(taus):
        if follow is not None:
            alloc.reset(**follow[k])
        c0 = time.thread_time_ns()
        t0 = time.perf_counter_ns()
        r = alloc.allocate(tau)
        t1 = time.perf_counter_ns()
        c1 = time.thread_time_ns()
        times.append((t1 - t0, c1 - c0))
        results.append(r)
    return times, results


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--calls", type=int, default=2000, help="wrenches in the sequence (default 2000)")
    ap.add_argument("--slsqp-calls", type=int, default=None, help="SLSQP calls (default: --calls)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--no-plugins", action="store_true", help="skip the other conic plugins")
    args = ap.parse_args(argv)
    if args.calls < 10:
        ap.error("--calls: expected at least 10")
    params = milliampere()
    taus = wrench_sequence(args.calls, args.seed)

    qp = AzimuthAllocator(params, DT)
    # states before each call, to pose SLSQP the same problem
    qp.reset()
    states = []
    for tau in taus:
        states.append(qp.state)
        qp.allocate(tau)
    t_qp, r_qp = time_allocator(qp, taus)
    feas = [r.feasible for r in r_qp]
    resid = max((float(np.abs(r.slack).max()) for r in r_qp if r.feasible), default=0.0)

    n_sl = args.slsqp_calls or args.calls
    sl = SLSQPAllocator(params, DT)
    t_sl, r_sl = time_allocator(sl, taus[:n_sl], follow=states, warmup=5)
    agree_f = max(float(np.abs(a.f - b.f).max()) for a, b in zip(r_qp, r_sl))
    agree_a = max(float(np.abs(wrap_angle(a.alpha - b.alpha)).max()) for a, b in zip(r_qp, r_sl))

    pinv = PseudoInverseAllocator(params)
    t_pi, r_pi = time_allocator(pinv, taus)

    ext = AzimuthAllocator(params, DT, formulation="extended")
    t_ex, r_ex = time_allocator(ext, taus)

    plugins = {}
    if not args.no_plugins:
        for name in SOLVER_PREFERENCE:
            if name == qp.plugin:
                continue
            try:
                with stdout_to_stderr():
                    other = AzimuthAllocator(params, DT, solver=name)
            except (ValueError, RuntimeError):
                continue
            n_o = min(args.calls, 500)
            with stdout_to_stderr():
                t_o, r_o = time_allocator(other, taus[:n_o], follow=states)
            plugins[name] = dict(_stats(t_o), ok=bool(all(r.ok for r in r_o)),
                                 max_thrust_diff_n=round(max(float(np.abs(a.f - b.f).max())
                                                             for a, b in zip(r_qp, r_o)), 6),
                                 calls=n_o)

    s_qp, s_sl, s_pi = _stats(t_qp), _stats(t_sl), _stats(t_pi)
    out = {
        "benchmark": "allocation",
        "calls": args.calls,
        "slsqp_calls": n_sl,
        "seed": args.seed,
        "dt_s": DT,
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(),
                    "load_avg_1min": round(os.getloadavg()[0], 2) if hasattr(os, "getloadavg") else None},
        "qp": dict(s_qp, plugin=qp.plugin, n_iter=qp.options.n_iter,
                   feasible_fraction=round(float(np.mean(feas)), 4),
                   max_residual_when_feasible=resid, all_ok=bool(all(r.ok for r in r_qp))),
        "slsqp": dict(s_sl, max_thrust_diff_vs_qp_n=round(agree_f, 6),
                      max_azimuth_diff_vs_qp_rad=round(agree_a, 8)),
        "qp_extended": dict(_stats(t_ex), plugin=ext.plugin,
                            feasible_fraction=round(float(np.mean([r.feasible for r in r_ex])), 4),
                            all_ok=bool(all(r.ok for r in r_ex))),
        "pseudo_inverse": dict(s_pi, feasible_fraction=round(float(np.mean([r.feasible for r in r_pi])), 4)),
        "ratio_qp_over_slsqp_median": round(s_qp["median_us"] / s_sl["median_us"], 5),
        "speedup_slsqp_over_qp_median": round(s_sl["median_us"] / s_qp["median_us"], 1),
        "ratio_qp_over_pseudo_inverse_median": round(s_qp["median_us"] / s_pi["median_us"], 3),
        "other_conic_plugins": plugins,
    }
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
