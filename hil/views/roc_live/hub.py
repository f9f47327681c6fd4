"""The viewers of one live ROC server: connections, the helm, and fan-out that never waits for a slow one.

:class:`Hub` is the session's sink (``state``, ``events``, ``alarms``,
``plan``, ``frame``, called from the loop and camera threads) and the
websocket handler (:meth:`Hub.serve`, on the server's asyncio loop).

Fan-out: each viewer has a sender task and three slots. Events, alarms,
plans and helm changes are *reliable* (a queue, every message delivered in
order); the state and each kind of binary frame are *latest only*: a new one
replaces an unsent one (counted as dropped for that viewer). So a viewer on a
slow link sees fewer frames, never old ones, and neither the loop nor the
other viewers wait for it.

The helm: a viewer asks with ``take_helm`` and gets it when nobody holds it
(``helm`` messages tell everybody who holds it); only the holder's
``input``, ``alert``, ``ack``, ``pause``, ``resume`` and ``step`` are
obeyed, everybody else's are dropped and logged. ``release_helm`` centres the
stick (hands-off with the link up). When the holder's connection drops, the
helm is free and the stick is simply not refreshed any more: the blend sees
a stale joystick (loss of signal) after its timeout.

Every message a viewer sends passes its token bucket and
:func:`hil.views.roc_live.protocol.parse_client_message`; a message that
fails either is dropped, counted and logged (one log line per viewer per
second at most), and the viewer gets a ``notice`` saying why.
"""
from __future__ import annotations

import asyncio
import collections
import hmac
import itertools
import json
import logging
import time
from typing import Optional

from .protocol import HELM_ONLY, MAX_MESSAGE_BYTES, ProtocolError, TokenBucket, pack_binary, parse_client_message

__all__ = ["Hub", "Viewer", "MAX_RELIABLE_BACKLOG"]

_log = logging.getLogger("hil.views.roc_live")

#: Reliable messages a viewer may have unsent before it is disconnected (it cannot keep up at all).
MAX_RELIABLE_BACKLOG = 2000
_FRAME_KINDS = ("selector_view", "camera", "bev")


def _dumps(obj) -> str:
    return json.dumps(obj, separators=(",", ":"), allow_nan=False)


class Viewer:
    """One websocket connection."""

    def __init__(self, vid: int, ws, remote: str):
        self.id = vid
        self.ws = ws
        self.remote = remote
        self.client: Optional[str] = None
        self.bucket = TokenBucket()
        self.reliable: collections.deque = collections.deque()
        self.state: Optional[str] = None
        self.frames: dict = {k: None for k in _FRAME_KINDS}
        self.wake = asyncio.Event()
        self.sent = {"state": 0, "frames": 0, "reliable": 0}
        self.dropped = {"state": 0, "frames": 0}
        self.refused = 0
        self._last_log = 0.0
        self._last_notice = 0.0
        self.closed = False
        self.replay_t: Optional[float] = None    # replay: this viewer's time
        self.replay_frame = None

    @property
    def label(self) -> str:
        return f"viewer {self.id}" + (f" ({self.client})" if self.client else "") + f" from {self.remote}"


