"""The closed alert -> fallback -> override run (``semantic-lookout demo``, ``make demo``).

:func:`run_demo` builds the HMI closed loop (:class:`hil.loop.HmiClosedLoop`)
from a loaded demo scenario (:func:`hil.loop.load_demo`), runs it, checks the
required events in order, measures the fallback (relief, standoff) and writes
``log.csv``, ``events.json``, ``summary.json``, the map and HMI plots and the
ROC frames (:mod:`hil.views.roc_view`).
"""
from __future__ import annotations

import dataclasses
import json
import math
import time
from pathlib import Path as FilePath

import numpy as np

from hil.fallback.execute import HORIZONS_S, relief_from_track
from hil.hmi import Arbiter
from hil.loop.closed_loop import ClosedLoopError
from hil.loop.hmi_loop import MODE_CODES, ORDER_CODES, HmiClosedLoop
from hil.loop.hmi_setup import (
    DemoSetup,
    check_decision_in_run,
    make_alert,
    make_operator,
    make_selector,
)
from hil.loop.log import summarize
from hil.supervisor import Order, Supervisor
from hil.views import roc_view
from lookout.evaluation.risk_relief import relief_curve
from vessel_model.config import ConfigError
from vessel_model.files import atomic_write_text

__all__ = ["REQUIRED_EVENTS", "run_demo"]

REQUIRED_EVENTS = ("alert", "decision", "fallback_started", "override_started", "full_override", "released",
                   "autonomy_resumed")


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



def run_demo(setup: DemoSetup, out_dir, progress: bool = True, frames: bool = True, plots: bool = True) -> dict:
    """Run the closed demo and write every output into ``out_dir``; returns the summary.

    ``out_dir`` None writes no file (the lean path of campaign cases); ``plots`` False skips the map and
    HMI plots, ``frames`` False the ROC frames and GIF.
    """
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

