"""The obstacle campaign: does the fallback touch what it flees? Contacts, groundings and clearance, measured.

One case is one geometry at the alert and one configuration of the fallback,
run through the full closed loop (:class:`hil.loop.HmiClosedLoop`: plant,
navigation, LOS/DP, allocation, the supervisor rendering the camera and
keeping the BEV, nobody at the joystick) with the hull checked against every
scene object every step (:mod:`hil.loop.contacts`).

Geometry (``geometry``: an index; the draw is ``numpy.random.default_rng(1000
+ geometry)`` in this order, each value overridable by its own key):

``hazard_bearing_deg``  uniform [-180, 180) from the bow (+ to starboard): outside the camera view too
``hazard_distance_m``   uniform [8, 40] from the vessel reference point
``initial_speed_kn``    uniform [0, 2] (the speed when the alert is raised)
``current_speed_m_s``   uniform [0, 0.3], ``current_from_deg`` uniform [0, 360)
``escape_offset_deg``   uniform [-40, 40]: where the obstacle lies, from the escape bearing (the fire's + 180)
``obstacle_distance_m`` uniform [7, 14] from the vessel along that bearing
``layout``              ``LAYOUTS[geometry % 6]`` (``auto``) or one of them:

- ``open``: nothing but the basin's quays (100 m away) and the burning boat;
- ``quay``: a quay face across the escape bearing (land: touching it is a grounding);
- ``pier``: a 30 m pier deck (3 m wide) across the escape bearing;
- ``moored``: a moored boat (8 x 2.8 m) across the escape bearing;
- ``gap_narrow`` / ``gap_wide``: two moored boats along the escape bearing
  with a gap of 2.2 m (narrower than the 2.8 m beam) or 7 m (wider than the
  beam plus two 1 m margins) between their hulls.

The scene is the fire study's basin (:func:`hil.fallback.study.study_scene`:
the demo harbour without piers, boats and buoys) with a burning boat (6 x
2.4 m, broadside to the vessel) at the fire and the layout's objects; or the
demo harbour itself (``base_scene: demo``, its own fire and objects, the
vessel at ``alert_pose: [N, E, heading_deg]``).

Configuration: ``selector`` (an offline selector: oracle, clearance,
keep-course, keep-starboard, forward, keep-station), ``perception_mode``
(camera | bev), ``shield`` (true | false), ``latency_s`` (4 s),
``horizon_s`` (simulated time after the alert, 40 s), ``run_in_s`` (5 s).

Metrics: ``contacts``, ``groundings``, ``time_in_contact_s``,
``min_clearance_m`` (+ ``_object``), ``shield_stops``, ``shield_alarms``,
``choice``, ``K``, ``unsafe_offered`` (offered candidates whose kinematic leg,
a turn on the spot then straight, brings the hull within 1 m of an object by
the scene polygons), ``chosen_true_clearance_m`` (the same for the chosen
one), in bev mode ``unsafe_accepts`` and ``false_reject_rate`` of the gate
(:func:`lookout.bev.audit_against_truth`), and the relief ``relief_{10,30}_m``
and ``relief_end_m`` (the distance to the fire gained since the alert).

Campaign runner: ``runner: hil.fallback.obstacles:run_case``
(``scenarios/campaigns/obstacle_safety.yaml``).
"""
from __future__ import annotations

import math
import time

import numpy as np

from hil.examples import folder
from hil.fallback.execute import relief_from_track
from hil.fallback.study import basin_dict
from hil.hmi import Arbiter
from hil.loop import HmiClosedLoop
from hil.loop.scenario import Scenario
from hil.supervisor import Supervisor, SupervisorConfig
from hil.supervisor.bev_mode import PERCEPTION_MODES, PerceptionConfig
from lookout.bev import audit_against_truth, densify_track, leg_track
from lookout.camera import body_to_world
from lookout.geometry import ContactModel
from lookout.scenes import load_scene, scene_from_dict
from lookout.selector.offline import OFFLINE_SELECTORS
from vessel_model import KNOT
from vessel_model.config import ConfigError, as_float, as_int, reject_unknown

__all__ = ["run_case", "check_case", "check_run_case", "LAYOUTS", "CASE_KEYS", "case_geometry", "case_scene"]

