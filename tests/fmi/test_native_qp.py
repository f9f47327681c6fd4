"""The compiled loop's allocation QP solver (hil/fmi/native_loop/nl_qp.c) against DAQP.

The C file is compiled here on its own and called through cffi; DAQP runs through CasADi's conic, the
solver the Python loop's allocator calls. The QPs have the allocation's shape (4 thrusts, 4 azimuth
changes, 6 slacks; three wrench rows), drawn at random, with the cases that make an active-set method
work: saturated thrusters, an unreachable wrench (slacks free), fixed variables, a wide and a narrow
azimuth window.
"""
from __future__ import annotations

import subprocess
from pathlib import Path

import casadi as ca
import cffi
import numpy as np
import pytest

from hil.fmi.fmu.native import find_compiler
from hil.fmi.native_loop import QP_SOURCE, NativeLoop
from hil.loop.scenario import Scenario

ROOT = Path(__file__).resolve().parents[2]
N = 14
CDEF = """
int nl_qp_solve(int n, int m, const double *h, const double *g, const double *A, const double *b,
                const double *l, const double *u, double *x, double *lam_a, double *lam_x, double *f);
void nl_qp_reset(void);
void nl_qp_counts(long *out);
"""


@pytest.fixture(scope="module")
def qp(tmp_path_factory):
    out = tmp_path_factory.mktemp("nlqp") / "nlqp.so"
    subprocess.run([find_compiler(), "-O2", "-shared", "-fPIC", str(QP_SOURCE), "-o", str(out), "-lm"], check=True)
    ffi = cffi.FFI()
    ffi.cdef(CDEF)
    lib = ffi.dlopen(str(out))

    def solve(h, g, A, b, lb, ub, m=3):
        n = len(h)
        x, la, lx, f = ffi.new("double[]", n), ffi.new("double[]", m), ffi.new("double[]", n), ffi.new("double *")
        args = [np.ascontiguousarray(v, dtype=float) for v in (h, g, np.asarray(A).ravel(order="F"), b, lb, ub)]
        ok = lib.nl_qp_solve(n, m, *(ffi.from_buffer("double[]", a) for a in args), x, la, lx, f)
        return ok, np.frombuffer(ffi.buffer(x), float).copy(), np.frombuffer(ffi.buffer(la), float).copy(), \
            np.frombuffer(ffi.buffer(lx), float).copy(), f[0]

    return solve, lib


def _daqp():
    return ca.conic("ref", "daqp", {"h": ca.Sparsity.diag(N), "a": ca.Sparsity.dense(3, N)},
                    {"daqp": {"primal_tol": 1e-12}, "error_on_fail": False})


def _random_qp(rng, kind):
    ang = rng.uniform(-np.pi, np.pi, 4)
    pos = np.array([[1.8, 0.9], [1.8, -0.9], [-1.8, 0.9], [-1.8, -0.9]])
    B = np.vstack([np.cos(ang), np.sin(ang), pos[:, 0] * np.sin(ang) - pos[:, 1] * np.cos(ang)])
    D = rng.normal(0.0, 0.1, (3, 4))
    A = np.hstack([B, D, np.eye(3), -np.eye(3)])
    h = np.concatenate([np.full(4, 4.0), rng.uniform(6.0, 30.0, 4), np.full(6, 200.0)])
    g = np.concatenate([np.zeros(4), rng.normal(0.0, 5.0, 4), np.full(6, 1000.0)])
    step = 0.025 if kind != "wide" else 0.5
    lb = np.concatenate([np.zeros(4), np.full(4, -step), np.zeros(6)])
    ub = np.concatenate([np.ones(4), np.full(4, step), np.full(6, np.inf)])
    scale = {"reachable": 0.1, "wide": 0.3, "saturated": 1.5, "unreachable": 6.0, "fixed": 0.1}[kind]
    b = rng.normal(0.0, scale, 3)
    if kind == "fixed":                       # an azimuth walking back to its sector: both bounds equal
        lb[5] = ub[5] = 0.02
        lb[6] = ub[6] = -0.025
    return h, g, A, b, lb, ub


