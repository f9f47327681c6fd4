"""The demand-step strategy of AzimuthAllocator (issue 25): the step level and what it buys after a jump."""
import numpy as np
import pytest

from allocation import AzimuthAllocator, PseudoInverseAllocator
from vessel_model import milliampere

DT = 0.05
NO_STEP = {"step_threshold": 0.0, "step_pull_gain": 0.0}


@pytest.fixture(scope="module")
def params():
    return milliampere()


def step_history(params, n_steps=12, hold=100, seed=3):
    """A new feasible wrench every ``hold`` calls (the quality benchmark's steps history, shorter)."""
    rng = np.random.default_rng(seed)
    pinv = PseudoInverseAllocator(params)
    taus = []
    while len(taus) < n_steps:
        cand = rng.normal(size=3) * np.array([250.0, 180.0, 300.0])
        if pinv.allocate(cand).feasible and np.linalg.norm(cand) > 50.0:
            taus.append(cand)
    return np.repeat(np.array(taus), hold, axis=0)


def run(alloc, taus):
    alloc.reset()
    short, level = np.zeros(len(taus)), np.zeros(len(taus))
    for k, t in enumerate(taus):
        short[k] = np.linalg.norm(alloc.allocate(t).slack)
        level[k] = alloc.state["memory"][10]
    return short, level


def test_step_level_is_set_by_a_jump_and_decays(params):
    a = AzimuthAllocator(params, DT)
    o = a.options
    base = np.array([200.0, 100.0, 60.0])
    assert np.linalg.norm(base / a.problem.scale) > o.step_threshold
    a.reset()
    a.allocate(base)                       # a fresh allocator's first demand is a step from zero
    first = a.state["memory"][10]
    assert first == 1.0
    for _ in range(200):                   # held: the level decays over step_hold_s
        a.allocate(base)
    held = a.state["memory"][10]
    assert held == pytest.approx(first * np.exp(-200 * DT / o.step_hold_s), rel=1e-9)
    a.allocate(base + np.array([0.0, 0.0, 20.0]))          # a small change (scaled 0.03): no step
    assert a.state["memory"][10] < held
    a.allocate(base + np.array([300.0, -200.0, 0.0]))      # a jump of 360 N (scaled 1.2): a step
    assert a.state["memory"][10] == 1.0
    # switched off: never set
    b = AzimuthAllocator(params, DT, **NO_STEP)
    b.allocate(base + np.array([300.0, -200.0, 0.0]))
    assert b.state["memory"][10] == 0.0


def test_demand_steps_are_met_sooner_with_the_step_strategy(params):
    taus = step_history(params)
    new, level = run(AzimuthAllocator(params, DT), taus)
    old, level_off = run(AzimuthAllocator(params, DT, **NO_STEP), taus)
    assert level.max() == 1.0 and level_off.max() == 0.0
    # the mean shortfall over the history (each jump's transient) drops by a quarter or more
    assert new.mean() < 0.75 * old.mean(), (new.mean(), old.mean())
    # and every held demand is met before the next jump
    met = new <= np.maximum(0.5, 1e-3 * np.linalg.norm(taus, axis=1))
    assert met.reshape(-1, 100)[:, -10:].all()


def test_without_steps_the_strategy_changes_nothing(params):
    """A slowly varying demand never crosses the threshold: the same commands as without the strategy."""
    k = np.arange(1500)
    taus = np.column_stack([200 * np.sin(k / 40), 120 * np.cos(k / 55), 150 * np.sin(k / 70)])
    taus[0] = 0.0                          # from rest, so the fresh start is no step either
    a, b = AzimuthAllocator(params, DT), AzimuthAllocator(params, DT, **NO_STEP)
    a.reset(), b.reset()
    for t in taus:
        ra, rb = a.allocate(t), b.allocate(t)
        np.testing.assert_array_equal(ra.f, rb.f)
        np.testing.assert_array_equal(ra.alpha, rb.alpha)


@pytest.mark.parametrize("bad", [{"step_threshold": -0.1}, {"step_hold_s": 0.0}, {"step_pull_gain": np.inf},
                                 {"thrust_power": 2.5}, {"thrust_power": 1.0}, {"thrust_power_floor": 0.0}])
def test_bad_step_and_power_options_are_rejected(params, bad):
    key = next(iter(bad))
    with pytest.raises(ValueError, match=key):
        AzimuthAllocator(params, DT, **bad)
