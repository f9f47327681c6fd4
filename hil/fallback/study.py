"""The fire-geometry study: does the fallback gain standoff from a fire, measured in the closed loop?

One case is one geometry at the alert: the fire at ``hazard_bearing_deg``
(from the bow, + to starboard) and ``hazard_distance_m`` from the vessel
reference point, the vessel moving straight at ``initial_speed_kn``, the
decision arriving ``latency_s`` after the alert. Each case runs three
fallback methods through the full closed loop
(:class:`hil.loop.HmiClosedLoop`: plant, navigation, LOS/DP, allocation, the
supervisor rendering and segmenting the synthetic camera, the ground-truth
``oracle`` deciding, nobody at the joystick):

``straight``
    single shot on the paper's straight candidates;
``dynamics``
    single shot on the dynamics-aware candidates (``candidates.model: dynamics``);
``replan``
    dynamics-aware, turn-to-look primitives (-60, -30, +30, +60 deg) and the
    receding-horizon re-decision (``replan_period_s``, ``replan_margin``).

The scene is an open basin (the demo harbour with its piers, moored boats
and buoys removed; quays 100 m to each side) with a burning boat at the
fire, so the camera, the water segmentation and the candidate gate see a
real obstacle there. Metrics per method ``M``: ``relief_{10,30,60}_M``
(d(t_alert + H) - d(t_alert) of the true track, [m]), ``min_distance_M``,
``choice_M``, ``replaced_M`` (re-decisions that replaced the order) and, for
``dynamics``, ``prediction_rms_m``: the predicted track of the chosen
candidate against the closed loop over its execution (60 s from the alert).

``relief_possible_60``: whether any pre-approved fallback could gain
standoff by 60 s in this geometry with this latency (:func:`relief_possible`:
the reduced model, the camera fan and the decision chain, no obstacles), and
``relief_bound_60`` the best such gain [m].

Campaign runner (``runner: hil.fallback.study:run_case``); a case file
(``scenarios/fallback_fire_case.yaml``)::

    name: fallback_fire_case
    hazard_bearing_deg: 20.0     # -35..35 (in the camera view)
    hazard_distance_m: 20.0      # 10..40
    initial_speed_kn: 2.0        # > 0
    latency_s: 8.0               # >= 0
    methods: [straight, dynamics, replan]
    replan_period_s: 4.0
    replan_margin: 0.1
    replan_horizon_s: 60.0       # the oracle's horizon in 'replan' (single shot: 30 s, the paper's)
    segmentation: classical      # or ground_truth
    horizon_s: 60.0
"""
from __future__ import annotations

import copy
import functools
import math

import numpy as np

from hil.examples import folder
from hil.fallback.execute import relief_from_track
from hil.hmi import Arbiter
from hil.loop import HmiClosedLoop
from hil.loop.scenario import Scenario
from hil.supervisor import Supervisor, SupervisorConfig
from hil.supervisor.predict import TrackPredictor
from lookout.camera import world_to_body
from lookout.risk import maneuver_positions
from lookout.scenes import scene_from_dict
from vessel_model import KNOT
from vessel_model.config import ConfigError, as_float, load_yaml, reject_unknown

__all__ = ["run_case", "check_case", "METHODS", "study_scene", "relief_possible", "CASE_KEYS"]

METHODS = ("straight", "dynamics", "replan")
CASE_KEYS = ("name", "description", "hazard_bearing_deg", "hazard_distance_m", "initial_speed_kn", "latency_s",
             "methods", "replan_period_s", "replan_margin", "segmentation", "horizon_s", "turn_primitives_deg",
             "replan_horizon_s", "dynamics_selector")
#: Pose of the vessel at the alert in the study basin [N, E, psi].
ALERT_POSE = (100.0, 0.0, 0.0)
RUN_IN_S = 10.0
HORIZONS = (10.0, 30.0, 60.0)


