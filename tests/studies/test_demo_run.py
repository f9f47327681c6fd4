"""The closed alert -> fallback -> override demo: outputs, event order, voyage-plan integrity, blend in the log."""
import csv
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from hil.cli import main
from hil.studies.demo import REQUIRED_EVENTS

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "scenarios" / "demo_harbour.yaml"


@pytest.fixture(scope="session")
def demo_out(tmp_path_factory):
    """The real demo, offline (oracle selector), frames included; run once per session."""
    out = tmp_path_factory.mktemp("demo")
    rc = main(["demo", "--out", str(out)])
    assert rc == 0
    return out


def _read_log(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    header = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    return header, data


def test_events_in_order_with_decision_fields(demo_out):
    doc = json.loads((demo_out / "events.json").read_text())
    names = [e["event"] for e in doc["events"]]
    pos = [names.index(n) for n in REQUIRED_EVENTS]
    assert pos == sorted(pos)
    ts = [e["t"] for e in doc["events"]]
    assert ts == sorted(ts)
    dec = doc["events"][names.index("decision")]
    assert dec["selector"] == "oracle"
    assert isinstance(dec["choice_id"], int) and dec["choice_id"] >= 0
    assert dec["latency_s"] == pytest.approx(8.0)
    alert = doc["events"][names.index("alert")]
    assert dec["t"] == pytest.approx(alert["t"] + dec["latency_s"])
    assert doc["events"][names.index("fallback_started")]["t"] == pytest.approx(dec["t"])
    # one decision, no replanning
    assert names.count("decision") == 1 and names.count("fallback_started") == 1
    T = json.loads((demo_out / "summary.json").read_text())["transition_time_s"]
    ev = {e["event"]: e["t"] for e in reversed(doc["events"])}
    assert ev["full_override"] - ev["override_started"] == pytest.approx(T, abs=0.051)
    assert ev["autonomy_resumed"] - ev["released"] == pytest.approx(2 * T, abs=0.051)


def test_voyage_plan_untouched(demo_out):
    doc = json.loads((demo_out / "events.json").read_text())
    assert doc["voyage_plan_before"] == doc["voyage_plan_after"]
    import yaml
    wp = yaml.safe_load(SCENARIO.read_text())["control"]["waypoints"]
    np.testing.assert_allclose(doc["voyage_plan_before"], wp, rtol=0, atol=1e-12)


def test_log_has_hmi_columns_and_tau_d_is_the_blend(demo_out):
    header, d = _read_log(demo_out / "log.csv")
    for c in ("alpha", "mode", "tau_m_x", "tau_m_y", "tau_m_n", "tau_h_x", "tau_h_y", "tau_h_n", "tau_d_x",
              "tau_d_y", "tau_d_n", "joystick_active", "north", "east", "psi", "f1", "a1"):
        assert c in header, c
    assert len(set(header)) == len(header)
    col = {c: d[:, i] for i, c in enumerate(header)}
    a = col["alpha"]
    for ax in "xyn":
        blend = (1 - a) * col[f"tau_m_{ax}"] + (0.5 + 0.5 * a) * col[f"tau_h_{ax}"]
        np.testing.assert_allclose(col[f"tau_d_{ax}"], blend, rtol=0, atol=1e-6)
    active = col["joystick_active"] > 0.5
    assert active.any()
    assert np.all(0.5 + 0.5 * a[active] >= 0.5)
    assert np.all(col["tau_h_x"][~active] == 0.0)
    # every mode occurred, MANUAL only with alpha = 1
    modes = set(col["mode"].astype(int))
    assert modes == {0, 1, 2, 3}
    assert np.all(a[col["mode"] == 3] == 1.0)
    assert np.abs(np.diff(a)).max() <= 0.05 / 3.0 + 1e-9
    assert len(d) == 4800  # 240 s at 20 Hz


def test_summary_and_plots(demo_out):
    s = json.loads((demo_out / "summary.json").read_text())
    assert s["complete"] is True
    assert s["transition_time_s"] == 3.0
    assert s["selector"] == "oracle"
    assert s["voyage_plan_unchanged"] is True
    assert s["blend_max_error"] < 1e-9
    for k in ("thrust_limit_violations", "azimuth_rate_violations", "real_time_factor", "duration_s"):
        assert k in s
    assert s["thrust_limit_violations"] == 0
    assert s["final_distance_to_dock_m"] < 6.0  # the operator brought it to the quay
    for name in ("map.png", "hmi_wrenches.png", "thrusters.png", "roc.gif"):
        assert (demo_out / name).stat().st_size > 20_000, name
    frames = sorted((demo_out / "roc").glob("*.png"))
    assert 5 <= len(frames) <= 14
    from PIL import Image
    with Image.open(demo_out / "roc.gif") as gif:
        assert gif.n_frames == len(frames)
        gif.seek(1)
        assert gif.info["duration"] == 1200  # ms per frame (roc.frame_s)
    assert not list(demo_out.rglob("*.tmp")) and not list(demo_out.rglob(".*.png"))


def test_cli_rejects_bad_arguments(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path / "a"), "--model", "m"]) == 2
    assert "--model needs --vlm-url" in capsys.readouterr().err
    assert main(["demo", "--out", str(tmp_path / "b"), "--selector", "bogus"]) == 2
    assert "unknown offline selector" in capsys.readouterr().err
    assert main(["demo", "--out", str(tmp_path / "c"), "--latency", "soon"]) == 2
    bad = tmp_path / "bad.yaml"
    text = SCENARIO.read_text().replace("roc:\n", "rock: 1\nroc:\n")
    bad.write_text(text)
    shutil.copytree(ROOT / "scenarios" / "scenes", tmp_path / "scenes")
    assert main(["demo", "--out", str(tmp_path / "d"), "--scenario", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "bad.yaml" in err and "rock" in err


def test_demo_alert_from_the_fast_anomaly_monitor(tmp_path):
    """source: monitor: captions scored by the real monitor (MiniLM weights); the anomalous one raises the alert."""
    import yaml
    data = yaml.safe_load((ROOT / "scenarios" / "demo_harbour_monitor.yaml").read_text())
    data["scene"] = str(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    data["duration_s"] = 70.0
    path = tmp_path / "mon.yaml"
    path.write_text(yaml.safe_dump(data))
    out = tmp_path / "out"
    rc = main(["demo", "--out", str(out), "--scenario", str(path), "--no-frames"])
    assert rc == 1  # no operator in 70 s: the run is marked incomplete, the outputs are still written
    doc = json.loads((out / "events.json").read_text())
    caps = [e for e in doc["events"] if e["event"] == "monitor_caption"]
    assert [c["anomalous"] for c in caps] == [False, False, True]
    assert all(c["origin"] == "scripted" for c in caps)
    alert = [e for e in doc["events"] if e["event"] == "alert"][0]
    assert alert["t"] == pytest.approx(caps[2]["t"])
    assert [e["event"] for e in doc["events"]].count("decision") == 1
    s = json.loads((out / "summary.json").read_text())
    assert s["complete"] is False and "incomplete_reason" in s


def test_default_demo_decides_a_maneuver_and_follows_its_frozen_path(demo_out):
    """The offline oracle picks a path (not station keeping) and the autonomy alone follows it at 1 kn by LOS."""
    from lookout.risk import min_standoff
    from vessel_model.params import milliampere

    doc = json.loads((demo_out / "events.json").read_text())
    ev = {}
    for e in doc["events"]:
        ev.setdefault(e["event"], e)
    # the hazard is close, on the starboard bow and in view at the alert
    (hz,) = ev["alert"]["hazards"]
    assert hz["kind"] == "fire" and hz["range_m"] < 25.0 and 15.0 < hz["bearing_deg"] < 35.0
    dec, fb = ev["decision"], ev["fallback_started"]
    assert dec["selector"] == "oracle" and dec["choice_id"] >= 1
    assert fb["order"] == "fallback_path" and fb["choice_id"] == dec["choice_id"]
    # the path is the frozen candidate (anchor -> endpoint in {n}), at the anomaly speed
    U = milliampere().speeds.anomaly_m_s
    assert fb["speed_m_s"] == pytest.approx(U, rel=1e-9)
    frozen = np.asarray(doc["fallback_plan"]["paths"][str(dec["choice_id"])])
    wp = np.asarray(fb["path"])
    np.testing.assert_allclose(wp, frozen[[0, -1]], rtol=0, atol=1e-3)
    # honest by the oracle's own rule: more standoff after 30 s at 1 kn than keeping station at the anchor
    h = np.asarray(hz["position_n"])[None]
    moved = min_standoff(wp[0], wp[1][None], h, 30.0, U)[0]
    stay = min_standoff(wp[0], wp[0][None], h, 30.0, U)[0]
    assert moved > stay + 0.5
    for other in doc["fallback_plan"]["paths"].values():
        poly = np.asarray(other)
        assert min_standoff(poly[0], poly[-1][None], h, 30.0, U)[0] <= moved + 1e-3  # paths rounded to 0.1 mm

    header, d = _read_log(demo_out / "log.csv")
    col = {c: d[:, i] for i, c in enumerate(header)}
    t = col["t"]
    t_fb, t_ov = fb["t"], ev["override_started"]["t"]
    # the autonomy alone on the frozen path: order 2, HMI FALLBACK, LOS path following, nobody at the stick
    follow = ((col["order"] == 2) & (col["mode"] == 1) & (col["motion_mode"] == 0) & (col["alpha"] == 0.0)
              & (col["joystick_active"] == 0) & (t >= t_fb) & (t < t_ov))
    assert follow.sum() * 0.05 >= 20.0  # a good while before the operator touches the joystick
    assert np.all(col["U_d"][follow] == pytest.approx(U, rel=1e-9))
    settled = follow & (t >= t_fb + 10.0)
    assert settled.sum() * 0.05 >= 10.0
    speed = np.hypot(col["u"][settled], col["v"][settled])
    assert np.mean(speed) == pytest.approx(U, abs=0.1)
    assert np.abs(col["cross_track_m"][settled]).max() < 1.0
    # true distance to the frozen segment stays small, and the vessel makes way along it
    a, b = wp
    seg = (b - a) / np.linalg.norm(b - a)
    rel = np.column_stack([col["north"][settled], col["east"][settled]]) - a
    along = rel @ seg
    across = np.abs(rel[:, 0] * seg[1] - rel[:, 1] * seg[0])
    assert across.max() < 1.0
    assert along.max() - along.min() > 8.0
    # the fallback started after the decision's latency and before any operator input
    assert np.all(col["joystick_active"][t < t_ov] == 0)
    s = json.loads((demo_out / "summary.json").read_text())
    assert s["choice_id"] == dec["choice_id"]
    assert s["fallback_path_followed_s"] == pytest.approx(follow.sum() * 0.05, abs=1e-9)
    assert s["fallback_speed_mean_m_s"] == pytest.approx(U, abs=0.1)
    assert s["fallback_cross_track_max_m"] < 1.0
    # station keeping at the alert is not a finished path: the first finished path is the fallback path
    assert s["path_finished_at_s"] is None or s["path_finished_at_s"] > t_fb
    if s["fallback_path_finished_at_s"] is not None:
        assert t_fb < s["fallback_path_finished_at_s"] < t_ov
