"""Operator inputs: UDP on a real loopback socket, pygame with the SDL dummy driver, scripted and model operators."""
import math
import os
import select
import socket
import time

import numpy as np
import pytest

from hil.hmi import (Arbiter, BlendConfig, DockingOperator, ScriptedProfile, UdpJoystick, decode_datagram,
                     encode_datagram)
from hil.hmi.udp import DatagramError
from vessel_model.config import ConfigError
from vessel_model.vessel import Vessel

FS = np.array([600.0, 600.0, 1200.0])


def _drain(joy, t, expect_accepted=None, tries=50):
    """Poll until the datagrams sent on loopback have arrived (loopback is fast but asynchronous)."""
    out = None
    for _ in range(tries):
        out = joy.read(t)
        if expect_accepted is None or joy.accepted + joy.rejected >= expect_accepted:
            break
        time.sleep(0.01)
    return out


@pytest.fixture
def udp():
    joy = UdpJoystick(FS, host="127.0.0.1", port=0)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    yield joy, tx
    tx.close()
    joy.close()


def test_datagram_round_trip():
    seq, tau, src = decode_datagram(encode_datagram(3, axes=[0.5, -0.25, 1.0], source="roc"), FS)
    assert seq == 3 and src == "roc"
    np.testing.assert_allclose(tau, [300.0, -150.0, 1200.0], rtol=0, atol=1e-12)
    _, tau, _ = decode_datagram(encode_datagram(4, wrench=[10.0, 2.0, -3.0]), FS)
    np.testing.assert_allclose(tau, [10.0, 2.0, -3.0])


@pytest.mark.parametrize("payload", [
    b"not json", b"[1, 2, 3]", b'{"seq": 1}', b'{"seq": -1, "axes": [0, 0, 0]}',
    b'{"seq": 1, "axes": [0, 0]}', b'{"seq": 1, "axes": [2.0, 0, 0]}', b'{"seq": 1, "axes": [NaN, 0, 0]}',
    b'{"seq": 1, "axes": [0, 0, 0], "wrench": [0, 0, 0]}', b'{"seq": 1, "axes": [0, 0, 0], "x": 1}',
    b'{"seq": true, "axes": [0, 0, 0]}', b'{"seq": 1, "axes": ["a", 0, 0]}', b"\xff\xfe", b"{" * 600,
])
def test_malformed_datagrams_are_rejected(payload):
    with pytest.raises(DatagramError):
        decode_datagram(payload, FS)


def test_udp_loopback_drives_the_arbiter(udp, caplog):
    joy, tx = udp
    addr = joy.address
    assert addr[0] == "127.0.0.1"
    arb = Arbiter(BlendConfig(transition_time_s=1.0, joystick_timeout_s=0.3))
    tau_m = np.array([100.0, 0.0, 0.0])
    # nothing yet: silent, hands-off
    out = arb.step(0.0, 0.1, {"tau_m": tau_m, "sample": joy.read(0.0), "alert_active": True})
    assert out["joystick_active"] is False
    tx.sendto(encode_datagram(1, axes=[0.5, 0.0, 0.0]), addr)
    s = _drain(joy, 0.1, expect_accepted=1)
    out = arb.step(0.1, 0.1, {"tau_m": tau_m, "sample": s, "alert_active": True})
    assert out["joystick_active"] is True and out["human_weight"] >= 0.5
    np.testing.assert_allclose(out["tau_d"], tau_m + 0.5 * np.array([300.0, 0, 0]), atol=1e-9)
    # malformed and NaN datagrams: ignored with a warning, never a crash; the good sample persists
    with caplog.at_level("WARNING", logger="hil.hmi"):
        tx.sendto(b"garbage", addr)
        tx.sendto(b'{"seq": 2, "axes": [NaN, 0, 0]}', addr)
        tx.sendto(encode_datagram(1, axes=[0.9, 0.0, 0.0]), addr)  # old seq: dropped
        s = _drain(joy, 0.2, expect_accepted=4)
    assert joy.rejected == 3 and joy.accepted == 1
    assert sum("ignored" in r.getMessage() or "dropped" in r.getMessage() for r in caplog.records) == 3
    out = arb.step(0.2, 0.1, {"tau_m": tau_m, "sample": s, "alert_active": True})
    assert out["joystick_active"] is True
    np.testing.assert_allclose(out["tau_h"], [300.0, 0.0, 0.0])
    # silence: the last sample goes stale after the timeout -> hands-off, alpha held (no jump)
    a_prev = out["alpha"]
    for k in range(3, 12):
        t = k * 0.1
        out = arb.step(t, 0.1, {"tau_m": tau_m, "sample": joy.read(t), "alert_active": True})
        assert abs(out["alpha"] - a_prev) <= 0.1 + 1e-9
        a_prev = out["alpha"]
    assert out["joystick_active"] is False and out["gate_status"] == "stale"
    # an explicit centred stick is a release
    tx.sendto(encode_datagram(10, axes=[0.0, 0.0, 0.0]), addr)
    s = _drain(joy, 1.2, expect_accepted=5)
    out = arb.step(1.2, 0.1, {"tau_m": tau_m, "sample": s, "alert_active": True})
    assert out["gate_status"] == "released" and out["joystick_active"] is False


def test_udp_binds_loopback_only_by_default():
    joy = UdpJoystick(FS)
    try:
        assert joy.address[0] == "127.0.0.1"
    finally:
        joy.close()


