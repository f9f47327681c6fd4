"""One live simulation: the demo's HMI closed loop stepped in a thread, paced to wall time x speed.

:class:`LiveSession` builds the same loop as ``semantic-lookout demo``
(supervisor, arbiter, selector, alert) from a demo setup, with two inputs the
page drives:

- :class:`WebJoystick`, the stick of the viewer at the helm: each checked
  ``input`` message becomes a :class:`hil.hmi.JoystickSample` whose age is
  the wall time since the message arrived. Nothing else refreshes it, so when
  the helm's connection drops the sample ages, the gate calls it stale after
  the blend's ``joystick_timeout_s`` and the blend holds and phases out
  exactly as for any lost joystick (hands-off);
- :class:`AlertSwitch`, the scenario's alert (scripted, or the fast monitor)
  or'ed with an alert raised by hand from the page.

Pacing (:meth:`LiveSession.run`): the loop state at simulated time ``t`` is
shown at wall time ``t0_wall + (t - t0_sim) / speed``; step ``k`` (which takes
the state to ``t_{k+1}``) runs once that wall time is reached. A slow step
(the perception at the alert) is followed by steps back to back until the
loop has caught up; nothing in this thread waits for a client: it hands
snapshots to a sink (the connection hub) that keeps only the newest state for
a slow viewer. Commands of the page (pause, resume, single step, alert,
acknowledge) reach this thread through a queue, so every object of the loop
is touched by this thread only; the stick sample is the one value shared
(replaced whole, never mutated).

State snapshots are taken from the loop's last logged row (the values at
``t_k`` and the commands computed from them), so what the page shows is what
``log.csv`` holds.
"""
from __future__ import annotations

import logging
import math
import queue
import threading
import time
from dataclasses import dataclass
from typing import Optional

import numpy as np

from hil.loop.log import jsonable
from vessel_model import KNOT

from . import adapter as ad
from .bev import BevSnapshots
from .protocol import MAX_SPEED

__all__ = ["WebJoystick", "AlertSwitch", "LiveSession", "MAX_SPEED", "ORDER_TEXT", "alarm_for_event", "jsonable", "static_info", "scene_geometry",
           "MODE_NAMES", "ORDER_NAMES"]

_log = logging.getLogger("hil.views.roc_live")

#: Most steps run back to back before the thread publishes and looks at its commands again.
MAX_BURST = 40

MODE_NAMES = {code: mode.value for mode, code in ad.MODE_CODES.items()}
ORDER_NAMES = {code: order.value for order, code in ad.ORDER_CODES.items()}
ORDER_TEXT = {"voyage": "voyage plan", "hold_at_alert": "holding station: selector deciding",
              "fallback_path": "fallback path", "fallback_station": "fallback: station keeping",
              "hold_at_release": "holding where the operator released"}


def _now_ms() -> float:
    return time.time() * 1000.0


@dataclass(frozen=True)
class _Stick:
    sample: object          # JoystickSample
    seq: int
    tc_ms: Optional[float]  # the browser's epoch time of the press [ms]
    src: str
    wall_s: float           # monotonic wall time it arrived [s]


