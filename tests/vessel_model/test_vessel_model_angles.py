"""wrap_angle: the one wrap helper maps onto [-pi, pi) for scalars and arrays alike."""
import math

import numpy as np
import pytest

from vessel_model import wrap_angle

EDGES = [math.pi, -math.pi, np.nextafter(-math.pi, -4.0), np.nextafter(math.pi, 4.0),
         3 * math.pi, -3 * math.pi, 0.0, 1e-300, -1e-300, 7.0, -7.0, 1e6]


@pytest.mark.parametrize("a", EDGES)
def test_scalar_in_range_and_equivalent(a):
    w = wrap_angle(float(a))
    assert isinstance(w, float)
    assert -math.pi <= w < math.pi
    assert math.cos(w) == pytest.approx(math.cos(a), abs=1e-9)
    assert math.sin(w) == pytest.approx(math.sin(a), abs=1e-9)


def test_array_matches_scalar_path():
    arr = np.array(EDGES + list(np.linspace(-20, 20, 101)))
    w = wrap_angle(arr)
    assert w.shape == arr.shape
    assert np.all((w >= -np.pi) & (w < np.pi))
    np.testing.assert_array_equal(w, [wrap_angle(float(a)) for a in arr])


def _ulps_around(x, n=50):
    out, lo, hi = [x], x, x
    for _ in range(n):
        lo, hi = math.nextafter(lo, -math.inf), math.nextafter(hi, math.inf)
        out += [lo, hi]
    return out


def test_float_fast_path_same_bits_as_general_formula():
    """A Python float skips the modulo inside [-pi, pi): the result has the same bits as the
    general formula ((a + pi) mod 2 pi - pi, folded), which numpy scalars and ints still take."""
    vals = [-0.0, 5e-324, -5e-324, 1e-20, -1e-20, 1e16, -1e16, 1e300, -1e300, 2.0 ** 53]
    for base in (0.0, math.pi, -math.pi, 2 * math.pi, -2 * math.pi, 3 * math.pi, math.pi / 2):
        vals += _ulps_around(base)
    vals += list(np.random.default_rng(3).uniform(-50.0, 50.0, 2000))
    for a in vals:
        a = float(a)
        ref = (a + math.pi) % (2.0 * math.pi) - math.pi
        ref = ref - 2.0 * math.pi if ref >= math.pi else ref
        fast, general = wrap_angle(a), wrap_angle(np.float64(a))
        assert type(fast) is float and type(general) is float
        assert math.copysign(1.0, fast) == math.copysign(1.0, ref) and fast == ref, a
        assert math.copysign(1.0, general) == math.copysign(1.0, ref) and general == ref, a
    assert wrap_angle(7) == wrap_angle(7.0) and wrap_angle(-7) == wrap_angle(-7.0)
    assert math.isnan(wrap_angle(math.nan))


def test_wrap_upper_maps_onto_minus_pi_exclusive_to_pi_and_keeps_angles_inside():
    """wrap_upper: the plant's range (-pi, pi], x itself inside it, the same angle as atan2(sin x, cos x)."""
    import casadi as ca

    from vessel_model.angles import wrap_upper

    rng = np.random.default_rng(3)
    arr = np.concatenate([np.array(EDGES, dtype=float), rng.uniform(-40.0, 40.0, 2000)])
    w = wrap_upper(arr)
    assert np.all((w > -np.pi) & (w <= np.pi))
    assert np.allclose(np.cos(w), np.cos(arr), atol=1e-9) and np.allclose(np.sin(w), np.sin(arr), atol=1e-9)
    inside = arr[(arr > -np.pi) & (arr <= np.pi)]
    assert np.array_equal(wrap_upper(inside), inside)                     # bit for bit
    ref = np.arctan2(np.sin(arr), np.cos(arr))
    # atan2's form lands within an ulp-sized distance, or on the other end of the range for the same angle
    d, tol = np.abs(w - ref), 1e-14 * (4.0 + np.abs(arr))        # both lose the ulps of |x| in the reduction
    assert np.all((d < tol) | (np.abs(d - 2.0 * np.pi) < tol))
    assert wrap_upper(-math.pi) == math.pi and wrap_upper(math.pi) == math.pi
    x = ca.SX.sym("x")
    f = ca.Function("w", [x], [wrap_upper(x, ca)])
    assert np.array_equal(np.array([float(f(a)) for a in arr]), w)        # the generated plant's numbers
