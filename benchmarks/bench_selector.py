"""Selector and anomaly-monitor timing; prints one JSON object.

- ``fb3_over_slowest_call``: wall time of one FB-3 decision divided by the
  slowest of its three calls, against the local scripted chat server
  sleeping 0.30 / 0.40 / 0.50 s (target <= 1.3: the calls run concurrently);
  ``fb3_over_fb1_slowest_s``: the same FB-3 wall time over a whole FB-1
  decision whose one call sleeps 0.50 s.
- ``overhead_ms``: the selector's own work around the model call for the
  1280x720 overlay of a rendered scene (render-scene + candidates; a
  synthetic one if those are missing), three votes: data-URL encoding, prompt rendering,
  parsing the three replies and voting (target <= 30 ms); also
  ``select_minus_call_ms``: a whole FB-3 decision against a server that
  answers at once, minus its slowest call; ``overhead_ms_worst_png``: the
  same work for a 1.75 MB PNG of noise.
- ``anomaly_score_ms``: scoring one caption against the shipped nominal
  cache with the MiniLM model already loaded (target <= 50 ms); also its
  CPU time (``anomaly_score_cpu_ms``, single-threaded, so wall time above it
  is other jobs on the machine).

Ratios within one run; medians of repeated runs (shared, noisy machine).

Run: ``.venv/bin/python benchmarks/bench_selector.py``
"""
from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from chat_server import ChatServer, Reply, selection_json  # noqa: E402

from lookout.selector import aggregate_calls, get_selector, load_prompt, parse_reply  # noqa: E402
from lookout.selector.client import encode_image_data_url  # noqa: E402
from lookout.selector.decision import CallRecord  # noqa: E402
from selector_fixtures import FAN  # noqa: E402


def _overlay_png(path: Path) -> Path:
    import cv2

    rng = np.random.default_rng(0)
    # a harbour-like picture: smooth gradients plus mild texture, about the size of a real overlay PNG
    h, w = 720, 1280
    y = np.linspace(0, 1, h)[:, None, None]
    img = (np.array([90, 140, 200]) * (1 - y) + np.array([38, 64, 78]) * y).repeat(w, axis=1)
    img = np.clip(img + rng.normal(0, 6, img.shape), 0, 255).astype(np.uint8)
    for k in range(15):
        cv2.circle(img, (80 + 75 * k, 400), 14, (255, 255, 255), -1)
        cv2.putText(img, str(k + 1), (72 + 75 * k, 406), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1)
    cv2.imwrite(str(path), img[:, :, ::-1])
    return path


def _real_overlay(tmp: Path):
    """Overlay and candidates of a rendered harbour scene (render-scene + candidates), or None."""
    scene = ROOT / "scenarios" / "scenes" / "fire_boat_starboard.yaml"
    if not scene.is_file():
        return None
    try:
        from hil.cli import main as cli

        if cli(["render-scene", str(scene), "--out", str(tmp / "frame")]) != 0:
            return None
        if cli(["candidates", str(tmp / "frame" / "image.png"), "--camera", str(tmp / "frame" / "camera.yaml"),
                "--water-mask", str(tmp / "frame" / "water_mask.png"), "--out", str(tmp / "cands")]) != 0:
            return None
    except Exception:  # noqa: BLE001 - the synthetic overlay still measures the selector
        return None
    return tmp / "cands" / "overlay.png"


def bench_fb3(overlay: Path, repeats: int = 5) -> dict:
    delays = [0.30, 0.40, 0.50]
    ratios, walls = [], []
    script = lambda req, i: Reply(selection_json(choice_id=2), delay_s=delays[i % 3])  # noqa: E731
    with ChatServer(script) as srv:
        sel = get_selector("vlm", base_url=srv.url, model="bench", votes=3, timeout_s=10.0)
        for _ in range(repeats):
            t0 = time.perf_counter()
            d = sel.select(FAN, overlay)
            wall = time.perf_counter() - t0
            assert d.choice_id == 2, d.to_dict()
            ratios.append(wall / max(c.latency_s for c in d.calls))
            walls.append(wall)
    # the slowest call alone: FB-1 against the same server answering after the longest delay
    singles = []
    with ChatServer([Reply(selection_json(choice_id=2), delay_s=max(delays))]) as srv:
        sel = get_selector("vlm", base_url=srv.url, model="bench", votes=1, timeout_s=10.0)
        for _ in range(repeats):
            t0 = time.perf_counter()
            sel.select(FAN, overlay)
            singles.append(time.perf_counter() - t0)
    return {"fb3_over_slowest_call": round(statistics.median(ratios), 3),
            "fb3_over_fb1_slowest_s": round(statistics.median(walls) / statistics.median(singles), 3),
            "fb3_wall_s": round(statistics.median(walls), 3), "fb1_slowest_wall_s": round(statistics.median(singles), 3),
            "server_delays_s": delays}


