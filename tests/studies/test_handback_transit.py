"""Path following in transit at the nominal speed (2 kn) on the closed loop: the straight leg and the hand-back.

The nonlinear closed loop (plant, navigation, LOS, QP allocation) on a
straight leg, and the hand-back after every joystick profile of
``override-timing`` at 2 kn.
"""
import dataclasses

import numpy as np
import pytest

from guidance import MotionDesign
from hil.hmi import Arbiter, BlendConfig, ScriptedProfile
from hil.loop import ClosedLoop, HmiClosedLoop, Scenario
from hil.studies import timing
from vessel_model.params import milliampere

#: The transit law before the crab-gain schedule and the transit sway loop (issue 25).
OLD = MotionDesign(crab_gain_schedule=False, transit_sway=None)


@pytest.fixture(scope="module")
def params():
    return milliampere()


def _straight_leg(kn, design, east0=0.5, duration=300.0, sensors=None):
    u0 = kn * milliampere().speeds.anomaly_m_s / milliampere().speeds.anomaly_kn
    doc = {"name": "straight", "duration_s": duration, "dt_s": 0.05, "seed": 1,
           "initial": {"north_m": 0.0, "east_m": east0, "heading_deg": 0.0, "u_m_s": u0},
           "control": {"mode": "path", "waypoints": [[0.0, 0.0], [u0 * duration + 50.0, 0.0]], "speed_kn": kn}}
    if sensors:
        doc["sensors"] = sensors
    loop = ClosedLoop(Scenario.from_dict(doc, source="test"), design=design)
    loop.run(progress=False)
    return loop.log


def test_straight_leg_at_2_kn_settles_where_the_old_law_weaves():
    new, old = _straight_leg(2.0, MotionDesign()), _straight_leg(2.0, OLD)
    late = new["t"] >= 150.0
    assert np.abs(new["east"][late]).max() < 0.03 and np.degrees(np.abs(new["psi"][late]).max()) < 0.3
    assert np.abs(old["east"][late]).max() > 0.8 and np.degrees(np.abs(old["psi"][late]).max()) > 15.0
    # sensor noise (GNSS 0.05 m, compass 0.2 deg): no weave either
    noisy = _straight_leg(2.0, MotionDesign(), sensors={"gnss_rate_hz": 5.0, "gnss_noise_std_m": 0.05,
                                                        "compass_rate_hz": 10.0, "compass_noise_std_deg": 0.2})
    late = noisy["t"] >= 150.0
    assert np.abs(noisy["east"][late]).max() < 0.1 and np.degrees(np.abs(noisy["psi"][late]).max()) < 1.5
    # the transit allocation carries the sway force (the fore pair stays reversed)
    assert np.all(new["alloc_mode"][new["t"] > 1.0] < 0.5)


def _handback(kn, profile, params, design=None):
    """One closed-loop run of ``override-timing``'s transient at ``kn`` (its scenario and profiles)."""
    cfg = BlendConfig()
    T = cfg.transition_time_s
    table = timing.transient_profiles(T, Arbiter(cfg, params).full_scale, cfg.threshold, seed=0, t0=10.0)
    duration = 10.0 + 8 * T + 90.0
    u0 = kn * params.speeds.anomaly_m_s / params.speeds.anomaly_kn
    sc = Scenario.from_dict({"name": "override_transient", "duration_s": duration, "dt_s": 0.05, "seed": 1,
                             "initial": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0, "u_m_s": u0},
                             "control": {"mode": "path", "waypoints": [[0.0, 0.0], [u0 * duration + 50.0, 0.0]],
                                         "speed_kn": kn}}, source="test")
    arb = Arbiter(cfg, params)
    loop = HmiClosedLoop(sc, arb, operator=ScriptedProfile.from_list(table[profile][0], "test"), params=params,
                         design=design)
    loop.run(progress=False)
    log = loop.log
    course = np.asarray(loop.motion.path.leg_angles)[np.clip(log["wp_index"].astype(int) - 1, 0, None)]
    return timing.handback_figures(log["t"], log["psi"], log["cross_track_m"], course, arb.events), loop


@pytest.mark.parametrize("profile", timing.TRANSIENT_PROFILES)
def test_handback_at_2_kn_meets_the_bounds(profile, params):
    hb, loop = _handback(2.0, profile, params)
    lim = timing.HANDBACK_LIMITS
    assert hb["heading_excursion_deg"] <= lim["heading_excursion_deg"]
    assert hb["cross_track_overshoot_m"] <= lim["cross_track_overshoot_m"]
    assert hb["settling_time_s"] is not None and hb["settling_time_s"] <= lim["settling_time_s"]
    assert hb["observed_after_handback_s"] > 60.0
    # the recovery ran with free azimuths and handed over to transit on the way
    (start, end), = loop.motion.recoveries
    assert start == pytest.approx(hb["t_handback_s"]) and end - start < 60.0
    assert np.all(loop.log["alloc_mode"][loop.log["t"] > end + 0.1] < 0.5)


def test_handback_at_2_kn_failed_before_the_recovery(params):
    """The same push-release with the old transit law and no recovery: the figures of the issue."""
    old = dataclasses.replace(OLD, transit_recovery=False)
    hb, _ = _handback(2.0, "push_release", params, old)
    assert hb["heading_excursion_deg"] > 15.0 and hb["cross_track_overshoot_m"] > 1.0
    assert hb["settling_time_s"] is None