def _parse(sc: dict, source: str = "<case>") -> dict:
    if not isinstance(sc, dict):
        raise ConfigError(source, None, f"expected a mapping, got {type(sc).__name__}")
    reject_unknown(sc, CASE_KEYS, source)
    out = {
        "bearing_deg": as_float(sc.get("hazard_bearing_deg", 20.0), "hazard_bearing_deg", source,
                                min_value=-180.0, max_value=180.0),
        "distance_m": as_float(sc.get("hazard_distance_m", 20.0), "hazard_distance_m", source, positive=True),
        "speed_kn": as_float(sc.get("initial_speed_kn", 2.0), "initial_speed_kn", source, positive=True),
        "latency_s": as_float(sc.get("latency_s", 8.0), "latency_s", source, min_value=0.0),
        "replan_period_s": as_float(sc.get("replan_period_s", 4.0), "replan_period_s", source, positive=True),
        "replan_margin": as_float(sc.get("replan_margin", 0.1), "replan_margin", source, min_value=0.0,
                                  max_value=1.0),
        "horizon_s": as_float(sc.get("horizon_s", 60.0), "horizon_s", source, positive=True),
        "replan_horizon_s": as_float(sc.get("replan_horizon_s", 60.0), "replan_horizon_s", source, positive=True),
        "segmentation": sc.get("segmentation", "classical"),
        "dynamics_selector": sc.get("dynamics_selector", "oracle"),
        "turn_primitives_deg": tuple(float(v) for v in sc.get("turn_primitives_deg", (-60.0, -30.0, 30.0, 60.0))),
    }
    methods = sc.get("methods", list(METHODS))
    if not isinstance(methods, (list, tuple)) or not methods or any(m not in METHODS for m in methods):
        raise ConfigError(source, "methods", f"expected a non-empty list of {list(METHODS)}, got {methods!r}")
    out["methods"] = tuple(methods)
    if out["dynamics_selector"] not in ("oracle", "oracle-safe"):
        raise ConfigError(source, "dynamics_selector", f"expected 'oracle' or 'oracle-safe', got {out['dynamics_selector']!r}")
    if out["segmentation"] not in ("classical", "ground_truth"):
        raise ConfigError(source, "segmentation", f"expected 'classical' or 'ground_truth', got {out['segmentation']!r}")
    return out


def check_case(scenario: dict, source: str = "<case>", **options) -> None:
    """Campaign validator: raise ConfigError for a case the study cannot run."""
    _parse(scenario, source)


@functools.lru_cache(maxsize=1)
def _basin_dict() -> dict:
    d = load_yaml(folder("scene") / "harbour_demo_fire.yaml")
    d["name"] = "fire_study_basin"
    d["description"] = "Open basin for the fire-geometry study (the demo harbour without piers, boats and buoys)."
    d["quays"] = d["quays"][:3]  # the west, east and north quay faces (E = -100, E = 100, N = 300)
    d["piers"], d["boats"], d["buoys"] = [], [], []
    return d


def study_scene(hazard_n):
    """The study basin with a burning boat at ``hazard_n`` [N, E]."""
    d = copy.deepcopy(_basin_dict())
    n, e = float(hazard_n[0]), float(hazard_n[1])
    d["boats"] = [{"position": [n, e], "heading_deg": 90, "length_m": 8, "beam_m": 2.8, "hull_colour": "white",
                   "cabin_colour": "white"}]
    d["hazards"] = [{"kind": "fire", "position": [n, e], "size_m": 4.0, "smoke_height_m": 18}]
    d["ground_truth"] = {"safe_side": "port", "avoid_radius_m": 35, "notes": "fire study"}
    return scene_from_dict(d, source="fire study", base_dir=folder("scene"))


def relief_possible(bearing_rad: float, distance_m: float, u0_m_s: float, latency_s: float,
                    speed_m_s: float = 0.5144, horizon_s: float = 60.0, replan_period_s: float = 4.0,
                    turn_primitives_deg=(-60.0, -30.0, 30.0, 60.0), phi_max_deg: float = 35.0) -> tuple:
    """``(possible, best_relief_m)`` at ``horizon_s``: could any pre-approved fallback gain standoff in time?

    Judged with the reduced model (:mod:`hil.supervisor.predict`), the camera's
    +-``phi_max_deg`` fan and the decision chain, ignoring obstacles and
    perception: (a) one decision at the latency, a straight leg from the
    predicted anchor at any bearing in the fan (10, 20 or 35 m); (b) a
    turn-to-look primitive at the latency, then a second decision
    ``replan_period_s + latency_s`` later (the first re-decision) sending the vessel along any
    bearing of the new fan. Possible when the best of these is farther from
    the fire at ``horizon_s`` than the vessel was at the alert.
    """
    h = distance_m * np.array([math.cos(bearing_rad), math.sin(bearing_rad)])
    pred = TrackPredictor([u0_m_s, 0.0], latency_s, speed_m_s=speed_m_s, horizon_s=horizon_s)
    fan = np.radians(np.linspace(-phi_max_deg, phi_max_deg, 15))
    ends = np.concatenate([pred.anchor_body_m + r * np.column_stack([np.cos(fan), np.sin(fan)])
                           for r in (10.0, 20.0, 35.0)])
    tr = pred.predict(ends)
    x = np.stack([np.interp(horizon_s, tr.t_s, tr.tracks_body_m[i, :, j]) for i in range(len(ends)) for j in (0, 1)])
    x = x.reshape(-1, 2)
    best = float(np.max(np.hypot(*(x - h).T)) - distance_m)
    dps = [math.radians(p + o) for p in turn_primitives_deg for o in np.linspace(-phi_max_deg, phi_max_deg, 5)]
    if dps:
        t, _, _, look = pred.turn_tracks(dps, replan_period_s + latency_s, 0.0)
        xl = np.stack([[np.interp(horizon_s, t, look[i, :, j]) for j in (0, 1)] for i in range(len(dps))])
        best = max(best, float(np.max(np.hypot(*(xl - h).T)) - distance_m))
    return best > 0.0, best


