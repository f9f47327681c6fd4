"""The HMI scenario: a closed-loop scenario with the alert, selector, supervisor, blend and operator sections.

The demo scenario is a closed-loop scenario (:mod:`hil.loop.scenario`) with extra
top-level sections, loaded here and removed before the rest goes to
:meth:`hil.loop.scenario.Scenario.from_dict` (so every key is checked once)::

    scene: scenes/harbour_demo_fire.yaml   # relative to the scenario file
    alert: {time_s: 48.0, clear_s: null}   # or source: monitor with captions: [{time_s, text}]
    selector: {name: oracle}               # or vlm_url/model (see the CLI)
    supervisor: {latency_s: 8.0, segmentation: classical, replan_period_s: null, replan_margin: 0.1}
    candidates: {model: straight}             # or dynamics [, turn_primitives_deg: [-60, -30, 30, 60]]
    blend: {transition_time_s: 3.0, threshold: 0.05, joystick_timeout_s: 0.5}
    operator: {model: dock, start_s: 92.0, dock: [N, E], ...}
    roc: {width: 1280, gif_width: 640, frame_s: 1.2}

:func:`load_demo` parses such a file into a :class:`DemoSetup`; :func:`make_alert`,
:func:`make_operator` and :func:`make_selector` build the run-time objects of its
sections (the studies, the FMUs and the live ROC all start from them).
"""
from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from typing import Optional

import numpy as np

from hil.hmi import (
    BlendConfig,
    DockingOperator,
    NullInput,
    ScriptedProfile,
    UdpJoystick,
)
from hil.loop.scenario import Scenario
from hil.supervisor import SupervisorConfig
from lookout.anomaly import (
    NOMINAL_CAPTIONS,
    AnomalyMonitor,
    Captioner,
    calibrate,
    get_embedder,
    read_captions,
)
from lookout.candidate_set import MAX_CANDIDATES
from lookout.candidates import CANDIDATE_MODELS, CandidateParams
from lookout.scenes import load_scene, render_scene
from lookout.selector import get_selector
from lookout.selector.client import check_base_url, check_request_options
from vessel_model.config import (
    ConfigError,
    as_array,
    as_float,
    from_mapping,
    load_yaml,
    reject_unknown,
)
from vessel_model.limits import MAX_DEADLINE_S, MAX_VOTES

__all__ = ["DEMO_KEYS", "AlertConfig", "MonitorAlert", "SelectorConfig", "RocConfig", "DemoSetup", "load_demo",
           "make_alert", "make_operator", "make_selector", "check_decision_in_run"]

DEMO_KEYS = ("scene", "alert", "selector", "supervisor", "blend", "operator", "roc", "candidates")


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
    try:
        embedder = get_embedder(cfg.embedder)
    except Exception as exc:
        raise ConfigError(setup.source, "alert.embedder", f"embedder {cfg.embedder!r} unavailable: {exc}") from None
    monitor = AnomalyMonitor(calibrate(read_captions(NOMINAL_CAPTIONS), embedder), embedder)
    captioner = None
    if setup.selector.vlm_url:
        captioner = Captioner(setup.selector.vlm_url, setup.selector.model, timeout_s=setup.selector.timeout_s,
                              request_options=setup.selector.request_options)
    return MonitorAlert(cfg, monitor, captioner, setup.scene)


def load_demo(path, data=None) -> DemoSetup:
    """Load a demo scenario (strict; errors name the file and the key).

    ``data``: the scenario mapping itself (e.g. a campaign case); ``path`` then only names it in errors
    and anchors relative file references.
    """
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
        # deferred: pygame is the optional [joystick] extra
        from hil.hmi.joystick import PygameJoystick
        return PygameJoystick(full_scale, device_index=op["device_index"])
    return NullInput()


def make_selector(cfg: SelectorConfig):
    """An injected selector object for the supervisor, or None (the supervisor builds the named one)."""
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

