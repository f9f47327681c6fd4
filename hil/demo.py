"""The closed alert -> fallback -> override run (``semantic-lookout demo``, ``make demo``).

:class:`HmiClosedLoop` is the project's :class:`hil.closed_loop.ClosedLoop`
with three stages extended (the loop itself is not re-implemented):

- ``control``: reads the operator input and gates it
  (:class:`hil.hmi.JoystickGate`), steps the :class:`hil.supervisor.Supervisor`
  (alert, perception, one decision, orders) and applies a new order to the
  motion controller (``set_path`` / ``set_station``), then runs the motion
  controller as usual (tau_m);
- ``arbitrate``: the override blend (:class:`hil.hmi.Arbiter`), tau_d;
  while the operator has any authority (joystick active or alpha > 0) the
  allocation runs in ``dp`` mode (free azimuths), so a sideways or turning
  demand of the operator can be delivered;
- extra log columns: ``alpha``, the HMI ``mode`` code, ``tau_h_*``,
  ``joystick_active``, the weights, the supervisor's order and the alert flag.

In ``log.csv`` the motion controller's column ``mode`` (path following /
station keeping) is written as ``motion_mode`` and ``mode`` is the HMI mode
(codes :data:`MODE_CODES`): 0 AUTONOMY, 1 FALLBACK, 2 SHARED, 3 MANUAL.

The demo scenario is a closed-loop scenario (:mod:`hil.scenario`) with extra
top-level sections, loaded here and removed before the rest goes to
:meth:`hil.scenario.Scenario.from_dict` (so every key is checked once)::

    scene: scenes/harbour_demo_fire.yaml   # relative to the scenario file
    alert: {time_s: 48.0, clear_s: null}   # or source: monitor with captions: [{time_s, text}]
    selector: {name: oracle}               # or vlm_url/model (see the CLI)
    supervisor: {latency_s: 8.0, segmentation: classical, replan_period_s: null, replan_margin: 0.1}
    candidates: {model: straight}             # or dynamics [, turn_primitives_deg: [-60, -30, 30, 60]]
    blend: {transition_time_s: 3.0, threshold: 0.05, joystick_timeout_s: 0.5}
    operator: {model: dock, start_s: 92.0, dock: [N, E], ...}
    roc: {width: 1280, gif_width: 640, frame_s: 1.2}
"""
from __future__ import annotations

import copy
import dataclasses
import json
import math
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from typing import Optional

import numpy as np

from hil.closed_loop import ClosedLoop, ClosedLoopError
from hil.hmi import (Arbiter, BlendConfig, DockingOperator, Mode, NullInput, ScriptedProfile,
                     UdpJoystick)
from hil.log import INT_COLUMNS, Log, summarize
from hil.scenario import Scenario
from hil.supervisor import ORDER_CODE as ORDER_CODES
from hil.supervisor import Order, Supervisor, SupervisorConfig
from vessel_model.config import ConfigError, as_array, as_float, load_yaml, reject_unknown
from vessel_model.files import atomic_write_text

__all__ = ["MODE_CODES", "ORDER_CODES", "HMI_COLUMNS", "HmiClosedLoop", "DemoSetup", "load_demo", "run_demo",
           "transient_runs", "REQUIRED_EVENTS"]

MODE_CODES = {Mode.AUTONOMY: 0, Mode.FALLBACK: 1, Mode.SHARED: 2, Mode.MANUAL: 3}
HMI_COLUMNS = ("alpha", "hmi_mode", "tau_h_x", "tau_h_y", "tau_h_n", "joystick_active", "human_weight",
               "autonomy_weight", "order", "alert_active")
#: log.csv header renames (in-memory name -> file name)
CSV_RENAME = {"mode": "motion_mode", "hmi_mode": "mode"}
REQUIRED_EVENTS = ("alert", "decision", "fallback_started", "override_started", "full_override", "released",
                   "autonomy_resumed")
DEMO_KEYS = ("scene", "alert", "selector", "supervisor", "blend", "operator", "roc", "candidates")


