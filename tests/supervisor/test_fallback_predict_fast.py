"""The single-track fast path of the reduced model gives the vectorised loop's tracks (to rounding)."""
from __future__ import annotations

import math

import numpy as np
import pytest

from hil.supervisor.predict import FITTED, HOLD, PATH, simulate_phase


def _both(mode, p, v, psi, duration, **kw):
    """One track through the fast path, and the same track as row 0 of a two-track (vectorised) call."""
    one = simulate_phase(FITTED, np.array([p]), np.array([v]), np.array([psi]), mode, duration, **kw)
    kw2 = {k: (np.repeat(np.asarray(val, dtype=float).reshape(1, -1), 2, 0).reshape((2,) + np.shape(val))
               if k in ("station", "wa", "wb") else
               np.repeat(np.asarray(val).reshape(1), 2) if k in ("heading", "finished") else val)
           for k, val in kw.items()}
    two = simulate_phase(FITTED, np.array([p, p]), np.array([v, v]), np.array([psi, psi]), mode, duration, **kw2)
    return one, two


@pytest.mark.parametrize("case", [
    (HOLD, (0.0, 0.0), (1.03, 0.0), 0.0, 8.0, {"station": (0.0, 0.0), "heading": 0.0}),
    (HOLD, (1.2, -0.4), (0.3, 0.2), 0.4, 60.0, {"station": (0.0, 0.0), "heading": math.radians(-60.0),
                                                 "velocities": True}),
    (HOLD, (2.0, 0.5), (0.2, 0.0), 0.0, 104.0, {"station": (0.0, 0.0), "heading": 0.0, "dt_s": 2.0,
                                                 "with_heading": False}),
    (PATH, (0.0, 0.0), (0.51, 0.0), 0.0, 30.0, {"wa": (0.0, 0.0), "wb": (20.0, -8.0), "speed_m_s": 0.5144}),
    (PATH, (3.0, 1.0), (0.2, 0.1), 0.3, 90.0, {"wa": (2.0, 0.0), "wb": (9.0, 6.0), "speed_m_s": 0.5144,
                                                "finished": False, "record_every": 2}),
    (PATH, (8.5, 5.5), (0.1, 0.0), 0.0, 20.0, {"wa": (2.0, 0.0), "wb": (9.0, 6.0), "finished": True}),
])
def test_single_track_matches_the_vectorised_loop(case):
    mode, p, v, psi, duration, kw = case
    one, two = _both(mode, p, v, psi, duration, **kw)
    assert len(one) == len(two)
    np.testing.assert_array_equal(one[0], two[0])                             # record times
    np.testing.assert_allclose(one[1][0], two[1][0], rtol=0, atol=1e-12)      # positions
    np.testing.assert_allclose(one[2][0], two[2][0], rtol=0, atol=1e-12)      # headings
    for a, b in zip(one[3], two[3]):                                          # end state
        np.testing.assert_allclose(np.asarray(a, dtype=float)[0], np.asarray(b, dtype=float)[0], rtol=0, atol=1e-12)
    if kw.get("velocities"):
        np.testing.assert_allclose(one[4][0], two[4][0], rtol=0, atol=1e-12)
    assert one[1].shape == (1,) + two[1].shape[1:]
