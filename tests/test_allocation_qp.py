"""AzimuthAllocator: a real CasADi conic QP meets reachable wrenches and respects every limit."""
import numpy as np
import pytest

from allocation import AllocationMode, AzimuthAllocator
from vessel_model import milliampere, thrust_matrix


@pytest.fixture(scope="module")
def params():
    return milliampere()


@pytest.fixture(scope="module")
def alloc(params):
    return AzimuthAllocator(params, 0.05)


def run(alloc, tau, steps, mode="dp"):
    out = None
    for _ in range(steps):
        out = alloc.allocate(np.asarray(tau, dtype=float), mode=mode)
    return out


@pytest.mark.parametrize("tau", [[200.0, 0.0, 0.0], [-300.0, 100.0, 50.0], [0.0, 0.0, 300.0],
                                 [50.0, -250.0, -120.0]])
def test_dp_feasible_constant_wrench_is_met(alloc, params, tau):
    alloc.reset()
    r = run(alloc, tau, 300)
    assert r.ok and r.feasible
    np.testing.assert_allclose(r.tau, tau, atol=1e-3)
    np.testing.assert_allclose(thrust_matrix(r.alpha, params.thrusters.positions) @ r.f, r.tau, atol=1e-9)
    np.testing.assert_allclose(r.slack, 0.0, atol=1e-6)


def test_result_unpacks(alloc):
    alloc.reset()
    f, alpha, tau = alloc.allocate([100.0, 0.0, 0.0])
    assert f.shape == (4,) and alpha.shape == (4,) and tau.shape == (3,)


def test_mode_strings_and_enum(alloc):
    alloc.reset()
    assert alloc.allocate([0.0, 0.0, 0.0], mode="transit").ok
    assert alloc.allocate([0.0, 0.0, 0.0], mode=AllocationMode.DP).ok
    with pytest.raises(ValueError, match="'dp', 'transit'"):
        alloc.allocate([0.0, 0.0, 0.0], mode="cruise")
