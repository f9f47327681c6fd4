"""Baselines: the pseudo-inverse agrees with the converged QP on easy wrenches, SLSQP solves the same QP."""
import numpy as np
import pytest

from allocation import AzimuthAllocator, PseudoInverseAllocator, SLSQPAllocator, extended_thrust_matrix
from vessel_model import milliampere, thrust_matrix, wrap_angle

DT = 0.05


@pytest.fixture(scope="module")
def params():
    return milliampere()


def test_extended_thrust_matrix_matches_thrust_matrix(params, rng):
    pos = params.thrusters.positions
    f = rng.uniform(0, 300, 4)
    alpha = rng.uniform(-np.pi, np.pi, 4)
    u = np.empty(8)
    u[0::2], u[1::2] = f * np.cos(alpha), f * np.sin(alpha)
    np.testing.assert_allclose(extended_thrust_matrix(pos) @ u, thrust_matrix(alpha, pos) @ f, rtol=1e-12)


def test_pseudo_inverse_meets_easy_wrench_with_minimum_norm(params):
    pinv = PseudoInverseAllocator(params)
    tau = np.array([150.0, 40.0, 60.0])
    r = pinv.allocate(tau)
    assert r.ok and r.feasible
    np.testing.assert_allclose(r.tau, tau, atol=1e-9)
    # minimum norm: pure surge splits equally over the four thrusters, all ahead
    r = pinv.allocate([400.0, 0.0, 0.0])
    np.testing.assert_allclose(r.f, 100.0, rtol=1e-12)
    np.testing.assert_allclose(r.alpha, 0.0, atol=1e-12)


def test_pseudo_inverse_saturates_and_reports(params):
    pinv = PseudoInverseAllocator(params)
    r = pinv.allocate([2000.0, 0.0, 0.0])
    assert not r.feasible
    np.testing.assert_allclose(r.f, params.thrusters.thrust_max_n)
    np.testing.assert_allclose(r.slack, [2000.0 - 4 * params.thrusters.thrust_max_n, 0.0, 0.0], atol=1e-9)
    r = pinv.allocate([300.0, 0.0, 50.0], mode="transit")
    fore = np.cos(np.asarray(params.thrusters.transit_angles_rad)) < 0
    np.testing.assert_allclose(r.alpha, wrap_angle(np.asarray(params.thrusters.transit_angles_rad)))
    assert np.all(r.f[fore] <= 0) and np.all(r.f[~fore] >= 0)
    with pytest.raises(ValueError, match="tau"):
        pinv.allocate([1.0, np.nan, 0.0])


@pytest.mark.parametrize("tau", [[150.0, 40.0, 60.0], [-200.0, 120.0, -80.0], [0.0, 0.0, 250.0]])
def test_qp_converges_to_the_pseudo_inverse_on_easy_wrenches(params, tau):
    # with no bound active the power-optimal allocation is the extended-thrust minimum-norm one;
    # the azimuth-change penalty makes the QP approach it over a couple of minutes
    qp = AzimuthAllocator(params, DT)
    for _ in range(2400):
        rq = qp.allocate(tau)
    rp = PseudoInverseAllocator(params).allocate(tau)
    assert rq.feasible and rp.feasible
    np.testing.assert_allclose(rq.f, rp.f, atol=0.05)
    np.testing.assert_allclose(wrap_angle(rq.alpha - rp.alpha), 0.0, atol=1e-3)


def test_slsqp_solves_the_same_problem(params, rng):
    qp = AzimuthAllocator(params, DT)
    sl = SLSQPAllocator(params, DT)
    assert sl.plugin == "scipy-slsqp"
    tau = np.zeros(3)
    diffs = []
    for k in range(40):
        tau = 0.9 * tau + rng.normal(size=3) * 80.0
        sl.reset(**qp.state)
        rq, rs = qp.allocate(tau), sl.allocate(tau)
        assert rs.ok and sl.last_success
        diffs.append(max(np.abs(rq.f - rs.f).max(), params.thrusters.thrust_max_n *
                         np.abs(wrap_angle(rq.alpha - rs.alpha)).max()))
        np.testing.assert_allclose(rs.tau, rq.tau, atol=0.5)
    # the same optimum up to SLSQP's accuracy (thrust in N; azimuth scaled by f_max)
    assert np.median(diffs) < 1e-4
    assert max(diffs) < 0.5
    # infeasible wrench: both saturate the same way
    sl.reset(**qp.state)
    rq, rs = qp.allocate([3000.0, 0.0, 0.0]), sl.allocate([3000.0, 0.0, 0.0])
    np.testing.assert_allclose(rs.f, rq.f, atol=1e-3)
    assert not rq.feasible and not rs.feasible