class HmiClosedLoop(ClosedLoop):
    """Closed loop with operator input, supervisor and override blend (module docstring).

    Parameters
    ----------
    scenario : Scenario
    arbiter : Arbiter
    operator : object with ``read(t, x)``, optional
        Operator input (None: nobody at the joystick).
    supervisor : Supervisor, optional
        None: no alert handling (the voyage plan only; used for transients).
    alert : callable ``(t, x) -> bool``, optional
        The raw anomaly flag at time ``t`` with the true state ``x``; default never.
    params, design, allocator
        As for :class:`ClosedLoop`.
    """

    extra_columns = HMI_COLUMNS

    def __init__(self, scenario: Scenario, arbiter: Arbiter, operator=None, supervisor: Supervisor | None = None,
                 alert=None, params=None, design=None, allocator=None):
        super().__init__(scenario, params=params, design=design, allocator=allocator)
        self.log = Log(self.columns, scenario.n_steps,
                       int_columns=set(INT_COLUMNS) | {"hmi_mode", "joystick_active", "order", "alert_active"})
        self.arbiter = arbiter
        self.operator = operator if operator is not None else NullInput()
        self.supervisor = supervisor
        self.alert = alert if alert is not None else (lambda t, x=None: False)
        self._gated = (False, np.zeros(3), "silent")
        self._sup = {"alert_active": False, "order": Order.VOYAGE}
        self._hmi = None

    def control(self, t: float, nav: dict) -> dict:
        x = self.plant_out["x"]
        sample = self.operator.read(t, x)
        self._gated = self.arbiter.gate.step(t, sample)
        alert = bool(self.alert(t, x))
        if self.supervisor is not None:
            sup = self.supervisor.step(t, self.dt, {
                "alert": alert, "pose": nav["eta"], "pose_true": x[:3], "nu": nav["nu"], "mode": self.arbiter.modes.mode,
                "blend_phase": None if self._hmi is None else self._hmi["phase"],
                "joystick_active": self._gated[0]})
            if sup["order_changed"]:
                if sup["path"] is not None:
                    self.motion.set_path(sup["path"])
                else:
                    st = sup["station"]
                    self.motion.set_station(st[:2], float(st[2]), eta=nav["eta"], nu=nav["nu"])
        else:
            sup = {"alert_active": alert, "order": Order.VOYAGE}
        self._sup = sup
        # the motion controller is told who commands (held integrals, re-seed at the hand-back)
        return self.motion.step(t, self.dt, {"eta": nav["eta"], "nu": nav["nu"],
                                             "authority": self.arbiter.authority(t, self._gated[0])})

    def arbitrate(self, t: float, tau_m, ctx: dict):
        out = self.arbiter.step(t, self.dt, {"tau_m": tau_m, "gated": self._gated,
                                             "alert_active": self._sup["alert_active"]})
        if out["joystick_active"] or out["alpha"] > 0.0:
            # the operator has authority: free azimuths so any demanded wrench can be delivered
            ctx["control"]["alloc_mode"] = "dp"
        ctx["hmi"] = out
        self._hmi = out
        return out["tau_d"]

    def extra_values(self, ctx: dict):
        h = ctx["hmi"]
        th = h["tau_h"]
        if type(th) is np.ndarray:
            th = th.tolist()     # the same numbers as float(th[i])
        sup = self._sup
        return (h["alpha"], MODE_CODES[h["mode"]], float(th[0]), float(th[1]), float(th[2]),
                1.0 if h["joystick_active"] else 0.0, h["human_weight"], h["autonomy_weight"],
                float(ORDER_CODES[sup["order"]]), 1.0 if sup["alert_active"] else 0.0)

    def csv_text(self) -> str:
        """``log.csv`` text with the header renames of :data:`CSV_RENAME`."""
        text = self.log.to_csv_text()
        header, rest = text.split("\n", 1)
        cols = [CSV_RENAME.get(c, c) for c in header.split(",")]
        return ",".join(cols) + "\n" + rest


# --------------------------------------------------------------------------- configuration

@dataclass(frozen=True)
class AlertConfig:
    """The anomaly flag.

    ``source: scripted``: raised at ``time_s``, cleared at ``clear_s`` (None:
    never) [s]. ``source: monitor``: the fast anomaly monitor
    (:mod:`lookout.anomaly`) scores one caption of the view at each of
    ``captions`` (``(time_s, text)``; with a VLM the text is replaced by the
    VLM's caption of the rendered view at that moment) and the first
    anomalous caption raises the alert; ``embedder`` names the text embedder.
    """

    time_s: float
    clear_s: Optional[float] = None
    source: str = "scripted"
    captions: tuple = ()
    embedder: str = "minilm"

    def __call__(self, t: float, x=None) -> bool:
        return t >= self.time_s - 1e-9 and (self.clear_s is None or t < self.clear_s - 1e-9)


