"""``semantic-lookout select``: decisions written for every bad-input case, exit 2 only for bad arguments."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

from chat_server import Reply, chat_server, refused_url, selection_json  # noqa: F401
from hil.cli import main
from lookout.candidate_set import CandidateSet
from selector_fixtures import FAN, cdir  # noqa: F401 - cdir is a fixture


def run(argv):
    return main(["select", *map(str, argv)])


def read(path):
    return json.loads(path.read_text())


def test_vlm_fb3(cdir, tmp_path, chat_server):
    srv = chat_server([selection_json(choice_id=2), selection_json(choice_id=2), selection_json(choice_id=5)])
    out = tmp_path / "DECISION.json"
    assert run([cdir, "--vlm-url", srv.url, "--model", "m", "--votes", 3, "--prompt", "neutral",
                "--out", out]) == 0
    d = read(out)
    assert d["choice_id"] == 2 and d["selector"] == "vlm:m" and sorted(d["votes"]) == [2, 2, 5]
    assert d["fallback_reason"] is None and len(d["calls"]) == 3 and d["see"]
    for c in d["calls"]:
        assert {"raw", "valid", "choice_id", "latency_s", "error"} <= set(c)


@pytest.mark.parametrize("name, choice", [("keep-station", 0), ("keep-course", 3), ("clearance", 3)])
def test_offline_selector(cdir, tmp_path, name, choice):
    out = tmp_path / "d.json"
    assert run([cdir, "--selector", name, "--out", out]) == 0
    d = read(out)
    assert d["choice_id"] == choice and d["selector"] == name and d["fallback_reason"] is None


def test_oracle_with_hazard(cdir, tmp_path):
    out = tmp_path / "d.json"
    assert run([cdir, "--selector", "oracle", "--hazard-body-m", "25,-15", "--out", out]) == 0
    assert read(out)["choice_id"] == 5 and read(out)["selector"] == "oracle"


def test_oracle_from_scene_json(cdir, tmp_path):
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({"pose": [0.0, 0.0, 90.0], "hazards": [{"kind": "fire", "position": [15.0, 25.0]}]}))
    out = tmp_path / "d.json"
    # heading east: world (15, 25) is body (25, -15), to port-ahead
    assert run([cdir, "--selector", "oracle", "--scene-json", scene, "--out", out]) == 0
    assert read(out)["choice_id"] == 5


def test_server_down_writes_station_keeping(cdir, tmp_path):
    out = tmp_path / "d.json"
    assert run([cdir, "--vlm-url", refused_url(), "--model", "m", "--out", out]) == 0
    d = read(out)
    assert d["choice_id"] == 0 and d["fallback_reason"] == "http_error" and d["calls"][0]["error"]


def test_late_reply_writes_timeout(cdir, tmp_path, chat_server):
    srv = chat_server([Reply(selection_json(choice_id=1), delay_s=1.0)])
    out = tmp_path / "d.json"
    assert run([cdir, "--vlm-url", srv.url, "--model", "m", "--timeout", 0.2, "--out", out]) == 0
    assert read(out)["fallback_reason"] == "timeout" and read(out)["choice_id"] == 0


def test_empty_set_and_missing_overlay(tmp_path, chat_server):
    srv = chat_server([selection_json(choice_id=1)])
    d = tmp_path / "empty"
    d.mkdir()
    CandidateSet(candidates=(), image_size=(1280, 720)).to_json(d / "candidates.json")
    out = tmp_path / "d.json"
    assert run([d, "--vlm-url", srv.url, "--model", "m", "--out", out]) == 0
    assert read(out)["fallback_reason"] == "no_candidates"
    d2 = tmp_path / "nooverlay"
    d2.mkdir()
    FAN.to_json(d2 / "candidates.json")
    assert run([d2, "--vlm-url", srv.url, "--model", "m", "--out", out]) == 0
    assert read(out)["choice_id"] == 0 and "overlay missing" in read(out)["calls"][0]["error"]
    assert srv.requests == []


@pytest.mark.parametrize("extra", [
    ["--selector", "keep-port"],
    ["--selector", "oracle"],                            # no hazard known
    ["--vlm-url", "http://127.0.0.1:9/v1"],              # no model
    ["--vlm-url", "ftp://x", "--model", "m"],
    ["--selector", "keep-course", "--vlm-url", "http://127.0.0.1:9/v1", "--model", "m"],
    ["--selector", "keep-course", "--votes", "0"],
    ["--vlm-url", "http://127.0.0.1:9/v1", "--model", "m", "--timeout", "0"],
    ["--selector", "oracle", "--hazard-body-m", "3"],
    ["--selector", "oracle", "--hazard-body-m", "3,4", "--pose", "0,0,0"],
    ["--selector", "keep-course", "--hazard-body-m", "3,4"],
    ["--vlm-url", "http://127.0.0.1:9/v1", "--model", "m", "--scene-json", "scene.json"],
])
def test_unusable_arguments_exit_2(cdir, tmp_path, extra, capsys):
    out = tmp_path / "d.json"
    assert run([cdir, *extra, "--out", out]) == 2
    assert "error" in capsys.readouterr().err
    assert not out.exists()


def test_missing_folder_exits_2(tmp_path):
    assert run([tmp_path / "nope", "--selector", "keep-station", "--out", tmp_path / "d.json"]) == 2
    assert run([tmp_path, "--selector", "keep-station", "--out", tmp_path / "d.json"]) == 2  # no candidates.json


def test_console_command(cdir, tmp_path):
    out = tmp_path / "d.json"
    exe = [sys.executable, "-m", "hil", "select", str(cdir), "--selector", "forward", "--out", str(out)]
    r = subprocess.run(exe, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert read(out)["choice_id"] == 3 and json.loads(r.stdout)["choice_id"] == 3
