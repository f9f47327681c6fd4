"""The live ROC's targets (issue 23), measured in headless Debian chromium against the real server.

Prints one JSON object. Run::

    .venv/bin/python benchmarks/bench_roc_live.py [--wall-s 300] [--speed 1] [--screenshots]

One ``semantic-lookout roc`` process (the shipped demo scenario, its scripted
alert, no scripted operator) and one viewer at 1280x720 that takes the helm and
drives the stick by keyboard: W held ``--press-s``, released, S held, released
(so the vessel stays near its track), one press every ``--cycle-s``. Measured:

- ``event_to_dom_ms``: a loop event (alert, decision, override, release, the
  page's own helm events) published by the loop thread -> its line painted in
  the page's event list (wall epoch clocks of one machine; the page takes the
  time one animation frame after the DOM change);
- ``state_to_dom_ms``: the same for every state message (the banner, 20 Hz);
- ``event_recv_ms`` and ``state_recv_ms``: the part of these up to the
  page's message handler (the server's queue and the socket), so the rest is
  the page's own work and its wait for a paint;
- ``key_to_loop_ms``: the browser's key event -> the first loop step that
  reads that stick sample (``/api/metrics``);
- ``pacing``: simulated time against the server's monotonic wall clock over
  the whole window (``drift_pct``, target <= 1 %), and the largest lag;
- ``camera_fps`` and ``map_hz``: frames shown and map redraws that drew a
  new state, per second in the page over the window;
- ``server_cpu_cores``: the user + system CPU time of the server process and
  its camera worker process over the window divided by the wall time
  (target <= 1 core).

The machine is shared: ``load_avg`` says how busy it was. ``--screenshots``
also writes docs/img/roc_bench_*.png (what the page looked like).
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from roc_live_fixtures import CHROMIUM, CHROMIUM_ARGS, DOCS_IMG, RocServer  # noqa: E402  (the tests' server helper)

TARGETS = {"event_to_dom_p95_ms": 100.0, "key_to_loop_p95_ms": 100.0, "drift_pct": 1.0, "camera_fps": 5.0,
           "map_hz": 10.0, "server_cpu_cores": 1.0}


def _proc_stat(pid: int) -> list:
    return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()


def _tree(pid: int) -> list:
    """``pid`` and its descendants (the server and its camera worker process)."""
    parents = {}
    for p in Path("/proc").iterdir():
        if p.name.isdigit():
            try:
                parents[int(p.name)] = int(_proc_stat(int(p.name))[1])
            except (OSError, IndexError, ValueError):
                pass
    out, grew = {pid}, True
    while grew:
        new = {c for c, pp in parents.items() if pp in out and c not in out}
        out |= new
        grew = bool(new)
    return sorted(out)


def _cpu_s(pids) -> dict:
    """User + system CPU time of each process in ``pids`` [s] (Linux /proc; a process gone is left out)."""
    out = {}
    for pid in pids:
        try:
            f = _proc_stat(pid)
        except OSError:
            continue
        out[pid] = (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")
    return out


def _stats(values) -> dict:
    a = np.asarray(list(values), dtype=float)
    if a.size == 0:
        return {"n": 0}
    return {"n": int(a.size), "p50": round(float(np.percentile(a, 50)), 1), "p95": round(float(np.percentile(a, 95)), 1),
            "max": round(float(a.max()), 1), "mean": round(float(a.mean()), 1)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--wall-s", type=float, default=300.0, help="measured window [s of wall time] (default 300)")
    ap.add_argument("--speed", type=float, default=1.0, help="roc --speed (default 1)")
    ap.add_argument("--fps", type=float, default=8.0, help="roc --fps (default 8)")
    ap.add_argument("--cycle-s", type=float, default=12.0, help="one key press every CYCLE_S [s] (default 12)")
    ap.add_argument("--press-s", type=float, default=4.0, help="how long each press is held [s] (default 4)")
    ap.add_argument("--screenshots", action="store_true", help="also write docs/img/roc_bench_*.png")
    args = ap.parse_args(argv)
    if not CHROMIUM.exists():
        print(json.dumps({"error": f"{CHROMIUM} missing: apt-get install -y chromium"}))
        return 2
    from playwright.sync_api import sync_playwright

    duration = args.wall_s * args.speed + 60.0
    with RocServer("--speed", f"{args.speed:g}", "--fps", f"{args.fps:g}", "--duration", f"{duration:g}") as srv, \
            sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS, headless=True)
        page = browser.new_page(viewport={"width": 1280, "height": 720})
        page.goto(srv.page_url)
        page.wait_for_function("() => window.__roc.state !== null", timeout=30000)
        page.click("#take-helm")
        page.wait_for_function("() => window.__roc.atHelm", timeout=10000)
        page.wait_for_timeout(1000)
        # the window: everything before it (start-up, first frames) is left out
        page.evaluate("""() => { const m = window.__roc.metrics;
            for (const k of ['eventLatencyMs', 'stateLatencyMs', 'eventRecvMs', 'stateRecvMs', 'frameTimes',
                             'mapTimes']) m[k].length = 0; }""")
        pid = srv.proc.pid
        st0 = srv.status()
        pids = _tree(pid)
        cpu0, wall0 = _cpu_s(pids), time.monotonic()
        n_keys0 = len(srv.api("metrics")["key_to_loop"])
        keys = ["KeyW", "KeyS"]
        i = 0
        shots = {}
        next_press = wall0 + 1.0
        while time.monotonic() - wall0 < args.wall_s:
            now = time.monotonic()
            if now >= next_press:
                key = keys[i % 2]
                page.keyboard.down(key)
                page.wait_for_timeout(args.press_s * 1000)
                page.keyboard.up(key)
                i += 1
                next_press += args.cycle_s
                if args.screenshots and "manual" not in shots and page.text_content("#mode") in ("SHARED", "MANUAL"):
                    shots["manual"] = True
            else:
                page.wait_for_timeout(min(500.0, (next_press - now) * 1000))
            if args.screenshots and "fallback" not in shots and page.text_content("#mode") == "FALLBACK":
                DOCS_IMG.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(DOCS_IMG / "roc_bench_fallback.png"))
                shots["fallback"] = True
        wall1 = time.monotonic()
        cpu1 = _cpu_s(pids)
        st1 = srv.status()
        m = page.evaluate("""() => { const m = window.__roc.metrics;
            return {ev: m.eventLatencyMs, st: m.stateLatencyMs, evr: m.eventRecvMs, str: m.stateRecvMs,
                    fr: m.frameTimes, mp: m.mapTimes, reconnects: m.reconnects}; }""")
        keys_lat = srv.api("metrics")["key_to_loop"][n_keys0:]
        if args.screenshots:
            page.screenshot(path=str(DOCS_IMG / "roc_bench_end.png"))
        events = srv.events()
        browser.close()
    window = wall1 - wall0

    def rate(times):
        t = np.asarray(times, dtype=float)
        return round(float((t.size - 1) / ((t[-1] - t[0]) / 1000.0)), 2) if t.size > 2 else 0.0

    sim = st1["t"] - st0["t"]
    wall_srv = st1["perf_counter"] - st0["perf_counter"]
    paused = st1["paused"] or st0["paused"]
    drift_pct = 100.0 * (sim / (args.speed * wall_srv) - 1.0)
    ev, key = _stats(m["ev"]), _stats(k["latency_ms"] for k in keys_lat)
    out = {
        "benchmark": "roc_live", "command": "python benchmarks/bench_roc_live.py " + " ".join(argv or sys.argv[1:]),
        "machine": {"python": platform.python_version(), "cpus": os.cpu_count(),
                    "load_avg": [round(x, 2) for x in os.getloadavg()]},
        "window_wall_s": round(window, 1), "speed": args.speed, "viewport": [1280, 720], "key_presses": i,
        "event_to_dom_ms": ev, "state_to_dom_ms": _stats(m["st"]),
        "event_recv_ms": _stats(m["evr"]), "state_recv_ms": _stats(m["str"]), "key_to_loop_ms": key,
        "pacing": {"sim_s": round(sim, 3), "server_wall_s": round(wall_srv, 3), "drift_pct": round(drift_pct, 3),
                   "max_lag_s": st1["pacing"]["max_lag_s"], "paused": paused},
        "camera_fps": rate(m["fr"]), "map_hz": rate(m["mp"]),
        "server_cpu_cores": round(sum(cpu1[p] - cpu0[p] for p in cpu1 if p in cpu0) / window, 3),
        "server_processes": len(pids),
        "reconnects": m["reconnects"], "events_in_run": [e["event"] for e in events][:60],
        "dropped": {"viewers": st1["viewers"]},
    }
    got = {"event_to_dom_p95_ms": ev.get("p95"), "key_to_loop_p95_ms": key.get("p95"),
           "drift_pct": abs(drift_pct), "camera_fps": out["camera_fps"], "map_hz": out["map_hz"],
           "server_cpu_cores": out["server_cpu_cores"]}
    out["targets"] = {
        name: {"target": ("<= " if name not in ("camera_fps", "map_hz") else ">= ") + f"{limit:g}", "got": got[name],
               "met": got[name] is not None and (got[name] >= limit if name in ("camera_fps", "map_hz")
                                                 else got[name] <= limit)}
        for name, limit in TARGETS.items()}
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