class MonitorAlert:
    """Alert from the fast anomaly monitor on captions of the view (a stateful callable ``(t, x) -> bool``).

    Parameters
    ----------
    config : AlertConfig
        ``source: monitor`` with its captions.
    monitor : lookout.anomaly.AnomalyMonitor
    captioner : object with ``caption(image) -> Caption``, optional
        A VLM captioner; the scripted texts are used without one.
    scene : Scene, optional
        Rendered at the true pose for the captioner.
    """

    def __init__(self, config: AlertConfig, monitor, captioner=None, scene=None):
        self.config = config
        self.monitor = monitor
        self.captioner = captioner
        self.scene = scene
        self.t_alert: Optional[float] = None
        self.events: list[dict] = []
        self._next = 0

    def _text(self, k, x):
        text = self.config.captions[k][1]
        if self.captioner is None or x is None:
            return text, "scripted"
        from lookout.scenes import render_scene
        cap = self.captioner.caption(render_scene(self.scene, np.asarray(x[:3], dtype=float)).image)
        got = getattr(cap, "text", None)
        return (got, "vlm") if got else (text, f"scripted (captioner: {getattr(cap, 'error', 'no caption')})")

    def __call__(self, t: float, x=None) -> bool:
        caps = self.config.captions
        while self._next < len(caps) and t >= caps[self._next][0] - 1e-9:
            text, origin = self._text(self._next, x)
            sc = self.monitor.score(text)
            self.events.append({"t": float(t), "event": "monitor_caption", "caption": text, "origin": origin,
                                "score": float(sc.score), "threshold": float(sc.threshold),
                                "anomalous": bool(sc.anomalous)})
            if sc.anomalous and self.t_alert is None:
                self.t_alert = float(t)
            self._next += 1
        return self.t_alert is not None and (self.config.clear_s is None or t < self.config.clear_s - 1e-9)


@dataclass(frozen=True)
class SelectorConfig:
    """Which selector decides: an offline name, or a VLM at ``vlm_url`` with ``model``.

    ``request_options``: provider fields added to every request body of the
    VLM (and of its captions), e.g. ``{reasoning_effort: low}``; recorded in
    the decision. The fields the selector sets itself are refused.
    """

    name: str = "oracle"
    vlm_url: Optional[str] = None
    model: Optional[str] = None
    votes: int = 1
    timeout_s: float = 30.0
    request_options: dict = field(default_factory=dict)

    def __post_init__(self):
        from lookout.selector.client import check_base_url, check_request_options
        from vessel_model.limits import MAX_DEADLINE_S, MAX_VOTES

        object.__setattr__(self, "request_options", check_request_options(self.request_options,
                                                                          "request_options"))

        if self.vlm_url is not None:
            check_base_url(self.vlm_url)
        if not 1 <= self.votes <= MAX_VOTES:
            raise ValueError(f"votes: expected an integer 1..{MAX_VOTES}, got {self.votes!r}")
        if not (isinstance(self.timeout_s, (int, float)) and 0 < self.timeout_s <= MAX_DEADLINE_S):
            raise ValueError(f"timeout_s: expected a deadline in (0, {MAX_DEADLINE_S:g}] s, got {self.timeout_s!r}")


@dataclass(frozen=True)
class RocConfig:
    """ROC view output: frame width [px] of the PNGs and of the GIF, seconds per GIF frame."""

    width: int = 1280
    gif_width: int = 640
    frame_s: float = 1.2

    def __post_init__(self):
        # 320..3840 px: the banner and the numbered markers stay legible, a frame stays < 50 MB
        if not 320 <= self.width <= 3840:
            raise ValueError(f"width: expected 320..3840 px, got {self.width!r}")
        if not 160 <= self.gif_width <= self.width:
            raise ValueError(f"gif_width: expected 160 px .. width ({self.width}), got {self.gif_width!r}")
        if not (0.05 <= self.frame_s <= 10.0):
            raise ValueError(f"frame_s: expected 0.05..10 s per GIF frame, got {self.frame_s!r}")


@dataclass
class DemoSetup:
    """Everything a demo run needs (from :func:`load_demo`)."""

    scenario: Scenario
    scene: object
    scene_path: str
    alert: AlertConfig
    selector: SelectorConfig
    supervisor: SupervisorConfig
    blend: BlendConfig
    operator: dict
    roc: RocConfig = field(default_factory=RocConfig)
    candidates: dict = field(default_factory=dict)
    source: str = "<memory>"


_OPERATOR_MODELS = ("dock", "scripted", "udp", "joystick", "none")
_DOCK_KEYS = ("model", "start_s", "dock", "release_s", "approach_speed_m_s", "slow_radius_m", "release_radius_m",
              "release_speed_m_s", "velocity_gain", "heading_gain", "yaw_rate_gain", "max_deflection")


def _section(data, key, src):
    value = data.get(key) or {}
    if not isinstance(value, dict):
        raise ConfigError(src, key, f"expected a mapping, got {value!r}")
    return value


