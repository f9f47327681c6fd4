"""The live ROC page in Debian's chromium against the real server: alert, decision, take-over, hand-back, helm.

Every test starts ``roc`` as its own process (a free port, the offline oracle
selector) and drives the page through Playwright. Loop times are read from
the server (``/api/status``, ``/api/events``) and from ``--record`` outputs.
"""
import csv
import json

import pytest

from roc_live_fixtures import (RocServer, browser_context_args, browser_type_launch_args, png_size,  # noqa: F401
                               shoot, wait_text)

pytestmark = pytest.mark.browser

DT = 0.05          # the demo scenario's step [s]
T = 3.0            # its blend transition time [s]


def _helm(page):
    page.click("#take-helm")
    wait_text(page, "#helm-status", lambda s: s == "YOU HAVE THE HELM")


def test_page_loads_streams_the_camera_and_map_and_names_the_selector(page, tmp_path):
    with RocServer("--speed", "2", "--no-scripted-alert") as srv:
        page.goto(srv.page_url)
        wait_text(page, "#mode", lambda s: s == "AUTONOMY")
        assert page.text_content("#selector-name") == "oracle"
        assert "offline selector" in page.text_content("#selector-detail")
        page.wait_for_function("() => Number(document.getElementById('camera').dataset.seq || 0) >= 3",
                               timeout=40000)
        page.wait_for_function("() => window.__roc.metrics.mapTimes.length >= 10", timeout=40000)
        size = page.evaluate("[document.getElementById('camera').naturalWidth, "
                             "document.getElementById('camera').naturalHeight]")
        assert size == [1280, 720]
        assert page.evaluate("document.documentElement.dataset.obcTheme") == "day"
        shot = shoot(page, tmp_path, "autonomy_day")
        assert png_size(shot) == (1280, 720)
        # the OpenBridge palettes: the page's colours change with the theme
        bg_day = page.evaluate("getComputedStyle(document.getElementById('banner')).backgroundColor")
        page.click("obc-toggle-button-option[value=night]")
        page.wait_for_function("() => document.documentElement.dataset.obcTheme === 'night'")
        bg_night = page.evaluate("getComputedStyle(document.getElementById('banner')).backgroundColor")
        assert bg_night != bg_day
        shoot(page, tmp_path, "autonomy_night")
        page.click("obc-toggle-button-option[value=dusk]")
        page.wait_for_function("() => document.documentElement.dataset.obcTheme === 'dusk'")
        status = srv.status()
        assert status["viewers"] and status["frames_published"]["camera"] >= 3
        assert status["t"] > 0.5


