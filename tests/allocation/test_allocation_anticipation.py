"""The DP anticipation, idle pull and orientation spread of AzimuthAllocator (issue 14).

The freeze defect of the plain formulation (idle thrusters that stop turning),
agreement with the plain formulation where no limit binds, the demand memory
round trip, and every limit on random demand histories.
"""
import numpy as np
import pytest

from allocation import V1_OPTIONS, AllocationMode, AzimuthAllocator, PseudoInverseAllocator
from vessel_model import milliampere, thrust_matrix, wrap_angle

DT = 0.05


@pytest.fixture(scope="module")
def params():
    return milliampere()


def smooth_history(K=3000):
    """History (a) of the quality benchmark: X = 200 sin(k/400), Y = 120 cos(k/550), N = 150 sin(k/700)."""
    k = np.arange(K)
    return np.column_stack([200 * np.sin(k / 400), 120 * np.cos(k / 550), 150 * np.sin(k / 700)])


def shortfalls(alloc, taus):
    alloc.reset()
    return np.array([np.linalg.norm(alloc.allocate(t).slack) for t in taus])


def met(short, taus):
    return short <= np.maximum(0.5, 1e-3 * np.linalg.norm(taus, axis=1))


def test_idle_thrusters_do_not_freeze_on_the_smooth_history(params):
    taus = smooth_history()
    new = shortfalls(AzimuthAllocator(params, DT), taus)
    old = shortfalls(AzimuthAllocator(params, DT, **V1_OPTIONS), taus)
    # the plain formulation: thrusters idle at 0 N stop turning and miss the demand that
    # needs them (around step 2479, by tens of N)
    assert old[2400:2700].max() > 10.0
    # the new one keeps them turning: every step after the first turn-in is met
    assert met(new[100:], taus[100:]).mean() >= 0.995
    assert np.all(met(new[2400:2700], taus[2400:2700]))


def test_idle_thrusters_serve_a_reversal_within_2_s_of_the_turn_time(params):
    alloc = AzimuthAllocator(params, DT)
    rate = params.thrusters.azimuth_rate_max_rad_s
    for _ in range(600):
        alloc.allocate([100.0, 0.0, 0.0])
    for _ in range(40):  # 2 s of no demand: every thruster idle
        r = alloc.allocate([0.0, 0.0, 0.0])
    assert np.all(r.f < 1e-6)
    tau_new = np.array([-300.0, 50.0, -100.0])
    target = PseudoInverseAllocator(params).allocate(tau_new)
    assert target.feasible
    # rate-limited time to turn from here to an orientation that meets tau_new
    t_turn = np.max(np.abs(wrap_angle(target.alpha - alloc.alpha))) / rate
    for k in range(int((t_turn + 2.0) / DT) + 1):
        if alloc.allocate(tau_new).feasible:
            break
    else:
        pytest.fail(f"not met within {t_turn + 2.0:.2f} s")


@pytest.mark.parametrize("tau", [[150.0, 0.0, 0.0], [-120.0, 60.0, 40.0], [30.0, -80.0, 100.0],
                                 [0.0, 0.0, -150.0]])
def test_equal_to_the_plain_formulation_where_no_limit_binds(params, tau):
    # a held demand well inside the thrust limits, from its power optimum (the pseudo-inverse,
    # which both converge to; the new one within a minute, the plain one within ~5 min)
    opt = PseudoInverseAllocator(params).allocate(tau)
    assert opt.feasible and np.all(opt.f < 0.9 * params.thrusters.thrust_max_n)
    new = AzimuthAllocator(params, DT)
    old = AzimuthAllocator(params, DT, **V1_OPTIONS)
    new.reset(alpha=opt.alpha, f=opt.f)
    old.reset(alpha=opt.alpha, f=opt.f)
    for _ in range(200):
        rn, ro = new.allocate(tau), old.allocate(tau)
        assert rn.feasible and ro.feasible
        np.testing.assert_allclose(rn.f, ro.f, atol=0.05)
        np.testing.assert_allclose(rn.tau, ro.tau, atol=0.05)
    np.testing.assert_allclose(rn.f, opt.f, atol=0.05)


def test_state_round_trip_carries_the_demand_memory(params):
    a = AzimuthAllocator(params, DT)
    b = AzimuthAllocator(params, DT)
    assert a.state["memory"] is None
    rng = np.random.default_rng(3)
    tau = np.zeros(3)
    for _ in range(50):
        tau = 0.95 * tau + rng.normal(size=3) * 30.0
        a.allocate(tau)
    b.reset(**a.state)
    for _ in range(20):
        tau = 0.95 * tau + rng.normal(size=3) * 30.0
        ra, rb = a.allocate(tau), b.allocate(tau)
        np.testing.assert_allclose(rb.f, ra.f, atol=1e-8)  # reset wraps alpha again (ulps)
        np.testing.assert_allclose(wrap_angle(rb.alpha - ra.alpha), 0.0, atol=1e-10)
    with pytest.raises(ValueError, match="memory"):
        b.reset(memory=[1.0, 2.0])


