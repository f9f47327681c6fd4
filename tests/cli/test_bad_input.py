"""Bad input on every subcommand, through the real command line (``python -m hil`` in a subprocess).

Each row of :data:`CASES` is one thing a user may mistype: the test checks the exit
status, that stderr is one line without a traceback and names what was wrong, and
what the output location holds afterwards (usually: nothing was created). The cases
run in a thread pool (each is a separate process), so the whole table costs a few
seconds.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from selector_fixtures import make_set

REPO = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class Case:
    """One bad input: the command line (``{name}`` placeholders are files of the ``inputs`` folder)."""

    name: str
    argv: tuple
    rc: int = 2
    err: tuple = ()                 # substrings the one stderr line must hold
    out: str | None = "out"         # the output path (placeholder-free, inside the case folder)
    out_state: str = "absent"       # "absent": not created; "file-unchanged"; "any"
    env: dict = field(default_factory=dict)


def _scenario(**changes) -> dict:
    data = yaml.safe_load((REPO / "scenarios" / "los_transit.yaml").read_text())
    data.update(changes)
    return data


def _write_yaml(path: Path, data) -> Path:
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad_inputs")
    rng = np.random.default_rng(7)
    (d / "random.bin").write_bytes(rng.integers(0, 256, 4096, dtype=np.uint8).tobytes())
    (d / "latin1.txt").write_bytes("b\xe5t i havn\n".encode("latin-1"))
    (d / "empty.bin").write_bytes(b"")
    (d / "taken").write_text("keep me\n")
    base = (REPO / "scenarios" / "los_transit.yaml").read_text()
    (d / "dup.yaml").write_text(base + "\nduration_s: 5\nduration_s: 6\n")
    _write_yaml(d / "nan.yaml", _scenario(duration_s=float("nan")))
    _write_yaml(d / "long.yaml", _scenario(duration_s=1.0e7))
    _write_yaml(d / "dt5.yaml", _scenario(dt_s=5.0))
    _write_yaml(d / "dt_nodiv.yaml", _scenario(dt_s=0.07))
    _write_yaml(d / "current50.yaml", _scenario(current={"speed_m_s": 50.0, "from_deg": 0.0}))
    fast = _scenario()
    fast["control"]["speed_kn"] = 40.0
    _write_yaml(d / "kn40.yaml", fast)
    # candidates folders
    good = make_set([(20.0, 0.0), (18.0, 6.0)])
    for name, patch in {
        "cand_nan": lambda j: j["candidates"][0].__setitem__("endpoint_body_m", ["NaN", 0.0]),
        "cand_unknown": lambda j: j.__setitem__("extra", 1),
        "cand_sk": lambda j: j.__setitem__("station_keeping_id", 3),
        "cand_dup": None,
    }.items():
        folder = d / name
        folder.mkdir()
        data = good.to_dict()
        if patch is not None:
            patch(data)
        text = json.dumps(data).replace('"NaN"', "NaN")
        if name == "cand_dup":
            text = text[:-1] + ', "d_min_px": 40}'
        (folder / "candidates.json").write_text(text)
        cv2.imwrite(str(folder / "overlay.png"), np.zeros((48, 64, 3), np.uint8))
    # demo scenarios: a latency past the end of the run, a zero-width ROC view
    demo = yaml.safe_load((REPO / "scenarios" / "demo_harbour.yaml").read_text())
    demo["scene"] = str((REPO / "scenarios" / demo["scene"]).resolve())
    _write_yaml(d / "demo_latency.yaml", dict(demo, supervisor=dict(demo["supervisor"], latency_s=1000.0)))
    _write_yaml(d / "demo_roc0.yaml", dict(demo, roc=dict(demo.get("roc", {}), width=0)))
    _write_yaml(d / "demo_k.yaml", dict(demo, candidates=dict(demo.get("candidates") or {}, k=100000)))
    _write_yaml(d / "demo_fast.yaml", dict(demo, supervisor=dict(demo["supervisor"], fallback_speed_kn=40.0)))
    _write_yaml(d / "demo_T.yaml", dict(demo, blend=dict(demo.get("blend") or {}, transition_time_s=1.0e6)))
    # archives: a zip cut in the middle
    import zipfile
    with zipfile.ZipFile(d / "whole.fmu", "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("modelDescription.xml", "<fmiModelDescription/>" + " " * 4000)
        zf.writestr("binaries/linux64/x.so", rng.integers(0, 256, 20000, dtype=np.uint8).tobytes())
    (d / "truncated.fmu").write_bytes((d / "whole.fmu").read_bytes()[:9000])
    (d / "whole.fmu").unlink()
    (d / "cand_binary").mkdir()
    (d / "cand_binary" / "candidates.json").write_bytes((d / "random.bin").read_bytes())
    return d


CASES = [
    # --- undecodable bytes and strict YAML -------------------------------------------------
    Case("simulate-undecodable", ("simulate", "{random.bin}", "--out", "out"), err=("not UTF-8",)),
    Case("simulate-duplicate-key", ("simulate", "{dup.yaml}", "--out", "out"), err=("duplicate key 'duration_s'",)),
    Case("simulate-nan", ("simulate", "{nan.yaml}", "--out", "out"), err=("duration_s", "finite")),
    Case("cosim-undecodable", ("cosim", "{random.bin}", "--out", "out"), err=("not UTF-8",)),
    Case("render-scene-undecodable", ("render-scene", "{random.bin}", "--out", "out"), err=("not UTF-8",)),
    Case("fmu-build-bad-params", ("fmu", "build", "--only", "native", "--params", "{random.bin}", "--out", "out"),
         err=("not UTF-8",), rc=None),
    Case("anomaly-calibrate-latin1", ("anomaly", "calibrate", "{latin1.txt}", "--out", "c.npz",
                                      "--embedder", "hashing"), out="c.npz", err=("not UTF-8",)),
    # --- physical ranges and step counts ---------------------------------------------------
    Case("simulate-1e7-s", ("simulate", "{long.yaml}", "--out", "out"), err=("duration_s", "at most 1000000")),
    Case("simulate-dt-5", ("simulate", "{dt5.yaml}", "--out", "out"), err=("dt_s", "<= 0.5 s")),
    Case("simulate-dt-not-dividing", ("simulate", "{dt_nodiv.yaml}", "--out", "out"), err=("dt_s", "divides")),
    Case("simulate-current-50", ("simulate", "{current50.yaml}", "--out", "out"), err=("current.speed_m_s",)),
    Case("simulate-40-kn", ("simulate", "{kn40.yaml}", "--out", "out"), err=("control.speed_kn", "kn")),
    Case("cosim-1e7-s", ("cosim", "{long.yaml}", "--fmu-kind", "core", "--out", "out"), err=("duration_s",)),
    Case("tune-bandwidth-1e6", ("tune", "dp", "--bandwidth", "1e6", "--out", "out"), err=("--bandwidth", "0.333")),
    Case("tune-damping-1e6", ("tune", "dp", "--damping", "1e6", "--out", "out"), err=("--damping", "1.5")),
    Case("override-rate-1e6", ("override-timing", "--rate", "1e6", "--out", "out"), err=("--rate", "200")),
    Case("override-timeout-inf", ("override-timing", "--timeout", "inf", "--out", "out"), err=("--timeout",)),
    Case("select-timeout-inf", ("select", "{cand_nan}", "--selector", "forward", "--timeout", "inf",
                                "--out", "d.json"), out="d.json", err=("--timeout", "finite")),
    Case("select-votes-1000", ("select", "{cand_nan}", "--vlm-url", "http://127.0.0.1:9/v1", "--model", "m",
                               "--votes", "1000", "--out", "d.json"), out="d.json", err=("--votes", "25")),
    Case("candidates-k-100000", ("candidates", "{taken}", "--camera", "{taken}", "--k", "100000", "--out", "out"),
         err=("--k", "0..20")),
    # --- unusable outputs ------------------------------------------------------------------
    Case("tune-out-is-file", ("tune", "dp", "--out", "{taken}"), out=None, err=("not a directory",)),
    Case("simulate-out-under-file", ("simulate", "{REPO}/scenarios/los_transit.yaml", "--out", "{taken}/sub"), out=None,
         err=("is a file",)),
    Case("override-timing-out-is-file", ("override-timing", "--out", "{taken}"), out=None, err=("not a directory",)),
    Case("demo-out-is-file", ("demo", "--out", "{taken}"), out=None, err=("not a directory",)),
    Case("make-dataset-out-is-file", ("make-dataset", "--out", "{taken}"), out=None, err=("not a directory",)),
    Case("evaluate-out-is-file", ("evaluate", "{cand_nan}", "--methods", "forward", "--out", "{taken}"), out=None,
         err=("not a directory",)),
    Case("select-out-is-folder", ("select", "{cand_nan}", "--selector", "forward", "--out", "{cand_nan}"), out=None,
         err=("is a folder",)),
    Case("anomaly-plot-not-png", ("anomaly", "calibrate", "{latin1.txt}", "--out", "c.npz", "--plot", "p",
                                  "--embedder", "hashing"), out="c.npz", err=("--plot", ".png")),
    # --- candidates.json -------------------------------------------------------------------
    Case("select-nan-endpoint", ("select", "{cand_nan}", "--selector", "forward", "--out", "d.json"), out="d.json",
         err=("endpoint_body_m", "finite")),
    Case("select-unknown-key", ("select", "{cand_unknown}", "--selector", "forward", "--out", "d.json"),
         out="d.json", err=("extra", "unknown key")),
    Case("select-station-keeping-id", ("select", "{cand_sk}", "--selector", "forward", "--out", "d.json"),
         out="d.json", err=("station_keeping_id",)),
    Case("select-duplicate-key", ("select", "{cand_dup}", "--selector", "forward", "--out", "d.json"),
         out="d.json", err=("duplicate key",)),
    Case("select-binary-json", ("select", "{cand_binary}", "--selector", "forward", "--out", "d.json"),
         out="d.json", err=("not UTF-8",)),
    # --- archives --------------------------------------------------------------------------
    Case("fmu-validate-random", ("fmu", "validate", "{random.bin}"), out=None, err=("not a readable zip",)),
    Case("fmu-validate-empty", ("fmu", "validate", "{empty.bin}"), out=None, err=("empty file",)),
    Case("fmu-validate-truncated", ("fmu", "validate", "{truncated.fmu}"), out=None, err=("not a readable zip",)),
    Case("fmu-validate-no-model-description", ("fmu", "validate", "{latin1.txt}"), out=None, err=("zip",)),
    # --- demo configuration ----------------------------------------------------------------
    Case("demo-latency-past-the-run", ("demo", "--scenario", "{demo_latency.yaml}", "--out", "out"),
         err=("supervisor.latency_s", "before the run ends")),
    Case("demo-k-100000", ("demo", "--scenario", "{demo_k.yaml}", "--out", "out"), err=("candidates.k", "20")),
    Case("demo-fallback-40-kn", ("demo", "--scenario", "{demo_fast.yaml}", "--out", "out"),
         err=("fallback_speed_kn",)),
    Case("demo-transition-1e6-s", ("demo", "--scenario", "{demo_T.yaml}", "--out", "out"),
         err=("transition_time_s",)),
    Case("demo-roc-width-0", ("demo", "--scenario", "{demo_roc0.yaml}", "--out", "out"), err=("roc", "width")),
    Case("demo-bad-port", ("demo", "--vlm-url", "http://127.0.0.1:99999/v1", "--model", "m", "--out", "out"),
         err=("99999",)),
    Case("select-ftp-url", ("select", "{cand_nan}", "--vlm-url", "ftp://127.0.0.1/v1", "--model", "m",
                            "--out", "d.json"), out="d.json", err=("http://",)),
    Case("select-bad-port", ("select", "{cand_nan}", "--vlm-url", "http://127.0.0.1:99999/v1", "--model", "m",
                             "--out", "d.json"), out="d.json", err=("99999",)),
    Case("evaluate-bad-port", ("evaluate", "{cand_nan}", "--methods", "vlm:m", "--vlm-url",
                               "http://127.0.0.1:99999/v1", "--out", "out"), err=("99999",)),
    Case("anomaly-score-bad-port", ("anomaly", "score", "{random.bin}", "--image", "{random.bin}", "--vlm-url",
                                    "http://127.0.0.1:99999/v1", "--model", "m"), out=None, err=("99999",)),
    # --- the other subcommands ------------------------------------------------------------
    Case("capability-current-50", ("capability", "--current-m-s", "50", "--out", "out"), err=("--current-m-s",)),
    Case("capability-directions-1e6", ("capability", "--directions", "1000000", "--out", "out"),
         err=("--directions",)),
    Case("capability-out-is-file", ("capability", "--out", "{taken}"), out=None, err=("not a directory",)),
    Case("capability-undecodable-vessel", ("capability", "--vessel", "{random.bin}", "--out", "out"),
         err=("not UTF-8",)),
    Case("campaign-undecodable", ("campaign", "{random.bin}", "--out", "out"), err=("not UTF-8",)),
    Case("campaign-duplicate-key", ("campaign", "{dup.yaml}", "--out", "out"), err=("duplicate key",)),
    Case("examples-copy-onto-file", ("examples", "--copy", "{taken}"), out=None, err=("not a folder",)),
    Case("make-dataset-into-a-foreign-folder", ("make-dataset", "--out", "{cand_nan}"), out=None,
         err=("holds no dataset.json",)),
    Case("render-scene-nan-pose", ("render-scene", "{REPO}/scenarios/scenes/nominal_basin.yaml", "--pose",
                                   "nan,0,0", "--out", "out"), err=("--pose", "finite")),
    Case("render-scene-pose-1e9", ("render-scene", "{REPO}/scenarios/scenes/nominal_basin.yaml", "--pose",
                                   "1e9,0,0", "--out", "out"), err=("--pose", "100000 m")),
    Case("cosim-realtime-tiny", ("cosim", "{REPO}/scenarios/los_transit.yaml", "--fmu-kind", "core",
                                 "--realtime", "1e-9", "--out", "out"), err=("--realtime",)),
    Case("select-negative-seed", ("select", "{cand_nan}", "--selector", "forward", "--seed", "-1",
                                  "--out", "d.json"), out="d.json", err=("--seed",)),
    Case("select-oracle-far-hazard", ("select", "{cand_nan}", "--selector", "oracle", "--hazard-body-m",
                                      "1e300,1", "--out", "d.json"), out="d.json", err=("--hazard-body-m",)),
    Case("fmu-build-n-sub-1e9", ("fmu", "build", "--n-sub", "1000000000", "--out", "out"), err=("--n-sub",)),
    Case("candidates-d-min-1e9", ("candidates", "{taken}", "--camera", "{taken}", "--d-min", "1e9",
                                  "--out", "out"), err=("--d-min",)),
    Case("fmu-build-scenario-names-the-users-file", ("fmu", "build", "--only", "control", "--scenario",
                                                     "{dup.yaml}", "--out", "out"), err=("dup.yaml",)),
    # --- argparse --------------------------------------------------------------------------
    Case("argparse-one-line", ("simulate", "--out", "out"), err=("required",)),
    Case("make-dataset-negative-seed", ("make-dataset", "--seed=-1", "--out", "out"), err=("--seed",)),
]


def _expand(arg: str, inputs: Path, case_dir: Path) -> str:
    out = arg.replace("{REPO}", str(REPO))
    for p in inputs.iterdir():
        out = out.replace("{" + p.name + "}", str(p))
    assert "{" not in out, f"unknown placeholder in {arg}"
    return out


def _run(case: Case, inputs: Path, root: Path):
    case_dir = root / case.name
    case_dir.mkdir()
    argv = [_expand(a, inputs, case_dir) for a in case.argv]
    env = dict(os.environ, PYTHONPATH=str(REPO), MPLBACKEND="Agg", **case.env)
    proc = subprocess.run([sys.executable, "-m", "hil", *argv], cwd=case_dir, env=env, capture_output=True,
                          text=True, timeout=120)
    return case_dir, proc


@pytest.fixture(scope="module")
def results(inputs, tmp_path_factory):
    root = tmp_path_factory.mktemp("bad_runs")
    with ThreadPoolExecutor(max_workers=4) as pool:
        done = list(pool.map(lambda c: (c, *_run(c, inputs, root)), CASES))
    return {c.name: (c, case_dir, proc) for c, case_dir, proc in done}


@pytest.mark.parametrize("name", [c.name for c in CASES])
def test_bad_input(results, inputs, name):
    case, case_dir, proc = results[name]
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert "Traceback" not in proc.stderr, proc.stderr
    assert len(lines) == 1, proc.stderr
    if case.rc is not None:
        assert proc.returncode == case.rc, proc.stderr
    else:
        assert proc.returncode in (1, 2), proc.stderr
    for s in case.err:
        assert s in lines[0], lines[0]
    assert "/tmp" not in lines[0] or str(inputs) in lines[0] or str(case_dir) in lines[0] or "--out" in lines[0], \
        f"message names a temporary path: {lines[0]}"
    if case.out is not None and case.out_state == "absent":
        assert not (case_dir / case.out).exists(), list((case_dir / case.out).iterdir())
    assert (inputs / "taken").read_text() == "keep me\n"


# --------------------------------------------------------------------------- runs that must refuse, not fail

def _cli(argv, cwd, **kw):
    env = dict(os.environ, PYTHONPATH=str(REPO), MPLBACKEND="Agg")
    return subprocess.run([sys.executable, "-m", "hil", *map(str, argv)], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=kw.get("timeout", 120))


@pytest.mark.parametrize("frame", ["black", "white", "noise"])
def test_classical_segmenter_finds_no_water_in_a_blank_or_noise_frame(tmp_path, frame):
    from lookout import DEFAULT_CAMERA

    w, h = DEFAULT_CAMERA.image_size
    img = {"black": np.zeros((h, w, 3), np.uint8), "white": np.full((h, w, 3), 255, np.uint8),
           "noise": np.random.default_rng(3).integers(0, 256, (h, w, 3), dtype=np.uint8)}[frame]
    cv2.imwrite(str(tmp_path / "f.png"), img)
    DEFAULT_CAMERA.to_yaml(tmp_path / "cam.yaml")
    proc = _cli(["candidates", "f.png", "--camera", "cam.yaml", "--out", "out"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    data = json.loads((tmp_path / "out" / "candidates.json").read_text())
    assert data["candidates"] == []
    reason = data["params"]["no_water_reason"]
    assert ("uniform" in reason or "exposed" in reason or "horizon" in reason), reason
    assert reason in proc.stderr


def test_truncated_overlay_is_never_sent(tmp_path):
    from chat_server import refused_url

    folder = tmp_path / "c"
    folder.mkdir()
    make_set([(20.0, 0.0)]).to_json(folder / "candidates.json")
    ok, buf = cv2.imencode(".png", np.random.default_rng(1).integers(0, 256, (48, 64, 3), dtype=np.uint8))
    (folder / "overlay.png").write_bytes(buf.tobytes()[: len(buf) // 2])
    proc = _cli(["select", folder, "--vlm-url", refused_url(), "--model", "m", "--out", "d.json"], tmp_path)
    assert proc.returncode == 0 and "Traceback" not in proc.stderr, proc.stderr
    d = json.loads((tmp_path / "d.json").read_text())
    assert d["choice_id"] == 0 and d["fallback_reason"] is not None
    assert "truncated PNG" in d["calls"][0]["error"]


def test_huge_reply_is_cut_off_and_keeps_station(tmp_path):
    from chat_server import ChatServer, Reply
    from lookout.selector.client import MAX_REPLY_BYTES

    folder = tmp_path / "c"
    folder.mkdir()
    make_set([(20.0, 0.0)]).to_json(folder / "candidates.json")
    cv2.imwrite(str(folder / "overlay.png"), np.zeros((48, 64, 3), np.uint8))
    huge = '{"choices": [{"message": {"content": "' + "x" * (2 * MAX_REPLY_BYTES) + '"}}]}'
    with ChatServer([Reply(body=huge)]) as srv:
        proc = _cli(["select", folder, "--vlm-url", srv.url, "--model", "m", "--timeout", "20",
                     "--structured-output", "off", "--out", "d.json"], tmp_path)
    assert proc.returncode == 0, proc.stderr
    d = json.loads((tmp_path / "d.json").read_text())
    assert d["choice_id"] == 0 and d["fallback_reason"] == "invalid_json"
    assert "larger than" in d["calls"][0]["error"]
    assert (tmp_path / "d.json").stat().st_size < 100_000


def test_interrupted_run_says_so_and_marks_its_folder(tmp_path):
    import signal
    import time

    data = _scenario(duration_s=20000.0)
    _write_yaml(tmp_path / "long.yaml", data)
    env = dict(os.environ, PYTHONPATH=str(REPO), MPLBACKEND="Agg")
    proc = subprocess.Popen([sys.executable, "-m", "hil", "simulate", "long.yaml", "--out", "out", "--quiet"],
                            cwd=tmp_path, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    marker = tmp_path / "out" / "INCOMPLETE.json"
    t0 = time.monotonic()
    while not marker.exists() and time.monotonic() - t0 < 60:
        time.sleep(0.1)
    assert marker.exists(), "the run never opened its output folder"
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "interrupted" in err and "Traceback" not in err
    # either nothing was written yet (and the folder the run created is gone) or the folder says why
    if (tmp_path / "out").exists():
        info = json.loads(marker.read_text())
        assert info["complete"] is False and info["reason"] == "interrupted"
        assert "INCOMPLETE.json" in err


def test_output_folder_protocol(tmp_path):
    """begin_output_dir / mark_incomplete / end_outputs: what a finished, failed or interrupted run leaves."""
    from vessel_model.config import ConfigError
    from vessel_model.files import (INCOMPLETE_MARKER, begin_output_dir, check_output_dir, check_output_file,
                                    end_outputs, mark_incomplete)

    (tmp_path / "file").write_text("x")
    with pytest.raises(ConfigError, match="not a directory"):
        check_output_dir(tmp_path / "file")
    with pytest.raises(ConfigError, match="is a file"):
        check_output_dir(tmp_path / "file" / "sub")
    with pytest.raises(ConfigError, match="is a folder"):
        check_output_file(tmp_path)
    assert not (tmp_path / "new").exists()

    done = begin_output_dir(tmp_path / "done", command="t")
    (done / "a.csv").write_text("1\n")
    assert json.loads((done / INCOMPLETE_MARKER).read_text())["complete"] is False
    assert end_outputs(None) == []
    assert not (done / INCOMPLETE_MARKER).exists() and (done / "a.csv").exists()

    cut = begin_output_dir(tmp_path / "cut", command="t")
    (cut / "a.csv").write_text("1\n")
    assert end_outputs("interrupted", remove_if_empty=True) == [cut]
    assert json.loads((cut / INCOMPLETE_MARKER).read_text())["reason"] == "interrupted"

    empty = begin_output_dir(tmp_path / "empty", command="t")
    end_outputs("error: bad input", remove_if_empty=True)
    assert not empty.exists()

    partial = begin_output_dir(tmp_path / "partial", command="t")
    mark_incomplete("run stopped early: diverged")
    end_outputs(None)
    assert json.loads((partial / INCOMPLETE_MARKER).read_text())["reason"] == "run stopped early: diverged"


@pytest.mark.parametrize("text, key, match", [
    ("a: 1\na: 2\n", None, "duplicate key 'a'"),
    ("a: [1, .nan]\n", "a", "finite"),
    ("a: {b: .inf}\n", "a.b", "finite"),
])
def test_strict_yaml(text, key, match):
    from vessel_model.config import ConfigError, parse_yaml

    with pytest.raises(ConfigError, match=match) as exc:
        parse_yaml(text, "f.yaml")
    assert exc.value.key == key and str(exc.value).startswith("f.yaml")


@pytest.mark.parametrize("text, match", [
    ('{"a": 1, "a": 2}', "duplicate key"), ('{"a": NaN}', "finite"), ('[1e999]', "finite"), ('{"a": ', "not valid"),
])
def test_strict_json(text, match):
    from vessel_model.config import ConfigError, parse_json

    with pytest.raises(ConfigError, match=match):
        parse_json(text, "f.json")


def test_png_checked_in_full(tmp_path):
    from lookout.images import ImageFileError, check_image_bytes

    ok, buf = cv2.imencode(".png", np.random.default_rng(0).integers(0, 256, (40, 50, 3), dtype=np.uint8))
    data = buf.tobytes()
    assert check_image_bytes(data) == "png"
    for cut in (len(data) - 12, len(data) // 2, 40):
        with pytest.raises(ImageFileError, match="truncated"):
            check_image_bytes(data[:cut])
    flipped = bytearray(data)
    flipped[60] ^= 0xFF
    with pytest.raises(ImageFileError, match="damaged"):
        check_image_bytes(bytes(flipped))
    ok, jpg = cv2.imencode(".jpg", np.zeros((20, 20, 3), np.uint8))
    assert check_image_bytes(jpg.tobytes()) == "jpeg"
    with pytest.raises(ImageFileError, match="truncated JPEG"):
        check_image_bytes(jpg.tobytes()[:-10])


def test_make_dataset_leaves_no_stale_scenes(tmp_path):
    from lookout.evaluation.synthetic import _remove_stale_scenes

    for name, synthetic in (("fire_000", True), ("fire_001", True), ("mob_007", True), ("mob_008", False),
                            ("notes", True)):
        (tmp_path / name).mkdir()
        (tmp_path / name / "meta.json").write_text(json.dumps({"synthetic": synthetic}))
    removed = _remove_stale_scenes(tmp_path, ["fire_000"])
    assert removed == ["fire_001", "mob_007"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fire_000", "mob_008", "notes"]


def test_unexpected_error_is_one_line_and_debug_shows_the_traceback(tmp_path, monkeypatch, capsys):
    import hil.cli.commands.tune as tune
    from hil.cli import main

    def broken(args):
        raise ZeroDivisionError("float division by zero")

    monkeypatch.setattr(tune, "run_dp", broken)
    rc = main(["tune", "dp", "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert rc == 1 and err.count("\n") == 1 and "Traceback" not in err
    assert "ZeroDivisionError" in err and "re-run with --debug" in err and "tune dp" in err
    rc = main(["tune", "dp", "--out", str(tmp_path / "o"), "--debug"])
    err = capsys.readouterr().err
    assert rc == 1 and "Traceback" in err and "re-run with --debug" not in err
