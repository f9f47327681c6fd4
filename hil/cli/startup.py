"""Ctrl-C while the console entry starts (the imports of numpy, CasADi, ... and the parsing).

Raised inside an import, a ``KeyboardInterrupt`` can surface as that import's ``ImportError`` or as an
"Exception ignored" traceback (numpy's C part, the import lock's callbacks). During the start-up a SIGINT
is therefore only remembered (:func:`watch_start_up`); :func:`end_start_up`, called just before the
command runs, gives SIGINT back to Python and raises ``KeyboardInterrupt`` if one came meanwhile.
Standard library only: :mod:`hil.cli` imports this before anything heavy.
"""
from __future__ import annotations

import signal

__all__ = ["watch_start_up", "interrupted_at_start_up", "end_start_up"]

_START_UP_SIGINTS: list = []


def _start_up_sigint(signum, frame):
    """SIGINT during the start-up imports: only remembered (raised inside an import, numpy's C part among
    them, it surfaces as that import's ImportError or as an "Exception ignored" traceback); the command
    stops with one line as soon as the imports are done (:func:`end_start_up`)."""
    _START_UP_SIGINTS.append(signum)


def watch_start_up() -> None:
    """Remember SIGINT instead of raising it (main thread, over Python's own handler only)."""
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        signal.signal(signal.SIGINT, _start_up_sigint)


def interrupted_at_start_up() -> bool:
    """True once a Ctrl-C arrived while the console entry was starting (:func:`main` as the program)."""
    return bool(_START_UP_SIGINTS)


def end_start_up() -> None:
    """Give SIGINT back to Python's own handler once the start-up is over (the command installs its own);
    a Ctrl-C remembered during the start-up raises ``KeyboardInterrupt`` here."""
    if signal.getsignal(signal.SIGINT) is _start_up_sigint:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if _START_UP_SIGINTS:
        raise KeyboardInterrupt
