"""``roc --replay RUN_DIR``: the live page playing a recorded run (or a ``demo`` output folder) with a time slider.

A run folder needs ``log.csv``; it may have ``events.json``, ``summary.json``,
``roc_live.json`` (written by ``roc --record``) and frames:

- ``sent_frames/index.csv``: the frames a live run sent (``roc --record``);
- else ``roc/frame_NN_TTTT.Ts_label.png``: the ROC frames of ``demo`` (a
  handful at the run's events; the time is in the name).

:class:`ReplaySource` answers a viewer's ``seek`` with the state at that time
(the log row at or before it, in the live state's layout) and the newest frame
at or before it, sent as the file's bytes unchanged: the replay of a demo
folder shows exactly the PNGs ``demo`` wrote. Each viewer has its own time
(the slider is the page's); a replay has no helm and no commands.
"""
from __future__ import annotations

import csv
import json
import re
from pathlib import Path
from typing import Optional

import numpy as np

from vessel_model.config import ConfigError

from .session import MODE_NAMES, ORDER_NAMES, ORDER_TEXT, alarm_for_event, jsonable, scene_geometry

__all__ = ["ReplaySource", "check_run_dir", "demo_frames"]

_DEMO_FRAME = re.compile(r"^frame_(\d+)_(\d+(?:\.\d+)?)s_(.*)\.png$")


def check_run_dir(path) -> Path:
    """The run folder, or ConfigError naming what is missing (exit 2)."""
    p = Path(path)
    if not p.is_dir():
        raise ConfigError(None, "--replay", f"{p}: expected a run folder (a demo output or a roc --record folder)")
    if not (p / "log.csv").is_file():
        raise ConfigError(None, "--replay", f"{p}: no log.csv in the folder (expected the output of demo or roc --record)")
    return p


def demo_frames(run_dir) -> list:
    """``(t, path, label)`` of the ROC frames ``demo`` wrote in ``run_dir/roc``, by time."""
    out = []
    for f in sorted((Path(run_dir) / "roc").glob("frame_*.png")):
        m = _DEMO_FRAME.match(f.name)
        if m:
            out.append((float(m.group(2)), f, m.group(3).replace("_", " ")))
    out.sort(key=lambda r: (r[0], r[1].name))
    return out


