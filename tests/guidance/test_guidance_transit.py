"""The transit course loop at the nominal speed (2 kn), linearised: the weave of the old law and its cure.

The closed-loop checks (straight leg, hand-back at 2 kn) are in
``tests/studies/test_handback_transit.py``.
"""
import numpy as np
import pytest

from guidance import MotionDesign
from guidance.tuning import transit_course_modes
from vessel_model.params import milliampere

#: The transit law before the crab-gain schedule and the transit sway loop (issue 25).
OLD = MotionDesign(crab_gain_schedule=False, transit_sway=None)


@pytest.fixture(scope="module")
def params():
    return milliampere()


def test_linear_course_loop_is_stable_at_2_kn_and_unchanged_at_1_kn(params):
    U2, U1 = 2.0 * params.speeds.anomaly_m_s, params.speeds.anomaly_m_s
    old2, new2 = transit_course_modes(params, U2, OLD), transit_course_modes(params, U2)
    # the old law: an unstable oscillation (the +-20 deg limit cycle), period about a minute
    assert old2[0].real > 0.01 and 50.0 < 2 * np.pi / abs(old2[0].imag) < 80.0
    # the new one: every mode decays, the oscillatory one with damping above 0.5
    assert new2[0].real < -0.015
    osc = new2[np.abs(new2.imag) > 1e-6]
    zeta = -osc.real / np.abs(osc)
    assert zeta.min() > 0.5
    # at 1 kn (no sway loop there, the crab gain unscheduled) nothing changed
    np.testing.assert_allclose(transit_course_modes(params, U1), transit_course_modes(params, U1, OLD), rtol=0,
                               atol=1e-12)
    assert transit_course_modes(params, U1)[0].real < 0.0
    with pytest.raises(ValueError, match="speed_m_s"):
        transit_course_modes(params, 0.0)