def test_alert_decision_take_over_and_hand_back_are_recorded_at_their_times(page, tmp_path):
    rec = tmp_path / "run"
    with RocServer("--speed", "5", "--no-scripted-alert", "--duration", "600", "--record", str(rec)) as srv:
        page.goto(srv.page_url)
        wait_text(page, "#mode", lambda s: s == "AUTONOMY")
        _helm(page)
        # every text the countdown shows is kept (the loop catches up after the alert's perception step,
        # so on a busy machine each value may be on screen for less than a poll of this test)
        page.evaluate("""() => { window.__countdowns = [];
            new MutationObserver(() => window.__countdowns.push(document.getElementById('countdown').textContent))
                .observe(document.getElementById('countdown'), {childList: true, characterData: true,
                                                                 subtree: true}); }""")
        # the alert button turns the banner to FALLBACK and starts the latency countdown
        page.click("#raise-alert")
        wait_text(page, "#mode", lambda s: s == "FALLBACK")
        alert = srv.wait_event("alert")
        assert srv.wait_event("alert_raised_by_operator")["t"] <= alert["t"] + DT + 1e-9
        page.wait_for_function("() => document.querySelectorAll('#alarms obc-alert-menu-item').length >= 1")
        shoot(page, tmp_path, "fallback_deciding")
        # the decision arrives (8 s of loop time later) with the selector's name
        text = wait_text(page, "#decision", lambda s: "by oracle" in s)
        dec = srv.wait_event("decision")
        assert abs(dec["t"] - alert["t"] - 8.0) < DT + 1e-9
        assert f"path {dec['choice_id']}" in text or "keep station" in text
        assert page.text_content("#countdown") == "decided"
        shown = [float(c.split()[2]) for c in page.evaluate("window.__countdowns") if c.startswith("decision in")]
        assert shown and all(0.0 <= v <= 8.0 for v in shown) and shown == sorted(shown, reverse=True), shown
        # a key press takes over: the operator's weight shows at once, the event is at the key's loop time
        page.keyboard.down("KeyW")
        wait_text(page, "#mode", lambda s: s in ("SHARED", "MANUAL"))
        assert float(page.text_content("#operator-weight")) >= 0.5
        ov = srv.wait_event("override_started")
        keyed = [k for k in srv.api("metrics")["key_to_loop"] if k["t"] <= ov["t"] + 1e-9]
        assert keyed, "the key press reached the loop before the override"
        assert abs(ov["t"] - keyed[-1]["t"]) <= DT + 1e-9
        full = srv.wait_event("full_override")
        assert abs(full["t"] - ov["t"] - T) <= DT + 1e-9
        wait_text(page, "#mode", lambda s: s == "MANUAL")
        wait_text(page, "#operator-weight", lambda s: s == "1.00")
        shoot(page, tmp_path, "manual_override")
        # release hands back: hold T, phase out over T, autonomy back (the alert is still active: FALLBACK)
        page.keyboard.up("KeyW")
        back = srv.wait_event("autonomy_resumed", timeout=30)
        rel = srv.wait_event("released")
        assert rel["cause"] == "hands off"
        assert abs(back["t"] - rel["t"] - 2 * T) <= 2 * DT + 1e-9
        wait_text(page, "#mode", lambda s: s == "FALLBACK")
        assert page.text_content("#operator-weight") == "0.00"
        # acknowledge the alarms (the helm holds the ACK)
        for _ in range(10):
            if not page.query_selector("#alarms obc-alert-menu-item[data-acked=no]"):
                break
            page.locator("#alarms obc-alert-menu-item[data-acked=no]").first.locator("obc-button").click()
            page.wait_for_timeout(300)
        assert page.query_selector("#alarms obc-alert-menu-item[data-acked=no]") is None
        assert any(e["event"] == "alarm_acknowledged" for e in srv.events())
    # --record: what demo writes, plus every input (wall and loop time) and every frame sent
    for name in ("log.csv", "events.json", "summary.json", "inputs.jsonl", "states.jsonl", "map.png", "roc.gif",
                 "roc_live.json"):
        assert (rec / name).is_file(), name
    assert not (rec / "INCOMPLETE.json").exists()
    events = json.loads((rec / "events.json").read_text())["events"]
    names = [e["event"] for e in events]
    for req in ("alert", "decision", "fallback_started", "override_started", "full_override", "released",
                "autonomy_resumed", "helm_taken", "alert_raised_by_operator"):
        assert req in names, req
    inputs = [json.loads(line) for line in (rec / "inputs.jsonl").read_text().splitlines()]
    pressed = [r for r in inputs if r["accepted"] and r.get("surge", 0) > 0]
    assert pressed and all({"tw", "t", "seq", "src"} <= set(r) for r in pressed)
    ov_t = next(e["t"] for e in events if e["event"] == "override_started")
    assert min(r["t"] for r in pressed) <= ov_t <= min(r["t"] for r in pressed) + DT + 1e-9
    with open(rec / "sent_frames" / "index.csv", newline="") as fh:
        frames = list(csv.DictReader(fh))
    assert len(frames) >= 10 and all((rec / "sent_frames" / f["file"]).is_file() for f in frames)
    assert any(f["kind"] == "selector_view" for f in frames)
    summary = json.loads((rec / "summary.json").read_text())
    assert summary["selector"] == "oracle" and summary["roc"]["inputs_recorded"] == len(inputs)


