"""Standoff geometry (lookout.risk) against closed forms."""
from __future__ import annotations

import numpy as np
import pytest

from lookout.risk import anomaly_speed_m_s, min_standoff, position_along, separation_change, standoff
from vessel_model import KNOT


def test_anomaly_speed_is_one_knot():
    assert anomaly_speed_m_s() == pytest.approx(KNOT, rel=1e-12)


def test_position_moves_then_stops_at_endpoint():
    t = np.array([0.0, 5.0, 10.0, 100.0])
    x = position_along([4.0, 0.0], [4.0, 10.0], t, speed_m_s=0.5)   # 10 m east-ward in {b}: y
    np.testing.assert_allclose(x, [[4, 0], [4, 2.5], [4, 5.0], [4, 10.0]], atol=1e-12)


def test_station_keeping_never_moves_and_has_zero_relief():
    d = separation_change([4.0, 0.0], [4.0, 0.0], [20.0, 3.0], [10.0, 30.0, 60.0])
    np.testing.assert_allclose(d, 0.0, atol=1e-12)


def test_separation_change_closed_form():
    # straight away from a hazard 10 m behind the anchor: relief = U t until the endpoint (L = 12 m)
    U = 0.514
    H = np.array([10.0, 30.0, 60.0])
    d = separation_change([0.0, 0.0], [12.0, 0.0], [-10.0, 0.0], H, speed_m_s=U)
    np.testing.assert_allclose(d, np.minimum(U * H, 12.0), rtol=1e-12)
    # perpendicular: sqrt(r^2 + s^2) - r
    d = separation_change([0.0, 0.0], [0.0, 100.0], [5.0, 0.0], H, speed_m_s=U)
    np.testing.assert_allclose(d, np.hypot(5.0, U * H) - 5.0, rtol=1e-12)


def test_vectorised_shapes():
    anchors = np.zeros((4, 2))
    ends = np.array([[10, 0], [0, 10], [-10, 0], [0, -10]], float)
    hz = np.array([5.0, 0.0])
    H = np.array([1.0, 2.0, 3.0])
    assert position_along(anchors, ends, H).shape == (4, 3, 2)
    assert position_along(anchors, ends, 2.0).shape == (4, 2)
    s = standoff(anchors, ends, hz, H, speed_m_s=1.0)
    assert s.shape == (4, 3)
    np.testing.assert_allclose(s[0], [4.0, 3.0, 2.0])
    np.testing.assert_allclose(s[2], [6.0, 7.0, 8.0])
    # broadcasting one anchor against many endpoints and many hazards
    m = min_standoff([0.0, 0.0], ends, [[5.0, 0.0], [-5.0, 0.0]], 2.0, speed_m_s=1.0)
    np.testing.assert_allclose(m, [3.0, np.hypot(5, 2), 3.0, np.hypot(5, 2)])


def test_bad_inputs():
    with pytest.raises(ValueError, match="last axis"):
        position_along([1.0, 2.0, 3.0], [0.0, 0.0], 1.0)
    with pytest.raises(ValueError, match=">= 0"):
        position_along([0.0, 0.0], [1.0, 0.0], -1.0)
    with pytest.raises(ValueError, match="at least one"):
        min_standoff([0, 0], [[1, 0]], np.zeros((0, 2)), 1.0)
