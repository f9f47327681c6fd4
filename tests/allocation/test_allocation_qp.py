"""AzimuthAllocator: a real CasADi conic QP meets reachable wrenches and respects every limit."""
import dataclasses
import logging

import numpy as np
import pytest

from allocation import AllocationMode, AllocationResult, AzimuthAllocator
from vessel_model import milliampere, thrust_matrix, wrap_angle

DT = 0.05


@pytest.fixture(scope="module")
def params():
    return milliampere()


@pytest.fixture(scope="module")
def alloc(params):
    return AzimuthAllocator(params, DT)


def rate_step(params):
    return params.thrusters.azimuth_rate_max_rad_s * DT


def run(alloc, tau, steps, mode="dp", check=None):
    """Call ``allocate`` ``steps`` times with the same wrench; ``check(prev_alpha, result)`` each step."""
    out = None
    for _ in range(steps):
        prev = alloc.alpha.copy()
        out = alloc.allocate(np.asarray(tau, dtype=float), mode=mode)
        if check is not None:
            check(prev, out)
    return out


def limit_checker(params, mode="dp", alloc=None):
    th = params.thrusters
    lim = alloc.limits(mode) if alloc is not None else None

    def check(prev, r):
        assert np.all(np.isfinite(r.f)) and np.all(np.isfinite(r.alpha))
        dalpha = wrap_angle(r.alpha - prev)
        assert np.all(np.abs(dalpha) <= th.azimuth_rate_max_rad_s * DT * (1 + 1e-9))
        assert np.all(r.alpha >= -np.pi) and np.all(r.alpha < np.pi)
        if lim is not None:
            assert np.all(r.f >= lim.f_lo - 1e-9) and np.all(r.f <= lim.f_hi + 1e-9)
        else:
            assert np.all(r.f >= th.thrust_min_n - 1e-9) and np.all(r.f <= th.thrust_max_n + 1e-9)
        np.testing.assert_allclose(thrust_matrix(r.alpha, th.positions) @ r.f, r.tau, atol=1e-9)
    return check


# --------------------------------------------------------------------------- DP, feasible
@pytest.mark.parametrize("tau", [[200.0, 0.0, 0.0], [-300.0, 100.0, 50.0], [0.0, 0.0, 300.0],
                                 [50.0, -250.0, -120.0], [-300.0, 0.0, 0.0], [0.0, 400.0, 0.0]])
def test_dp_feasible_constant_wrench_is_met(alloc, params, tau):
    # from all azimuths ahead, including wrenches that need every thruster turned round
    alloc.reset()
    r = run(alloc, tau, 300, check=limit_checker(params))
    assert r.ok and r.feasible and r.message == ""
    np.testing.assert_allclose(r.tau, tau, atol=1e-3)
    np.testing.assert_allclose(r.slack, np.asarray(tau) - r.tau, atol=1e-12)
    np.testing.assert_allclose(r.slack, 0.0, atol=1e-3)