class Hub:
    """Sink of a live session (or the source of a replay) and handler of its viewers (module docstring).

    Parameters
    ----------
    session : LiveSession or ReplaySource
    token : str or None
        Required of every viewer when set (``?token=`` on the websocket URL).
    recorder : Recorder, optional
        Gets every operator input and every published frame and state.
    """

    def __init__(self, session, token: Optional[str] = None, recorder=None):
        self.session = session
        self.token = token
        self.recorder = recorder
        self.replay = bool(getattr(session, "is_replay", False))
        self.loop: Optional[asyncio.AbstractEventLoop] = None
        self.viewers: dict[int, Viewer] = {}
        self.helm: Optional[int] = None
        self._ids = itertools.count(1)
        self.refused_total = 0
        self.refusals: collections.deque = collections.deque(maxlen=200)
        self.frames_published = {k: 0 for k in _FRAME_KINDS}
        self.last_frames: dict = {k: None for k in _FRAME_KINDS}
        self.states_published = 0

    # ------------------------------------------------------------------ sink (any thread)
    def _call(self, fn, *args) -> None:
        loop = self.loop
        if loop is None or loop.is_closed():
            return
        try:
            loop.call_soon_threadsafe(fn, *args)
        except RuntimeError:      # the loop closed between the test and the call (shutdown)
            pass

    def state(self, st: dict) -> None:
        st = dict(st)
        st["viewers"] = len(self.viewers)
        st["helm"] = self.helm
        text = _dumps(st)
        if self.recorder is not None:
            self.recorder.state(text)
        self._call(self._fan_state, text)

    def events(self, events: list) -> None:
        """New loop events (the loop thread, right after the step that made them); ``tw`` = published [epoch ms]."""
        self._call(self._fan_reliable, _dumps({"type": "events", "events": events, "tw": time.time() * 1000.0}))

    def alarms(self, alarms: list) -> None:
        self._call(self._fan_reliable, _dumps({"type": "alarms", "alarms": alarms}))

    def plan(self, plan: dict) -> None:
        self._call(self._fan_reliable, _dumps(plan))

    def frame(self, header: dict, payload: bytes) -> None:
        data = pack_binary(header, payload)
        kind = header["kind"]
        if self.recorder is not None:
            self.recorder.frame(header, payload)
        self._call(self._fan_frame, kind, data)

    # ------------------------------------------------------------------ fan-out (asyncio loop)
    def _fan_state(self, text: str) -> None:
        self.states_published += 1
        for v in list(self.viewers.values()):
            if v.state is not None:
                v.dropped["state"] += 1
            v.state = text
            v.wake.set()

    def _fan_reliable(self, text: str) -> None:
        for v in list(self.viewers.values()):
            self._queue(v, text)

    def _queue(self, v: Viewer, text: str) -> None:
        if len(v.reliable) >= MAX_RELIABLE_BACKLOG:
            _log.warning("%s: %d messages unsent; disconnecting it", v.label, len(v.reliable))
            v.closed = True
            v.wake.set()
            return
        v.reliable.append(text)
        v.wake.set()

    def _fan_frame(self, kind: str, data: bytes) -> None:
        self.frames_published[kind] += 1
        self.last_frames[kind] = data
        if self.replay:
            return
        for v in list(self.viewers.values()):
            if v.frames[kind] is not None:
                v.dropped["frames"] += 1
            v.frames[kind] = data
            v.wake.set()

    async def _sender(self, v: Viewer) -> None:
        try:
            await self._send_loop(v)
        except Exception as exc:  # noqa: BLE001 - the receive loop sees the disconnect and cleans up
            _log.info("%s: sending ended: %s", v.label, exc)
            v.closed = True

    async def _send_loop(self, v: Viewer) -> None:
        ws = v.ws
        while not v.closed:
            await v.wake.wait()
            v.wake.clear()
            while v.reliable and not v.closed:
                await ws.send_text(v.reliable.popleft())
                v.sent["reliable"] += 1
            if v.state is not None:
                text, v.state = v.state, None
                await ws.send_text(text)
                v.sent["state"] += 1
            for kind in _FRAME_KINDS:
                data = v.frames[kind]
                if data is not None:
                    v.frames[kind] = None
                    await ws.send_bytes(data)
                    v.sent["frames"] += 1
        await ws.close(code=1013)

    # ------------------------------------------------------------------ helm
    def _helm_message(self, v: Viewer, reason: str = "") -> str:
        holder = self.viewers.get(self.helm) if self.helm is not None else None
        return _dumps({"type": "helm", "holder": self.helm, "holder_label": None if holder is None else holder.label,
                       "you": v.id, "yours": self.helm == v.id, "reason": reason})

    def _broadcast_helm(self, reason: str) -> None:
        for v in list(self.viewers.values()):
            self._queue(v, self._helm_message(v, reason))

    def _roc_event(self, name: str, **fields) -> None:
        if not self.replay:
            self.session.command("roc_event", name=name, fields=fields)

    def take_helm(self, v: Viewer) -> bool:
        if self.replay:
            self._queue(v, self._helm_message(v, "a replay has no helm"))
            return False
        if self.helm is not None and self.helm != v.id:
            self._refuse(v, f"take_helm: the helm is held by viewer {self.helm}")
            self._queue(v, self._helm_message(v, f"refused: viewer {self.helm} has the helm"))
            return False
        if self.helm != v.id:
            self.helm = v.id
            self._roc_event("helm_taken", client=v.client, viewer=v.id)
            self._broadcast_helm(f"viewer {v.id} took the helm")
        return True

    def release_helm(self, v: Viewer, lost: bool = False) -> None:
        if self.helm != v.id:
            return
        self.helm = None
        if lost:
            # nothing refreshes the stick any more: the gate calls it stale after the timeout
            _log.warning("%s at the helm lost its connection: loss of joystick signal", v.label)
            self._roc_event("helm_lost", client=v.client, viewer=v.id)
            self._broadcast_helm(f"viewer {v.id} lost its connection: loss of joystick signal")
        else:
            self.session.joystick.center()
            self._roc_event("helm_released", client=v.client, viewer=v.id)
            self._broadcast_helm(f"viewer {v.id} released the helm")

    # ------------------------------------------------------------------ input
    def _refuse(self, v: Viewer, reason: str) -> None:
        v.refused += 1
        self.refused_total += 1
        self.refusals.append({"tw": time.time() * 1000.0, "viewer": v.id, "reason": reason[:200]})
        now = time.monotonic()
        if now - v._last_log >= 1.0:
            v._last_log = now
            _log.warning("%s: message dropped: %s (%d dropped from it so far)", v.label, reason, v.refused)
        if now - v._last_notice >= 0.25:
            v._last_notice = now
            self._queue(v, _dumps({"type": "notice", "level": "warning", "text": f"message dropped: {reason}"[:240]}))

    def handle_text(self, v: Viewer, text) -> None:
        """One message of a viewer: rate limit, check, dispatch (never raises)."""
        if not v.bucket.allow():
            self._refuse(v, "over the rate limit")
            return
        try:
            msg = parse_client_message(text)
        except ProtocolError as exc:
            self._refuse(v, str(exc))
            if self.recorder is not None:
                self.recorder.input({"viewer": v.id, "accepted": False, "reason": str(exc)[:200],
                                     "t": self._sim_t()})
            return
        mtype = msg.type
        if mtype in HELM_ONLY and self.helm != v.id:
            self._refuse(v, f"{mtype}: only the viewer at the helm commands (take the helm first)")
            if self.recorder is not None and mtype == "input":
                self.recorder.input({"viewer": v.id, "accepted": False, "reason": "not at the helm",
                                     "t": self._sim_t(), **msg.fields})
            return
        if mtype == "hello":
            v.client = msg["client"]
        elif mtype == "take_helm":
            self.take_helm(v)
        elif mtype == "release_helm":
            self.release_helm(v)
        elif mtype == "input":
            t = self.session.joystick.submit(msg["surge"], msg["sway"], msg["yaw"], msg["seq"], msg.get("tc"),
                                             msg["src"])
            if self.recorder is not None:
                self.recorder.input({"viewer": v.id, "accepted": True, "t": t, **msg.fields})
        elif mtype == "alert":
            self.session.command("alert", **{"raise": msg["raise"], "by": v.client or v.id})
        elif mtype == "ack":
            self.session.command("ack", id=msg["id"], by=v.client or v.id)
        elif mtype in ("pause", "resume"):
            self.session.command(mtype)
        elif mtype == "step":
            self.session.command("step", n=msg.get("n", 1))
        elif mtype == "ping":
            self._queue(v, _dumps({"type": "pong", "tc": msg["tc"], "tw": time.time() * 1000.0}))
        elif mtype == "seek":
            if not self.replay:
                self._refuse(v, "seek: only a replay has a time slider")
                return
            self._replay_seek(v, msg["t"])

    def _sim_t(self) -> float:
        loop = getattr(self.session, "loop", None)
        return float(loop.t) if loop is not None else 0.0

    def _replay_seek(self, v: Viewer, t: float) -> None:
        src = self.session
        v.replay_t = float(t)
        v.state = _dumps(src.state_at(t))
        fr = src.frame_at(t)
        if fr is not None and fr[0]["seq"] != v.replay_frame:
            v.replay_frame = fr[0]["seq"]
            v.frames["camera"] = pack_binary(*fr)
        v.wake.set()

    # ------------------------------------------------------------------ connection
    def token_ok(self, given: Optional[str]) -> bool:
        if self.token is None:
            return True
        return given is not None and hmac.compare_digest(given.encode(), self.token.encode())

    async def serve(self, ws) -> None:
        """The websocket handler: hello, sender task, the receive loop; cleans up on any exit."""
        origin = ws.headers.get("origin")
        host = ws.headers.get("host")
        refusal = None
        if not self.token_ok(ws.query_params.get("token")):
            refusal = (4401, "token required")
        elif origin is not None and host is not None and origin.split("://", 1)[-1].rstrip("/") != host:
            refusal = (4403, "cross-origin connection refused")
        # accepted, then closed with the reason: a page can tell "refused" (no retry) from a network loss
        # (a close before the handshake is an HTTP 403 the browser reports as code 1006, like a lost link)
        await ws.accept()
        if refusal is not None:
            _log.warning("websocket from %s refused: %s", ws.client.host if ws.client else "?", refusal[1])
            await ws.close(code=refusal[0], reason=refusal[1])
            return
        client = ws.client
        v = Viewer(next(self._ids), ws, f"{client.host}:{client.port}" if client else "?")
        self.viewers[v.id] = v
        _log.info("%s connected (%d viewers)", v.label, len(self.viewers))
        hello = self.session.hello()
        hello.update({"type": "hello", "you": v.id, "helm": self.helm})
        v.reliable.append(_dumps(hello))
        if not self.replay:
            for kind in _FRAME_KINDS:
                v.frames[kind] = self.last_frames[kind]
            v.state = _dumps({**self.session.last_state, "viewers": len(self.viewers), "helm": self.helm})
        else:
            sv = self.session.selector_view()
            if sv is not None:
                v.frames["selector_view"] = pack_binary(*sv)
            self._replay_seek(v, 0.0)
        v.reliable.append(self._helm_message(v, "connected"))
        v.wake.set()
        sender = asyncio.create_task(self._sender(v))
        try:
            while True:
                msg = await ws.receive()
                if msg["type"] == "websocket.disconnect":
                    break
                if msg.get("text") is not None:
                    self.handle_text(v, msg["text"])
                elif msg.get("bytes") is not None:
                    b = msg["bytes"]
                    self.handle_text(v, b if len(b) <= MAX_MESSAGE_BYTES else b"")
                if sender.done():
                    break
        except Exception as exc:  # noqa: BLE001 - a broken connection is a disconnect
            _log.info("%s: connection ended: %s", v.label, exc)
        finally:
            v.closed = True
            v.wake.set()
            self.viewers.pop(v.id, None)
            self.release_helm(v, lost=True)
            sender.cancel()
            _log.info("%s disconnected (%d viewers)", v.label, len(self.viewers))

    def status(self) -> dict:
        """Counts for ``/api/status``."""
        return {"viewers": [{"id": v.id, "client": v.client, "remote": v.remote, "sent": dict(v.sent),
                             "dropped": dict(v.dropped), "refused": v.refused} for v in self.viewers.values()],
                "helm": self.helm, "refused_total": self.refused_total, "refusals": list(self.refusals)[-20:],
                "frames_published": dict(self.frames_published), "states_published": self.states_published}
