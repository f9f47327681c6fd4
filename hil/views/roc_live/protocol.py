"""The websocket protocol of the live ROC page: message checks and the per-connection rate limit.

Every message a browser sends is one JSON object (text frame) with a
``type``; :func:`parse_client_message` turns the raw text into a checked
:class:`ClientMessage` or raises :class:`ProtocolError` naming what is wrong
(the server drops that message, logs the reason and keeps the loop running).
Client -> server:

===============  ==========================================================
``hello``        ``client`` (str, <= 64 chars): the page's own id (kept in
                 its session storage across reconnects)
``take_helm``    ask for the helm (granted when nobody holds it)
``release_helm`` hand the helm back
``input``        ``seq`` (int >= 0), ``surge``, ``sway``, ``yaw`` stick
                 deflections in [-1, 1] ({b}: forward, starboard, clockwise),
                 ``src`` (``keyboard``, ``pointer``, ``gamepad``, ``none``),
                 optional ``tc`` (the browser's epoch time of the key press
                 or pointer move [ms]); helm only
``alert``        ``raise`` (bool): raise the anomaly alert by hand, or clear
                 the hand-raised alert; helm only
``ack``          ``id`` (int): acknowledge one alarm; helm only
``pause``        stop stepping (helm only); ``resume`` goes on; ``step``
                 with ``n`` (1..:data:`MAX_SINGLE_STEPS`) steps while paused
``ping``         ``tc`` [ms]: answered by ``pong`` with the same ``tc``
``seek``         ``t`` [s]: replay only, the state at that time
===============  ==========================================================

Numbers must be finite JSON numbers (booleans are not numbers), unknown
fields are refused, and a text frame longer than :data:`MAX_MESSAGE_BYTES`
is refused before it is parsed.

Server -> client messages are JSON objects too (``hello``, ``state``,
``event``, ``alarms``, ``plan``, ``helm``, ``notice``, ``pong``), built in
:mod:`hil.views.roc_live.session` and :mod:`hil.views.roc_live.hub`, plus
binary frames: a 4-byte big-endian header length, a JSON header (``kind``
``camera`` or ``selector_view``, ``seq``, ``t`` [s], ``tw`` [ms]) and the
JPEG or PNG bytes (:func:`pack_binary`).
"""
from __future__ import annotations

import json
import math
import struct
import time
from dataclasses import dataclass, field

__all__ = ["ProtocolError", "ClientMessage", "parse_client_message", "TokenBucket", "pack_binary",
           "unpack_binary", "MAX_MESSAGE_BYTES", "MAX_SINGLE_STEPS", "INPUT_SOURCES", "HELM_ONLY",
           "MESSAGE_RATE_HZ", "MESSAGE_BURST", "MAX_SPEED"]

#: Longest text frame a client may send [bytes]; a longer one is dropped unparsed.
MAX_MESSAGE_BYTES = 2048
#: Fastest simulated-time factor a live session accepts: at 20x the loop steps 400 times a second (about
#: a tenth of a core here, more while the selector's frame is processed); a person at the helm cannot
#: follow a faster run.
MAX_SPEED = 20.0
#: Most steps one ``step`` message may ask for.
MAX_SINGLE_STEPS = 200
#: Sustained messages per second a connection may send, and the burst above it (a token bucket).
#: The page sends inputs at 25 Hz while at the helm; the rest are occasional.
MESSAGE_RATE_HZ = 60.0
MESSAGE_BURST = 120
#: The input devices the page names.
INPUT_SOURCES = ("keyboard", "pointer", "gamepad", "none")
#: Message types only the viewer at the helm may send (the others are refused for viewers).
HELM_ONLY = frozenset({"input", "alert", "ack", "pause", "resume", "step"})

_NUM = "number"
_INT = "int"
_BOOL = "bool"
_STR = "str"

# type -> {field: (kind, required, lo, hi)}; strings use hi as the longest length
_SCHEMA = {
    "hello": {"client": (_STR, True, 1, 64)},
    "take_helm": {},
    "release_helm": {},
    "input": {"seq": (_INT, True, 0, 2 ** 53), "surge": (_NUM, True, -1.0, 1.0), "sway": (_NUM, True, -1.0, 1.0),
              "yaw": (_NUM, True, -1.0, 1.0), "src": (_STR, True, 1, 16), "tc": (_NUM, False, 0.0, 1e16)},
    "alert": {"raise": (_BOOL, True, None, None)},
    "ack": {"id": (_INT, True, 0, 2 ** 31)},
    "pause": {},
    "resume": {},
    "step": {"n": (_INT, False, 1, MAX_SINGLE_STEPS)},
    "ping": {"tc": (_NUM, True, 0.0, 1e16)},
    "seek": {"t": (_NUM, True, 0.0, 1e9)},
}


class ProtocolError(ValueError):
    """A client message that cannot be used (the reason is the message)."""


@dataclass(frozen=True)
class ClientMessage:
    """A checked client message: its ``type`` and its fields (``fields`` excludes ``type``)."""

    type: str
    fields: dict = field(default_factory=dict)

    def __getitem__(self, key):
        return self.fields[key]

    def get(self, key, default=None):
        return self.fields.get(key, default)


