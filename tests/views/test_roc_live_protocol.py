"""The live ROC's pure parts: message checks, the rate limit, binary frames, the web stick's loss of signal."""
import json

import numpy as np
import pytest

from hil.hmi import Arbiter, BlendConfig, GateStatus
from hil.views.roc_live.protocol import (MAX_MESSAGE_BYTES, ProtocolError, TokenBucket, pack_binary,
                                         parse_client_message, unpack_binary)
from hil.views.roc_live.session import AlertSwitch, WebJoystick, alarm_for_event


def test_a_valid_input_message_is_returned_with_its_fields():
    m = parse_client_message(json.dumps({"type": "input", "seq": 7, "surge": 0.5, "sway": -1, "yaw": 0,
                                         "src": "keyboard", "tc": 1.7e12}))
    assert m.type == "input"
    assert m["seq"] == 7 and m["surge"] == 0.5 and m["sway"] == -1.0 and m["yaw"] == 0.0
    assert isinstance(m["sway"], float) and m["src"] == "keyboard" and m["tc"] == 1.7e12


@pytest.mark.parametrize("text, says", [
    ("not json", "not JSON"),
    ("[1, 2]", "expected a JSON object"),
    ('{"type": "launch"}', "unknown message type"),
    ('{"seq": 1}', "unknown message type"),
    ('{"type": "input", "seq": 1, "surge": 2.0, "sway": 0, "yaw": 0, "src": "keyboard"}', "input.surge"),
    ('{"type": "input", "seq": 1, "surge": NaN, "sway": 0, "yaw": 0, "src": "keyboard"}', "not JSON"),
    ('{"type": "input", "seq": 1, "surge": true, "sway": 0, "yaw": 0, "src": "keyboard"}', "expected a number"),
    ('{"type": "input", "seq": -1, "surge": 0, "sway": 0, "yaw": 0, "src": "keyboard"}', "input.seq"),
    ('{"type": "input", "seq": 1.5, "surge": 0, "sway": 0, "yaw": 0, "src": "keyboard"}', "expected an integer"),
    ('{"type": "input", "seq": 1, "surge": 0, "sway": 0, "yaw": 0, "src": "mouse"}', "input.src"),
    ('{"type": "input", "seq": 1, "surge": 0, "sway": 0, "src": "keyboard"}', "missing field 'yaw'"),
    ('{"type": "input", "seq": 1, "surge": 0, "sway": 0, "yaw": 0, "src": "keyboard", "boost": 1}',
     "unrecognized field 'boost'"),
    ('{"type": "alert", "raise": 1}', "expected true or false"),
    ('{"type": "step", "n": 100000}', "step.n"),
    ('{"type": "hello", "client": ""}', "hello.client"),
])
def test_malformed_messages_are_refused_with_the_reason(text, says):
    with pytest.raises(ProtocolError, match=says.replace("(", r"\(")):
        parse_client_message(text)


def test_oversized_and_binary_frames_are_refused_unparsed():
    big = json.dumps({"type": "hello", "client": "x" * (MAX_MESSAGE_BYTES + 10)})
    with pytest.raises(ProtocolError, match="at most"):
        parse_client_message(big)
    with pytest.raises(ProtocolError, match="binary frame"):
        parse_client_message(b'{"type": "pause"}')


def test_token_bucket_allows_the_burst_then_the_rate():
    now = [0.0]
    b = TokenBucket(rate=10.0, burst=5, clock=lambda: now[0])
    assert [b.allow() for _ in range(7)] == [True] * 5 + [False] * 2
    now[0] += 0.35                     # 3.5 tokens come back
    assert [b.allow() for _ in range(4)] == [True, True, True, False]
    now[0] += 100.0                    # never more than the burst
    assert sum(b.allow() for _ in range(10)) == 5


def test_binary_frames_round_trip():
    data = pack_binary({"kind": "camera", "seq": 3, "t": 1.5}, b"\xff\xd8jpeg")
    head, payload = unpack_binary(data)
    assert head == {"kind": "camera", "seq": 3, "t": 1.5} and payload == b"\xff\xd8jpeg"
    with pytest.raises(ProtocolError):
        unpack_binary(b"\x00\x00\x01\x00{}")


def test_web_stick_goes_stale_after_the_blend_timeout_when_nothing_refreshes_it():
    """A dropped helm connection: the last sample ages and the gate calls it stale (hands-off)."""
    cfg = BlendConfig(joystick_timeout_s=0.5)
    arb = Arbiter(cfg)
    wall = [100.0]
    stick = WebJoystick(arb.full_scale, lambda: 10.0, wall=lambda: wall[0])
    stick.submit(0.8, 0.0, 0.0, seq=1, tc_ms=123.0)
    wall[0] += 0.45                       # the age is wall time since the message (the link is real time)
    active, tau, status = arb.gate.step(30.0, stick.read(30.0))
    assert active and status == GateStatus.ACTIVE
    np.testing.assert_allclose(tau, [0.8 * arb.full_scale[0], 0.0, 0.0])
    wall[0] += 0.1                        # 0.55 s without a message: stale, whatever the loop time
    active, tau, status = arb.gate.step(30.05, stick.read(30.05))
    assert not active and status == GateStatus.STALE and not tau.any()
    assert stick.age() == pytest.approx(0.55)
    assert stick.latencies[0][:2] == (1, 123.0)     # the first read of seq 1 is timed once
    assert len(stick.latencies) == 1


def test_web_stick_centred_on_release_reads_fresh_and_hands_off():
    arb = Arbiter(BlendConfig())
    stick = WebJoystick(arb.full_scale, lambda: 0.0)
    stick.submit(1.0, 0.0, 0.0, seq=1)
    stick.center()
    active, _, status = arb.gate.step(60.0, stick.read(60.0))   # long after the last input: still fresh
    assert not active and status == GateStatus.RELEASED
    assert stick.age(60.0) == 0.0


def test_alert_switch_ors_the_scenario_alert_with_the_hand_raised_one():
    sw = AlertSwitch(lambda t, x=None: t >= 5.0)
    assert sw(1.0) is False
    sw.manual = True
    assert sw(1.0) is True
    sw.manual = False
    assert sw(6.0) is True
    assert AlertSwitch(None)(100.0) is False


def test_alarms_follow_the_events_that_need_an_operator():
    sev, title, text = alarm_for_event({"event": "alert", "K": 15, "hazards": [
        {"kind": "fire", "range_m": 19.6, "bearing_deg": 28.9}]})
    assert sev == "alarm" and "fire 20 m at +29 deg" in text and "K = 15" in text
    assert alarm_for_event({"event": "decision", "choice_id": 0, "selector": "oracle", "latency_s": 8.0})[0] == "warning"
    assert alarm_for_event({"event": "retouch"}) is None
