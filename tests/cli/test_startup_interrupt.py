"""Ctrl-C while the command starts (imports, parsing): one line and status 130, never a traceback."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

# the console script's lines as pip writes them (``from hil.cli import main``: two tiny modules, then
# ``sys.exit(main())``: main reads sys.argv and ends the process itself), with a mark between them; the
# interpreter's own start-up before is Python's. (``main(argv)`` is the in-process call: it returns 130 and
# the interpreter's shutdown that follows, atexit handlers included, is the caller's.)
START = ("import sys; from hil.cli import main; sys.stderr.write('go\\n'); sys.stderr.flush(); "
         "sys.exit(main())")


def _default_sigint():
    signal.signal(signal.SIGINT, signal.SIG_DFL)


@pytest.mark.parametrize("argv", [("simulate", "dp_hold", "--out", "o", "--quiet"),
                                  ("campaign", "dp_current_sweep", "--out", "o", "--quiet"),
                                  ("capability", "--out", "o")])
def test_ctrl_c_during_start_up_is_one_line(tmp_path, argv):
    env = dict(os.environ, PYTHONPATH=str(REPO))
    for delay in (0.02, 0.1, 0.25, 0.5):
        p = subprocess.Popen([sys.executable, "-c", START, *argv], cwd=tmp_path, env=env, stderr=subprocess.PIPE,
                             stdout=subprocess.DEVNULL, text=True, preexec_fn=_default_sigint)
        assert p.stderr.readline() == "go\n"
        time.sleep(delay)
        p.send_signal(signal.SIGINT)
        err = p.stderr.read()
        p.wait(timeout=60)
        lines = [ln for ln in err.splitlines() if ln.strip()]
        assert "Traceback" not in err, (delay, err)
        if p.returncode == 130:      # (a fast command may finish its start-up before the signal)
            assert len(lines) == 1 and "interrupted" in lines[0], (delay, err)