LAYOUTS = ("open", "quay", "pier", "moored", "gap_narrow", "gap_wide")
GAPS_M = {"gap_narrow": 2.2, "gap_wide": 7.0}
SELECTORS = tuple(OFFLINE_SELECTORS)
_DRAWN = ("hazard_bearing_deg", "hazard_distance_m", "initial_speed_kn", "current_speed_m_s", "current_from_deg",
          "escape_offset_deg", "obstacle_distance_m")
CASE_KEYS = ("name", "description", "geometry", "layout", "selector", "perception_mode", "shield", "latency_s",
             "horizon_s", "run_in_s", "base_scene", "alert_pose", "dt_s", *_DRAWN)
#: The vessel's pose at the alert in the basin [N, E, psi] (the fire study's).
ALERT_POSE = (100.0, 0.0, 0.0)


def case_geometry(sc: dict, source: str = "<case>") -> dict:
    """The geometry of a case: the seeded draw of ``geometry`` with any key given overriding it (module docstring)."""
    g = sc.get("geometry", 0)
    as_int(g, "geometry", source)
    rng = np.random.default_rng(1000 + g)
    draw = {"hazard_bearing_deg": rng.uniform(-180.0, 180.0), "hazard_distance_m": rng.uniform(8.0, 40.0),
            "initial_speed_kn": rng.uniform(0.0, 2.0), "current_speed_m_s": rng.uniform(0.0, 0.3),
            "current_from_deg": rng.uniform(0.0, 360.0), "escape_offset_deg": rng.uniform(-40.0, 40.0),
            "obstacle_distance_m": rng.uniform(7.0, 14.0)}
    ranges = {"hazard_bearing_deg": (-180.0, 180.0), "hazard_distance_m": (8.0, 40.0), "initial_speed_kn": (0.0, 2.0),
              "current_speed_m_s": (0.0, 0.3), "current_from_deg": (0.0, 360.0), "escape_offset_deg": (-90.0, 90.0),
              "obstacle_distance_m": (5.0, 40.0)}
    out = {}
    for k in _DRAWN:
        lo, hi = ranges[k]
        out[k] = as_float(sc[k], k, source, min_value=lo, max_value=hi) if k in sc else float(draw[k])
    layout = sc.get("layout", "auto")
    if layout == "auto":
        layout = LAYOUTS[g % len(LAYOUTS)]
    if layout not in LAYOUTS:
        raise ConfigError(source, "layout", f"expected 'auto' or one of {list(LAYOUTS)}, got {layout!r}")
    out["layout"] = layout
    out["geometry"] = g
    return out


def _parse(sc: dict, source: str) -> dict:
    if not isinstance(sc, dict):
        raise ConfigError(source, None, f"expected a mapping, got {type(sc).__name__}")
    reject_unknown(sc, CASE_KEYS, source)
    p = case_geometry(sc, source)
    sel = sc.get("selector", "oracle")
    if sel not in SELECTORS:
        raise ConfigError(source, "selector", f"expected one of {list(SELECTORS)}, got {sel!r}")
    mode = sc.get("perception_mode", "bev")
    if mode not in PERCEPTION_MODES:
        raise ConfigError(source, "perception_mode", f"expected one of {list(PERCEPTION_MODES)}, got {mode!r}")
    shield = sc.get("shield", True)
    if not isinstance(shield, bool):
        raise ConfigError(source, "shield", f"expected true or false, got {shield!r}")
    base = sc.get("base_scene", "basin")
    if base not in ("basin", "demo"):
        raise ConfigError(source, "base_scene", f"expected 'basin' or 'demo', got {base!r}")
    pose = sc.get("alert_pose")
    if base == "demo":
        if not (isinstance(pose, (list, tuple)) and len(pose) == 3):
            raise ConfigError(source, "alert_pose", f"base_scene demo needs [N, E, heading_deg], got {pose!r}")
        pose = (float(pose[0]), float(pose[1]), math.radians(float(pose[2])))
    elif pose is not None:
        raise ConfigError(source, "alert_pose", "only with base_scene: demo (the basin's pose is fixed)")
    p.update(selector=sel, mode=mode, shield=shield, base=base, pose=pose or ALERT_POSE,
             latency_s=as_float(sc.get("latency_s", 4.0), "latency_s", source, min_value=0.0, max_value=30.0),
             horizon_s=as_float(sc.get("horizon_s", 40.0), "horizon_s", source, min_value=5.0, max_value=300.0),
             run_in_s=as_float(sc.get("run_in_s", 5.0), "run_in_s", source, min_value=1.0, max_value=60.0),
             dt_s=as_float(sc.get("dt_s", 0.05), "dt_s", source, min_value=0.01, max_value=0.2))
    return p