def _check_field(mtype: str, name: str, value, spec) -> object:
    kind, _, lo, hi = spec
    where = f"{mtype}.{name}"
    if kind == _BOOL:
        if not isinstance(value, bool):
            raise ProtocolError(f"{where}: expected true or false, got {value!r}")
        return value
    if kind == _STR:
        if not isinstance(value, str) or not lo <= len(value) <= hi:
            raise ProtocolError(f"{where}: expected a string of {lo}..{hi} characters, got {value!r}"[:200])
        if not value.isprintable():
            raise ProtocolError(f"{where}: expected printable characters")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ProtocolError(f"{where}: expected a number, got {value!r}"[:200])
    if kind == _INT:
        if isinstance(value, float):
            if not (math.isfinite(value) and value.is_integer()):
                raise ProtocolError(f"{where}: expected an integer, got {value!r}")
            value = int(value)
        if not lo <= value <= hi:
            raise ProtocolError(f"{where}: expected an integer {lo}..{hi}, got {value!r}")
        return value
    value = float(value)
    if not math.isfinite(value):
        raise ProtocolError(f"{where}: expected a finite number, got {value!r}")
    if not lo <= value <= hi:
        raise ProtocolError(f"{where}: expected a number in [{lo:g}, {hi:g}], got {value!r}")
    return value


def parse_client_message(text) -> ClientMessage:
    """Check one text frame from a browser; returns the message or raises :class:`ProtocolError`.

    Parameters
    ----------
    text : str or bytes
        The raw frame (bytes are refused: the page sends text only).
    """
    if not isinstance(text, str):
        raise ProtocolError("expected a text frame holding a JSON object, got a binary frame")
    if len(text) > MAX_MESSAGE_BYTES:
        raise ProtocolError(f"message of {len(text)} characters: expected at most {MAX_MESSAGE_BYTES}")
    try:
        data = json.loads(text, parse_constant=_refuse_constant)
    except (ValueError, RecursionError) as exc:
        raise ProtocolError(f"not JSON: {exc}"[:200]) from None
    if not isinstance(data, dict):
        raise ProtocolError(f"expected a JSON object, got {type(data).__name__}")
    mtype = data.get("type")
    if not isinstance(mtype, str) or mtype not in _SCHEMA:
        raise ProtocolError(f"unknown message type {mtype!r}; expected one of {sorted(_SCHEMA)}"[:300])
    schema = _SCHEMA[mtype]
    out = {}
    for key, value in data.items():
        if key == "type":
            continue
        if key not in schema:
            raise ProtocolError(f"{mtype}: unrecognized field {key!r}"[:200])
        out[key] = _check_field(mtype, key, value, schema[key])
    for key, spec in schema.items():
        if spec[1] and key not in out:
            raise ProtocolError(f"{mtype}: missing field {key!r}")
    if mtype == "input" and out["src"] not in INPUT_SOURCES:
        raise ProtocolError(f"input.src: expected one of {list(INPUT_SOURCES)}, got {out['src']!r}")
    return ClientMessage(mtype, out)


def _refuse_constant(name):
    raise ValueError(f"{name} is not a JSON number")


class TokenBucket:
    """Rate limit of one connection: ``rate`` messages per second sustained, ``burst`` at once.

    Parameters
    ----------
    rate : float
        Tokens added per second [1/s].
    burst : int
        Bucket size (and the initial fill).
    clock : callable, optional
        Monotonic clock [s] (default ``time.monotonic``).
    """

    def __init__(self, rate: float = MESSAGE_RATE_HZ, burst: int = MESSAGE_BURST, clock=time.monotonic):
        if not (rate > 0 and math.isfinite(rate)):
            raise ValueError(f"rate: expected a positive number of messages per second, got {rate!r}")
        if not (isinstance(burst, int) and burst >= 1):
            raise ValueError(f"burst: expected an integer >= 1, got {burst!r}")
        self.rate = float(rate)
        self.burst = int(burst)
        self.clock = clock
        self.tokens = float(burst)
        self._t = clock()

    def allow(self) -> bool:
        """Take one token if there is one; False means the message is over the limit."""
        now = self.clock()
        self.tokens = min(float(self.burst), self.tokens + (now - self._t) * self.rate)
        self._t = now
        if self.tokens >= 1.0:
            self.tokens -= 1.0
            return True
        return False


def pack_binary(header: dict, payload: bytes) -> bytes:
    """A binary frame: 4-byte big-endian header length, the JSON header, the payload."""
    head = json.dumps(header, separators=(",", ":")).encode()
    return struct.pack(">I", len(head)) + head + payload


def unpack_binary(data: bytes) -> tuple[dict, bytes]:
    """Inverse of :func:`pack_binary` (for tests and tools)."""
    if len(data) < 4:
        raise ProtocolError("binary frame shorter than its length prefix")
    (n,) = struct.unpack(">I", data[:4])
    if n > len(data) - 4:
        raise ProtocolError("binary frame header runs past the frame")
    return json.loads(data[4:4 + n]), data[4 + n:]
