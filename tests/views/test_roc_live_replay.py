"""``roc --replay``: the page plays a ``demo`` output folder and shows exactly the frames ``demo`` wrote.

One real ``demo`` run (the shipped harbour scenario, offline oracle) makes the
folder; ``roc --replay`` serves it and Debian's chromium seeks the page's time
slider to every frame time: the image on the page is the same file, byte for
byte (its SHA-256, computed in the page), and the banner shows the mode of the
log row at that time.
"""
import csv
import hashlib

import pytest

from hil.cli import main
from roc_live_fixtures import (RocServer, browser_context_args, browser_type_launch_args,  # noqa: F401
                               shoot, wait_text)

pytestmark = pytest.mark.browser

MODE_NAMES = {0: "AUTONOMY", 1: "FALLBACK", 2: "SHARED", 3: "MANUAL"}


@pytest.fixture(scope="module")
def demo_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo") / "run"
    assert main(["demo", "--out", str(out)]) == 0
    return out


def _seek(page, t: float) -> None:
    page.evaluate("""(t) => { const s = document.getElementById('replay-slider');
                              s.value = String(t); s.dispatchEvent(new Event('input')); }""", t)


def _mode_at(log_rows, t: float) -> str:
    row = [r for r in log_rows if float(r["t"]) <= t + 1e-9][-1]
    return MODE_NAMES[int(float(row["mode"]))]


def test_replay_of_a_demo_folder_shows_the_demo_frames_byte_for_byte(page, demo_dir, tmp_path):
    frames = sorted((demo_dir / "roc").glob("frame_*.png"))
    assert len(frames) >= 8
    with open(demo_dir / "log.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    with RocServer("--replay", str(demo_dir)) as srv:
        page.goto(srv.page_url)
        page.wait_for_function("() => window.__roc.hello && window.__roc.hello.mode === 'replay'")
        assert page.evaluate("window.__roc.hello.frames.length") == len(frames)
        assert page.is_visible("#replay-bar")
        for f in frames:
            t = float(f.name.split("_")[2][:-1])
            _seek(page, t)
            page.wait_for_function("(name) => document.getElementById('camera').dataset.file === name", arg=f.name,
                                   timeout=10000)
            want = hashlib.sha256(f.read_bytes()).hexdigest()
            page.wait_for_function("(h) => document.getElementById('camera').dataset.sha256 === h", arg=want,
                                   timeout=10000)
            wait_text(page, "#mode", lambda s, t=t: s == _mode_at(rows, t))
            if "fallback_maneuver" in f.name:
                shoot(page, tmp_path, "replay_fallback")
        # before the first frame's time there is no frame; between two frames the earlier one stays
        t_mid = (float(frames[3].name.split("_")[2][:-1]) + float(frames[4].name.split("_")[2][:-1])) / 2
        _seek(page, t_mid)
        page.wait_for_function("(name) => document.getElementById('camera').dataset.file === name",
                               arg=frames[3].name, timeout=10000)
        # a replay has no helm: the take_helm is answered "no helm", an input after it is dropped
        page.evaluate("window.__roc.send({type: 'take_helm'})")
        page.evaluate("window.__roc.send({type: 'input', seq: 1, surge: 1, sway: 0, yaw: 0, src: 'keyboard'})")
        st = srv.wait_for(lambda s: s["refused_total"] >= 1 and s, what="the refused input")
        assert st["helm"] is None and "only the viewer at the helm" in st["refusals"][-1]["reason"]