def test_scripted_profile_from_yaml_items_and_errors():
    prof = ScriptedProfile.from_list([
        {"start_s": 1.0, "end_s": 3.0, "tau_h": [200, 0, 0], "ramp_s": 0.5},
        {"start_s": 3.0, "end_s": 4.0, "signal": "nan"},
        {"start_s": 4.0, "end_s": 5.0, "signal": "lost"},
    ], source="s.yaml")
    assert prof.read(0.5).tau_h == (0.0, 0.0, 0.0)
    np.testing.assert_allclose(prof.read(1.25).tau_h, [100.0, 0, 0])
    np.testing.assert_allclose(prof.read(2.0).tau_h, [200.0, 0, 0])
    assert math.isnan(prof.read(3.5).tau_h[0])
    assert prof.read(4.5) is None
    with pytest.raises(ConfigError, match=r"operator.segments\[0\].end_s"):
        ScriptedProfile.from_list([{"start_s": 2.0, "end_s": 1.0}], source="s.yaml")
    with pytest.raises(ConfigError, match="overlap"):
        ScriptedProfile.from_list([{"start_s": 0.0, "end_s": 2.0}, {"start_s": 1.0, "end_s": 3.0}], source="s.yaml")
    with pytest.raises(ConfigError, match="signal"):
        ScriptedProfile.from_list([{"start_s": 0.0, "end_s": 2.0, "signal": "bogus"}], source="s.yaml")


def test_docking_operator_brings_the_vessel_to_the_dock():
    """The operator model alone (alpha = 1) steers the real hull model to the dock and lets go."""
    vessel = Vessel()
    arb = Arbiter(BlendConfig(transition_time_s=1.0))
    op = DockingOperator(dock=np.array([30.0, 20.0]), full_scale=arb.full_scale, start_s=1.0)
    x = np.array([0.0, 0.0, 0.0, 0.5, 0.0, 0.0])
    dt = 0.1
    for k in range(int(240 / dt)):
        t = k * dt
        out = arb.step(t, dt, {"tau_m": np.zeros(3), "sample": op.read(t, x), "alert_active": True})
        x = vessel.step(x, out["tau_d"], dt)
        if op.released_at is not None and t > op.released_at + 3.0:
            break
    assert op.released_at is not None
    assert np.hypot(x[0] - 30.0, x[1] - 20.0) < op.release_radius_m + 2.0
    names = [e["event"] for e in arb.events]
    assert names[:3] == ["override_started", "full_override", "released"]


def test_pygame_joystick_absent_device_is_hands_off(caplog):
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    pytest.importorskip("pygame")
    from hil.hmi.joystick import PygameJoystick
    joy = PygameJoystick(FS, device_index=7)  # the dummy driver has no device 7
    try:
        assert joy.connected is False
        arb = Arbiter()
        with caplog.at_level("WARNING", logger="hil.hmi"):
            for k in range(5):
                out = arb.step(k * 0.1, 0.1, {"tau_m": np.ones(3), "sample": joy.read(k * 0.1), "alert_active": False})
                assert out["joystick_active"] is False
        assert joy.warnings == 1  # warned once, not every step
        assert any("not present" in r.getMessage() for r in caplog.records)
    finally:
        joy.close()


def test_udp_joystick_drives_the_closed_loop(caplog):
    """A ROC console over UDP on loopback steers the real closed loop; garbage and silence are hands-off."""
    from hil.loop import HmiClosedLoop
    from hil.loop.scenario import Scenario

    scen = Scenario.from_dict({
        "name": "udp_loop", "duration_s": 40.0, "dt_s": 0.1,
        "initial": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0, "u_m_s": 0.5},
        "control": {"mode": "path", "waypoints": [[0.0, 0.0], [200.0, 0.0]], "speed_kn": 1.0}})
    arb = Arbiter(BlendConfig(transition_time_s=1.0, joystick_timeout_s=0.5))
    joy = UdpJoystick(arb.full_scale)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        loop = HmiClosedLoop(scen, arb, operator=joy)
        seq = 0
        with caplog.at_level("WARNING", logger="hil.hmi"):
            for k in range(scen.n_steps):
                t = k * scen.dt_s
                if 5.0 <= t < 12.0:  # the console pushes sideways to starboard at 10 Hz
                    seq += 1
                    tx.sendto(encode_datagram(seq, axes=[0.0, 0.3, 0.0], source="roc"), joy.address)
                    if abs(t - 8.0) < 1e-9:
                        tx.sendto(b'{"seq": 99999, "axes": [NaN, 0, 0]}', joy.address)
                    # loopback is asynchronous: wait until the datagram is readable before the step
                    select.select([joy.sock], [], [], 1.0)
                loop.step()
    finally:
        tx.close()
        joy.close()
    log = loop.log
    t = log["t"]
    active = log["joystick_active"] > 0.5
    assert active[(t >= 5.2) & (t < 12.0)].all()
    assert not active[t < 5.0].any() and not active[t > 12.6].any()  # silence -> stale after the timeout
    assert log["alpha"][np.argmin(np.abs(t - 7.0))] == 1.0
    assert log["east"].max() > 1.0  # it did move the vessel to starboard
    assert log["alpha"][-1] == 0.0  # autonomy back
    assert joy.rejected == 1 and any("malformed" in r.getMessage() for r in caplog.records)
    names = [e["event"] for e in arb.events]
    assert names == ["override_started", "full_override", "released", "autonomy_resumed"]
    a = log["alpha"]
    np.testing.assert_allclose(log["tau_d_y"], (1 - a) * log["tau_m_y"] + (0.5 + 0.5 * a) * log["tau_h_y"], atol=1e-9)