def _parse_operator(d, src):
    model = d.get("model", "none")
    if model not in _OPERATOR_MODELS:
        raise ConfigError(src, "operator.model", f"expected one of {list(_OPERATOR_MODELS)}, got {model!r}")
    if model == "dock":
        reject_unknown(d, _DOCK_KEYS, src, "operator.")
        if "start_s" not in d or "dock" not in d:
            raise ConfigError(src, "operator.start_s" if "start_s" not in d else "operator.dock",
                              "missing required field (the dock operator needs start_s and dock)")
        out = {"model": "dock", "dock": as_array(d["dock"], "operator.dock", (2,), src)}
        for k in _DOCK_KEYS[3:] + ("start_s",):
            if k in d:
                out[k] = as_float(d[k], f"operator.{k}", src, min_value=0.0)
        return out
    if model == "scripted":
        reject_unknown(d, ("model", "segments"), src, "operator.")
        return {"model": "scripted", "profile": ScriptedProfile.from_list(d.get("segments", []), src)}
    if model == "udp":
        reject_unknown(d, ("model", "host", "port"), src, "operator.")
        host = d.get("host", "127.0.0.1")
        port = d.get("port", 0)
        if not isinstance(host, str) or isinstance(port, bool) or not isinstance(port, int) or not 0 <= port < 65536:
            raise ConfigError(src, "operator.port", f"expected a host string and a port 0..65535, got {host!r}:{port!r}")
        return {"model": "udp", "host": host, "port": port}
    if model == "joystick":
        reject_unknown(d, ("model", "device_index"), src, "operator.")
        return {"model": "joystick", "device_index": int(d.get("device_index", 0))}
    reject_unknown(d, ("model",), src, "operator.")
    return {"model": "none"}


def _parse_alert(a, src, duration_s) -> AlertConfig:
    reject_unknown(a, ("source", "time_s", "clear_s", "captions", "embedder"), src, "alert.")
    source = a.get("source", "scripted")
    if source not in ("scripted", "monitor"):
        raise ConfigError(src, "alert.source", f"expected 'scripted' or 'monitor', got {source!r}")
    clear = as_float(a.get("clear_s"), "alert.clear_s", src, allow_none=True)
    if source == "scripted":
        if "time_s" not in a:
            raise ConfigError(src, "alert.time_s", "missing required field")
        for k in ("captions", "embedder"):
            if k in a:
                raise ConfigError(src, f"alert.{k}", "only with source: monitor")
        t_alert = as_float(a["time_s"], "alert.time_s", src, min_value=0.0, max_value=duration_s)
        if clear is not None and clear <= t_alert:
            raise ConfigError(src, "alert.clear_s", f"expected a time after alert.time_s = {t_alert}, got {clear}")
        return AlertConfig(t_alert, clear)
    items = a.get("captions")
    if not isinstance(items, list) or not items:
        raise ConfigError(src, "alert.captions", "expected a non-empty list of {time_s, text}")
    caps = []
    for i, it in enumerate(items):
        key = f"alert.captions[{i}]"
        if not isinstance(it, dict):
            raise ConfigError(src, key, f"expected a mapping, got {it!r}")
        reject_unknown(it, ("time_s", "text"), src, key + ".")
        ts = as_float(it.get("time_s"), key + ".time_s", src, min_value=0.0, max_value=duration_s)
        text = it.get("text")
        if not isinstance(text, str) or not text.strip():
            raise ConfigError(src, key + ".text", f"expected a caption sentence, got {text!r}")
        caps.append((ts, text.strip()))
    caps.sort()
    emb = a.get("embedder", "minilm")
    if not isinstance(emb, str):
        raise ConfigError(src, "alert.embedder", f"expected an embedder name, got {emb!r}")
    return AlertConfig(time_s=caps[0][0], clear_s=clear, source="monitor", captions=tuple(caps), embedder=emb)


def make_alert(setup: "DemoSetup"):
    """The alert callable of a setup (scripted flag or the fast monitor)."""
    cfg = setup.alert
    if cfg.source == "scripted":
        return cfg
    from lookout.anomaly import NOMINAL_CAPTIONS, AnomalyMonitor, calibrate, get_embedder, read_captions
    try:
        embedder = get_embedder(cfg.embedder)
    except Exception as exc:
        raise ConfigError(setup.source, "alert.embedder", f"embedder {cfg.embedder!r} unavailable: {exc}") from None
    monitor = AnomalyMonitor(calibrate(read_captions(NOMINAL_CAPTIONS), embedder), embedder)
    captioner = None
    if setup.selector.vlm_url:
        from lookout.anomaly import Captioner
        captioner = Captioner(setup.selector.vlm_url, setup.selector.model, timeout_s=setup.selector.timeout_s,
                              request_options=setup.selector.request_options)
    return MonitorAlert(cfg, monitor, captioner, setup.scene)


