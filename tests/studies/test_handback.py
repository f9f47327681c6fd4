"""Hand-back without a bump: the autonomy's state while the operator has authority, and the transient after.

The closed-loop bounds are checked on the real closed loop (plant, navigation,
LOS/DP, QP allocation, the real arbiter) through ``override-timing`` itself.
"""
import json
import math

import numpy as np
import pytest

from guidance import MotionController, MotionDesign, Path
from guidance.motion import Authority
from hil.studies import timing
from hil.cli import main
from hil.hmi import Arbiter, BlendConfig, BlendPhase, JoystickSample
from vessel_model.params import milliampere


@pytest.fixture(scope="module")
def params():
    return milliampere()


@pytest.fixture(scope="module")
def override_timing_report(tmp_path_factory):
    """``override-timing`` at its defaults, run once for the module: (timing.json, output folder)."""
    out = tmp_path_factory.mktemp("timing") / "timing"
    assert main(["override-timing", "--out", str(out)]) == 0
    return json.loads((out / "timing.json").read_text()), out


@pytest.mark.parametrize("speed", ["1kn", "2kn"])
def test_handback_bounds_hold_for_every_joystick_profile(speed, override_timing_report):
    """override-timing at its defaults (T = 3 s, 20 Hz): every closed-loop profile meets the bounds at 1 kn (the
    anomaly speed, DP hand-over) and at 2 kn (the nominal transit speed)."""
    rep, out = override_timing_report
    lim = timing.HANDBACK_LIMITS
    assert set(rep["handback"]) == {"1kn", "2kn"}
    assert set(rep["handback"][speed]) == set(timing.TRANSIENT_PROFILES)
    for name, hb in rep["handback"][speed].items():
        assert hb["heading_excursion_deg"] <= lim["heading_excursion_deg"], name
        assert hb["cross_track_overshoot_m"] <= lim["cross_track_overshoot_m"], name
        assert hb["settling_time_s"] is not None and hb["settling_time_s"] <= lim["settling_time_s"], name
        assert hb["observed_after_handback_s"] > 60.0          # settled for good, not at the end of the run
        assert hb["all_pass"] is True
        assert rep["transients"]["runs"][speed][name]["speed_kn"] == float(speed[:-2])
    # the operator really moved the vessel off the path (so the bounds are not met trivially)
    push = rep["handback"][speed]["push_release"]
    assert abs(push["peak_cross_track_m"]) > 0.5 and abs(push["heading_deviation_at_handback_deg"]) > 5.0
    assert rep["handback"][speed]["retouch"]["handbacks_s"][0] < rep["handback"][speed]["retouch"]["t_handback_s"]
    # both speeds are requirements, no longer informational
    for key in ("heading_excursion_deg", "cross_track_overshoot_m", "settling_time_s"):
        r = rep["requirements"][f"handback_{speed}_{key}"]
        assert r["pass"] is True and r["failing_profiles"] == []
    assert "handback_informational" not in rep
    assert rep["all_pass"] is True
    assert (out / "handback.png").stat().st_size > 40_000
    assert (out / ("transients_los.png" if speed == "1kn" else "transients_los_2kn.png")).stat().st_size > 20_000


def test_handback_requirement_fails_with_the_profile_and_speed_named():
    """A figure over its bound fails its requirement at that speed and names the profile (the other speed passes)."""
    ok = {"heading_excursion_deg": 1.0, "cross_track_overshoot_m": 0.0, "settling_time_s": 10.0}
    bad = dict(ok, heading_excursion_deg=7.0)
    lim = {k: timing.HANDBACK_LIMITS[k] for k in ok}

    def figs(v):
        return {"handback": {**v, "pass": {k: v[k] <= lim[k] for k in ok}}}

    tr = {"runs": {"1kn": {"push_release": figs(ok)}, "2kn": {"push_release": figs(ok), "retouch": figs(bad)}},
          "handback": {"1kn": {"speed_kn": 1.0, "limits": lim, "worst": ok},
                       "2kn": {"speed_kn": 2.0, "limits": lim, "worst": bad}}}
    req = timing.handback_requirements(tr)
    assert req["handback_1kn_heading_excursion_deg"]["pass"] is True
    r = req["handback_2kn_heading_excursion_deg"]
    assert r["pass"] is False and r["failing_profiles"] == ["retouch"] and r["value"] == 7.0
    assert "2 kn" in r["expected"]
    with pytest.raises(ValueError, match="speeds_kn"):
        timing.transient_runs(BlendConfig(), 20.0, "/nonexistent", speeds_kn=[1.0, 1.0])


