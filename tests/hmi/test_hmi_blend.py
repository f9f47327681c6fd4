"""Override blend, alpha schedule and modes: formula checks and property tests."""
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hil.hmi import (AlphaSchedule, Arbiter, BlendConfig, BlendPhase, JoystickSample, Mode, OverrideBlend,
                     ProfileSegment, ScriptedProfile, blend_wrench, classify, joystick_full_scale)
from vessel_model.config import ConfigError
from vessel_model.params import milliampere

TAU_M = np.array([120.0, -40.0, 30.0])
TAU_H = np.array([300.0, 150.0, -200.0])


def run_schedule(active_seq, T, dt):
    sch = AlphaSchedule(T)
    return np.array([sch.step(k * dt, dt, a) for k, a in enumerate(active_seq)])


def test_blend_formula_matches_equation():
    for a in (0.0, 0.3, 1.0):
        np.testing.assert_allclose(blend_wrench(a, TAU_M, TAU_H, True), (1 - a) * TAU_M + (0.5 + 0.5 * a) * TAU_H,
                                   rtol=0, atol=1e-12)
        np.testing.assert_allclose(blend_wrench(a, TAU_M, TAU_H, False), (1 - a) * TAU_M, rtol=0, atol=1e-12)


@pytest.mark.parametrize("T,dt", [(3.0, 0.1), (2.0, 0.05), (5.0, 0.2), (1.0, 0.01)])
def test_schedule_times_match_the_formula(T, dt):
    n_touch = int(round(2.5 * T / dt))
    seq = [False] * 10 + [True] * n_touch + [False] * int(round(3 * T / dt))
    alpha = run_schedule(seq, T, dt)
    t = np.arange(len(seq)) * dt
    t_touch = 10 * dt
    t_rel = (10 + n_touch) * dt
    assert alpha[10] == 0.0  # first active sample: a unchanged, human weight 0.5
    t_full = t[np.argmax(alpha >= 1.0)]
    assert t_full - t_touch == pytest.approx(T, abs=1e-9)
    after = t > t_rel
    falling = np.nonzero(after[1:] & (np.diff(alpha) < 0))[0]
    t_fall_start = t[falling[0]]  # last sample at a = 1 before it falls
    assert t_fall_start - t_rel == pytest.approx(T, abs=1e-9)
    t_zero = t[np.nonzero(after & (alpha <= 0.0))[0][0]]
    assert t_zero - t_rel == pytest.approx(2 * T, abs=1e-9)
    np.testing.assert_allclose(np.abs(np.diff(alpha)).max(), dt / T, rtol=1e-9)


def test_release_mid_phase_in_holds_then_phases_out():
    T, dt = 2.0, 0.1
    seq = [True] * 10 + [False] * 60  # released at a = 0.5
    alpha = run_schedule(seq, T, dt)
    np.testing.assert_allclose(alpha[10:30], 0.5, atol=1e-12)  # held for T
    assert alpha[31] < 0.5
    assert alpha[40] == 0.0  # 0.5 / (1/T) = 1 s of phase-out


def test_retouch_during_phase_out_ramps_up_from_current_value():
    T, dt = 1.0, 0.1
    seq = [True] * 15 + [False] * 15 + [True] * 20
    alpha = run_schedule(seq, T, dt)
    k = 30  # first re-touch sample
    assert 0.0 < alpha[k] < 1.0
    assert np.all(np.diff(alpha[k:]) >= -1e-12)
    assert alpha[-1] == 1.0


def test_phase_labels_follow_the_figure():
    T, dt = 1.0, 0.1
    sch = AlphaSchedule(T)
    seen = []
    for k, a in enumerate([True] * 15 + [False] * 25):
        t = k * dt
        seen.append(sch.phase(t, a))
        sch.step(t, dt, a)
    order = [p for i, p in enumerate(seen) if i == 0 or p is not seen[i - 1]]
    assert order == [BlendPhase.PHASE_IN, BlendPhase.FULL_OVERRIDE, BlendPhase.HOLD, BlendPhase.PHASE_OUT,
                     BlendPhase.AUTONOMY]


