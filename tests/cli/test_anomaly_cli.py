"""The captioner against the scripted chat server, and ``semantic-lookout anomaly calibrate|score``."""
from __future__ import annotations

import json

import numpy as np
import pytest

from anomaly_fixtures import needs_minilm
from chat_server import Reply, chat_server, refused_url  # noqa: F401
from hil.cli import main
from lookout.anomaly import NOMINAL_CAPTIONS, Captioner, NominalCache, clean_caption, read_captions
from lookout.selector import load_prompt
from selector_fixtures import overlay_png


def test_clean_caption():
    assert clean_caption('  "Calm water ahead."  \nSecond line') == "Calm water ahead."
    assert clean_caption("\n\n  ") is None and clean_caption(None) is None


def test_captioner_request_and_failure(chat_server, tmp_path):
    img = overlay_png(tmp_path / "frame.png")
    srv = chat_server(['"A fire burns on the quay ahead."'])
    cap = Captioner(srv.url, "cap-model").caption(img)
    assert cap.text == "A fire burns on the quay ahead." and cap.error is None
    req = srv.requests[0]
    assert req.image_urls[0].startswith("data:image/png;base64,")
    assert req.text_parts == [load_prompt("caption").template]
    assert "response_format" not in req.body
    cap = Captioner(refused_url(), "m", timeout_s=2.0).caption(img)
    assert cap.text is None and cap.error


@pytest.fixture
def small_captions(tmp_path):
    path = tmp_path / "nominal.txt"
    path.write_text("\n".join(read_captions(NOMINAL_CAPTIONS)[:40]) + "\n\n")
    return path


def test_calibrate_and_score_hashing(small_captions, tmp_path, capsys):
    cache = tmp_path / "cache.npz"
    assert main(["anomaly", "calibrate", str(small_captions), "--out", str(cache), "--embedder", "hashing"]) == 0
    loaded = NominalCache.load(cache)
    assert len(loaded.captions) == 40 and loaded.alpha == 0.95 and loaded.embedder_id.startswith("hashing")
    capsys.readouterr()
    lines = tmp_path / "q.txt"
    first = read_captions(small_captions)[0]
    lines.write_text(f"{first}\nzebra quantum xylophone\n")
    assert main(["anomaly", "score", str(cache), "--captions", str(lines)]) == 0
    out = [json.loads(x) for x in capsys.readouterr().out.splitlines()]
    assert [o["caption"] for o in out] == [first, "zebra quantum xylophone"]
    assert out[0]["anomalous"] is False and out[1]["anomalous"] is True
    assert out[0]["threshold"] == pytest.approx(loaded.threshold, abs=1e-6)
    assert set(out[0]) == {"caption", "score", "threshold", "anomalous"}


@needs_minilm
def test_score_image_with_minilm(small_captions, tmp_path, capsys, chat_server):
    cache = tmp_path / "cache.npz"
    assert main(["anomaly", "calibrate", str(small_captions), "--out", str(cache)]) == 0
    capsys.readouterr()
    srv = chat_server(["Thick black smoke and flames rise from a burning boat at the pier."])
    img = overlay_png(tmp_path / "f.png")
    assert main(["anomaly", "score", str(cache), "--image", img, "--vlm-url", srv.url, "--model", "m"]) == 0
    (line,) = capsys.readouterr().out.splitlines()
    d = json.loads(line)
    assert d["caption"].startswith("Thick black smoke")
    assert d["anomalous"] is (d["score"] > d["threshold"])
    assert main(["anomaly", "score", str(cache), "--caption", read_captions(small_captions)[5]]) == 0
    nominal = json.loads(capsys.readouterr().out)
    assert nominal["anomalous"] is False and nominal["score"] < 1e-5 < d["score"]
    # a VLM that is down gives no caption: a JSON line with the error, exit 1
    assert main(["anomaly", "score", str(cache), "--image", img, "--vlm-url", refused_url(), "--model", "m",
                 "--timeout", "2"]) == 1
    d = json.loads(capsys.readouterr().out)
    assert d["caption"] is None and d["anomalous"] is None and d["error"]


@pytest.mark.parametrize("argv", [
    ["anomaly", "calibrate", "missing.txt", "--out", "c.npz"],
    ["anomaly", "calibrate", "CAPTIONS", "--out", "c.npz", "--alpha", "1.5"],
    ["anomaly", "score", "missing.npz", "--caption", "x"],
    ["anomaly", "score", "CACHE"],
    ["anomaly", "score", "CACHE", "--image", "f.png"],
    ["anomaly", "score", "CACHE", "--caption", "x", "--model", "m"],
    ["anomaly"],
])
def test_bad_arguments_exit_2(argv, small_captions, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    cache = tmp_path / "cache.npz"
    main(["anomaly", "calibrate", str(small_captions), "--out", str(cache), "--embedder", "hashing"])
    argv = [str(small_captions) if a == "CAPTIONS" else str(cache) if a == "CACHE" else a for a in argv]
    assert main(argv) == 2
    assert not (tmp_path / "c.npz").exists()
    np.testing.assert_equal(cache.exists(), True)


def test_calibrate_plot(small_captions, tmp_path, capsys):
    anomalous = tmp_path / "anom.txt"
    anomalous.write_text("zebra quantum xylophone\nfire smoke flames burning\n")
    png = tmp_path / "hist.png"
    assert main(["anomaly", "calibrate", str(small_captions), "--out", str(tmp_path / "c.npz"), "--embedder", "hashing",
                 "--plot", str(png), "--anomalous", str(anomalous)]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert summary["plot"] == str(png) and 0.0 <= summary["anomalous_above_threshold"] <= 1.0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["anomaly", "calibrate", str(small_captions), "--out", str(tmp_path / "d.npz"), "--embedder",
                 "hashing", "--anomalous", str(anomalous)]) == 2