def bench_overhead(overlay: Path, repeats: int = 30) -> dict:
    prompt = load_prompt("conservative")
    replies = [selection_json(choice_id=k) for k in (2, 2, 3)]
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        url = encode_image_data_url(overlay)
        text = prompt.render(FAN.K)
        calls = []
        for r in replies:
            p = parse_reply(r, FAN.K)
            calls.append(CallRecord(raw=r, valid=p.valid, choice_id=p.choice_id, latency_s=0.0, parsed=p.fields))
        aggregate_calls(calls)
        times.append(time.perf_counter() - t0)
        assert url and text
    e2e = []
    with ChatServer([selection_json(choice_id=2)]) as srv:
        sel = get_selector("vlm", base_url=srv.url, model="bench", votes=3, timeout_s=10.0)
        sel.select(FAN, overlay)  # warm-up (imports, structured-output probe)
        for _ in range(10):
            t0 = time.perf_counter()
            d = sel.select(FAN, overlay)
            e2e.append(time.perf_counter() - t0 - max(c.latency_s for c in d.calls))
    return {"overhead_ms": round(1e3 * statistics.median(times), 3),
            "select_minus_call_ms": round(1e3 * statistics.median(e2e), 3),
            "overlay_png_kb": round(overlay.stat().st_size / 1024, 1)}


def bench_anomaly(repeats: int = 50) -> dict:
    from lookout.anomaly import NOMINAL_CAPTIONS, AnomalyMonitor, MiniLMEmbedder, calibrate, read_captions
    from lookout.anomaly.embedder import EmbedderUnavailable

    try:
        t0 = time.perf_counter()
        emb = MiniLMEmbedder()
        load_s = time.perf_counter() - t0
    except EmbedderUnavailable as exc:
        return {"anomaly_score_ms": None, "anomaly_note": str(exc)}
    nominal = read_captions(NOMINAL_CAPTIONS)
    t0 = time.perf_counter()
    mon = AnomalyMonitor(calibrate(nominal, emb), emb)
    calib_s = time.perf_counter() - t0
    caption = "Thick black smoke rises from a burning motorboat moored at the quay on the right."
    mon.score(caption)
    times, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        mon.score(caption)
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return {"anomaly_score_ms": round(1e3 * statistics.median(times), 2),
            "anomaly_score_cpu_ms": round(1e3 * statistics.median(cpu), 2), "model_load_s": round(load_s, 2),
            "calibrate_s": round(calib_s, 2), "nominal_captions": len(nominal)}


def main() -> None:
    import contextlib
    import io

    with tempfile.TemporaryDirectory() as tmp:
        with contextlib.redirect_stdout(io.StringIO()):
            real = _real_overlay(Path(tmp))
        noisy = _overlay_png(Path(tmp) / "noisy_overlay.png")
        out = {"benchmark": "selector"}
        out.update(bench_fb3(real or noisy))
        out.update(bench_overhead(real or noisy))
        out["overlay"] = "rendered scene fire_boat_starboard" if real else "synthetic"
        if real:  # worst case: a 1.75 MB PNG of noise
            worst = bench_overhead(noisy, repeats=15)
            out["overhead_ms_worst_png"] = worst["overhead_ms"]
            out["worst_png_kb"] = worst["overlay_png_kb"]
        out.update(bench_anomaly())
    out["targets"] = {"fb3_over_slowest_call": 1.3, "overhead_ms": 30.0, "anomaly_score_ms": 50.0}
    out["meets_targets"] = bool(out["fb3_over_slowest_call"] <= 1.3 and out["overhead_ms"] <= 30.0
                                and (out.get("anomaly_score_ms") or 0.0) <= 50.0)
    print(json.dumps(out))


if __name__ == "__main__":
    main()
