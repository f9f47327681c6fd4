"""``roc --record DIR``: what ``demo`` writes, plus every operator input and every frame the page was sent.

Written while the run goes on (appended and flushed, so a run that is cut
short keeps them):

- ``inputs.jsonl``: every operator message that reached the server, one JSON
  object a line: ``tw`` (wall time, epoch [ms]), ``t`` (loop time the input
  was stamped with [s]), ``viewer``, ``accepted`` (false with a ``reason`` for
  a message that was dropped: malformed, over the rate limit, or from a viewer
  without the helm) and the message's fields (``seq``, ``surge``, ``sway``,
  ``yaw`` deflections in [-1, 1], ``src``, ``tc`` the browser's time of the
  press [ms]);
- ``states.jsonl``: every state message published (one a line, as sent);
- ``sent_frames/NNNNNN_TTTT.TTs.jpg`` and ``sent_frames/index.csv`` (``seq``,
  ``kind``, ``t``, ``tw``, ``file``): every camera frame published, the
  selector's own overlay at each alert (``kind`` ``selector_view``) and, in
  bev perception mode, every BEV image (``kind`` ``bev``, ``..._bev.png``).

Written when the run ends (the scenario's duration reached, or the server
stopped): ``log.csv``, ``events.json`` (the demo's layout, with the page's
own events, ``source: roc``: helm taken, released or lost, alerts raised by
hand, alarms acknowledged), ``summary.json`` (:func:`hil.log.summarize` plus
the ROC figures: pacing, viewers, inputs, frames), the demo's plots and ROC
frames (``map.png``, ``hmi_wrenches.png``, ``thrusters.png``, ``roc/*.png``,
``roc.gif``) and ``roc_live.json`` (the page's static information, so that
``--replay`` needs no scene file). The folder carries ``INCOMPLETE.json``
until the outputs are written.
"""
from __future__ import annotations

import json
import logging
import threading
import time
from pathlib import Path

import numpy as np

from vessel_model.files import atomic_write_text, begin_output_dir, end_outputs

from . import adapter as ad
from .session import jsonable

__all__ = ["Recorder"]

_log = logging.getLogger("hil.views.roc_live")