def _kkt(h, g, A, b, lb, ub, x, la, lx):
    """Largest violation of the QP's optimality conditions (CasADi's sign convention)."""
    stat = np.abs(h * x + g + A.T @ la + lx).max()
    feas = max(np.abs(A @ x - b).max(), np.maximum(lb - x, 0).max(), np.maximum(x - ub, 0).max())
    inner = (x > lb + 1e-12) & (x < ub - 1e-12)
    free_sign = lb == ub                      # a fixed variable's multiplier has either sign
    low, up = (x <= lb + 1e-12) & ~free_sign, (x >= ub - 1e-12) & ~free_sign
    comp = max(np.abs(lx[inner]).max(initial=0.0), np.maximum(lx[low], 0).max(initial=0.0),
               np.maximum(-lx[up], 0).max(initial=0.0))
    return max(stat, feas, comp)


@pytest.mark.parametrize("kind", ["reachable", "wide", "saturated", "unreachable", "fixed"])
def test_dual_newton_finds_daqps_solution(qp, kind):
    solve, lib = qp
    ref = _daqp()
    rng = np.random.default_rng({"reachable": 1, "wide": 2, "saturated": 3, "unreachable": 4, "fixed": 5}[kind])
    lib.nl_qp_reset()
    worst, handed = 0.0, 0
    for _ in range(300):
        h, g, A, b, lb, ub = _random_qp(rng, kind)
        ok, x, la, lx, f = solve(h, g, A, b, lb, ub)
        if not ok:                             # not finished in NLQP_MAX_IT steps: the loop asks DAQP
            handed += 1
            continue
        assert _kkt(h, g, A, b, lb, ub, x, la, lx) <= 1e-9
        sol = ref(h=ca.diag(h), g=g, a=A, lba=b, uba=b, lbx=lb, ubx=ub)
        worst = max(worst, float(np.abs(x - np.array(sol["x"]).ravel()).max()))
        assert f == pytest.approx(float(sol["cost"]), rel=1e-7, abs=1e-10)
    assert worst <= 1e-9
    assert handed <= 3                         # independent random QPs, no warm start: about 1 in 10,000
    if kind == "unreachable":                   # the slacks carry the shortfall: multipliers beyond the L1 weight
        assert np.abs(la).max() > 1000.0


def test_what_is_not_this_qp_is_handed_back(qp):
    solve, lib = qp
    rng = np.random.default_rng(7)
    h, g, A, b, lb, ub = _random_qp(rng, "reachable")
    assert solve(h, g, A[:2], b[:2], lb, ub, m=2)[0] == 0            # two rows: not the wrench QP
    bad_h = h.copy()
    bad_h[3] = 0.0
    assert solve(bad_h, g, A, b, lb, ub)[0] == 0                    # a zero weight: not strictly convex
    bad_b = b.copy()
    bad_b[0] = np.nan
    assert solve(h, g, A, bad_b, lb, ub)[0] == 0             # a NaN demand
    bad_g = g.copy()
    bad_g[5] = np.inf
    assert solve(h, bad_g, A, b, lb, ub)[0] == 0             # an infinite gradient
    crossed = lb.copy()
    crossed[4] = ub[4] + 0.1
    assert solve(h, g, A, b, crossed, ub)[0] == 0             # crossed bounds
    big = 65                                                   # more variables than the solver holds
    assert solve(np.ones(big), np.zeros(big), np.ones((3, big)), b, -np.ones(big), np.ones(big))[0] == 0
    assert solve(h, g, A, b, lb, ub)[0] == 1


@pytest.mark.parametrize("name", ["dp_hold", "los_transit"])
def test_the_loop_solves_every_allocation_qp_itself(name):
    sc = Scenario.from_yaml(ROOT / "scenarios" / f"{name}.yaml")
    nl = NativeLoop(sc)
    c0 = nl.qp_counts()
    log, _, err = nl.run()
    c1 = nl.qp_counts()
    assert err is None
    # n_iter = 4 linearisations a step; the first two always run, the later ones until the iterate converged
    assert 2 * sc.n_steps <= c1["solves"] - c0["solves"] <= 4 * sc.n_steps
    if name == "dp_hold":       # station keeping converges: the skip holds about one QP in seven
        assert c1["solves"] - c0["solves"] < 3.5 * sc.n_steps
    assert c1["handed_to_daqp"] == c0["handed_to_daqp"]
    assert (c1["newton_iterations"] - c0["newton_iterations"]) / (4 * sc.n_steps) < 3.0