class WebJoystick:
    """The helm's stick (an operator input: ``read(t, x) -> JoystickSample | None``).

    A sample's age is the *wall* time since its message arrived (the link
    is real time, whatever the simulation speed): :meth:`read` stamps the
    sample ``t - age``, so the gate calls it stale exactly when no message
    has come for longer than the blend's ``joystick_timeout_s`` of wall time
    (at speed 1, the loop time as well). The page refreshes its stick every
    40 ms while it holds the helm.

    Parameters
    ----------
    full_scale : array_like, shape (3,)
        Wrench of a full deflection [N, N, N m] (the blend's).
    clock : callable
        Loop time now [s] (read by the server thread when a message arrives).
    wall : callable, optional
        Monotonic wall clock [s] (default ``time.monotonic``).
    """

    def __init__(self, full_scale, clock, wall=time.monotonic):
        self.full_scale = np.asarray(full_scale, dtype=float).reshape(3)
        self.clock = clock
        self.wall = wall
        self._stick: Optional[_Stick] = None
        self._centred = False
        self._last_seq = -1
        #: (seq, browser press time [ms], loop read time [ms], loop time [s]) of every new sample the loop read
        self.latencies: list[tuple] = []

    def submit(self, surge: float, sway: float, yaw: float, seq: int, tc_ms: Optional[float] = None,
               src: str = "keyboard") -> float:
        """A new deflection of the helm's stick; returns the loop time it arrived at [s]."""
        t = float(self.clock())
        fs = self.full_scale
        tau = (float(surge) * fs[0], float(sway) * fs[1], float(yaw) * fs[2])
        self._stick = _Stick(ad.JoystickSample(t, tau, f"web-{src}"), int(seq), tc_ms, src, self.wall())
        self._centred = False
        return t

    def center(self) -> None:
        """The helm was handed back: the stick reads centred and fresh (hands-off, link up) until the next input."""
        self._centred = True

    def read(self, t, x=None):
        if self._centred:
            return ad.JoystickSample(float(t), (0.0, 0.0, 0.0), "web-centred")
        st = self._stick
        if st is None:
            return None
        if st.seq != self._last_seq:
            self._last_seq = st.seq
            if st.tc_ms is not None:
                self.latencies.append((st.seq, st.tc_ms, _now_ms(), float(t)))
                if len(self.latencies) > 10000:
                    del self.latencies[:5000]
        age = max(0.0, self.wall() - st.wall_s)
        return ad.JoystickSample(float(t) - age, st.sample.tau_h, st.sample.source)

    def describe(self) -> dict:
        """The stick as the status page shows it: centred, or the last sample's seq, source and deflection."""
        st = self._stick
        if self._centred or st is None:
            return {"centred": self._centred, "seq": None, "src": None, "deflection": [0.0, 0.0, 0.0]}
        fs = self.full_scale
        return {"centred": False, "seq": st.seq, "src": st.src, "t_stamp": st.sample.t_stamp,
                "deflection": [float(v / f) for v, f in zip(st.sample.tau_h, fs)]}

    def age(self, t: float = 0.0) -> Optional[float]:
        """Wall time since the last sample arrived [s] (0 while centred); None before the first."""
        if self._centred:
            return 0.0
        st = self._stick
        return None if st is None else max(0.0, self.wall() - st.wall_s)


class _WithScripted:
    """The web stick while its link is fresh, else the scenario's scripted operator (``--scripted-operator``)."""

    def __init__(self, web: WebJoystick, scripted, timeout_s: float):
        self.web, self.scripted, self.timeout_s = web, scripted, float(timeout_s)

    def read(self, t, x):
        age = self.web.age(t)
        if age is not None and age <= self.timeout_s:
            return self.web.read(t, x)
        return self.scripted.read(t, x)

    def close(self):
        if hasattr(self.scripted, "close"):
            self.scripted.close()


class AlertSwitch:
    """The scenario's alert or'ed with one raised by hand (a callable ``(t, x) -> bool``).

    Parameters
    ----------
    base : callable or None
        The scenario's alert (None: only by hand).
    """

    def __init__(self, base=None):
        self.base = base
        self.manual = False

    def __call__(self, t, x=None) -> bool:
        b = bool(self.base(t, x)) if self.base is not None else False
        return b or self.manual

    @property
    def events(self) -> list:
        return list(getattr(self.base, "events", []))


