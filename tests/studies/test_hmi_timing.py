"""Override timing figures against the schedule's formula; shared-loop linear analysis; the CLI."""
import json

import numpy as np
import pytest

from hil.studies import timing
from hil.cli import main
from hil.hmi import BlendConfig


@pytest.mark.parametrize("T,rate", [(3.0, 20.0), (2.0, 10.0), (5.0, 8.0), (1.5, 50.0)])
def test_timing_figures_match_the_formula(T, rate):
    cfg = BlendConfig(transition_time_s=T)
    rep = timing.timing_report(timing.run_profiles(cfg, rate), cfg, rate)
    dt = 1.0 / rate
    assert rep["human_weight_first_active_sample"] >= 0.5
    assert rep["time_to_full_override_s"] == pytest.approx(T, abs=dt)
    assert rep["phase_out_starts_after_release_s"] == pytest.approx(T, abs=dt)
    assert rep["time_to_autonomy_after_release_s"] == pytest.approx(2 * T, abs=dt)
    assert rep["loss_of_signal_reverts"] is True
    assert rep["largest_tau_d_step"] <= rep["largest_tau_d_step_bound"] + 1e-9
    # the intended step at first touch is half the human wrench
    assert rep["first_touch_tau_d_step"] == pytest.approx(rep["first_touch_tau_d_step_expected"], rel=1e-9)
    assert rep["largest_alpha_rate_per_s"] <= 1.0 / T + 1e-6
    assert rep["all_pass"] is True


def test_flicker_never_phases_out_while_flickering():
    cfg = BlendConfig(transition_time_s=2.0)
    runs = timing.run_profiles(cfg, 20.0, seed=3)
    r = runs["flicker"]
    assert r.active.any() and (~r.active[r.t < r.t_release]).any()  # it does flicker
    inside = (r.t > r.t_touch) & (r.t < r.t_release)
    assert np.all(np.diff(r.alpha[inside]) >= -1e-12)  # alpha never falls during the flicker


def test_linear_analysis_at_alpha_zero_is_autonomy_plus_half_the_operator():
    import control

    an = timing.shared_heading_analysis(alphas=[0.0, 1.0])
    row0 = an["rows"][0]
    assert row0["stable"] is True
    # the operator with yaw-rate damping keeps the loop stable over the whole alpha range
    damped = timing.shared_heading_analysis(human_rate_gain=4000.0)
    assert damped["all_stable"] is True
    # cross-check alpha = 0 against a loop built here from the same parts
    from guidance import HeadingController, MotionDesign
    from guidance.tuning import hull_statespace
    from vessel_model import Vessel
    from vessel_model.params import milliampere
    p = milliampere()
    U = p.speeds.anomaly_m_s
    X = -Vessel(p).derivatives(np.array([0, 0, 0, U, 0, 0.0]), np.zeros(3))[3] * p.hull.m11
    G = control.ss2tf(hull_statespace(p, [0, 0, 0, U, 0, 0], [X, 0, 0])[2, 2])
    s = control.tf("s")
    G = G / (p.thrusters.thrust_time_constant_s * s + 1)
    d = MotionDesign()
    hc = HeadingController(p, d.heading, d.heading_reference)
    num, den = control.pade(an["reaction_delay_s"], 2)
    C = hc.kp + hc.ki / s + hc.kd * s / (0.5 * s + 1) + 0.5 * an["human_gain_nm_per_rad"] * control.tf(num, den)
    L = C
    poles = np.sort_complex(np.asarray(control.feedback(control.minreal(L * G, verbose=False), 1).poles()))
    ref = np.sort_complex(np.array([complex(a, b) for a, b in row0["poles"]]))
    np.testing.assert_allclose(ref, poles, rtol=1e-6, atol=1e-9)


def test_override_timing_cli_writes_timing_json(tmp_path):
    out = tmp_path / "ot"
    rc = main(["override-timing", "--transition-time", "2", "--rate", "10", "--no-transients", "--out", str(out)])
    assert rc == 0
    rep = json.loads((out / "timing.json").read_text())
    for key in ("human_weight_first_active_sample", "time_to_full_override_s", "phase_out_starts_after_release_s",
                "time_to_autonomy_after_release_s", "loss_of_signal_reverts", "largest_tau_d_step"):
        assert key in rep
    assert rep["time_to_full_override_s"] == pytest.approx(2.0, abs=0.1)
    assert all(r["pass"] for r in rep["requirements"].values())
    assert (out / "blend_profiles.png").stat().st_size > 10_000
    assert (out / "shared_loop_margins.png").stat().st_size > 10_000
    assert not list(out.glob("*.partial*"))


@pytest.mark.parametrize("argv", [["--rate", "0"], ["--transition-time", "-1"], ["--threshold", "2"],
                                  ["--rate", "0.1", "--transition-time", "1"]])
def test_override_timing_cli_rejects_bad_arguments(tmp_path, argv, capsys):
    assert main(["override-timing", *argv, "--no-transients", "--out", str(tmp_path / "x")]) == 2
    assert "error" in capsys.readouterr().err


def test_closed_loop_transients_loss_of_signal_equals_release(tmp_path):
    """On the real closed loop, a lost link behaves exactly like letting go (hands-off), never a jump."""
    from hil.studies.timing import transient_runs

    cfg = BlendConfig(transition_time_s=2.0)
    res = transient_runs(cfg, 10.0, tmp_path, speeds_kn=[1.0])
    runs = res["runs"]["1kn"]
    a, b = runs["push_release"], runs["loss_of_signal"]
    assert a["max_cross_track_m"] == pytest.approx(b["max_cross_track_m"], rel=1e-12)
    names = [e["event"] for e in b["events"]]
    assert names == ["override_started", "full_override", "released", "autonomy_resumed"]
    rel = [e for e in b["events"] if e["event"] == "released"][0]
    assert rel["phase_out_start_s"] - rel["t"] == pytest.approx(2.0, abs=1e-6)
    assert "retouch" in [e["event"] for e in runs["retouch"]["events"]]
    assert all(r["max_cross_track_m"] < 10.0 for r in runs.values())  # a nudge, not a loss of the path
    assert (tmp_path / "transients_los.png").stat().st_size > 20_000
