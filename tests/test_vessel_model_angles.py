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