class Recorder:
    """Records one live run into ``out`` (module docstring)."""

    def __init__(self, out):
        self.out = Path(out)
        self._lock = threading.Lock()
        self.n_inputs = 0
        self.n_frames = 0
        self.n_states = 0
        self.done = False
        self._files = {}
        self._finishing = threading.Lock()     # a second finish (the server's stop) waits for the first

    def begin(self) -> None:
        """Create the folder (marked incomplete) and open the streams."""
        begin_output_dir(self.out, flag="--record", command="roc")
        (self.out / "sent_frames").mkdir(exist_ok=True)
        self._files["inputs"] = open(self.out / "inputs.jsonl", "a", encoding="utf-8")
        self._files["states"] = open(self.out / "states.jsonl", "a", encoding="utf-8")
        idx = self.out / "sent_frames" / "index.csv"
        new = not idx.exists()
        self._files["frames"] = open(idx, "a", encoding="utf-8")
        if new:
            self._files["frames"].write("seq,kind,t,tw,file\n")

    def input(self, rec: dict) -> None:
        rec = {"tw": time.time() * 1000.0, **rec}
        with self._lock:
            f = self._files.get("inputs")
            if f is None:
                return
            f.write(json.dumps(jsonable(rec), separators=(",", ":")) + "\n")
            f.flush()
            self.n_inputs += 1

    def state(self, text: str) -> None:
        with self._lock:
            f = self._files.get("states")
            if f is None:
                return
            f.write(text + "\n")
            self.n_states += 1
            if self.n_states % 20 == 0:
                f.flush()

    def frame(self, header: dict, payload: bytes) -> None:
        kind = header["kind"]
        name = f"{int(header['seq']):06d}_{float(header['t']):08.2f}s" + (f"_{kind}" if kind != "camera" else "")
        name += ".png" if header.get("mime") == "image/png" else ".jpg"
        with self._lock:
            f = self._files.get("frames")
            if f is None:
                return
            (self.out / "sent_frames" / name).write_bytes(payload)
            f.write(f"{int(header['seq'])},{kind},{float(header['t']):.3f},{float(header['tw']):.1f},{name}\n")
            f.flush()
            self.n_frames += 1

    def _close_streams(self) -> None:
        with self._lock:
            for f in self._files.values():
                f.close()
            self._files = {}

    def finish(self, session, hub=None, camera=None) -> dict:
        """Write the end-of-run outputs of ``session`` (module docstring); returns the summary.

        Idempotent: a second call (the run's end in the loop thread, then the server's stop) returns
        once the first has written everything, so the process never ends half-way through the outputs.
        """
        with self._finishing:
            if self.done:
                return {}
            try:
                return self._finish(session, hub)
            finally:
                self.done = True

    def _finish(self, session, hub) -> dict:
        self._close_streams()
        loop, setup, sup = session.loop, session.setup, session.supervisor
        out = self.out
        atomic_write_text(out / "log.csv", loop.csv_text())
        events = jsonable(session.all_events())
        plan_after = np.array(session.voyage.waypoints, dtype=float).tolist()
        ev_doc = {"events": events, "voyage_plan_before": session.plan_before, "voyage_plan_after": plan_after,
                  "mode_transitions": session.arbiter.modes.to_list(),
                  "mode_codes": {m.value: c for m, c in ad.MODE_CODES.items()},
                  "order_codes": {o.value: c for o, c in ad.ORDER_CODES.items()},
                  "alarms": jsonable(session.alarms)}
        if sup.perception is not None:
            ev_doc["fallback_plan"] = sup.perception.plan.to_dict()
            ev_doc["candidates_K"] = int(sup.perception.candidates.K)
        _write_json(out / "events.json", ev_doc)
        summary = ad.summarize(loop.log, setup.scenario, session.params,
                               wall_time_s=float(session.pacing.get("wall_run_s") or 0.0),
                               complete=session.finished and session.error is None and loop.k >= session.n_steps,
                               error=session.error, n_thrusters=session.params.thrusters.n)
        d = sup.perception.decision if sup.perception is not None and sup.decided else None
        summary.update({
            "selector": session.selector_label()["name"], "selector_kind": session.selector_label()["kind"],
            "choice_id": None if d is None else int(d.choice_id),
            "events": [e["event"] for e in events],
            "voyage_plan_unchanged": session.plan_before == plan_after,
            "scene": setup.scene_path, "scenario": setup.source,
            "roc": {"speed": session.speed, "t_end_s": float(loop.t), "steps": int(loop.k),
                    "inputs_recorded": self.n_inputs, "frames_recorded": self.n_frames,
                    "states_recorded": self.n_states, "max_lag_s": session.pacing.get("max_lag_s"),
                    "hub": None if hub is None else {k: v for k, v in hub.status().items() if k != "refusals"}},
        })
        written = {}
        try:
            written = ad.roc_view.write_demo_plots(out, loop, setup, sup, events)
            if sup.perception is not None:
                written.update(ad.roc_view.write_roc_frames(out, loop, setup, sup, events))
        except Exception as exc:  # noqa: BLE001 - plots must never hide the run's results
            summary["plot_error"] = f"{type(exc).__name__}: {exc}"
            _log.exception("live ROC: plots failed")
        summary["outputs"] = {k: str(v) for k, v in written.items()}
        _write_json(out / "summary.json", summary)
        _write_json(out / "roc_live.json", {"static": session.static_info(), "plan": session.plan_message()})
        end_outputs(None)
        return summary


def _write_json(path, obj) -> None:
    atomic_write_text(path, json.dumps(jsonable(obj), indent=2, allow_nan=False) + "\n")