def test_a_second_viewer_cannot_take_the_helm_and_its_keys_do_not_command(browser, tmp_path):
    with RocServer("--speed", "3", "--no-scripted-alert", "--duration", "600") as srv:
        ctx_a, ctx_b = browser.new_context(viewport={"width": 1280, "height": 720}), browser.new_context()
        a, b = ctx_a.new_page(), ctx_b.new_page()
        a.goto(srv.page_url)
        b.goto(srv.page_url)
        _helm(a)
        wait_text(b, "#helm-status", lambda s: s.endswith("has the helm"))
        b.click("#take-helm")
        wait_text(b, "#notice", lambda s: "refused" in s)
        assert b.text_content("#helm-status").endswith("has the helm")
        assert srv.status()["helm"] == a.evaluate("window.__roc.you")
        before = srv.status()["refused_total"]
        b.keyboard.down("KeyW")
        b.wait_for_timeout(600)
        b.keyboard.up("KeyW")
        st = srv.status()
        # nothing of b reached the loop: the stick is the helm's (centred, or a's own refresh), never b's W
        assert st["mode"] == "AUTONOMY" and st["stick"]["deflection"] == [0.0, 0.0, 0.0]
        assert st["stick"]["seq"] is None or st["stick"]["src"] == "none"
        # b's page sends no input without the helm (the server would refuse it: test_malformed_...)
        assert st["refused_total"] == before
        # the helm holder commands
        a.keyboard.down("KeyD")
        srv.wait_for(lambda s: s["mode"] in ("SHARED", "MANUAL"), what="the helm's take-over")
        a.keyboard.up("KeyD")
        ctx_a.close()
        ctx_b.close()


def test_malformed_websocket_messages_are_dropped_and_the_loop_goes_on():
    from websockets.sync.client import connect

    with RocServer("--speed", "3", "--no-scripted-alert", "--duration", "600") as srv, \
            connect(srv.ws_url, max_size=None) as ws:
        hello = json.loads(ws.recv(timeout=10))
        assert hello["type"] == "hello" and hello["mode"] == "live"
        t0 = srv.status()["t"]
        bad = ["not json", "[1,2,3]", '{"type": "self_destruct"}', '{"type": "input", "seq": 1}',
               '{"type": "input", "seq": 1, "surge": 9, "sway": 0, "yaw": 0, "src": "keyboard"}',
               '{"type": "alert", "raise": "yes"}', "x" * 5000, b"\x00\x01binary",
               '{"type": "input", "seq": 1, "surge": 1, "sway": 0, "yaw": 0, "src": "keyboard"}']  # not at the helm
        for m in bad:
            ws.send(m)
        st = srv.wait_for(lambda s: s["refused_total"] >= len(bad) and s, what="the refusals")
        assert st["refused_total"] == len(bad)
        reasons = " | ".join(r["reason"] for r in st["refusals"])
        for says in ("not JSON", "expected a JSON object", "unknown message type", "missing field",
                     "input.surge", "expected true or false", "at most 2048", "binary frame", "only the viewer at the helm"):
            assert says in reasons, says
        # the same connection still works, and the loop never stopped
        ws.send(json.dumps({"type": "take_helm"}))
        ws.send(json.dumps({"type": "input", "seq": 2, "surge": 0.6, "sway": 0, "yaw": 0, "src": "keyboard"}))
        srv.wait_for(lambda s: s["mode"] in ("SHARED", "MANUAL"), what="a valid input after the bad ones")
        assert srv.status()["t"] > t0
        # a flood is cut by the rate limit, not by the loop
        for i in range(400):
            ws.send(json.dumps({"type": "ping", "tc": float(i)}))
        st = srv.wait_for(lambda s: "over the rate limit" in " ".join(r["reason"] for r in s["refusals"]) and s,
                          what="the rate limit")
        assert not st["finished"] and st["error"] is None