def test_dp_met_immediately_when_reachable_at_current_angles(alloc):
    # all azimuths ahead; a forward wrench needs no turning: met on the first call, no slack
    alloc.reset()
    r = alloc.allocate([400.0, 0.0, 0.0])
    assert r.feasible
    np.testing.assert_allclose(r.tau, [400.0, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(r.f, 100.0, atol=1e-6)


def test_dp_slowly_varying_wrench_met_while_turning(alloc):
    # a smooth wrench history well inside the envelope: after the first turn-in, met every step
    alloc.reset()
    t = np.arange(0, 60.0, DT)
    taus = np.stack([150 * np.cos(0.05 * t), 120 * np.sin(0.04 * t), 80 * np.sin(0.03 * t)], axis=1)
    errs = []
    for k, tau in enumerate(taus):
        r = alloc.allocate(tau)
        if k > 200:
            errs.append(np.abs(r.tau - tau).max())
    assert max(errs) < 1e-3


# --------------------------------------------------------------------------- infeasible
def test_infeasible_surge_saturates_and_keeps_the_rest(alloc, params):
    alloc.reset()
    fmax = params.thrusters.thrust_max_n
    r = run(alloc, [5000.0, 0.0, 0.0], 5, check=limit_checker(params))
    assert r.ok and not r.feasible
    np.testing.assert_allclose(r.f, fmax, atol=1e-6)
    np.testing.assert_allclose(r.tau, [4 * fmax, 0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(r.slack, [5000.0 - 4 * fmax, 0.0, 0.0], atol=1e-6)


def test_infeasible_yaw_best_effort(alloc, params):
    alloc.reset()
    th = params.thrusters
    n_max = th.thrust_max_n * np.sum(np.linalg.norm(th.positions, axis=1))  # all thrusters tangential
    r = run(alloc, [0.0, 0.0, 2 * n_max], 400, check=limit_checker(params))
    assert r.ok and not r.feasible
    np.testing.assert_allclose(r.tau[:2], 0.0, atol=1e-3)
    assert r.tau[2] > 0.99 * n_max
    np.testing.assert_allclose(r.f, th.thrust_max_n, atol=1e-6)


def test_random_wrenches_never_violate_a_bound(alloc, params, rng):
    alloc.reset()
    check = limit_checker(params)
    for tau in rng.normal(size=(400, 3)) * [800.0, 800.0, 1500.0]:
        prev = alloc.alpha.copy()
        r = alloc.allocate(tau)
        check(prev, r)
        assert r.ok
        assert r.feasible == bool(np.linalg.norm(r.slack) <= 1e-3)


# --------------------------------------------------------------------------- transit
def transit_setup(alloc, params):
    alloc.reset(alpha=params.thrusters.transit_angles_rad)


@pytest.mark.parametrize("tau", [[300.0, 0.0, 0.0], [200.0, 0.0, 120.0], [250.0, 20.0, -150.0],
                                 [100.0, 0.0, 60.0]])
def test_transit_forward_and_yaw_met_inside_sector(alloc, params, tau):
    th = params.thrusters
    transit_setup(alloc, params)
    centre = np.asarray(th.transit_angles_rad)
    fore = np.cos(centre) < 0

    def check(prev, r):
        limit_checker(params, "transit", alloc)(prev, r)
        assert np.all(np.abs(wrap_angle(r.alpha - centre)) <= th.transit_sector_half_width_rad + 1e-9)
        assert np.all(r.f[fore] <= 1e-9) and np.all(r.f[~fore] >= -1e-9)

    r = run(alloc, tau, 200, mode="transit", check=check)
    assert r.ok and r.feasible
    np.testing.assert_allclose(r.tau, tau, atol=1e-3)


def test_transit_cannot_turn_on_the_spot(alloc, params):
    # every transit thruster pushes the hull forward (fore pair pulling at ~pi, aft pair pushing
    # at ~0), so a pure yaw moment with zero surge is out of reach: nothing is produced
    transit_setup(alloc, params)
    r = run(alloc, [0.0, 0.0, 200.0], 100, mode="transit")
    assert r.ok and not r.feasible
    np.testing.assert_allclose(r.f, 0.0, atol=1e-6)
    np.testing.assert_allclose(r.slack, [0.0, 0.0, 200.0], atol=1e-6)


def test_transit_fore_pair_pulls_forward(alloc, params):
    transit_setup(alloc, params)
    r = run(alloc, [400.0, 0.0, 0.0], 50, mode=AllocationMode.TRANSIT)
    th = params.thrusters
    fore = np.cos(np.asarray(th.transit_angles_rad)) < 0
    assert np.all(r.f[fore] < -10.0)           # reversed thrust ...
    assert np.all(np.cos(r.alpha[fore]) < 0)   # ... at alpha ~ pi: a forward force
    np.testing.assert_allclose(r.tau, [400.0, 0.0, 0.0], atol=1e-3)


def test_mode_switch_walks_azimuths_at_the_rate_limit(alloc, params):
    th = params.thrusters
    centre = np.asarray(th.transit_angles_rad)
    alloc.reset()
    run(alloc, [0.0, 0.0, 300.0], 200)           # DP: thrusters turned tangential
    start = alloc.alpha.copy()
    assert np.any(np.abs(wrap_angle(start - centre)) > th.transit_sector_half_width_rad)
    dist = np.abs(wrap_angle(start - centre)) - th.transit_sector_half_width_rad
    steps_needed = int(np.ceil(dist.max() / rate_step(params)))
    inside_at = None
    for k in range(steps_needed + 100):
        prev = alloc.alpha.copy()
        r = alloc.allocate([200.0, 0.0, 0.0], mode="transit")
        assert r.ok
        dalpha = np.abs(wrap_angle(r.alpha - prev))
        assert np.all(dalpha <= rate_step(params) * (1 + 1e-9))
        outside = np.abs(wrap_angle(r.alpha - centre)) > th.transit_sector_half_width_rad + 1e-9
        # a thruster outside its sector moves at the full rate towards it
        np.testing.assert_allclose(dalpha[np.abs(wrap_angle(prev - centre)) >
                                          th.transit_sector_half_width_rad + rate_step(params)],
                                   rate_step(params), rtol=1e-6)
        if inside_at is None and not outside.any():
            inside_at = k
    assert inside_at is not None and inside_at <= steps_needed + 1
    assert r.feasible
    np.testing.assert_allclose(r.tau, [200.0, 0.0, 0.0], atol=1e-3)
    # and back to DP: free again, still rate limited, wrench met
    r = run(alloc, [-200.0, 100.0, 0.0], 300, mode="dp", check=limit_checker(params))
    assert r.feasible


# --------------------------------------------------------------------------- sectors
def test_dp_sectors_are_respected(params, rng):
    lo, hi = -2.0, 2.0  # forbid pointing aft
    alloc = AzimuthAllocator(params, DT, dp_sectors=[[lo, hi]] * 4)
    check = limit_checker(params)
    for tau in rng.normal(size=(300, 3)) * [400.0, 400.0, 400.0]:
        prev = alloc.alpha.copy()
        r = alloc.allocate(tau)
        check(prev, r)
        assert np.all(r.alpha >= lo - 1e-9) and np.all(r.alpha <= hi + 1e-9)
    # a pure astern wrench: met from inside the sector (cos 2 < 0: the edges push a little aft)
    r = run(alloc, [-300.0, 0.0, 0.0], 300)
    assert np.all(r.alpha >= lo - 1e-9) and np.all(r.alpha <= hi + 1e-9)
    assert r.feasible and np.all(np.abs(np.abs(r.alpha) - 2.0) < 1e-6)
    # beyond what the sector edges can push: best effort inside the sector
    r = run(alloc, [-600.0, 0.0, 0.0], 100)
    assert np.all(r.alpha >= lo - 1e-9) and np.all(r.alpha <= hi + 1e-9)
    assert not r.feasible and r.tau[0] < 0.0


def test_dp_sector_across_pi(params):
    # allowed interval through +-pi (counter-clockwise from 2.5 to -2.5 rad)
    alloc = AzimuthAllocator(params, DT, dp_sectors=[[2.5, -2.5]] * 4)
    alloc.reset(alpha=[np.pi - 0.1] * 4)
    r = run(alloc, [-300.0, 0.0, 0.0], 200)
    assert r.feasible
    assert np.all(np.abs(wrap_angle(r.alpha - np.pi)) <= np.pi - 2.5 + 1e-9)
    r = run(alloc, [300.0, 0.0, 0.0], 200)       # forward is forbidden: cannot be met
    assert not r.feasible
    assert np.all(np.abs(wrap_angle(r.alpha - np.pi)) <= np.pi - 2.5 + 1e-9)


# --------------------------------------------------------------------------- wrap-around
def test_wrap_around_near_pi(alloc, params):
    # start just either side of +-pi; astern wrench: stay at pi, never jump by 2 pi
    alloc.reset(alpha=[np.pi - 0.01, -np.pi + 0.01, np.pi - 0.02, -np.pi + 0.02])
    r = run(alloc, [-400.0, 0.0, 0.0], 300, check=limit_checker(params))
    assert r.feasible
    np.testing.assert_allclose(np.abs(wrap_angle(r.alpha - np.pi)), 0.0, atol=1e-5)


def test_turns_the_short_way_through_pi(alloc, params):
    target = -np.pi + 0.2
    start = np.pi - 0.1
    alloc.reset(alpha=[start] * 4)
    tau = 400.0 * np.array([np.cos(target), np.sin(target), 0.0])
    r = None
    for k in range(40):
        prev = alloc.alpha.copy()
        r = alloc.allocate(tau)
        limit_checker(params)(prev, r)
    # 0.3 rad the short way at 0.025 rad per step: done long before 40 steps
    assert r.feasible
    np.testing.assert_allclose(wrap_angle(r.alpha - target), 0.0, atol=1e-4)


# --------------------------------------------------------------------------- failures
def test_solver_nan_returns_last_valid_command(params, monkeypatch, caplog):
    alloc = AzimuthAllocator(params, DT)
    good = run(alloc, [200.0, 50.0, 30.0], 50)
    monkeypatch.setattr(alloc, "_qp", lambda: np.full(alloc.problem.n_out, np.nan))
    with caplog.at_level(logging.WARNING, logger="allocation.qp"):
        bad = alloc.allocate([100.0, -20.0, 0.0])
    assert not bad.ok and not bad.feasible and "non-finite" in bad.message
    np.testing.assert_array_equal(bad.f, good.f)
    np.testing.assert_array_equal(bad.alpha, good.alpha)
    np.testing.assert_allclose(bad.tau, good.tau, atol=1e-9)
    assert np.all(np.isfinite(bad.slack))
    assert any("repeating the last valid command" in rec.getMessage() for rec in caplog.records)


def test_solver_exception_and_out_of_bounds_are_failures(params, monkeypatch):
    alloc = AzimuthAllocator(params, DT)
    good = run(alloc, [0.0, 100.0, 0.0], 50)

    def boom():
        raise RuntimeError("solver crashed")
    monkeypatch.setattr(alloc, "_qp", boom)
    r = alloc.allocate([0.0, 100.0, 0.0])
    assert not r.ok and "solver crashed" in r.message
    np.testing.assert_array_equal(r.f, good.f)

    out = np.zeros(alloc.problem.n_out)
    out[2 * alloc.n + 3] = 0.5  # bound violation reported by the step function
    monkeypatch.setattr(alloc, "_qp", lambda: out)
    r = alloc.allocate([0.0, 100.0, 0.0])
    assert not r.ok and "outside the bounds" in r.message
    np.testing.assert_array_equal(r.alpha, good.alpha)
    monkeypatch.undo()
    assert alloc.allocate([0.0, 100.0, 0.0]).ok    # and recovers with the real solver


# --------------------------------------------------------------------------- API and bad input
def test_result_unpacks_and_is_frozen(alloc):
    alloc.reset()
    res = alloc.allocate([100.0, 0.0, 0.0])
    f, alpha, tau = res
    assert f.shape == (4,) and alpha.shape == (4,) and tau.shape == (3,)
    with pytest.raises(dataclasses.FrozenInstanceError):
        res.f = np.zeros(4)
    with pytest.raises(ValueError):
        res.f[0] = 1.0


def test_result_is_the_step_output_and_the_slack_its_shortfall(params):
    alloc = AzimuthAllocator(params, DT)
    rng = np.random.default_rng(11)
    n = alloc.n
    for k in range(200):
        tau_d = rng.normal(0.0, 250.0, 3) * (3.0 if k % 7 == 0 else 1.0)  # now and then out of reach
        r = alloc.allocate(tau_d, mode="transit" if k % 5 == 0 else "dp")
        out = alloc._out
        assert r.ok
        np.testing.assert_array_equal(r.f, out[0:n])
        np.testing.assert_array_equal(r.alpha, out[n:2 * n])
        np.testing.assert_array_equal(r.tau, out[2 * n:2 * n + 3])
        np.testing.assert_array_equal(r.slack, tau_d - r.tau)
        assert r.feasible is bool(r.slack @ r.slack <= alloc.options.feasibility_tol ** 2)
        assert r.ok is True and r.message == ""
        for arr in (r.f, r.alpha, r.tau, r.slack):
            assert arr.dtype == np.float64 and not arr.flags.writeable
        assert alloc.f is r.f and alloc.alpha is r.alpha  # the state is the command, read-only
        np.testing.assert_array_equal(alloc.state["memory"], out[alloc._lay["memory_out"]])
    kept = alloc.allocate([50.0, 0.0, 0.0])
    f_kept = kept.f.copy()
    alloc.allocate([-300.0, 100.0, 50.0])       # a later step leaves an earlier result as it was
    np.testing.assert_array_equal(kept.f, f_kept)


def test_result_from_other_arrays_is_converted_and_read_only():
    own = np.array([1.0, 2.0, 3.0])
    r = AllocationResult(f=[1, 2, 3, 4], alpha=own, tau=np.zeros(3, dtype=np.float32), slack=(0.0, 0.0, 0.0),
                         feasible=True, ok=True)
    for arr in (r.f, r.alpha, r.tau, r.slack):
        assert type(arr) is np.ndarray and arr.dtype == np.float64 and not arr.flags.writeable
    assert r.alpha is not own and own.flags.writeable  # a writeable array is copied, the caller's kept
    f, alpha, tau = r
    assert f is r.f and alpha is r.alpha and tau is r.tau and r.message == ""


def test_mode_strings_and_enum(alloc):
    alloc.reset()
    assert alloc.allocate([0.0, 0.0, 0.0], mode="transit").ok
    assert alloc.allocate([0.0, 0.0, 0.0], mode=AllocationMode.DP).ok
    with pytest.raises(ValueError, match="'dp', 'transit'"):
        alloc.allocate([0.0, 0.0, 0.0], mode="cruise")
    with pytest.raises(ValueError, match="'dp', 'transit'"):
        alloc.allocate([0.0, 0.0, 0.0], mode=1)


@pytest.mark.parametrize("tau", [[1.0, 2.0], [[1.0, 2.0, 3.0]], [np.nan, 0.0, 0.0], [np.inf, 0, 0], "abc"])
def test_bad_tau_is_rejected(alloc, tau):
    with pytest.raises(ValueError, match="tau"):
        alloc.allocate(tau)


def test_bad_step_is_rejected(alloc):
    with pytest.raises(ValueError, match="dt"):
        alloc.allocate([0.0, 0.0, 0.0], dt=-0.05)
    with pytest.raises(ValueError, match="dt"):
        alloc.step(0.0, float("nan"), {"tau": np.zeros(3)})


def test_bad_construction_is_rejected(params):
    with pytest.raises(TypeError, match="unrecognized keyword: colour"):
        AzimuthAllocator(params, DT, colour="red")
    with pytest.raises(ValueError, match="dt"):
        AzimuthAllocator(params, 0.0)
    with pytest.raises(ValueError, match="solver 'nope'"):
        AzimuthAllocator(params, DT, solver="nope")
    with pytest.raises(ValueError, match="formulation"):
        AzimuthAllocator(params, DT, formulation="magic")
    with pytest.raises(ValueError, match="n_iter"):
        AzimuthAllocator(params, DT, n_iter=0)
    with pytest.raises(ValueError, match="sectors"):
        AzimuthAllocator(params, DT, dp_sectors=[[0.0, 1.0]] * 3)


def test_step_core_interface(alloc):
    alloc.reset()
    out = alloc.step(0.0, DT, {"tau": np.array([200.0, 0.0, 0.0])})
    assert set(out) >= {"f_cmd", "alpha_cmd", "tau", "slack", "feasible", "ok"}
    np.testing.assert_allclose(out["tau"], [200.0, 0.0, 0.0], atol=1e-6)
    out = alloc.step(DT, DT, {"tau": np.array([200.0, 0.0, 0.0]), "mode": "transit"})
    assert out["ok"]


def test_other_conic_plugin_agrees(params, rng):
    # cross-implementation: the same problem through qpOASES gives the same commands
    a = AzimuthAllocator(params, DT)
    b = AzimuthAllocator(params, DT, solver="qpoases")
    assert a.plugin == "daqp" and b.plugin == "qpoases"
    tau = np.zeros(3)
    for _ in range(200):
        tau = 0.95 * tau + rng.normal(size=3) * 40.0
        b.reset(**a.state)
        ra, rb = a.allocate(tau), b.allocate(tau)
        np.testing.assert_allclose(rb.f, ra.f, atol=1e-3)
        np.testing.assert_allclose(wrap_angle(rb.alpha - ra.alpha), 0.0, atol=1e-5)


def test_rate_limit_follows_the_step_given_per_call(params):
    alloc = AzimuthAllocator(params, DT)
    # fore pair at 0 must walk towards its transit sector at pi: at the full rate, over dt = 0.2 s
    r = alloc.allocate([100.0, 0.0, 0.0], mode="transit", dt=0.2)
    fore = np.cos(np.asarray(params.thrusters.transit_angles_rad)) < 0
    np.testing.assert_allclose(np.abs(r.alpha[fore]), params.thrusters.azimuth_rate_max_rad_s * 0.2, rtol=1e-6)


hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings
from hypothesis import strategies as st

_angles = st.lists(st.floats(-np.pi, np.pi, allow_nan=False), min_size=4, max_size=4)
_thrusts = st.lists(st.floats(0.0, 300.0, allow_nan=False), min_size=4, max_size=4)
_wrench = st.lists(st.floats(-3000.0, 3000.0, allow_nan=False), min_size=3, max_size=3)


@settings(max_examples=150, derandomize=True, deadline=None)
@given(alpha0=_angles, f0=_thrusts, tau=_wrench, transit=st.booleans())
def test_any_state_and_wrench_gives_a_valid_command(alpha0, f0, tau, transit):
    params = milliampere()
    alloc = _PROPERTY_ALLOC.setdefault("a", AzimuthAllocator(params, DT))
    mode = "transit" if transit else "dp"
    lim = alloc.limits(mode)
    alloc.reset(alpha=alpha0, f=np.clip(f0, lim.f_lo, lim.f_hi) if not transit else -np.asarray(f0))
    prev = alloc.alpha.copy()
    r = alloc.allocate(tau, mode=mode)
    assert r.ok
    assert np.all(np.isfinite(r.f)) and np.all(np.isfinite(r.alpha)) and np.all(np.isfinite(r.tau))
    assert np.all(r.f >= lim.f_lo - 1e-9) and np.all(r.f <= lim.f_hi + 1e-9)
    assert np.all(np.abs(wrap_angle(r.alpha - prev)) <= rate_step(params) * (1 + 1e-9))
    np.testing.assert_allclose(r.tau, thrust_matrix(r.alpha, params.thrusters.positions) @ r.f, atol=1e-8)
    np.testing.assert_allclose(r.slack, np.asarray(tau) - r.tau, atol=1e-8)


_PROPERTY_ALLOC = {}


def test_converged_linearisations_are_skipped_at_round_off(params):
    """converged_tol: the later linearisations are held once the iterate and its multipliers agree; the
    commands equal those of all four linearisations to round-off (the QPs it saves are counted by the
    compiled loop's test, tests/fmi/test_native_qp.py)."""
    rng = np.random.default_rng(21)
    skip, full = AzimuthAllocator(params, 0.05), AzimuthAllocator(params, 0.05, converged_tol=0.0)
    assert skip.options.converged_tol == 1e-12
    tau = np.zeros(3)
    worst_f = worst_a = 0.0
    for k in range(1500):
        tau = 0.98 * tau + rng.normal(0.0, [12.0, 8.0, 10.0])     # a DP-like demand
        if k % 300 == 0:
            tau = rng.normal(0.0, [250.0, 150.0, 200.0])            # and some steps
        a, b = skip.allocate(tau), full.allocate(tau)
        worst_f = max(worst_f, float(np.max(np.abs(a.f - b.f))))
        worst_a = max(worst_a, float(np.max(np.abs(wrap_angle(a.alpha - b.alpha)))))
    assert worst_f < 1e-6 and worst_a < 1e-9


@pytest.mark.parametrize("value", [-1e-12, float("nan"), float("inf")])
def test_converged_tol_is_checked(params, value):
    with pytest.raises(ValueError, match="converged_tol"):
        AzimuthAllocator(params, 0.05, converged_tol=value)