def test_config_rejects_bad_values_and_unknown_keys():
    with pytest.raises(ConfigError, match="transition_time_s"):
        BlendConfig.from_dict({"transition_time_s": -1.0}, source="x.yaml")
    with pytest.raises(ConfigError, match="unknown key"):
        BlendConfig.from_dict({"transition_tme_s": 1.0}, source="x.yaml")
    with pytest.raises(ConfigError, match="threshold"):
        BlendConfig.from_dict({"threshold": 1.5}, source="x.yaml")


def test_full_scale_comes_from_the_vessel_parameters():
    p = milliampere()
    fs = joystick_full_scale(p)
    n, fmax = p.thrusters.n, p.thrusters.thrust_max_n
    np.testing.assert_allclose(fs[:2], 0.5 * n * fmax, rtol=1e-12)
    np.testing.assert_allclose(fs[2], 0.5 * fmax * np.linalg.norm(p.thrusters.positions, axis=1).sum(), rtol=1e-12)
    assert BlendConfig(full_scale_y_n=100.0).full_scale(p)[1] == 100.0


def test_classify_modes():
    assert classify(False, 0.0, False) is Mode.AUTONOMY
    assert classify(True, 0.0, False) is Mode.FALLBACK
    assert classify(True, 0.0, True) is Mode.SHARED
    assert classify(False, 0.4, False) is Mode.SHARED
    assert classify(True, 1.0, False) is Mode.MANUAL


# ----------------------------------------------------------------- property tests

KINDS = ("wrench", "centred", "nan", "lost", "stale", "tiny")

segment = st.tuples(st.sampled_from(KINDS), st.integers(1, 40),
                    st.lists(st.floats(-1.0, 1.0, allow_nan=False), min_size=3, max_size=3))


def history_samples(segments, dt, fs, timeout):
    """Turn random segments into a per-step list of JoystickSample | None."""
    out = []
    k = 0
    for kind, n, stick in segments:
        for _ in range(n):
            t = k * dt
            if kind == "wrench":
                s = np.array(stick)
                if np.linalg.norm(s) < 0.2:
                    s = s + np.array([0.3, 0.0, 0.0])
                out.append(JoystickSample(t, tuple(s * fs)))
            elif kind == "centred":
                out.append(JoystickSample(t, (0.0, 0.0, 0.0)))
            elif kind == "tiny":
                out.append(JoystickSample(t, tuple(np.array(stick) * 0.01 * fs)))
            elif kind == "nan":
                out.append(JoystickSample(t, (math.nan, 1.0, 0.0)))
            elif kind == "lost":
                out.append(None)
            else:  # stale: a frozen sample from long ago with a big deflection
                out.append(JoystickSample(t - 2 * timeout - 1.0, tuple(0.8 * fs)))
            k += 1
    return out


@settings(max_examples=120, deadline=None, derandomize=True)
@given(st.lists(segment, min_size=1, max_size=12), st.sampled_from([0.05, 0.1, 0.2]),
       st.sampled_from([0.5, 1.0, 3.0]), st.booleans())
