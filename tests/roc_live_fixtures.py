"""Shared pieces of the live ROC tests: a real server in a subprocess and Debian's chromium for Playwright.

Import the fixtures by name into a test module (``from roc_live_fixtures import
browser_type_launch_args, browser_context_args``): they point pytest-playwright
at ``/usr/bin/chromium`` (Debian's package; a Playwright browser download
cannot work here) and skip, saying why, only where that browser is absent.
"""
from __future__ import annotations

import json
import os
import re
import select
import signal
import subprocess
import sys
import threading
import time
import urllib.request
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
#: The command under test (``semantic-lookout roc``, as ``python -m hil roc``).
ROC_COMMAND = [sys.executable, "-m", "hil", "roc"]
_URL = re.compile(r"roc: serving (http://\S+?)/?(\?token=\S+)? \(")
DOCS_IMG = ROOT / "docs" / "img"


def chromium_missing_reason():
    """Why the browser tests cannot run here, or None."""
    if not CHROMIUM.exists():
        return (f"Debian's chromium is not installed ({CHROMIUM}); 'apt-get install -y chromium' (.ci/run does it "
                "as root)")
    return None


@pytest.fixture(scope="session")
def browser_type_launch_args():
    reason = chromium_missing_reason()
    if reason:
        pytest.skip(reason)
    return {"executable_path": str(CHROMIUM), "args": CHROMIUM_ARGS, "headless": True}


@pytest.fixture(scope="session")
def browser_context_args():
    return {"viewport": {"width": 1280, "height": 720}}


class RocServer:
    """``roc`` started as its own process on a free port; stopped with SIGINT (as Ctrl-C)."""

    def __init__(self, *args, timeout: float = 40.0):
        env = dict(os.environ, PYTHONUNBUFFERED="1", MPLBACKEND="Agg")
        env["PYTHONPATH"] = str(ROOT) + os.pathsep + env.get("PYTHONPATH", "")
        self.args = list(args)
        self.proc = subprocess.Popen(ROC_COMMAND + ["--port", "0", *self.args], cwd=ROOT, env=env,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.stderr_lines = []
        self.url = None
        self.token = None
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                rest = self.proc.stderr.read()
                raise RuntimeError(f"roc exited with {self.proc.returncode}: {''.join(self.stderr_lines)}{rest}")
            r, _, _ = select.select([self.proc.stderr], [], [], 0.2)
            if r:
                line = self.proc.stderr.readline()
                self.stderr_lines.append(line)
                m = _URL.search(line)
                if m:
                    self.url = m.group(1)
                    self.token = m.group(2)[len("?token="):] if m.group(2) else None
                    # the rest of the server's log, kept (and printed at the stop: a failing test shows it)
                    threading.Thread(target=self._drain, daemon=True).start()
                    return
        self.stop()
        raise RuntimeError(f"roc did not say where it serves within {timeout} s: {''.join(self.stderr_lines)}")

    def _drain(self):
        for line in self.proc.stderr:
            self.stderr_lines.append(line)

    @property
    def page_url(self) -> str:
        return self.url + "/" + (f"?token={self.token}" if self.token else "")

    @property
    def ws_url(self) -> str:
        return self.url.replace("http://", "ws://") + "/ws" + (f"?token={self.token}" if self.token else "")

    def api(self, name: str) -> dict:
        q = f"?token={self.token}" if self.token else ""
        with urllib.request.urlopen(f"{self.url}/api/{name}{q}", timeout=10) as r:
            return json.loads(r.read())

    def status(self) -> dict:
        return self.api("status")

    def events(self) -> list:
        return self.api("events")["events"]

    def wait_for(self, predicate, timeout: float = 40.0, what: str = "condition"):
        """Poll ``predicate(status)`` until it is truthy; returns its value."""
        end = time.monotonic() + timeout
        last = None
        while time.monotonic() < end:
            last = self.status()
            got = predicate(last)
            if got:
                return got
            time.sleep(0.05)
        raise AssertionError(f"timed out waiting for {what}; last status t = {last and last.get('t')}")

    def wait_event(self, name: str, timeout: float = 40.0, after: float = -1.0) -> dict:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            for e in self.events():
                if e["event"] == name and e["t"] > after:
                    return e
            time.sleep(0.05)
        raise AssertionError(f"no {name!r} event within {timeout} s; events: {[e['event'] for e in self.events()]}")

    def stop(self, timeout: float = 30.0) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGINT)
            try:
                self.proc.wait(timeout)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(5)
        print("roc server log:\n" + "".join(self.stderr_lines[-60:]), file=sys.stderr)
        return self.proc.returncode

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def wait_text(page, selector: str, predicate, timeout: float = 40.0) -> str:
    """Poll the text of ``selector`` in ``page`` until ``predicate(text)``; returns the text."""
    end = time.monotonic() + timeout
    text = None
    while time.monotonic() < end:
        text = page.text_content(selector)
        if text is not None and predicate(text):
            return text
        page.wait_for_timeout(50)
    raise AssertionError(f"{selector}: text {text!r} did not meet the condition within {timeout} s")


def shoot(page, tmp_path, name: str) -> Path:
    """A screenshot into ``tmp_path``; also into docs/img/ as ``roc_<name>.png`` when ROC_DOCS_SCREENSHOTS=1.

    docs/roc.md's pictures: ``ROC_DOCS_SCREENSHOTS=1 python -m pytest -q tests/views/test_roc_live_page.py
    tests/views/test_roc_live_replay.py``.
    """
    out = tmp_path / f"roc_{name}.png"
    page.screenshot(path=str(out))
    if os.environ.get("ROC_DOCS_SCREENSHOTS") == "1":
        DOCS_IMG.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(DOCS_IMG / f"roc_{name}.png"))
    return out


def png_size(path) -> tuple:
    """(width, height) of a PNG file (from its IHDR chunk)."""
    data = Path(path).read_bytes()[:24]
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
