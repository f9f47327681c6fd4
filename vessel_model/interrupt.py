"""Ctrl-C that survives C extensions.

A ``KeyboardInterrupt`` raised by Python's SIGINT handler while a C
extension runs can be lost: SWIG wrappers (CasADi's among them) clear a
pending Python error while they try their overloads, so a long closed loop
would run to its end after Ctrl-C. :func:`install` puts a handler in place
that records the interrupt before it raises; the long loops call
:func:`check` once per step, which raises ``KeyboardInterrupt`` when an
interrupt was recorded, wherever the first one went.

:func:`deferred` is the other mode, for loops over whole units of work (the
cases of a campaign run in one process): the first Ctrl-C is only recorded
(the unit running finishes; :func:`deferred_pending` says so between units),
a second one raises at once.
"""
from __future__ import annotations

import contextlib
import signal
import sys
import threading

__all__ = ["install", "check", "pending", "on_sigint", "deferred", "deferred_pending"]

_HITS: list = []
_DEFERRED: list = []


def on_sigint(signum, frame):
    """SIGINT handler: remember the interrupt, then raise as Python's default handler does."""
    _HITS.append(signum)
    raise KeyboardInterrupt


def install() -> None:
    """Use :func:`on_sigint` for SIGINT (main thread only, and only over Python's default handler)."""
    if threading.current_thread() is not threading.main_thread():
        return
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, on_sigint)


def pending() -> bool:
    """True once an interrupt was recorded by :func:`on_sigint`."""
    return bool(_HITS)


def check() -> None:
    """Raise ``KeyboardInterrupt`` if an interrupt was recorded (cheap: call it every step)."""
    if _HITS:
        raise KeyboardInterrupt


@contextlib.contextmanager
def deferred(notice: str = "interrupt: stopping after the running unit (Ctrl-C again to stop now)"):
    """Within the block, the first SIGINT prints ``notice`` and is only recorded (:func:`deferred_pending`);
    the second raises ``KeyboardInterrupt`` at once. Main thread only (elsewhere, and over a handler that
    is not Python's default or :func:`on_sigint`, nothing changes)."""
    hits = []

    def handler(signum, frame):
        hits.append(signum)
        if len(hits) > 1:
            raise KeyboardInterrupt
        print(notice, file=sys.stderr)

    old = None
    if threading.current_thread() is threading.main_thread():
        cur = signal.getsignal(signal.SIGINT)
        if cur is signal.default_int_handler or cur is on_sigint:
            old = signal.signal(signal.SIGINT, handler)
    _DEFERRED.append(hits)
    try:
        yield
    finally:
        _DEFERRED.remove(hits)
        if old is not None:
            signal.signal(signal.SIGINT, old)


def deferred_pending() -> bool:
    """True inside :func:`deferred` once the first SIGINT came."""
    return bool(_DEFERRED and _DEFERRED[-1])