def load_demo(path, data=None) -> DemoSetup:
    """Load a demo scenario (strict; errors name the file and the key).

    ``data``: the scenario mapping itself (e.g. a campaign case); ``path`` then only names it in errors
    and anchors relative file references.
    """
    from lookout.scenes import load_scene

    src = str(path)
    data = load_yaml(path) if data is None else copy.deepcopy(dict(data))
    mine = {k: data.pop(k) for k in DEMO_KEYS if k in data}
    scenario = Scenario.from_dict(data, source=path)
    if scenario.path is None:
        raise ConfigError(src, "control.mode", "the demo needs a voyage plan: expected mode 'path'")
    scene_ref = mine.get("scene")
    if not isinstance(scene_ref, str):
        raise ConfigError(src, "scene", f"expected a scene file name (relative to this file), got {scene_ref!r}")
    sp = FilePath(scene_ref)
    if not sp.is_absolute():
        sp = FilePath(path).parent / sp
    if not sp.is_file():
        raise ConfigError(src, "scene", f"scene file {sp} not found")
    scene = load_scene(sp)
    alert = _parse_alert(_section(mine, "alert", src), src, scenario.duration_s)
    from vessel_model.config import from_mapping
    sel = from_mapping(SelectorConfig, _section(mine, "selector", src), src, "selector.")
    sup = SupervisorConfig.from_dict(_section(mine, "supervisor", src), src)
    blend = BlendConfig.from_dict(_section(mine, "blend", src), src, "blend.")
    roc = from_mapping(RocConfig, _section(mine, "roc", src), src, "roc.")
    op = _parse_operator(_section(mine, "operator", src), src)
    cand = _section(mine, "candidates", src)
    _check_candidates(cand, sup, src)
    return DemoSetup(scenario=scenario, scene=scene, scene_path=str(sp), alert=alert,
                     selector=sel, supervisor=sup, blend=blend, operator=op, roc=roc, candidates=dict(cand),
                     source=src)


def _check_candidates(cand: dict, sup: SupervisorConfig, src) -> None:
    """The ``candidates`` section: fields of :class:`lookout.candidates.CandidateParams` (errors name the key)."""
    from lookout.candidates import CANDIDATE_MODELS, CandidateParams
    model = cand.get("model", "straight")
    if model not in CANDIDATE_MODELS:
        raise ConfigError(src, "candidates.model", f"expected one of {list(CANDIDATE_MODELS)}, got {model!r}")
    try:
        CandidateParams.from_kwargs(**cand)
    except TypeError as exc:
        raise ConfigError(src, "candidates", str(exc)) from None
    except ValueError as exc:
        key = str(exc).split(":", 1)[0] if ":" in str(exc) else ""
        raise ConfigError(src, f"candidates.{key}" if key.isidentifier() else "candidates", str(exc)) from None
    from lookout.candidate_set import MAX_CANDIDATES
    k = cand.get("k", 15)
    if isinstance(k, int) and not isinstance(k, bool) and k > MAX_CANDIDATES:
        raise ConfigError(src, "candidates.k", f"expected at most {MAX_CANDIDATES} (the ids the overlay numbers "
                                               f"legibly), got {k}")
    if cand.get("turn_primitives_deg") and sup.replan_period_s is None:
        raise ConfigError(src, "candidates.turn_primitives_deg",
                          "turn-to-look primitives need the re-decision on (supervisor.replan_period_s)")


def make_operator(op: dict, full_scale):
    """Operator input object for a parsed ``operator`` section."""
    m = op["model"]
    if m == "dock":
        kw = {k: v for k, v in op.items() if k not in ("model", "dock")}
        return DockingOperator(dock=np.asarray(op["dock"], dtype=float), full_scale=np.asarray(full_scale), **kw)
    if m == "scripted":
        return op["profile"]
    if m == "udp":
        return UdpJoystick(full_scale, host=op["host"], port=op["port"])
    if m == "joystick":
        from hil.hmi.joystick import PygameJoystick
        return PygameJoystick(full_scale, device_index=op["device_index"])
    return NullInput()


def make_selector(cfg: SelectorConfig):
    """An injected selector object for the supervisor, or None (the supervisor builds the named one)."""
    from lookout.selector import get_selector
    if cfg.vlm_url:
        if not cfg.model:
            raise ConfigError("selector", "model", "a VLM selector needs a model name (--model)")
        return get_selector("vlm", base_url=cfg.vlm_url, model=cfg.model, votes=cfg.votes, timeout_s=cfg.timeout_s,
                            request_options=cfg.request_options)
    if cfg.name in ("oracle", "oracle-safe"):
        return None  # needs the scene's ground truth at the alert pose: built by the supervisor
    try:
        return get_selector(cfg.name)
    except ValueError as exc:
        raise ConfigError("selector", "name", str(exc)) from None