def check_case(scenario: dict, source: str = "<case>", **options) -> None:
    """Campaign validator: raise ConfigError for a case the runner cannot run."""
    _parse(scenario, source)


def _boat(pos, heading_rad, length, beam, colour="white"):
    return {"position": [float(pos[0]), float(pos[1])], "heading_deg": math.degrees(heading_rad), "length_m": length,
            "beam_m": beam, "hull_colour": colour, "cabin_colour": "white"}


def case_scene(p: dict):
    """The scene of a parsed case: the basin, the burning boat and the layout's objects (module docstring)."""
    pose = np.asarray(p["pose"], dtype=float)
    if p["base"] == "demo":
        return load_scene(folder("scene") / "harbour_demo_fire.yaml")
    b = math.radians(p["hazard_bearing_deg"])
    fire = body_to_world(p["hazard_distance_m"] * np.array([math.cos(b), math.sin(b)]), pose)[0]
    d = basin_dict()
    los = pose[2] + b
    d["boats"] = [_boat(fire, los + math.pi / 2, 6.0, 2.4)]
    d["hazards"] = [{"kind": "fire", "position": [float(fire[0]), float(fire[1])], "size_m": 3.0,
                     "smoke_height_m": 14}]
    d["ground_truth"] = {"safe_side": "port", "avoid_radius_m": 35, "notes": "obstacle campaign"}
    e = pose[2] + b + math.pi + math.radians(p["escape_offset_deg"])      # the bearing the obstacle lies on
    u = np.array([math.cos(e), math.sin(e)])
    n = np.array([-u[1], u[0]])
    D = p["obstacle_distance_m"]
    c = pose[:2] + D * u
    lay = p["layout"]
    if lay == "quay":
        face = [c + 40.0 * n, c - 40.0 * n]
        back = [c - 40.0 * n + 30.0 * u, c + 40.0 * n + 30.0 * u]
        d["quays"] = list(d["quays"]) + [{"polygon": [list(map(float, q)) for q in face + back], "height_m": 1.5}]
    elif lay == "pier":
        d["piers"] = [{"start": list(map(float, c + 15.0 * n)), "end": list(map(float, c - 15.0 * n)),
                       "width_m": 3.0, "height_m": 0.6}]
    elif lay == "moored":
        d["boats"].append(_boat(c + 1.4 * u, e + math.pi / 2, 8.0, 2.8, "navy"))
    elif lay in GAPS_M:
        half = GAPS_M[lay] / 2 + 1.4        # from the escape line to each boat's centreline
        for side in (1.0, -1.0):
            d["boats"].append(_boat(c + 4.0 * u + side * half * n, e, 8.0, 2.8, "navy"))
    return scene_from_dict(d, source="obstacle campaign", base_dir=folder("scene"))


def _leg_clearance(model: ContactModel, pose, end_n, hull) -> float:
    """True smallest clearance [m] of the kinematic leg (turn on the spot, then straight) to ``end_n``."""
    poses, _ = leg_track(pose, end_n)
    return float(model.clearance_many(densify_track(poses[:3], hull, 0.2)).min())


def _offered_audit(sup, model: ContactModel, choice: int) -> dict:
    p = sup.perception
    if p is None:
        return {"K": 0, "unsafe_offered": 0, "chosen_true_clearance_m": None}
    pose = np.asarray(p.plan.pose_at_alert, dtype=float)
    cl = {}
    for c in p.candidates:
        if c.is_turn:
            continue
        end = body_to_world(np.asarray(c.endpoint_body_m, dtype=float)[None], pose)[0]
        start = body_to_world(np.asarray(c.anchor, dtype=float)[None], pose)[0]
        cl[c.id] = _leg_clearance(model, np.array([start[0], start[1], pose[2]]), end, sup.hull)
    out = {"K": int(p.candidates.K), "unsafe_offered": int(sum(v < 1.0 for v in cl.values())),
           "chosen_true_clearance_m": cl.get(int(choice))}
    if p.bev_candidates is not None:
        a = audit_against_truth(p.bev_candidates, model, sup.hull)
        out.update(unsafe_accepts=a.unsafe_accepts, false_reject_rate=a.false_reject_rate,
                   gate_accepted=a.accepted, gate_truth_clear=a.truth_clear)
    return out