def test_a_dropped_helm_connection_is_loss_of_joystick_signal(browser):
    with RocServer("--speed", "4", "--no-scripted-alert", "--duration", "600") as srv:
        ctx = browser.new_context()
        page = ctx.new_page()
        page.goto(srv.page_url)
        _helm(page)
        page.keyboard.down("KeyW")
        srv.wait_for(lambda s: s["mode"] == "MANUAL", what="full override")
        ctx.close()                         # the browser goes away with the key held
        lost = srv.wait_event("helm_lost")
        st = srv.wait_for(lambda s: s["gate"] == "stale" and s, what="the stale stick")
        assert st["helm"] is None
        rel = srv.wait_event("released", timeout=30)
        assert rel["cause"] == "joystick stale"
        # stale one timeout (0.5 s of wall time, x4 in loop time) after the last sample, then hold T, phase-out T
        back = srv.wait_event("autonomy_resumed", timeout=30)
        assert lost["t"] - 4 * 0.5 - 0.5 <= rel["t"] <= lost["t"] + 4 * 0.5 + 1.0
        assert abs(back["t"] - rel["t"] - 2 * T) <= 2 * DT + 1e-9
        assert srv.status()["mode"] == "AUTONOMY"


def test_pointer_pad_and_gamepad_take_over(browser):
    with RocServer("--speed", "3", "--no-scripted-alert", "--duration", "600") as srv:
        ctx = browser.new_context(viewport={"width": 1280, "height": 720})
        # a gamepad as the Gamepad API reports it (the page polls navigator.getGamepads)
        ctx.add_init_script("""
            window.__axes = [0, 0, 0, 0];
            navigator.getGamepads = () => [{connected: true, id: 'test pad', axes: window.__axes, buttons: []}];
        """)
        page = ctx.new_page()
        page.goto(srv.page_url)
        _helm(page)
        box = page.locator("#pad").bounding_box()
        page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
        page.mouse.down()
        page.mouse.move(box["x"] + box["width"] / 2, box["y"] + 0.1 * box["height"], steps=4)
        st = srv.wait_for(lambda s: s["stick"]["src"] == "pointer" and s["stick"]["deflection"][0] > 0.5 and s,
                          what="the pointer's surge")
        srv.wait_for(lambda s: s["mode"] in ("SHARED", "MANUAL"), what="the pointer take-over")
        page.mouse.up()
        srv.wait_for(lambda s: s["stick"]["deflection"] == [0.0, 0.0, 0.0], what="the pad springing back")
        page.evaluate("window.__axes[2] = 0.7")                      # right stick: yaw to starboard
        st = srv.wait_for(lambda s: s["stick"]["src"] == "gamepad" and s, what="the gamepad")
        assert st["stick"]["deflection"][2] == pytest.approx(0.7)
        page.evaluate("window.__axes[2] = 0.0")
        srv.wait_for(lambda s: s["stick"]["src"] != "gamepad", what="the gamepad centred")
        ctx.close()


def test_token_is_required_when_set(browser):
    import urllib.error
    import urllib.request

    with RocServer("--speed", "2", "--token", "s3cret-token", "--no-scripted-alert") as srv:
        with pytest.raises(urllib.error.HTTPError) as err:
            urllib.request.urlopen(f"{srv.url}/api/status", timeout=5)
        assert err.value.code == 401
        ctx = browser.new_context()
        page = ctx.new_page()
        page.goto(srv.url + "/")
        wait_text(page, "#connection", lambda s: s.startswith("refused"))
        page.goto(srv.page_url)
        wait_text(page, "#connection", lambda s: s == "connected")
        wait_text(page, "#mode", lambda s: s == "AUTONOMY")
        ctx.close()