# --------------------------------------------------------------------------- run

def _merge_events(sup_events, arb_events) -> list:
    evs = sorted(list(sup_events) + list(arb_events), key=lambda e: e["t"])
    return [{k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in e.items()} for e in evs]


def _event_order_ok(events) -> bool:
    names = [e["event"] for e in events]
    pos = []
    for req in REQUIRED_EVENTS:
        if req not in names:
            return False
        pos.append(names.index(req))
    return pos == sorted(pos)


def _jsonable(o):
    if isinstance(o, dict):
        return {str(k): _jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return _jsonable(o.tolist())
    if isinstance(o, (np.floating, float)):
        v = float(o)
        return v if math.isfinite(v) else None
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.bool_,)):
        return bool(o)
    if hasattr(o, "value") and not isinstance(o, (str, int, float, bool)):
        return o.value
    return o


def _write_json(path, obj) -> None:
    atomic_write_text(path, json.dumps(_jsonable(obj), indent=2, allow_nan=False) + "\n")


def check_decision_in_run(setup: DemoSetup) -> None:
    """A scripted alert and a modelled latency must put the decision inside the run (else ConfigError).

    Otherwise the run would end while the selector "thinks", and nothing it chose is ever enacted.
    """
    lat = setup.supervisor.latency_s
    if setup.alert.source == "scripted" and lat is not None:
        t_dec = setup.alert.time_s + lat
        if t_dec >= setup.scenario.duration_s:
            raise ConfigError(setup.source, "supervisor.latency_s",
                              f"the decision would come at t = {t_dec:g} s (alert.time_s {setup.alert.time_s:g} s + "
                              f"latency {lat:g} s), not before the run ends (duration_s = "
                              f"{setup.scenario.duration_s:g} s); expected a shorter latency or a longer run")


def run_demo(setup: DemoSetup, out_dir, progress: bool = True, frames: bool = True, plots: bool = True) -> dict:
    """Run the closed demo and write every output into ``out_dir``; returns the summary.

    ``out_dir`` None writes no file (the lean path of campaign cases); ``plots`` False skips the map and
    HMI plots, ``frames`` False the ROC frames and GIF.
    """
    import time

    out = None if out_dir is None else FilePath(out_dir)
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
    check_decision_in_run(setup)
    t_wall = time.perf_counter()
    params = setup.scenario.params()
    arbiter = Arbiter(setup.blend, params)
    operator = make_operator(setup.operator, arbiter.full_scale)
    selector = make_selector(setup.selector)
    voyage = setup.scenario.path
    plan_before = np.array(voyage.waypoints, dtype=float).tolist()
    supervisor = Supervisor(setup.scene, voyage, selector=selector, selector_name=setup.selector.name,
                            config=setup.supervisor, params=params, candidate_params=setup.candidates)
    alert = make_alert(setup)
    loop = HmiClosedLoop(setup.scenario, arbiter, operator=operator, supervisor=supervisor, alert=alert,
                         params=params)
    complete, error, cause = True, None, None
    try:
        loop.run(progress=progress)
    except ClosedLoopError as exc:
        complete, error, cause = False, str(exc), exc.__cause__
    finally:
        if hasattr(operator, "close"):
            operator.close()
    plan_after = np.array(voyage.waypoints, dtype=float).tolist()
    events = _merge_events(list(getattr(alert, "events", [])) + supervisor.events, arbiter.events)
    d = supervisor.perception.decision if supervisor.perception is not None else None
    if out is not None:
        atomic_write_text(out / "log.csv", loop.csv_text())
    ev_doc = {"events": events, "voyage_plan_before": plan_before, "voyage_plan_after": plan_after,
              "mode_transitions": arbiter.modes.to_list(),
              "mode_codes": {m.value: c for m, c in MODE_CODES.items()},
              "order_codes": {o.value: c for o, c in ORDER_CODES.items()}}
    if supervisor.perception is not None:
        ev_doc["fallback_plan"] = supervisor.perception.plan.to_dict()
        ev_doc["candidates_K"] = int(supervisor.perception.candidates.K)
    if out is not None:
        _write_json(out / "events.json", ev_doc)
    summary = summarize(loop.log, setup.scenario, params, wall_time_s=getattr(loop, "wall_time_s", 0.0),
                        complete=complete, error=error, n_thrusters=params.thrusters.n)
    summary.update(_demo_figures(loop, setup, events, d, plan_before, plan_after))
    written = {}
    try:
        from hil import roc_view
        if out is not None and plots:
            written = roc_view.write_demo_plots(out, loop, setup, supervisor, events)
        if out is not None and frames and supervisor.perception is not None:
            written.update(roc_view.write_roc_frames(out, loop, setup, supervisor, events))
    except Exception as exc:  # plots must never hide the run's results
        summary["plot_error"] = f"{type(exc).__name__}: {exc}"
    summary["outputs"] = {k: str(v) for k, v in written.items()}
    summary["demo_wall_time_s"] = float(time.perf_counter() - t_wall)
    summary["run_complete"] = bool(complete)
    summary["complete"] = bool(complete and summary.get("event_order_ok", False))
    if not summary["event_order_ok"] and complete:
        summary["incomplete_reason"] = "not every required event happened in order"
    if out is not None:
        _write_json(out / "summary.json", summary)
    if isinstance(cause, ConfigError):
        raise cause  # bad input met during the run (e.g. a scene the selector cannot use): exit 2
    return summary