def run_case(scenario: dict, case_dir=None, keep_logs: bool = False, **options) -> dict:
    """Campaign runner: one geometry and one configuration (module docstring); returns the metrics."""
    t0 = time.perf_counter()
    p = _parse(scenario, str(scenario.get("name", "<case>")))
    scene = case_scene(p)
    n0, e0, psi0 = p["pose"]
    u0 = p["initial_speed_kn"] * KNOT
    c, s = math.cos(psi0), math.sin(psi0)
    start = (n0 - c * u0 * p["run_in_s"], e0 - s * u0 * p["run_in_s"])
    far = (start[0] + 400.0 * c, start[1] + 400.0 * s)
    scen = Scenario.from_dict({
        "name": "obstacle_case", "duration_s": p["run_in_s"] + p["horizon_s"] + p["dt_s"], "dt_s": p["dt_s"],
        "seed": int(p["geometry"]),
        "initial": {"north_m": start[0], "east_m": start[1], "heading_deg": math.degrees(psi0), "u_m_s": u0},
        "current": {"speed_m_s": p["current_speed_m_s"], "from_deg": p["current_from_deg"]},
        "control": {"mode": "path", "waypoints": [list(start), list(far)],
                    "speed_kn": max(p["initial_speed_kn"], 0.1)}}, source="obstacle campaign")
    params = scen.params()
    cfg = SupervisorConfig(latency_s=p["latency_s"], segmentation="classical", shield=p["shield"])
    sup = Supervisor(scene, scen.path, selector_name=p["selector"], config=cfg, params=params,
                     perception=PerceptionConfig(mode=p["mode"]), seed=int(p["geometry"]))
    loop = HmiClosedLoop(scen, Arbiter(None, params), supervisor=sup,
                         alert=lambda t, x=None: t >= p["run_in_s"] - 1e-9, params=params)
    loop.run(progress=False)
    log = loop.log
    t = np.asarray(log["t"], dtype=float) - p["run_in_s"]
    hz = np.array([h.position for h in scene.hazards], dtype=float).reshape(-1, 2)
    dist = np.min(np.hypot(log["north"][:, None] - hz[None, :, 0], log["east"][:, None] - hz[None, :, 1]), axis=1)
    k0 = int(np.searchsorted(t, -1e-9))
    rel = relief_from_track(t[k0:], dist[k0:], (10.0, 30.0, p["horizon_s"]))
    cs = loop.contact_summary()
    ev = sup.events
    dec = sup.perception.decision if sup.perception is not None else None
    choice = None if dec is None else int(dec.choice_id)
    out = {"geometry": p["geometry"], "layout": p["layout"], "selector": p["selector"], "perception_mode": p["mode"],
           "shield": p["shield"], **{k: p[k] for k in _DRAWN},
           "contacts": cs["contacts"], "groundings": cs["groundings"], "time_in_contact_s": cs["time_in_contact_s"],
           "max_depth_m": cs["max_depth_m"], "min_clearance_m": cs["min_clearance_m"],
           "min_clearance_object": cs["min_clearance_object"],
           "contact_events": ";".join(f"{e['event']}:{e['object']}@{e['t'] - p['run_in_s']:.1f}s"
                                      for e in loop.contacts.events if e["event"] in ("contact", "grounding")),
           "shield_stops": sum(1 for e in ev if e["event"] == "shield_stop"),
           "shield_alarms": sum(1 for e in ev if e["event"] == "shield_alarm"),
           "choice": choice, "relief_10_m": rel[10.0], "relief_30_m": rel[30.0], "relief_end_m": rel[p["horizon_s"]],
           "fire_distance_min_m": float(dist[k0:].min())}
    out.update(_offered_audit(sup, ContactModel(sup.obstacles, sup.hull), choice or 0))
    out["complete"] = True
    out["wall_time_s"] = time.perf_counter() - t0
    return out


#: The campaign validator (``check_<runner>``, found by :func:`hil.studies.campaign.get_runner`).
check_run_case = check_case