def alarm_for_event(e: dict) -> Optional[tuple]:
    """``(severity, title, text)`` of the alarm an event raises, or None.

    Severities as OpenBridge names them: ``alarm``, ``warning``, ``caution``.
    """
    name = e.get("event")
    if name == "alert":
        hz = e.get("hazards") or []
        what = ", ".join(f"{h.get('kind', 'hazard')} {h.get('range_m', 0):.0f} m at {h.get('bearing_deg', 0):+.0f} deg"
                         for h in hz[:3]) or "no hazard in view"
        return "alarm", "Anomaly alert", f"{what}; K = {e.get('K', 0)} candidates; holding station"
    if name == "decision":
        cid = e.get("choice_id")
        what = "keep station (0)" if cid == 0 else f"path {cid}"
        why = f" ({e['fallback_reason']})" if e.get("fallback_reason") else ""
        return "warning", "Fallback decision", f"{what} by {e.get('selector')}{why}, latency {e.get('latency_s', 0):.1f} s"
    if name == "perception_failed":
        return "warning", "Perception failed", str(e.get("error", ""))[:160]
    if name == "no_plausible_water":
        return "warning", "No plausible water", str(e.get("reason", ""))[:160]
    if name == "helm_lost":
        return "warning", "Helm connection lost", f"{e.get('client', 'helm')}: stick goes stale, hands-off"
    if name == "autonomy_resumed":
        return "caution", "Autonomy back", "the operator released; autonomy has full authority"
    return None