def _demo_figures(loop, setup, events, decision, plan_before, plan_after) -> dict:
    log = loop.log
    T = setup.blend.transition_time_s
    a = log["alpha"]
    th = np.column_stack([log["tau_h_x"], log["tau_h_y"], log["tau_h_n"]])
    tm = np.column_stack([log["tau_m_x"], log["tau_m_y"], log["tau_m_n"]])
    td = np.column_stack([log["tau_d_x"], log["tau_d_y"], log["tau_d_n"]])
    blend_err = float(np.abs(td - ((1 - a)[:, None] * tm + (0.5 + 0.5 * a)[:, None] * th)).max()) if len(log) else 0.0
    active = log["joystick_active"] > 0.5
    wh = log["human_weight"]
    first = {}
    for e in events:
        first.setdefault(e["event"], e)
    out = {
        "transition_time_s": T,
        "blend": dataclasses.asdict(setup.blend),
        "selector": None if decision is None else str(decision.selector),
        "selector_request_options": None if decision is None else dict(decision.request_options),
        # only a decision the run reached (its event logged) is a choice; one still pending at the end is none
        "choice_id": None if decision is None or "decision" not in first else int(decision.choice_id),
        "decision_latency_s": first.get("decision", {}).get("latency_s"),
        "event_order_ok": _event_order_ok(events),
        "events": [e["event"] for e in events],
        "voyage_plan_unchanged": plan_before == plan_after,
        "blend_max_error": blend_err,
        "human_weight_min_when_active": float(wh[active].min()) if active.any() else None,
        "alpha_max_rate_per_s": float(np.abs(np.diff(a)).max() / loop.dt) if len(a) > 1 else 0.0,
        "mode_codes": {m.value: c for m, c in MODE_CODES.items()},
        "scene": setup.scene_path,
    }
    if "override_started" in first and "full_override" in first:
        out["time_to_full_override_s"] = first["full_override"]["t"] - first["override_started"]["t"]
    if "released" in first and "autonomy_resumed" in first:
        out["time_to_autonomy_after_release_s"] = first["autonomy_resumed"]["t"] - first["released"]["t"]
    # hazard standoff along the track
    hz = [np.asarray(h.position, dtype=float) for h in setup.scene.hazards]
    if hz and len(log):
        pts = np.column_stack([log["north"], log["east"]])
        dist = np.min([np.hypot(*(pts - h).T) for h in hz], axis=0)
        out["min_hazard_distance_m"] = float(dist.min())
        ta = first.get("alert", {}).get("t")
        if ta is not None:
            k = int(round(ta / loop.dt))
            out["hazard_distance_at_alert_m"] = float(dist[min(k, len(dist) - 1)])
        out.update(_fallback_figures(loop, first, dist))
        out.update(_relief_figures(loop, first, dist))
    dock = setup.operator.get("dock")
    if dock is not None and len(log):
        out["final_distance_to_dock_m"] = float(np.hypot(log["north"][-1] - dock[0], log["east"][-1] - dock[1]))
    return out


#: Steps after the fallback path starts that are left out of its speed and cross-track figures: the
#: vessel accelerates from station keeping and turns onto the path [s].
FALLBACK_SETTLE_S = 10.0