def test_blend_invariants_over_random_joystick_histories(segments, dt, T, alert):
    cfg = BlendConfig(transition_time_s=T)
    arb = Arbiter(cfg)
    samples = history_samples(segments, dt, arb.full_scale, cfg.joystick_timeout_s)
    rng = np.random.default_rng(7)
    rows = []
    for k, s in enumerate(samples):
        t = k * dt
        tau_m = rng.normal(0.0, 200.0, 3)
        out = arb.step(t, dt, {"tau_m": tau_m, "sample": s, "alert_active": alert})
        rows.append((t, out["alpha"], out["joystick_active"], out["human_weight"], out["autonomy_weight"],
                     tau_m, out["tau_h"], out["tau_d"], out["mode"], s))
    alphas = np.array([r[1] for r in rows])
    active = np.array([r[2] for r in rows])
    # alpha stays in [0, 1] and moves at most dt/T per step (continuous, never a jump)
    assert np.all((alphas >= 0.0) & (alphas <= 1.0))
    assert np.all(np.abs(np.diff(alphas)) <= dt / T + 1e-9)
    for (t, a, act, wh, wm, tm, th, td, mode, s) in rows:
        # tau_d is the blend of tau_m and the gated tau_h
        np.testing.assert_allclose(td, (1 - a) * tm + (0.5 + 0.5 * a) * th, rtol=0, atol=1e-6)
        if act:
            assert wh >= 0.5  # human weight at least 50 % whenever active
            assert mode in (Mode.SHARED, Mode.MANUAL)
            assert s is not None and all(math.isfinite(v) for v in s.tau_h)
            assert t - s.t_stamp <= cfg.joystick_timeout_s
        else:
            assert wh == 0.0 and np.all(th == 0.0)  # bad or centred input: hands-off
    # autonomy never gains weight while the human is active
    for k in range(1, len(rows)):
        if active[k - 1]:
            assert alphas[k] >= alphas[k - 1] - 1e-12
    # alpha only falls after T of continuous hands-off
    n_hold = int(round(T / dt))
    for k in range(1, len(rows)):
        if alphas[k] < alphas[k - 1]:
            lo = k - 1 - n_hold + 1
            assert not active[max(lo, 0):k].any()
    # every 'released' is followed by phase-out only after T
    for ev in arb.events:
        if ev["event"] == "released":
            # the first sample at or after t_c + T (exactly T when dt divides T)
            delay = ev["phase_out_start_s"] - ev["t"]
            assert T - 1e-6 <= delay < T + dt - 1e-6 or delay == pytest.approx(T, abs=1e-6)


def test_loss_of_signal_reverts_to_autonomy_through_phase_out(caplog):
    T, dt = 1.0, 0.1
    prof = ScriptedProfile([ProfileSegment(0.5, 2.0, (400.0, 0.0, 0.0)),
                            ProfileSegment(2.0, 10.0, signal="lost")])
    arb = Arbiter(BlendConfig(transition_time_s=T))
    alphas, tds = [], []
    with caplog.at_level("WARNING", logger="hil.hmi"):
        for k in range(60):
            t = k * dt
            out = arb.step(t, dt, {"tau_m": TAU_M, "sample": prof.read(t), "alert_active": True})
            alphas.append(out["alpha"])
            tds.append(out["tau_d"])
    assert any("hands-off" in r.getMessage() for r in caplog.records)
    alphas = np.array(alphas)
    assert alphas[-1] == 0.0
    assert np.abs(np.diff(alphas)).max() <= dt / T + 1e-9
    names = [e["event"] for e in arb.events]
    assert names == ["override_started", "full_override", "released", "autonomy_resumed"]
    rel = [e for e in arb.events if e["event"] == "released"][0]
    assert rel["t"] == pytest.approx(2.0 + 0.5 * dt, abs=0.06)
    assert "lost" in rel["cause"] or "stale" in rel["cause"]
    assert arb.modes.mode is Mode.FALLBACK


def test_stale_sample_becomes_hands_off_after_the_timeout():
    cfg = BlendConfig(transition_time_s=1.0, joystick_timeout_s=0.3)
    blend = OverrideBlend(cfg)
    from hil.hmi import JoystickGate
    gate = JoystickGate(blend)
    s = JoystickSample(1.0, (300.0, 0.0, 0.0))
    assert gate.step(1.0, s)[0] is True
    assert gate.step(1.3, s)[0] is True
    active, tau, status = gate.step(1.31, s)
    assert active is False and status == "stale" and np.all(tau == 0.0)