def test_handback_figures_on_known_signals():
    t = np.arange(0.0, 100.0, 0.5)
    events = [{"t": 5.0, "event": "released", "phase_out_start_s": 10.0}]
    course = np.full_like(t, 0.3)
    # heading from +8 deg back to the course, swinging 2 deg past it; e decays from 1 m, crosses to -0.25 m
    dpsi = np.where(t < 10, 8.0, 8.0 * np.exp(-(t - 10) / 3.0) - 2.0 * np.sin(np.clip((t - 10) / 10, 0, math.pi)))
    e = np.where(t < 10, 1.0, np.exp(-(t - 10) / 4.0) - 0.25 * np.sin(np.clip((t - 10) / 8, 0, math.pi)))
    e[t > 40] = 0.0
    hb = timing.handback_figures(t, course + np.radians(dpsi), e, course, events)
    assert hb["t_handback_s"] == 10.0
    assert hb["heading_deviation_at_handback_deg"] == pytest.approx(8.0)
    assert hb["heading_excursion_deg"] == pytest.approx(-dpsi[t >= 10].min(), rel=1e-9)
    assert hb["cross_track_overshoot_m"] == pytest.approx(-e[t >= 10].min(), rel=1e-9)
    last = t[(t >= 10) & (np.abs(e) >= 0.1)].max()
    assert hb["settling_time_s"] == pytest.approx(last + 0.5 - 10.0)
    # never settles: None and a failure; no release: no hand-back
    bad = timing.handback_figures(t, course, np.ones_like(t), course, events)
    assert bad["settling_time_s"] is None and bad["all_pass"] is False
    assert timing.handback_figures(t, course, e, course, [])["handback"] is None


def test_arbiter_authority_preview_matches_the_blend_phase(params):
    """The motion controller runs before the blend: the preview must equal the phase the blend then uses."""
    cfg = BlendConfig(transition_time_s=1.0)
    arb = Arbiter(cfg, params)
    fs = arb.full_scale
    push = tuple(0.3 * fs)
    expect = {BlendPhase.AUTONOMY: Authority.AUTONOMY, BlendPhase.PHASE_OUT: Authority.HANDBACK}
    seen = set()
    dt = 0.05
    for k in range(200):
        t = k * dt
        sample = JoystickSample(t, push if (1.0 <= t < 2.5 or 3.6 <= t < 4.0) else (0.0, 0.0, 0.0))
        gated = arb.gate.step(t, sample)
        preview = arb.authority(t, gated[0])
        out = arb.step(t, dt, {"tau_m": np.zeros(3), "gated": gated})
        assert preview is expect.get(out["phase"], Authority.OVERRIDDEN), (t, out["phase"])
        seen.add(preview)
    assert seen == set(Authority)


def _step(mc, t, eta, nu, auth):
    return mc.step(t, 0.05, {"eta": np.asarray(eta, float), "nu": np.asarray(nu, float), "authority": auth})


def test_path_following_holds_integrals_and_reseeds_at_handback(params):
    mc = MotionController(params, 0.05)
    mc.set_path(Path([[0.0, 0.0], [200.0, 0.0]], speeds_m_s=[0.514]))
    for k in range(100):       # the autonomy alone, a little off the path: the integrals move
        _step(mc, k * 0.05, [0.0, 0.5, 0.05], [0.45, 0.0, 0.0], Authority.AUTONOMY)
    z_h, z_u = mc.heading.z, mc.speed.z
    assert z_h != 0.0 and z_u != 0.0
    for k in range(100, 300):  # the operator turns the vessel far away: nothing winds up
        _step(mc, k * 0.05, [5.0, 3.0, 0.5], [0.2, 0.1, 0.05], Authority.OVERRIDDEN)
    assert mc.heading.z == z_h and mc.speed.z == z_u
    assert abs(mc.heading.ref.x - 0.5) > 0.3      # the reference followed the LOS course, not the vessel
    # the hand-back step: references start at the estimate, integrals as before the override
    psi, r, u = 0.5, 0.05, 0.2
    out = _step(mc, 15.0, [5.0, 3.0, psi], [u, 0.1, r], Authority.HANDBACK)
    assert mc.handbacks == [15.0]
    assert mc.heading.ref.x == pytest.approx(psi + 0.05 * r, abs=0.01)
    assert mc.speed.u_r == pytest.approx(u, abs=0.01)
    assert mc.heading.z == z_h and mc.speed.z == z_u
    assert out["alloc_mode"] == "dp"                 # the slow leg is recovered with the DP hand-over
    for k in range(301, 320):                        # phase-out: still held; no second re-seed
        _step(mc, k * 0.05, [5.0, 3.0, psi], [u, 0.1, r], Authority.HANDBACK)
    assert mc.heading.z == z_h and mc.handbacks == [15.0]
    _step(mc, 16.0, [5.0, 3.0, psi], [u, 0.1, r], Authority.AUTONOMY)
    assert mc.heading.z != z_h                       # alone again: integrating
    with pytest.raises(TypeError, match="authority"):
        _step(mc, 16.05, [5.0, 3.0, psi], [u, 0.1, r], "human")


