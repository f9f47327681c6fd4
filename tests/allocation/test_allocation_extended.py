"""AzimuthAllocator(formulation="extended"): force components per thruster, exact wrench, one QP."""
import numpy as np
import pytest

from allocation import AzimuthAllocator, Formulation, SLSQPAllocator
from vessel_model import milliampere, thrust_matrix, wrap_angle

DT = 0.05


@pytest.fixture(scope="module")
def params():
    return milliampere()


@pytest.fixture(scope="module")
def ext(params):
    return AzimuthAllocator(params, DT, formulation="extended")


def check_limits(params, alloc, mode, prev, r):
    lim = alloc.limits(mode)
    th = params.thrusters
    assert r.ok
    assert np.all(r.f >= lim.f_lo - 1e-9) and np.all(r.f <= lim.f_hi + 1e-9)
    assert np.all(np.abs(wrap_angle(r.alpha - prev)) <= th.azimuth_rate_max_rad_s * DT * (1 + 1e-9))
    np.testing.assert_allclose(thrust_matrix(r.alpha, th.positions) @ r.f, r.tau, atol=1e-9)
    if mode == "transit":
        centre = np.asarray(th.transit_angles_rad)
        inside = np.abs(wrap_angle(prev - centre)) <= th.transit_sector_half_width_rad
        assert np.all(np.abs(wrap_angle(r.alpha - centre))[inside] <= th.transit_sector_half_width_rad + 1e-9)


def run(params, alloc, tau, steps, mode="dp"):
    r = None
    for _ in range(steps):
        prev = alloc.alpha.copy()
        r = alloc.allocate(np.asarray(tau, dtype=float), mode=mode)
        check_limits(params, alloc, mode, prev, r)
    return r


def test_formulation_enum(ext):
    assert ext.options.formulation is Formulation.EXTENDED


@pytest.mark.parametrize("tau", [[200.0, 0.0, 0.0], [-300.0, 100.0, 50.0], [0.0, 0.0, 300.0],
                                 [-300.0, 0.0, 0.0], [0.0, 400.0, 0.0]])
def test_dp_feasible_wrench_met_exactly(params, ext, tau):
    ext.reset()
    r = run(params, ext, tau, 300)
    assert r.feasible
    np.testing.assert_allclose(r.tau, tau, atol=1e-3)


@pytest.mark.parametrize("tau", [[300.0, 0.0, 0.0], [200.0, 0.0, 120.0], [250.0, 20.0, -150.0]])
def test_transit_met_inside_sector(params, ext, tau):
    ext.reset(alpha=params.thrusters.transit_angles_rad)
    r = run(params, ext, tau, 200, mode="transit")
    assert r.feasible
    np.testing.assert_allclose(r.tau, tau, atol=1e-3)
    fore = np.cos(np.asarray(params.thrusters.transit_angles_rad)) < 0
    assert np.all(r.f[fore] <= 0) and np.all(r.f[~fore] >= 0)


def test_infeasible_saturates_within_bounds(params, ext):
    ext.reset()
    r = run(params, ext, [5000.0, 0.0, 0.0], 5)
    assert not r.feasible
    # the magnitude bound is safe over the whole rate wedge: within cos(rate dt) of f_max
    fmax = params.thrusters.thrust_max_n
    step = params.thrusters.azimuth_rate_max_rad_s * DT
    assert np.all(r.f <= fmax) and np.all(r.f >= fmax * np.cos(step) - 1e-6)
    np.testing.assert_allclose(r.tau[1:], 0.0, atol=1e-6)


def test_random_sequence_with_mode_switches_respects_every_bound(params, ext, rng):
    ext.reset()
    mode = "dp"
    for k, tau in enumerate(rng.normal(size=(400, 3)) * [600.0, 600.0, 900.0]):
        if k % 100 == 50:
            mode = "transit" if mode == "dp" else "dp"
        prev = ext.alpha.copy()
        r = ext.allocate(tau, mode=mode)
        check_limits(params, ext, mode, prev, r)


def test_agrees_with_linearised_at_the_converged_optimum(params):
    tau = [150.0, 40.0, 60.0]
    a = AzimuthAllocator(params, DT, formulation="extended")
    b = AzimuthAllocator(params, DT)
    for _ in range(2400):
        ra, rb = a.allocate(tau), b.allocate(tau)
    np.testing.assert_allclose(ra.f, rb.f, atol=0.05)
    np.testing.assert_allclose(wrap_angle(ra.alpha - rb.alpha), 0.0, atol=1e-3)


def test_extended_rejects_a_non_convex_wedge_and_slsqp(params):
    with pytest.raises(ValueError, match="pi/4"):
        AzimuthAllocator(params, 2.0, formulation="extended")
    alloc = AzimuthAllocator(params, DT, formulation="extended")
    with pytest.raises(ValueError, match="dt"):
        alloc.allocate([0.0, 0.0, 0.0], dt=5.0)
    with pytest.raises(ValueError, match="linearised"):
        SLSQPAllocator(params, DT, formulation="extended")