class LiveSession:
    """The paced live loop of one demo setup (module docstring).

    Parameters
    ----------
    setup : DemoSetup
    speed : float
        Simulated seconds per wall second, in (0, :data:`MAX_SPEED`].
    scripted_operator : bool
        Keep the scenario's operator (used while nobody commands from the page).
    scripted_alert : bool
        Keep the scenario's alert (else only the page raises one).
    state_hz : float
        State snapshots per wall second (plus one at every event).
    """

    def __init__(self, setup, speed: float = 1.0, scripted_operator: bool = False, scripted_alert: bool = True,
                 state_hz: float = 20.0):
        if not (isinstance(speed, (int, float)) and math.isfinite(speed) and 0.0 < speed <= MAX_SPEED):
            raise ValueError(f"speed: expected a factor in (0, {MAX_SPEED:g}], got {speed!r}")
        self.setup = setup
        self.speed = float(speed)
        self.state_period = 1.0 / float(state_hz)
        self.params = setup.scenario.params()
        self.arbiter = ad.Arbiter(setup.blend, self.params)
        self.joystick = WebJoystick(self.arbiter.full_scale, lambda: self.loop.t)
        self.scripted = ad.make_operator(setup.operator, self.arbiter.full_scale) if scripted_operator else None
        operator = self.joystick if self.scripted is None else _WithScripted(
            self.joystick, self.scripted, setup.blend.joystick_timeout_s)
        self.selector = ad.make_selector(setup.selector, setup.perception)
        self.voyage = setup.scenario.path
        self.plan_before = np.array(self.voyage.waypoints, dtype=float).tolist()
        self.supervisor = ad.make_supervisor(setup, self.selector, self.params, self.voyage)
        self.alert = AlertSwitch(ad.make_alert(setup) if scripted_alert else None)
        self.loop = ad.HmiClosedLoop(setup.scenario, self.arbiter, operator=operator, supervisor=self.supervisor,
                                     alert=self.alert, params=self.params)
        self.operator = operator
        self.dt = float(self.loop.dt)
        self.n_steps = int(setup.scenario.n_steps)
        self.sink = None                 # set by the hub: state(dict), events(list), alarms(list), plan(dict)
        self.roc_events: list[dict] = []  # events of the page itself (helm, hand-raised alert, acknowledgements)
        self.alarms: list[dict] = []
        self.error: Optional[str] = None
        self.finished = False
        self.paused = False
        self.t_started_wall: Optional[float] = None
        self._commands: queue.SimpleQueue = queue.SimpleQueue()
        self._stop = threading.Event()
        self._thread: Optional[threading.Thread] = None
        self._seen = {"alert": 0, "supervisor": 0, "arbiter": 0}
        self._plan_sent = None
        self._gate_status = None
        self._last_state: Optional[dict] = None
        self.pacing = {"anchor_wall": None, "anchor_sim": 0.0, "wall_run_s": 0.0, "max_lag_s": 0.0}
        self.on_finish = []              # callables run in this thread when the run ends (recorder)
        self.bev = BevSnapshots()        # bev perception mode: copies of the supervisor's grid for the page

    # ------------------------------------------------------------------ commands (any thread)
    def command(self, what: str, **kw) -> None:
        """Queue a command for the loop thread: ``pause``, ``resume``, ``step`` (n), ``alert`` (raise),
        ``ack`` (id, by), ``roc_event`` (name, fields)."""
        self._commands.put((what, kw))

    def start(self) -> None:
        self._thread = threading.Thread(target=self.run, name="roc-live-loop", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        self._commands.put(("wake", {}))
        if self._thread is not None:
            self._thread.join(timeout)

    # ------------------------------------------------------------------ loop thread
    def _apply(self, name: str, kw: dict) -> int:
        """Apply one command; returns the number of single steps it asks for."""
        t = self.loop.t
        if name == "pause" and not self.paused:
            self.paused = True
            self._roc_event(t, "paused")
        elif name == "resume" and self.paused:
            self.paused = False
            self._anchor()
            self._roc_event(t, "resumed")
        elif name == "step" and self.paused:
            return int(kw.get("n", 1))
        elif name == "alert":
            raise_it = bool(kw["raise"])
            if raise_it != self.alert.manual:
                self.alert.manual = raise_it
                self._roc_event(t, "alert_raised_by_operator" if raise_it else "alert_cleared_by_operator",
                                client=kw.get("by"))
        elif name == "ack":
            for a in self.alarms:
                if a["id"] == kw["id"] and not a["acked"]:
                    a["acked"] = True
                    a["acked_t"] = float(t)
                    a["acked_by"] = kw.get("by")
                    self._roc_event(t, "alarm_acknowledged", alarm=a["id"], title=a["title"], client=kw.get("by"))
                    if self.sink is not None:
                        self.sink.alarms([dict(x) for x in self.alarms])
        elif name == "roc_event":
            self._roc_event(t, kw["name"], **kw.get("fields", {}))
        return 0

    def _roc_event(self, t, name, **fields):
        e = {"t": float(t), "event": name, "source": "roc", **fields}
        self.roc_events.append(e)
        self._publish_events([e])

    def _anchor(self) -> None:
        self.pacing["anchor_wall"] = time.perf_counter()
        self.pacing["anchor_sim"] = float(self.loop.t)

    def run(self) -> None:
        """The pacing loop (module docstring); returns when the run ends or :meth:`stop` is called."""
        self.t_started_wall = time.time()
        self._anchor()
        self.publish_state()
        next_state = time.perf_counter() + self.state_period
        try:
            while not self._stop.is_set():
                now = time.perf_counter()
                singles = 0
                timeout = 0.0
                if self.finished:
                    timeout = 0.5
                elif self.paused:
                    timeout = 0.1
                else:
                    due = self.pacing["anchor_wall"] + (self.loop.t + self.dt - self.pacing["anchor_sim"]) / self.speed
                    timeout = max(0.0, due - now)
                try:
                    name, kw = self._commands.get(timeout=timeout) if timeout > 0 else self._commands.get_nowait()
                    singles += self._apply(name, kw)
                    while True:
                        name, kw = self._commands.get_nowait()
                        singles += self._apply(name, kw)
                except queue.Empty:
                    pass
                if self._stop.is_set():
                    break
                n = 0
                if not self.finished:
                    if self.paused:
                        for _ in range(singles):
                            if not self._step_once():
                                break
                            n += 1
                    else:
                        now = time.perf_counter()
                        target = self.pacing["anchor_sim"] + self.speed * (now - self.pacing["anchor_wall"])
                        while n < MAX_BURST and self.loop.t + self.dt <= target + 1e-9:
                            if not self._step_once():
                                break
                            n += 1
                        lag = target - self.loop.t
                        self.pacing["max_lag_s"] = max(self.pacing["max_lag_s"], lag if n == MAX_BURST else 0.0)
                now = time.perf_counter()
                if n and now >= next_state or (singles and n):
                    self.publish_state()
                    next_state = now + self.state_period
                elif now >= next_state + self.state_period and (self.paused or self.finished):
                    self.publish_state()          # keep-alive while nothing moves (viewer counts, helm)
                    next_state = now + self.state_period
        except Exception as exc:  # noqa: BLE001 - reported to the page and the log; the server stays up
            self.error = f"{type(exc).__name__}: {exc}"
            _log.exception("live loop stopped at t = %.2f s", self.loop.t)
            self._finish()
        if not self.finished:
            self._finish()

    def _step_once(self) -> bool:
        """One loop step plus its events; False when the run is over."""
        if self.loop.k >= self.n_steps:
            self._finish()
            return False
        try:
            self.loop.step()
        except Exception as exc:  # noqa: BLE001
            self.error = f"step {self.loop.k} (t = {self.loop.t:.3f} s): {type(exc).__name__}: {exc}"
            _log.error("live loop: %s", self.error)
            self._finish()
            return False
        self._collect()
        if self.loop.k >= self.n_steps:
            self._finish()
            return False
        return True

    def _finish(self) -> None:
        if self.finished:
            return
        self.finished = True
        self.pacing["wall_run_s"] = time.perf_counter() - self.pacing["anchor_wall"]
        self._roc_event(self.loop.t, "run_ended", error=self.error)
        self.publish_state()
        for fn in self.on_finish:
            try:
                fn(self)
            except Exception:  # noqa: BLE001 - an output that fails must not take the server down
                _log.exception("live ROC: writing the run's outputs failed")

    def all_events(self) -> list:
        """Every event so far (supervisor, arbiter, alert, page), by time."""
        evs = list(self.alert.events) + list(self.supervisor.events) + list(self.arbiter.events) + list(
            self.roc_events)
        return sorted(evs, key=lambda e: e["t"])

    def _collect(self) -> None:
        """Publish the loop's new events, alarms, the frozen plan and gate changes after one step."""
        sup, arb = self.supervisor, self.arbiter
        new = []
        for key, evs in (("alert", getattr(self.alert.base, "events", ())), ("supervisor", sup.events),
                         ("arbiter", arb.events)):
            seen = self._seen[key]
            if len(evs) > seen:           # the lists only grow
                new.extend(evs[seen:])
                self._seen[key] = len(evs)
        if new:
            new.sort(key=lambda e: e["t"])
            self._publish_events(new)
        p = sup.perception
        new_plan = p is not None and self._plan_sent is not p
        if new_plan:
            self._plan_sent = p
            if self.sink is not None:
                self.sink.plan(self.plan_message())
        self.bev.take(self.loop.t, sup, self.loop.plant_out["x"], force=new_plan)
        status = arb.gate.status
        if status != self._gate_status:
            prev, self._gate_status = self._gate_status, status
            if status in (ad.GateStatus.STALE, ad.GateStatus.INVALID) and prev == ad.GateStatus.ACTIVE:
                self._add_alarm(self.loop.t, "warning", "Joystick signal lost",
                                f"stick {status}: counted as hands-off")

    def _publish_events(self, events) -> None:
        clean = list(events)
        for e in clean:
            a = alarm_for_event(e)
            if a is not None:
                self._add_alarm(e["t"], *a, publish=False)
        if self.sink is not None:
            self.sink.events(jsonable(clean))
            if any(alarm_for_event(e) for e in clean):
                self.sink.alarms([dict(x) for x in self.alarms])
        if any(e["event"] in ("alert", "decision", "override_started", "full_override", "released",
                              "autonomy_resumed", "fallback_started", "alert_raised_by_operator",
                              "alert_cleared_by_operator", "alert_cleared", "hold_at_release") for e in clean):
            self.publish_state()    # the banner follows the event at once

    def _add_alarm(self, t, severity, title, text, publish=True) -> None:
        self.alarms.append({"id": len(self.alarms) + 1, "t": float(t), "tw": _now_ms(), "severity": severity,
                            "title": title, "text": text, "acked": False})
        if publish and self.sink is not None:
            self.sink.alarms([dict(x) for x in self.alarms])

    # ------------------------------------------------------------------ snapshots
    def plan_message(self) -> dict:
        """The frozen candidates of the (latest) alert frame for the map."""
        p = self.supervisor.perception
        if p is None:
            return {"type": "plan", "candidates": []}
        cands = [{"id": int(cid), "path": np.round(np.asarray(poly), 3).tolist()}
                 for cid, poly in sorted(p.plan.paths.items())]
        return {"type": "plan", "t_alert": float(p.t_alert), "K": int(p.candidates.K), "candidates": cands,
                "station_point": np.asarray(p.plan.station_point).tolist(),
                "pose_at_alert": np.asarray(p.plan.pose_at_alert).tolist(),
                "selector": str(p.decision.selector)}

    def snapshot(self) -> dict:
        """The state message of the last logged step (module docstring)."""
        log = self.loop.log
        sup = self.supervisor
        base = {"type": "state", "tw": _now_ms(), "paused": self.paused, "finished": self.finished,
                "speed": self.speed, "error": self.error, "duration_s": self.n_steps * self.dt,
                "manual_alert": self.alert.manual, "selector": self.selector_label()}
        if log.n == 0:
            x = self.loop.plant_out["x"]
            base.update({"t": 0.0, "k": 0, "x": [float(v) for v in x], "mode": "AUTONOMY", "alpha": 0.0,
                         "human_weight": 0.0, "autonomy_weight": 1.0, "joystick_active": False,
                         "order": "voyage", "order_text": ORDER_TEXT["voyage"], "alert_active": False,
                         "tau_h": [0.0, 0.0, 0.0], "tau_d": [0.0, 0.0, 0.0], "gate": self.arbiter.gate.status,
                         "t_decision": None, "decided": False, "choice_id": None, "drift_s": 0.0})
            return base
        row = log.table[log.n - 1]
        ix = log.index

        def col(name):
            return float(row[ix[name]])

        order = ORDER_NAMES[int(col("order"))]
        d = sup.perception.decision if (sup.perception is not None and sup.decided) else None
        now = time.perf_counter()
        drift = 0.0
        if not (self.paused or self.finished) and self.pacing["anchor_wall"] is not None:
            drift = (self.loop.t - self.pacing["anchor_sim"]) - self.speed * (now - self.pacing["anchor_wall"])
        text = ORDER_TEXT[order]
        if order == "fallback_path" and d is not None:
            text = f"fallback path {int(d.choice_id)} at {sup.fallback_speed_m_s / KNOT:.2g} kn"
        base.update({
            "t": col("t"), "k": int(log.n - 1),
            "x": [col("north"), col("east"), col("psi"), col("u"), col("v"), col("r")],
            "mode": MODE_NAMES[int(col("hmi_mode"))], "alpha": col("alpha"),
            "human_weight": col("human_weight"), "autonomy_weight": col("autonomy_weight"),
            "joystick_active": col("joystick_active") > 0.5, "order": order, "order_text": text,
            "alert_active": col("alert_active") > 0.5,
            "tau_h": [col("tau_h_x"), col("tau_h_y"), col("tau_h_n")],
            "tau_d": [col("tau_d_x"), col("tau_d_y"), col("tau_d_n")],
            "gate": self.arbiter.gate.status,
            "t_decision": sup.t_decision if sup.t_alert is not None else None, "decided": bool(sup.decided),
            "choice_id": None if d is None else int(d.choice_id), "drift_s": float(drift)})
        return base

    def selector_label(self) -> dict:
        """Which selector decides, said as the outputs say it (an offline selector is always named)."""
        sel = self.setup.selector
        if sel.vlm_url:
            return {"kind": "vlm", "name": f"VLM {sel.model}", "detail": sel.vlm_url}
        return {"kind": "offline", "name": sel.name,
                "detail": "offline selector (ground-truth oracle of the simulation)" if sel.name.startswith("oracle")
                else "offline selector (geometry baseline)"}

    def static_info(self) -> dict:
        """What the map and the banner need once: scene geometry, voyage plan, dock, vessel, blend, selector."""
        return static_info(self.setup, speed=self.speed, selector=self.selector_label())

    def track(self, every_s: float = 0.5) -> list:
        """The track so far as ``[t, N, E, mode]`` rows every ``every_s`` [s] (for a viewer that joins late)."""
        log = self.loop.log
        n = log.n
        if n == 0:
            return []
        step = max(1, int(round(every_s / self.dt)))
        idx = list(range(0, n, step)) + ([n - 1] if (n - 1) % step else [])
        t, N, E, m = log["t"], log["north"], log["east"], log["hmi_mode"]
        return [[round(float(t[i]), 3), round(float(N[i]), 3), round(float(E[i]), 3), MODE_NAMES[int(m[i])]]
                for i in idx]

    def hello(self) -> dict:
        """The first message to a viewer: static info, every event and alarm so far, the plan, the track."""
        return {"mode": "live", "static": self.static_info(), "events": jsonable(self.all_events()),
                "alarms": [dict(a) for a in self.alarms], "plan": self.plan_message(), "track": self.track()}

    def publish_state(self) -> None:
        st = self.snapshot()
        self._last_state = st
        if self.sink is not None:
            self.sink.state(st)

    @property
    def last_state(self) -> dict:
        return self._last_state if self._last_state is not None else self.snapshot()


def scene_geometry(scene) -> dict:
    """The scene's quays, piers, boats, buoys and hazards for the map (plain lists, {n} [m])."""
    if scene is None:
        return {"scene_name": "", "quays": [], "piers": [], "boats": [], "buoys": [], "hazards": [],
                "avoid_radius_m": None}
    return jsonable({
        "scene_name": getattr(scene, "name", ""),
        "quays": [np.asarray(q.polygon, dtype=float) for q in scene.quays],
        "piers": [{"start": p.start, "end": p.end, "width_m": p.width_m} for p in scene.piers],
        "boats": [{"position": b.position, "heading": b.heading, "length_m": b.length_m, "beam_m": b.beam_m}
                  for b in scene.boats],
        "buoys": [{"position": b.position, "radius_m": b.radius_m} for b in scene.buoys],
        "hazards": [{"kind": getattr(h.kind, "value", str(h.kind)), "position": h.position, "size_m": h.size_m}
                    for h in scene.hazards],
        "avoid_radius_m": scene.ground_truth.avoid_radius_m})


def static_info(setup, speed: float = 1.0, selector: Optional[dict] = None) -> dict:
    """Scene geometry for the map (quays, piers, boats, buoys, hazards), voyage plan, dock, vessel, blend."""
    scene = setup.scene
    hull = setup.scenario.params().hull
    dock = setup.operator.get("dock") if isinstance(setup.operator, dict) else None
    blend = setup.blend
    return jsonable({
        "scenario": setup.scenario.name, "description": getattr(setup.scenario, "description", ""),
        "source": setup.source, "scene_path": setup.scene_path,
        "dt_s": setup.scenario.dt_s, "duration_s": setup.scenario.duration_s, "speed": speed,
        "voyage_plan": np.asarray(setup.scenario.path.waypoints, dtype=float),
        **scene_geometry(scene),
        "dock": dock, "vessel": {"length_m": hull.length_m, "beam_m": hull.beam_m},
        "blend": {"transition_time_s": blend.transition_time_s, "threshold": blend.threshold,
                  "joystick_timeout_s": blend.joystick_timeout_s},
        "latency_s": setup.supervisor.latency_s, "selector": selector,
        "mode_codes": {m.value: c for m, c in ad.MODE_CODES.items()},
    })