def test_fast_leg_handback_recovers_with_dp_allocation_then_transit(params):
    """At transit speed the hand-back recovers the path with free azimuths, then hands over to transit."""
    mc = MotionController(params, 0.05)
    d = mc.design
    mc.set_path(Path([[0.0, 0.0], [200.0, 0.0]], speeds_m_s=[1.03]))
    _step(mc, 0.0, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], Authority.OVERRIDDEN)
    out = _step(mc, 0.05, [0.0, 1.0, 0.1], [1.0, 0.0, 0.0], Authority.HANDBACK)
    assert out["alloc_mode"] == "dp" and mc.handbacks == [0.05]
    assert out["tau"][1] < -100.0                      # the sway loop pushes back towards the path (to port)
    # back on the path: transit again after recovery_hold_s inside the bands (the filters start at the first step)
    k, t = 2, 0.1
    while out["alloc_mode"] == "dp":
        out = _step(mc, t, [t * 1.03, 0.0, 0.0], [1.03, 0.0, 0.0], Authority.AUTONOMY)
        k, t = k + 1, (k + 1) * 0.05
        assert t < 60.0
    assert len(mc.recoveries) == 1 and mc.recoveries[0][0] == 0.05
    assert mc.recoveries[0][1] - 0.05 >= d.recovery_hold_s
    assert out["alloc_mode"] == "transit"


def test_transit_recovery_ends_at_its_timeout_and_with_a_new_path(params):
    mc = MotionController(params, 0.05, MotionDesign(recovery_timeout_s=2.0))
    mc.set_path(Path([[0.0, 0.0], [200.0, 0.0]], speeds_m_s=[1.03]))
    _step(mc, 0.0, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], Authority.OVERRIDDEN)
    modes = [_step(mc, k * 0.05, [0.0, 1.0, 0.1], [1.0, 0.0, 0.0], Authority.AUTONOMY if k > 2 else
                   Authority.HANDBACK)["alloc_mode"] for k in range(1, 61)]
    # far off the path all the time: dp until the timeout (2 s after the hand-back at 0.05 s), transit after
    assert modes[:40] == ["dp"] * 40 and set(modes[41:]) == {"transit"}
    assert mc.recoveries == [(0.05, pytest.approx(2.05))]
    # a hand-back, then a new path ordered: the new path starts in transit (no recovery carried over)
    _step(mc, 3.1, [0.0, 1.0, 0.1], [1.0, 0.0, 0.0], Authority.OVERRIDDEN)
    assert _step(mc, 3.15, [0.0, 1.0, 0.1], [1.0, 0.0, 0.0], Authority.HANDBACK)["alloc_mode"] == "dp"
    mc.set_path(Path([[0.0, 1.0], [200.0, 1.0]], speeds_m_s=[1.03]))
    assert _step(mc, 3.2, [0.0, 1.0, 0.0], [1.0, 0.0, 0.0], Authority.AUTONOMY)["alloc_mode"] == "transit"
    # switched off: a fast-leg hand-back stays in transit (the behaviour before the transit recovery)
    off = MotionController(params, 0.05, MotionDesign(transit_recovery=False))
    off.set_path(Path([[0.0, 0.0], [200.0, 0.0]], speeds_m_s=[1.03]))
    _step(off, 0.0, [0.0, 0.0, 0.0], [1.0, 0.0, 0.0], Authority.OVERRIDDEN)
    assert _step(off, 0.05, [0.0, 1.0, 0.1], [1.0, 0.0, 0.0], Authority.HANDBACK)["alloc_mode"] == "transit"


def test_station_keeping_handback_restarts_the_dp_reference_at_the_vessel(params):
    mc = MotionController(params, 0.05)
    mc.set_station([0.0, 0.0], 0.0, eta=np.zeros(3), nu=np.zeros(3))
    for k in range(100):
        _step(mc, k * 0.05, [0.3, -0.2, 0.02], [0.0, 0.0, 0.0], Authority.AUTONOMY)
    z = mc.dp.z.copy()
    assert np.all(z != 0.0)
    for k in range(100, 200):
        _step(mc, k * 0.05, [4.0, 2.0, 0.4], [0.3, 0.1, 0.02], Authority.OVERRIDDEN)
    np.testing.assert_array_equal(mc.dp.z, z)
    out = _step(mc, 10.0, [4.0, 2.0, 0.4], [0.3, 0.1, 0.02], Authority.HANDBACK)
    # the reference starts where the vessel is (moved one step along its velocity), not at the set-point
    c, s = math.cos(0.4), math.sin(0.4)
    np.testing.assert_allclose(out["eta_ref"][:2], [4.0 + 0.05 * (c * 0.3 - s * 0.1), 2.0 + 0.05 * (s * 0.3 + c * 0.1)],
                               atol=2e-3)
    np.testing.assert_array_equal(mc.dp.z, z)
    np.testing.assert_array_equal(out["station"][:2], [0.0, 0.0])
