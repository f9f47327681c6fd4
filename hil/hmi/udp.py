"""Joystick demands over UDP, so a ROC console or a HIL rig can drive the blend.

Datagram format (one JSON object per datagram, UTF-8, at most 512 bytes)::

    {"seq": 17, "axes": [0.4, 0.0, -0.1]}           # stick deflection in [-1, 1]
    {"seq": 18, "wrench": [240.0, 0.0, -118.0]}     # or the wrench [N, N, N m] in {b}

- ``seq``: non-negative integer, increasing per sender; a datagram whose
  ``seq`` is not larger than the last accepted one is dropped (reordered or
  duplicated).
- exactly one of ``axes`` (surge, sway, yaw deflection, each in [-1, 1],
  multiplied by the blend's full-scale wrench) or ``wrench`` (three finite
  numbers).
- An optional ``"source"`` string names the console in logs.

A centred stick (``axes`` all 0) is an explicit hands-off. Anything else
(not JSON, not an object, missing or extra keys, wrong lengths, NaN, out of
range, too long) is ignored with a logged warning and counted in
``rejected``; the last good sample then ages and the gate counts it as
hands-off once it is older than the joystick timeout. The receiving socket
is non-blocking: :meth:`UdpJoystick.read` drains what has arrived and never
waits.
"""
from __future__ import annotations

import json
import logging
import math
import socket
from typing import Optional

import numpy as np

from hil.hmi.inputs import JoystickSample

__all__ = ["UdpJoystick", "encode_datagram", "decode_datagram", "DatagramError", "MAX_DATAGRAM"]

log = logging.getLogger("hil.hmi")

MAX_DATAGRAM = 512


class DatagramError(ValueError):
    """A datagram that does not follow the format."""


def encode_datagram(seq: int, axes=None, wrench=None, source: Optional[str] = None) -> bytes:
    """Build one datagram (``axes`` or ``wrench``, see the module docstring)."""
    if (axes is None) == (wrench is None):
        raise ValueError("give exactly one of axes or wrench")
    body = {"seq": int(seq)}
    if axes is not None:
        body["axes"] = [float(v) for v in axes]
    else:
        body["wrench"] = [float(v) for v in wrench]
    if source is not None:
        body["source"] = str(source)
    return json.dumps(body, separators=(",", ":")).encode("utf-8")


def _three_finite(value, key):
    if not isinstance(value, list) or len(value) != 3:
        raise DatagramError(f"'{key}' must be a list of 3 numbers")
    out = []
    for v in value:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise DatagramError(f"'{key}' must hold numbers, got {v!r}")
        if not math.isfinite(v):
            raise DatagramError(f"'{key}' holds a non-finite value")
        out.append(float(v))
    return out


def decode_datagram(data: bytes, full_scale) -> tuple[int, tuple, str]:
    """Parse one datagram into ``(seq, tau_h (3,) [N, N, N m], source)``.

    Raises
    ------
    DatagramError
        When the datagram does not follow the format.
    """
    if len(data) > MAX_DATAGRAM:
        raise DatagramError(f"datagram of {len(data)} bytes exceeds {MAX_DATAGRAM}")
    try:
        body = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise DatagramError("not a UTF-8 JSON document") from None
    if not isinstance(body, dict):
        raise DatagramError("expected a JSON object")
    extra = set(body) - {"seq", "axes", "wrench", "source"}
    if extra:
        raise DatagramError(f"unknown keys {sorted(extra)}")
    seq = body.get("seq")
    if isinstance(seq, bool) or not isinstance(seq, int) or seq < 0:
        raise DatagramError(f"'seq' must be a non-negative integer, got {seq!r}")
    if ("axes" in body) == ("wrench" in body):
        raise DatagramError("expected exactly one of 'axes' or 'wrench'")
    source = body.get("source", "udp")
    if not isinstance(source, str):
        raise DatagramError("'source' must be a string")
    if "axes" in body:
        axes = _three_finite(body["axes"], "axes")
        if any(abs(a) > 1.0 for a in axes):
            raise DatagramError("'axes' values must lie in [-1, 1]")
        fs = np.asarray(full_scale, dtype=float)
        tau = tuple(a * float(f) for a, f in zip(axes, fs))
    else:
        tau = tuple(_three_finite(body["wrench"], "wrench"))
    return seq, tau, source


class UdpJoystick:
    """Non-blocking UDP receiver of joystick datagrams.

    Parameters
    ----------
    full_scale : array_like, shape (3,)
        Wrench of a full deflection [N, N, N m] (``OverrideBlend.full_scale``).
    host : str
        Address to bind; loopback by default.
    port : int
        Port to bind; 0 picks a free one (see :attr:`address`).
    """

    def __init__(self, full_scale, host: str = "127.0.0.1", port: int = 0):
        self.full_scale = np.asarray(full_scale, dtype=float)
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind((host, int(port)))
        self.sock.setblocking(False)
        self.last_seq = -1
        self.accepted = 0
        self.rejected = 0
        self._latest: Optional[JoystickSample] = None

    @property
    def address(self) -> tuple[str, int]:
        """The bound ``(host, port)``."""
        return self.sock.getsockname()

    def read(self, t: float, x=None) -> Optional[JoystickSample]:
        """Drain arrived datagrams; return the newest good sample (stamped at receipt, loop time ``t``)."""
        while True:
            try:
                data, peer = self.sock.recvfrom(MAX_DATAGRAM + 1)
            except (BlockingIOError, InterruptedError):
                break
            except OSError as exc:  # e.g. ICMP errors surfacing on some platforms
                log.warning("t=%.2f s: UDP joystick receive error %s: ignored", t, exc)
                break
            try:
                seq, tau, source = decode_datagram(data, self.full_scale)
            except DatagramError as exc:
                self.rejected += 1
                log.warning("t=%.2f s: malformed joystick datagram from %s:%s ignored: %s", t, peer[0], peer[1], exc)
                continue
            if seq <= self.last_seq:
                self.rejected += 1
                log.warning("t=%.2f s: joystick datagram seq %d not after %d: dropped", t, seq, self.last_seq)
                continue
            self.last_seq = seq
            self.accepted += 1
            self._latest = JoystickSample(float(t), tau, f"udp:{source}")
        return self._latest

    def close(self) -> None:
        self.sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
