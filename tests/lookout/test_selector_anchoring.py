"""World anchoring: frozen polylines against analytic rotations."""
from __future__ import annotations

import math

import numpy as np
import pytest

from lookout.selector import freeze
from selector_fixtures import FAN, make_set


def test_heading_north_is_a_translation():
    plan = freeze(FAN, [100.0, -50.0, 0.0])
    for c in FAN:
        np.testing.assert_allclose(plan.path_for(c.id), c.polyline_body_m + [100.0, -50.0], atol=1e-12)


@pytest.mark.parametrize("psi", [math.pi / 2, math.pi, -math.pi / 2, 0.3])
def test_rotations(psi):
    cands = make_set([(4.0, 1.0), (24.0, 0.0)])
    plan = freeze(cands, [10.0, 10.0, psi], t_alert=12.5)
    anchor_world = plan.path_for(2)[0]
    # the bow anchor (4, 0) lies 4 m along the heading
    np.testing.assert_allclose(anchor_world, [10 + 4 * math.cos(psi), 10 + 4 * math.sin(psi)], atol=1e-9)
    end = plan.path_for(2)[-1]
    np.testing.assert_allclose(end, [10 + 24 * math.cos(psi), 10 + 24 * math.sin(psi)], atol=1e-9)
    assert plan.t_alert == 12.5


def test_starboard_point_heading_east_goes_south():
    cands = make_set([(4.0, 10.0)])
    plan = freeze(cands, [0.0, 0.0, math.pi / 2])
    # body (4, 10): x along east, y (starboard) along south (-N)
    np.testing.assert_allclose(plan.path_for(1)[-1], [-10.0, 4.0], atol=1e-12)


def test_lengths_preserved_and_read_only():
    plan = freeze(FAN, [3.0, 4.0, 0.7])
    for c in FAN:
        w = plan.path_for(c.id)
        np.testing.assert_allclose(np.linalg.norm(np.diff(w, axis=0), axis=1),
                                   np.linalg.norm(np.diff(c.polyline_body_m, axis=0), axis=1), rtol=1e-12)
        with pytest.raises(ValueError):
            w[0, 0] = 1.0
    with pytest.raises(TypeError):
        plan.paths[99] = None
    with pytest.raises(ValueError):
        plan.station_point[0] = 1.0


def test_station_keeping_point_and_unknown_id():
    plan = freeze(FAN, [3.0, 4.0, 7.0])
    assert plan.path_for(0) is None
    np.testing.assert_allclose(plan.station_pose, [3.0, 4.0, 7.0 - 2 * math.pi], atol=1e-12)
    np.testing.assert_allclose(plan.endpoint_for(0), [3.0, 4.0])
    assert plan.ids == [1, 2, 3, 4, 5]
    with pytest.raises(KeyError, match="no frozen candidate"):
        plan.path_for(6)
    with pytest.raises(ValueError):
        freeze(FAN, [1.0, 2.0])
    assert set(plan.to_dict()["paths"]) == {"1", "2", "3", "4", "5"}