def _fallback_figures(loop, first: dict, dist) -> dict:
    """How the autonomy followed the frozen fallback path (alone, before any override).

    ``fallback_path_followed_s``: time with the order ``fallback_path``, the
    motion controller path following, nobody at the joystick and alpha = 0
    (the autonomy alone on the frozen path). Over those steps from
    :data:`FALLBACK_SETTLE_S` after the start: ``fallback_speed_mean_m_s``
    (speed over ground in {b}, sqrt(u^2 + v^2)), ``fallback_cross_track_rms_m``
    and ``_max_m`` (LOS cross-track error of the fallback path).
    ``fallback_path_finished_at_s``: when the path follower reached the end of
    the fallback path (the rule of ``path_finished_at_s``, null if the
    operator took over first); ``hazard_distance_*``: true distance from the
    nearest hazard [m] at the decision, at the override and its minimum
    between the alert and the override.
    """
    log = loop.log
    t = log["t"]
    order = log["order"]
    on_path = order == ORDER_CODES[Order.FALLBACK_PATH]
    follow = (on_path & (log["mode"] == 0) & (log["joystick_active"] < 0.5) & (log["alpha"] == 0.0))
    out = {"fallback_path_followed_s": float(follow.sum() * loop.dt),
           "fallback_path_finished_at_s": None, "fallback_speed_mean_m_s": None,
           "fallback_cross_track_rms_m": None, "fallback_cross_track_max_m": None}
    if "fallback_started" in first and follow.any():
        settled = follow & (t >= first["fallback_started"]["t"] + FALLBACK_SETTLE_S)
        if settled.any():
            out["fallback_speed_mean_m_s"] = float(np.mean(np.hypot(log["u"][settled], log["v"][settled])))
            e = np.abs(log["cross_track_m"][settled])
            out["fallback_cross_track_rms_m"] = float(np.sqrt(np.mean(e * e)))
            out["fallback_cross_track_max_m"] = float(e.max())
    wp = log["wp_index"]
    done = np.flatnonzero(on_path & (log["mode"] == 1) & (wp >= 1) & (log["waypoints_reached"] == wp + 1)
                          & (log["alpha"] == 0.0))
    if done.size:
        out["fallback_path_finished_at_s"] = float(t[done[0]])
    n = len(dist)
    for key, ev in (("hazard_distance_at_decision_m", "decision"), ("hazard_distance_at_override_m",
                                                                      "override_started")):
        if ev in first:
            out[key] = float(dist[min(int(round(first[ev]["t"] / loop.dt)), n - 1)])
    if "alert" in first:
        k0 = int(round(first["alert"]["t"] / loop.dt))
        k1 = int(round(first["override_started"]["t"] / loop.dt)) if "override_started" in first else n
        if k1 > k0:
            out["hazard_distance_min_before_override_m"] = float(dist[k0:k1].min())
    return out


def _relief_figures(loop, first: dict, dist) -> dict:
    """Relief of the fallback at 10 / 30 / 60 s, measured and as the paper scores it.

    ``relief_closed_loop_m``: d(t_alert + H) - d(t_alert) [m] from the true
    track of the vessel reference point (the body origin) to the nearest
    hazard, on the fallback alone: null where the operator took over (or the
    run ended) before t_alert + H. ``relief_kinematic_m``: the paper's formula
    for the chosen candidate (start at its anchor at the alert, straight at the
    fallback speed, :func:`lookout.evaluation.risk_relief.relief_curve`) for
    the hazard nearest at the alert; for dynamics-aware candidates, their
    predicted track. Keys are the horizons in seconds as strings.
    """
    from hil.fallback.execute import HORIZONS_S, relief_from_track
    from lookout.evaluation.risk_relief import relief_curve

    sup = loop.supervisor
    out = {"relief_closed_loop_m": None, "relief_kinematic_m": None}
    if "alert" not in first or sup is None or sup.perception is None:
        return out
    log = loop.log
    t = np.asarray(log["t"], dtype=float)
    ta = float(first["alert"]["t"])
    k0 = int(np.searchsorted(t, ta - 1e-9))
    t_end = (first["override_started"]["t"] if "override_started" in first else t[-1]) - ta
    cl = relief_from_track(t[k0:] - ta, np.asarray(dist[k0:len(t)], dtype=float), HORIZONS_S, t_end_s=t_end)
    out["relief_closed_loop_m"] = {f"{h:g}": (None if not math.isfinite(v) else v) for h, v in cl.items()}
    p = sup.perception
    hz = [np.asarray(h["position_body"], dtype=float) for h in p.render.hazards]
    if hz:
        h = min(hz, key=lambda v: float(np.hypot(*v)))
        try:
            kin = relief_curve(p.candidates, int(p.decision.choice_id), h, HORIZONS_S, sup.fallback_speed_m_s)
            out["relief_kinematic_m"] = {f"{H:g}": float(v) for H, v in zip(HORIZONS_S, kin)}
        except KeyError:
            pass  # a choice that is not in the set was refused by the supervisor; nothing to score
    return out


# --------------------------------------------------------------------------- transients (override-timing)

# The LOS transients while the blend switches and the hand-back figures live beside the override-timing
# analysis; re-exported here for the callers that know them as hil.demo.transient_runs.
from hil.timing import transient_runs  # noqa: E402