def test_activity_counts_a_sustained_change_above_noise(params):
    # demand noise that averages out (white, 20 N per axis and step around a constant) against a
    # demand turning steadily (X = 200 sin(0.3 t), up to 60 N/s): the slow activity filter ranks
    # them that way round; a filter as fast as the anticipation's would not
    def activities(**kw):
        rng = np.random.default_rng(5)
        noisy, turning = AzimuthAllocator(params, DT, **kw), AzimuthAllocator(params, DT, **kw)
        base = np.array([100.0, 50.0, 30.0])
        act = np.zeros((600, 2))
        for k in range(600):
            noisy.allocate(base + rng.normal(size=3) * 20.0)
            turning.allocate(base + np.array([200.0 * np.sin(0.3 * k * DT), 0.0, 0.0]))
            act[k] = noisy.state["memory"][6], turning.state["memory"][6]
        return act[300:].mean(axis=0)  # after the first 15 s

    noisy, turning = activities()
    assert turning > 1.5 * noisy
    noisy, turning = activities(activity_filter_s=0.5)
    assert noisy > turning


@pytest.mark.parametrize("angle", [0.3, np.pi / 2, 2.0, 2.8])
def test_spread_pattern_has_no_net_wrench(params, angle):
    from allocation import extended_thrust_matrix
    from allocation.qp import QPProblem, AllocatorOptions
    q = QPProblem(params.thrusters, AllocatorOptions(spread_angle_rad=angle))
    np.testing.assert_allclose(extended_thrust_matrix(params.thrusters.positions) @ q.spread, 0.0, atol=1e-12)


@pytest.mark.parametrize("bad", [{"rate_filter_s": 0.0}, {"lookahead_s": -1.0}, {"spread_n": np.nan},
                                 {"activity_ref_n_s": -2.0}, {"idle_thrust": 0.0}, {"activity_max": 0.0},
                                 {"activity_filter_s": -1.0}])
def test_bad_options_are_rejected(params, bad):
    key = next(iter(bad))
    with pytest.raises(ValueError, match=key):
        AzimuthAllocator(params, DT, **bad)


hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_PROPERTY = {}


@settings(max_examples=30, derandomize=True, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), scale=st.floats(10.0, 1500.0), phi=st.floats(0.0, 0.995),
       switch_every=st.integers(5, 400), dt=st.sampled_from([0.02, 0.05, 0.1]))
def test_every_limit_holds_on_random_histories(seed, scale, phi, switch_every, dt):
    params = milliampere()
    th = params.thrusters
    alloc = _PROPERTY.setdefault("a", AzimuthAllocator(params, DT))
    rng = np.random.default_rng(seed)
    alloc.reset(alpha=rng.uniform(-np.pi, np.pi, th.n))
    lims = {m: alloc.limits(m) for m in AllocationMode}
    modes = [AllocationMode.DP, AllocationMode.TRANSIT]
    mode = modes[int(rng.integers(2))]
    tau = np.zeros(3)
    step = th.azimuth_rate_max_rad_s * dt
    inside = np.zeros(th.n, dtype=bool)
    for k in range(150):
        if k % switch_every == 0 and k:
            mode = modes[1 - modes.index(mode)]
        tau = phi * tau + rng.normal(size=3) * scale * np.sqrt(1 - phi * phi)
        prev = alloc.alpha.copy()
        r = alloc.allocate(tau, mode, dt=dt)
        lim = lims[mode]
        assert r.ok
        assert np.all(r.f >= lim.f_lo - 1e-9) and np.all(r.f <= lim.f_hi + 1e-9)
        assert np.all(np.abs(wrap_angle(r.alpha - prev)) <= step * (1 + 1e-9))
        off = np.abs(wrap_angle(r.alpha - lim.sector_centre))
        if mode is AllocationMode.TRANSIT:
            # once inside its sector a thruster stays inside
            assert np.all(off[inside] <= lim.sector_half_width[inside] + 1e-9)
            inside = off <= lim.sector_half_width + 1e-9
        else:
            inside[:] = False
        np.testing.assert_allclose(r.tau, thrust_matrix(r.alpha, th.positions) @ r.f, atol=1e-8)
        np.testing.assert_allclose(r.slack, tau - r.tau, atol=1e-8)
