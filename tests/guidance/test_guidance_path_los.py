"""Path and LOS guidance: immutability, bad input, geometry, waypoint switching."""
import math

import numpy as np
import pytest

from guidance import LOSGuidance, Path
from vessel_model import ConfigError


def square_path():
    return Path([[0, 0], [50, 0], [50, 50], [0, 50]], [1.0, 1.0, 0.5], source="plan.yaml")


def test_path_is_immutable():
    p = square_path()
    with pytest.raises(ValueError):
        p.waypoints[0, 0] = 3.0
    with pytest.raises(ValueError):
        p.speeds_m_s[0] = 3.0
    with pytest.raises(AttributeError):
        p.acceptance_radius = 1.0
    src = np.array([[0.0, 0.0], [20.0, 0.0]])
    q = Path(src, 1.0)
    src[1, 0] = 99.0          # the caller's array is copied, not aliased
    assert q.waypoints[1, 0] == 20.0


def test_path_geometry():
    p = square_path()
    np.testing.assert_allclose(p.leg_lengths, [50, 50, 50])
    np.testing.assert_allclose(p.leg_angles, [0.0, math.pi / 2, math.pi], atol=1e-12)
    np.testing.assert_allclose(np.degrees(p.turn_angles()), [90, 90], atol=1e-9)
    assert p.length == pytest.approx(150.0)
    assert p.distance_to([25.0, 3.0]) == pytest.approx(3.0)
    np.testing.assert_allclose(p.distances_to([[25.0, 3.0], [60.0, 25.0]]), [3.0, 10.0])
    np.testing.assert_allclose(Path([[0, 0], [10, 0]], 0.7).speeds_m_s, [0.7])


@pytest.mark.parametrize("waypoints, speeds, key, text", [
    ([[0, 0]], 1.0, "waypoints", "at least 2"),
    ([[0, 0], [5, 0]], 1.0, "waypoints[1]", "acceptance radius"),
    ([[0, 0], [50, 0], [50, 7.5]], 1.0, "waypoints[2]", "acceptance radius"),
    ([[0, 0], [float("nan"), 0]], 1.0, "waypoints", "finite"),
    ([[0, 0], [50, 0]], [1.0, 2.0], "speeds", "shape"),
    ([[0, 0], [50, 0], [90, 0]], [1.0, -1.0], "speeds[1]", "positive"),
    ([[0, 0], [50, 0]], float("nan"), "speeds", "finite"),
])
def test_path_rejects_bad_input(waypoints, speeds, key, text):
    with pytest.raises(ConfigError) as err:
        Path(waypoints, speeds, source="scen.yaml")
    assert err.value.key == key
    assert "scen.yaml" in str(err.value) and text in str(err.value)


def test_path_error_names_configured_key():
    with pytest.raises(ConfigError) as err:
        Path([[0, 0], [3, 0]], 1.0, source="s.yaml", key="control.waypoints")
    assert err.value.key == "control.waypoints[1]"


def test_los_course_and_cross_track():
    los = LOSGuidance(square_path(), lookahead=10.0)
    out = los.step(0.0, 0.05, {"eta": np.array([10.0, 10.0, 0.0])})
    # 10 m to starboard of a northbound leg: steer 45 deg to port.
    assert out["cross_track_m"] == pytest.approx(10.0)
    assert out["psi_d"] == pytest.approx(-math.pi / 4)
    assert out["U_d"] == 1.0 and out["wp_index"] == 1 and not out["finished"]
    assert out["waypoints_reached"] == 1


def test_los_switches_by_circle_and_by_normal():
    los = LOSGuidance(square_path(), acceptance_radius=7.5)
    out = los.step(0.0, 0.05, {"eta": np.array([44.0, 1.0, 0.0])})     # inside circle of wp 1
    assert out["wp_index"] == 2 and out["waypoints_reached"] == 2
    out = los.step(0.0, 0.05, {"eta": np.array([40.0, 55.0, 0.0])})    # wide, past the leg end normal
    assert out["wp_index"] == 3 and out["waypoints_reached"] == 3
    out = los.step(0.0, 0.05, {"eta": np.array([2.0, 49.0, 0.0])})
    assert out["finished"] and out["U_d"] == 0.0 and out["waypoints_reached"] == 4
    assert out["wp_index"] == 3


def test_los_never_touches_the_path():
    p = square_path()
    before = p.waypoints.copy()
    los = LOSGuidance(p)
    for k in range(100):
        los.step(0.0, 0.05, {"eta": np.array([k * 1.0, 0.0, 0.0])})
    np.testing.assert_array_equal(p.waypoints, before)