class ReplaySource:
    """A recorded run served to the page (module docstring).

    Parameters
    ----------
    run_dir : path
        The run folder (checked by :func:`check_run_dir`).
    """

    is_replay = True

    def __init__(self, run_dir):
        self.dir = check_run_dir(run_dir)
        self.log = self._read_log(self.dir / "log.csv")
        self.t = self.log["t"]
        ev_path = self.dir / "events.json"
        self.ev_doc = json.loads(ev_path.read_text()) if ev_path.is_file() else {}
        self.events = list(self.ev_doc.get("events", []))
        sm = self.dir / "summary.json"
        self.summary = json.loads(sm.read_text()) if sm.is_file() else {}
        self.frames = self._frames()
        first = {}
        for e in self.events:
            first.setdefault(e["event"], e)
        self.first = first
        self._static = self._static_info()

    # ------------------------------------------------------------------ reading
    @staticmethod
    def _read_log(path) -> dict:
        with open(path, newline="") as fh:
            rows = list(csv.reader(fh))
        if len(rows) < 2:
            raise ConfigError(str(path), None, "log.csv has no rows (expected a header and at least one step)")
        header = rows[0]
        try:
            data = np.array([[float(v) if v != "" else np.nan for v in r] for r in rows[1:]], dtype=float)
        except ValueError as exc:
            raise ConfigError(str(path), None, f"log.csv: expected numbers: {exc}") from None
        if "t" not in header:
            raise ConfigError(str(path), "t", "log.csv has no time column 't'")
        return {c: data[:, i] for i, c in enumerate(header)}

    def _frames(self) -> list:
        """``(t, path, mime, kind)`` of every frame, by time."""
        idx = self.dir / "sent_frames" / "index.csv"
        out = []
        if idx.is_file():
            with open(idx, newline="") as fh:
                for r in csv.DictReader(fh):
                    f = self.dir / "sent_frames" / r["file"]
                    if f.is_file():
                        mime = "image/png" if f.suffix == ".png" else "image/jpeg"
                        out.append((float(r["t"]), f, mime, r["kind"]))
        else:
            out = [(t, f, "image/png", "camera") for t, f, _ in demo_frames(self.dir)]
        out.sort(key=lambda r: r[0])
        return out

    def _static_info(self) -> dict:
        live = self.dir / "roc_live.json"
        if live.is_file():
            info = json.loads(live.read_text())
            st = info.get("static", {})
            st["replay_plan"] = info.get("plan")
            return st
        scene = None
        scene_path = self.summary.get("scene")
        if scene_path and Path(scene_path).is_file():
            from lookout.scenes import load_scene
            scene = load_scene(scene_path)
        t = self.t
        dt = float(t[1] - t[0]) if len(t) > 1 else 0.05
        blend = self.summary.get("blend") or {}
        return jsonable({
            "scenario": self.dir.name, "description": "", "source": str(self.dir), "scene_path": scene_path,
            "dt_s": dt, "duration_s": float(t[-1] + dt), "speed": 1.0,
            "voyage_plan": self.ev_doc.get("voyage_plan_before") or [], **scene_geometry(scene),
            "dock": None, "vessel": {"length_m": 8.45, "beam_m": 2.8},
            "blend": {"transition_time_s": blend.get("transition_time_s"), "threshold": blend.get("threshold"),
                      "joystick_timeout_s": blend.get("joystick_timeout_s")},
            "latency_s": None,
            "selector": {"kind": "offline" if not str(self.summary.get("selector", "")).startswith("vlm") else "vlm",
                         "name": self.summary.get("selector") or "unknown", "detail": "as recorded"}})

    # ------------------------------------------------------------------ hub interface
    def plan_message(self) -> dict:
        fp = self.ev_doc.get("fallback_plan")
        if not fp:
            return self._static.get("replay_plan") or {"type": "plan", "candidates": []}
        cands = [{"id": int(k), "path": v} for k, v in sorted(fp["paths"].items(), key=lambda kv: int(kv[0]))]
        a = self.first.get("alert", {})
        return {"type": "plan", "t_alert": fp.get("t_alert", a.get("t")), "K": len(cands), "candidates": cands,
                "station_point": fp.get("station_point"), "pose_at_alert": fp.get("pose_at_alert"),
                "selector": self.first.get("decision", {}).get("selector")}

    def track(self, every_s: float = 0.25) -> list:
        t = self.t
        if not len(t):
            return []
        dt = float(t[1] - t[0]) if len(t) > 1 else 0.05
        step = max(1, int(round(every_s / dt)))
        idx = list(range(0, len(t), step)) + ([len(t) - 1] if (len(t) - 1) % step else [])
        m = self.log.get("mode", np.zeros(len(t)))
        return [[round(float(t[i]), 3), round(float(self.log["north"][i]), 3), round(float(self.log["east"][i]), 3),
                 MODE_NAMES.get(int(m[i]), "AUTONOMY")] for i in idx]

    def hello(self) -> dict:
        alarms = []
        for e in self.events:
            a = alarm_for_event(e)
            if a is not None:
                alarms.append({"id": len(alarms) + 1, "t": float(e["t"]), "severity": a[0], "title": a[1],
                               "text": a[2], "acked": True})
        return {"mode": "replay", "static": self._static, "events": jsonable(self.events), "alarms": alarms,
                "plan": self.plan_message(), "track": self.track(),
                "frames": [{"seq": i, "t": f[0], "kind": f[3]} for i, f in enumerate(self.frames)],
                "run_dir": str(self.dir)}

    @property
    def last_state(self) -> dict:
        return self.state_at(float(self.t[-1]))

    def _row(self, t: float) -> int:
        return int(np.clip(np.searchsorted(self.t, float(t) + 1e-9, side="right") - 1, 0, len(self.t) - 1))

    def state_at(self, t: float) -> dict:
        """The live state layout at loop time ``t`` [s] (the log row at or before it)."""
        k = self._row(t)
        g = self.log

        def col(name, default=0.0):
            c = g.get(name)
            return default if c is None else float(c[k])

        order = ORDER_NAMES.get(int(col("order")), "voyage")
        dec = self.first.get("decision")
        decided = dec is not None and col("t") >= dec["t"] - 1e-9
        choice = int(dec["choice_id"]) if decided else None
        text = ORDER_TEXT[order]
        if order == "fallback_path" and choice is not None:
            text = f"fallback path {choice}"
        fr = self._frame_index(t)
        return jsonable({
            "type": "state", "tw": None, "paused": True, "finished": False, "speed": 1.0, "error": None,
            "duration_s": float(self.t[-1]), "manual_alert": False, "selector": self._static.get("selector"),
            "t": col("t"), "k": k, "x": [col("north"), col("east"), col("psi"), col("u"), col("v"), col("r")],
            "mode": MODE_NAMES.get(int(col("mode")), "AUTONOMY"), "alpha": col("alpha"),
            "human_weight": col("human_weight"), "autonomy_weight": col("autonomy_weight", 1.0),
            "joystick_active": col("joystick_active") > 0.5, "order": order, "order_text": text,
            "alert_active": col("alert_active") > 0.5,
            "tau_h": [col("tau_h_x"), col("tau_h_y"), col("tau_h_n")],
            "tau_d": [col("tau_d_x"), col("tau_d_y"), col("tau_d_n")],
            "gate": "active" if col("joystick_active") > 0.5 else "released",
            "t_decision": None if dec is None else float(dec["t"]), "decided": decided, "choice_id": choice,
            "drift_s": 0.0, "replay": True, "t_end": float(self.t[-1]),
            "frame": None if fr is None else {"seq": fr, "t": self.frames[fr][0]}})

    def _frame_index(self, t: float) -> Optional[int]:
        cams = [i for i, f in enumerate(self.frames) if f[3] == "camera" and f[0] <= float(t) + 1e-6]
        return cams[-1] if cams else None

    def frame_at(self, t: float):
        """``(header, bytes)`` of the newest camera frame at or before ``t``; None before the first."""
        i = self._frame_index(t)
        if i is None:
            return None
        ft, path, mime, kind = self.frames[i]
        return {"kind": "camera", "seq": i, "t": ft, "tw": None, "mime": mime, "file": path.name}, path.read_bytes()

    def selector_view(self):
        for i, (ft, path, mime, kind) in enumerate(self.frames):
            if kind == "selector_view":
                return {"kind": "selector_view", "seq": i, "t": ft, "tw": None, "mime": mime}, path.read_bytes()
        return None
