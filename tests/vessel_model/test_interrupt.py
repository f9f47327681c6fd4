"""Ctrl-C stops a loop of CasADi calls (vessel_model.interrupt), although the wrapper eats the exception."""
from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time

import pytest

from vessel_model import interrupt

CHILD = textwrap.dedent("""
    import sys, time
    import casadi as ca, numpy as np
    from vessel_model import interrupt
    interrupt.install()
    x = ca.SX.sym("x", 6)
    f = ca.Function("f", [x], [ca.sin(x) * 2])
    n, t0 = 0, time.monotonic()
    try:
        print("ready", flush=True)     # inside the try: the signal may come before the first check
        while time.monotonic() - t0 < 60:
            interrupt.check()
            f(np.ones(6))
            n += 1
        print("ran to the end", flush=True)
    except KeyboardInterrupt:
        print("interrupted", flush=True)
""")


def test_sigint_during_casadi_calls_stops_the_loop():
    for _ in range(3):   # the interrupt lands inside or outside the CasADi call: both must stop
        p = subprocess.Popen([sys.executable, "-c", CHILD], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True)
        assert p.stdout.readline().strip() == "ready"
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
        assert out.strip() == "interrupted", err


def test_check_raises_once_an_interrupt_was_recorded(monkeypatch):
    monkeypatch.setattr(interrupt, "_HITS", [])
    interrupt.check()                                   # nothing recorded: no-op
    assert not interrupt.pending()
    try:                                                # a C extension that swallows the raise
        interrupt.on_sigint(signal.SIGINT, None)
    except KeyboardInterrupt:
        pass
    assert interrupt.pending()
    with pytest.raises(KeyboardInterrupt):
        interrupt.check()


def test_deferred_mode_records_the_first_interrupt_and_raises_on_the_second(capsys):
    """``deferred``: the first Ctrl-C is a note (the running unit finishes), the second stops at once; the
    handler in place before comes back."""
    import os

    before = signal.getsignal(signal.SIGINT)
    with interrupt.deferred("stopping after this unit"):
        assert not interrupt.deferred_pending()
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(0.05)                       # the handler runs at the next bytecode boundary
        assert interrupt.deferred_pending()
        assert not interrupt.pending()         # not the per-step flag: a closed loop inside goes on
        with pytest.raises(KeyboardInterrupt):
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.5)
    assert signal.getsignal(signal.SIGINT) is before and not interrupt.deferred_pending()
    assert "stopping after this unit" in capsys.readouterr().err
