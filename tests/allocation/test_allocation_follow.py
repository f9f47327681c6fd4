"""The idle pull weight of DP demands that are not station keeping (``follow=True``)."""
import numpy as np
import pytest

from allocation import AzimuthAllocator
from vessel_model import milliampere


def _history(alloc, mode, follow, n=400, seed=5):
    rng = np.random.default_rng(seed)
    tau, out = np.zeros(3), []
    for k in range(n):
        tau = 0.95 * tau + rng.normal(0.0, [30.0, 30.0, 20.0])
        if k == 150:
            tau = tau + np.array([250.0, -200.0, 120.0])     # a demand step
        r = alloc.allocate(tau, mode, follow=follow)
        out.append(np.concatenate([r.f, r.alpha]))
    return np.array(out)


def test_follow_uses_its_own_idle_weight_in_dp_only():
    p = milliampere()
    base = _history(AzimuthAllocator(p, 0.05), "dp", False)
    # follow with its weight equal to the station-keeping one: the same allocation, bit for bit
    same = _history(AzimuthAllocator(p, 0.05, follow_idle_pull_weight=10.0), "dp", True)
    assert np.array_equal(base, same)
    # the default follow weight (1) turns idle thrusters differently on the same demands
    follow = _history(AzimuthAllocator(p, 0.05), "dp", True)
    assert np.abs(follow[:, 4:] - base[:, 4:]).max() > 1e-3
    # ... and equals the station-keeping allocation with idle_pull_weight 1
    ref = _history(AzimuthAllocator(p, 0.05, idle_pull_weight=1.0), "dp", False)
    assert np.allclose(follow, ref, rtol=0.0, atol=1e-9)
    # in transit there is no pull: the flag changes nothing
    t0 = _history(AzimuthAllocator(p, 0.05), "transit", False)
    t1 = _history(AzimuthAllocator(p, 0.05), "transit", True)
    assert np.array_equal(t0, t1)


def test_follow_weight_is_checked():
    with pytest.raises(ValueError, match="follow_idle_pull_weight"):
        AzimuthAllocator(milliampere(), 0.05, follow_idle_pull_weight=-1.0)