def _run_method(method: str, p: dict, scene, hazard_n) -> dict:
    u0 = p["speed_kn"] * KNOT
    n0, e0, psi0 = ALERT_POSE
    start = n0 - u0 * RUN_IN_S
    duration = RUN_IN_S + p["horizon_s"] + 0.1
    scen = Scenario.from_dict({
        "name": f"fire_study_{method}", "duration_s": duration, "dt_s": 0.05, "seed": 0,
        "initial": {"north_m": start, "east_m": e0, "heading_deg": math.degrees(psi0), "u_m_s": u0},
        "control": {"mode": "path", "waypoints": [[start, e0], [start + 400.0, e0]], "speed_kn": p["speed_kn"]}},
        source="fire study")
    cand = {} if method == "straight" else {"model": "dynamics"}
    if method == "replan":
        cand["turn_primitives_deg"] = p["turn_primitives_deg"]
    cfg = SupervisorConfig(latency_s=p["latency_s"], segmentation=p["segmentation"],
                           replan_period_s=p["replan_period_s"] if method == "replan" else None,
                           replan_margin=p["replan_margin"],
                           oracle_horizon_s=p["replan_horizon_s"] if method == "replan" else 30.0)
    params = scen.params()
    sel = p["dynamics_selector"] if method == "dynamics" else "oracle"
    sup = Supervisor(scene, scen.path, selector_name=sel, config=cfg, params=params, candidate_params=cand)
    loop = HmiClosedLoop(scen, Arbiter(None, params), supervisor=sup,
                         alert=lambda t, x=None: t >= RUN_IN_S - 1e-9, params=params)
    loop.run(progress=False)
    log = loop.log
    t = np.asarray(log["t"], dtype=float) - RUN_IN_S
    pts = np.column_stack([log["north"], log["east"]])
    d = np.hypot(pts[:, 0] - hazard_n[0], pts[:, 1] - hazard_n[1])
    k0 = int(np.searchsorted(t, -1e-9))
    rel = relief_from_track(t[k0:], d[k0:], HORIZONS)
    ev = sup.events
    out = {f"relief_{int(h)}": rel[h] for h in HORIZONS}
    out["min_distance"] = float(d[k0:].min())
    dec = sup.perception.decision if sup.perception is not None else None
    out["choice"] = None if dec is None else int(dec.choice_id)
    out["replaced"] = sum(1 for e in ev if e["event"] == "fallback_replaced")
    out["frames"] = len(sup.frames)
    out["perception_failed"] = sum(1 for e in ev if e["event"] == "perception_failed")
    if method == "dynamics" and sup.perception is not None and dec is not None:
        tt = t[k0:]
        sel = tt <= p["horizon_s"] + 1e-9
        pred = maneuver_positions(sup.perception.candidates, int(dec.choice_id), tt[sel])
        # the prediction is in {b} of the estimated pose at the frame; compare in that frame
        true_b = world_to_body(pts[k0:][sel], sup.perception.pose)
        err = np.hypot(*(pred - true_b).T)
        out["prediction_rms_m"] = float(np.sqrt(np.mean(err * err)))
        out["prediction_max_m"] = float(err.max())
    return out


def run_case(scenario: dict, case_dir=None, keep_logs: bool = False, **options) -> dict:
    """Campaign runner: every method of one fire geometry (module docstring); returns the metrics."""
    import time
    t0 = time.perf_counter()
    p = _parse(scenario, str(scenario.get("name", "<case>")))
    b = math.radians(p["bearing_deg"])
    n0, e0, psi0 = ALERT_POSE
    hazard_n = np.array([n0 + p["distance_m"] * math.cos(psi0 + b), e0 + p["distance_m"] * math.sin(psi0 + b)])
    scene = study_scene(hazard_n)
    possible, best = relief_possible(b, p["distance_m"], p["speed_kn"] * KNOT, p["latency_s"],
                                     horizon_s=p["horizon_s"], replan_period_s=p["replan_period_s"],
                                     turn_primitives_deg=p["turn_primitives_deg"])
    out = {"hazard_bearing_deg": p["bearing_deg"], "hazard_distance_m": p["distance_m"],
           "initial_speed_kn": p["speed_kn"], "latency_s": p["latency_s"],
           "relief_possible_60": bool(possible), "relief_bound_60": best}
    for m in p["methods"]:
        for k, v in _run_method(m, p, scene, hazard_n).items():
            out[f"{k}_{m}"] = v
    out["complete"] = True
    out["wall_time_s"] = time.perf_counter() - t0
    return out
