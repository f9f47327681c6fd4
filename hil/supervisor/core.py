"""The supervisory block: alert -> perception -> one decision -> frozen fallback order.

Pure core with ``step(t, dt, inputs) -> outputs``. It decides what the
*autonomy* commands (the operator's share is the arbiter's business,
:class:`hil.hmi.Arbiter`):

inputs
    ``alert`` (bool, the raw anomaly flag), ``pose`` (3,) navigation estimate
    [N, E, psi] [m, m, rad] (freezing and hold points use it), ``pose_true``
    (3,) optional true pose (the camera renders from it; default ``pose``),
    ``mode`` (:class:`hil.hmi.Mode` of the previous step), ``blend_phase``
    (:class:`hil.hmi.BlendPhase` of the previous step, optional) and
    ``joystick_active`` (bool).
outputs
    ``order`` (:class:`Order`), ``order_changed`` (bool: apply the new order
    now), ``path`` (:class:`guidance.Path` to follow or None), ``station``
    (3,) [N, E, psi] to hold or None, ``alert_active`` (bool), ``decision``
    (:class:`lookout.selector.Decision` or None; only from ``t_alert +
    latency`` on) and ``t_decision`` [s] or None.

Flow (one decision per alert; the receding-horizon re-decision below is off by default):

1. ``VOYAGE``: follow the voyage plan (never modified; a separate object
   from every fallback path).
2. Alert rising edge at t_alert: render the camera at the pose, water mask
   (classical segmenter or the renderer's ground truth), candidates, numbered
   overlay, selector -> :class:`Decision`; freeze the candidates in {n} with
   the pose at the alert. Order ``HOLD_AT_ALERT`` (station keeping at that
   pose) while the decision is "in flight".
3. At ``t_alert + latency`` (configured, or the selector's measured wall
   time) the decision arrives: ``FALLBACK_PATH`` (the frozen polyline of the
   chosen id at the anomaly speed, by LOS) or ``FALLBACK_STATION`` (id 0).
4. Operator override (joystick active) ends the fallback maneuver. When the
   operator has let go and the autonomy gets weight again (the blend leaves
   MANUAL, i.e. the phase-out starts): ``HOLD_AT_RELEASE`` (station keeping
   where the vessel then is, the DP reference starting from its motion)
   while the alert is still active, or ``VOYAGE`` if it has cleared. Autonomy resumes the voyage plan only when the alert has cleared
   and the operator has released.

Receding-horizon re-decision (``replan_period_s``; off by default, as in the
paper): while a fallback order is active (``FALLBACK_PATH`` or
``FALLBACK_STATION``), the alert is active and nobody has taken over, a fresh
frame is taken every period at the current pose (never while a re-decision
is in flight): render, segment, candidates in the current view (with the
current order continued for the decision latency as phase A of the predicted
tracks), select with the world-frozen memory of the hazards reported in every
earlier frame. At ``t_frame + latency`` the new choice replaces the current
order only if it beats it by the margin (hysteresis)::

    scores (selectors with ``standoffs``, e.g. the oracle): s = (predicted standoff
        ``oracle_horizon_s`` into the new maneuver, i.e. latency + H after the
        frame, - standoff at the frame) / (U H),
        the relief as a fraction of the distance the fallback can cover in the
        horizon (U the fallback speed, H the horizon), in [-1, 1]; s_cur = that
        of the current order continued to the same time (the predictor's phase A extended)
    others (a VLM): s = the decision's confidence in [0, 1] (None counts as 0),
        s_cur = the confidence of the decision being executed
    replace  iff  s_new - s_cur > replan_margin      (margin in [0, 1])

so equal scores never flip the choice; a re-decision whose selector fell back
to 0 (a failed frame, a timeout, an invalid reply, no candidates) never
replaces the order being executed. A re-decision never touches the voyage
plan; each frame and each verdict is an event (``redecision_frame``,
``redecision`` with ``replaced``, both scores and the margin) and every frame
is kept in :attr:`Supervisor.frames` (the memory of earlier candidates).

Dynamics-aware candidates (``candidates.model: dynamics``): the supervisor
hands :func:`lookout.candidates.generate_candidates` a
:class:`hil.supervisor.predict.TrackPredictor` built from the estimated
velocity at the frame, the decision latency and the order in force; a chosen
leg starts at the candidate's predicted anchor (``anchor_body_m``) frozen in
{n}; a turn-to-look primitive is station keeping at the frame pose with the
frame heading plus its heading change. While a turn is in progress (the
station heading more than 5 deg from the present one) re-decision frames
offer no further turn: the turn finishes and the legs in the new view compete
with its continuation.

Side products for the ROC view (``perception``): the render, water mask,
candidate set, overlay and the frozen :class:`~lookout.selector.FallbackPlan`.
No file or network code here; a VLM selector is injected as an object.
"""
from __future__ import annotations

import enum
import logging
import math
import time
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from guidance import Path
from guidance.path import DEFAULT_ACCEPTANCE_RADIUS_M
from hil.hmi.blend import BlendPhase
from hil.hmi.modes import Mode
from hil.supervisor.predict import TrackPredictor
from hil.supervisor.selectors import SafetyFirstOracle
from lookout.camera import body_to_world, world_to_body
from lookout.candidate_set import CandidateSet
from lookout.candidates import generate_candidates
from lookout.overlay import draw_overlay
from lookout.scenes import render_scene
from lookout.segmentation import ClassicalSegmenter
from lookout.selector import Decision, FallbackReason, freeze, get_selector
from vessel_model import KNOT
from vessel_model.angles import wrap_angle
from vessel_model.config import ConfigError, from_mapping
from vessel_model.limits import max_speed_m_s
from vessel_model.params import VesselParams, milliampere

_log = logging.getLogger("hil.supervisor")

__all__ = ["Order", "SupervisorConfig", "Perception", "Supervisor", "fallback_path", "flat_outputs", "FLAT_OUTPUTS",
           "ORDER_CODE", "replaces"]


class Order(enum.Enum):
    """What the autonomy is told to do."""

    VOYAGE = "voyage"                      # the voyage plan
    HOLD_AT_ALERT = "hold_at_alert"        # station keeping while the decision is in flight
    FALLBACK_PATH = "fallback_path"        # the chosen frozen polyline, by LOS
    FALLBACK_STATION = "fallback_station"  # decision 0: station keeping at the alert pose
    HOLD_AT_RELEASE = "hold_at_release"    # station keeping where the operator let go


@dataclass(frozen=True)
class SupervisorConfig:
    """Parameters of the supervisory block.

    Attributes
    ----------
    latency_s : float or None
        Modelled decision latency [s] in simulated time; None uses the
        selector's measured wall time.
    segmentation : str
        ``"classical"`` (:class:`lookout.segmentation.ClassicalSegmenter`) or
        ``"ground_truth"`` (the renderer's water mask).
    fallback_speed_kn : float or None
        Speed on the fallback path [kn]; None = the vessel's anomaly speed.
    acceptance_radius_m : float
        Acceptance radius of the fallback path [m] (reduced to half the leg
        when the leg is shorter than twice it).
    oracle_horizon_s : float
        Horizon of the ground-truth oracle [s].
    replan_period_s : float or None
        Period of the receding-horizon re-decision [s] (> 0); None = one
        decision per alert (the paper).
    replan_margin : float
        Hysteresis margin in [0, 1]: a re-decision replaces the current order
        only if ``s_new - s_cur > replan_margin`` (normalised scores, module docstring).
    """

    latency_s: Optional[float] = 8.0
    segmentation: str = "classical"
    fallback_speed_kn: Optional[float] = None
    acceptance_radius_m: float = DEFAULT_ACCEPTANCE_RADIUS_M
    oracle_horizon_s: float = 30.0
    replan_period_s: Optional[float] = None
    replan_margin: float = 0.1

    def __post_init__(self):
        if self.latency_s is not None and not (self.latency_s >= 0.0 and math.isfinite(self.latency_s)):
            raise ValueError(f"latency_s: expected a number >= 0 or null, got {self.latency_s!r}")
        if self.segmentation not in ("classical", "ground_truth"):
            raise ValueError(f"segmentation: expected 'classical' or 'ground_truth', got {self.segmentation!r}")
        if self.fallback_speed_kn is not None and not self.fallback_speed_kn > 0.0:
            raise ValueError(f"fallback_speed_kn: expected a positive number, got {self.fallback_speed_kn!r}")
        if self.fallback_speed_kn is not None:
            u_max = max_speed_m_s(milliampere()) / KNOT    # the valid speed range of vessel_model.limits
            if self.fallback_speed_kn > u_max:
                raise ValueError(f"fallback_speed_kn: expected at most {u_max:.1f} kn (the surge speed the "
                                 f"thrusters can hold), got {self.fallback_speed_kn!r}")
        if not self.acceptance_radius_m > 0.0:
            raise ValueError(f"acceptance_radius_m: expected a positive number, got {self.acceptance_radius_m!r}")
        if self.replan_period_s is not None and not (self.replan_period_s > 0.0
                                                     and math.isfinite(self.replan_period_s)):
            raise ValueError(f"replan_period_s: expected a period > 0 [s] or null (off), got {self.replan_period_s!r}")
        if not (0.0 <= self.replan_margin <= 1.0):
            raise ValueError(f"replan_margin: expected a margin in [0, 1], got {self.replan_margin!r}")

    @classmethod
    def from_dict(cls, data, source=None, prefix: str = "supervisor.") -> "SupervisorConfig":
        data = dict(data or {})
        if data.get("latency_s") == "measured":
            data["latency_s"] = None
        return from_mapping(cls, data, source=source, prefix=prefix)


@dataclass(frozen=True)
class Perception:
    """What the supervisor saw and decided at the alert (for logs and the ROC view)."""

    t_alert: float
    pose: np.ndarray
    render: object            # lookout.scenes.SceneRender
    water_mask: np.ndarray
    candidates: object        # lookout.CandidateSet
    overlay: np.ndarray
    plan: object              # lookout.selector.FallbackPlan
    decision: object          # lookout.selector.Decision
    wall_time_s: float        # perception + selection wall time [s]


def fallback_path(plan, choice_id: int, speed_m_s: float,
                  acceptance_radius_m: float = DEFAULT_ACCEPTANCE_RADIUS_M, candidates=None) -> Optional[Path]:
    """Guidance path of a frozen candidate: anchor -> endpoint in {n}; None for id 0 (and turn primitives).

    The straight candidates are lines sampled at N_l points, so the path keeps
    the first (bow anchor) and last (endpoint) points. A dynamics-aware
    candidate (``candidates`` given and the candidate has ``anchor_body_m``)
    is the leg from its predicted anchor to its endpoint, frozen with the
    plan's pose (its polyline is the predicted track, braking included). The
    acceptance radius is reduced to half the leg if the leg is shorter than
    twice it, so that a short candidate is still a valid path.
    """
    if int(choice_id) == 0:
        return None
    c = None
    if candidates is not None:
        c = candidates.get(int(choice_id))
        if c.is_turn:
            return None
    if c is not None and c.anchor_body_m is not None:
        wp = body_to_world(np.array([c.anchor, c.endpoint_body_m]), plan.pose_at_alert)
    else:
        poly = plan.path_for(choice_id)
        if poly is None:
            return None
        wp = np.array([poly[0], poly[-1]], dtype=float)
    L = float(np.hypot(*(wp[1] - wp[0])))
    R = min(float(acceptance_radius_m), 0.5 * L)
    return Path(wp, speed_m_s, acceptance_radius=R, source=f"fallback candidate {int(choice_id)}")


def replaces(score_new: float, score_current: float, margin: float) -> bool:
    """Hysteresis of the re-decision: ``score_new - score_current > margin`` (scores normalised to [-1, 1]).

    Strict, so equal scores never replace the current order (for any margin
    in [0, 1]); non-finite scores never replace it either.
    """
    if not (math.isfinite(score_new) and math.isfinite(score_current)):
        return False
    return bool(score_new - score_current > float(margin))


_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)


class Supervisor:
    """Alert handling core (see the module docstring).

    Parameters
    ----------
    scene : lookout.scenes.Scene
        The synthetic scene the camera sees.
    voyage_plan : guidance.Path
        The voyage plan (read-only; never replaced or modified).
    selector : object with ``select(candidates, overlay) -> Decision``, optional
        An injected selector (e.g. a VLM selector). If None, ``selector_name``
        is built from :func:`lookout.selector.get_selector` at the alert (the
        oracle gets the hazards' body positions from the scene's ground truth).
    selector_name : str
        Registry name when ``selector`` is None (default ``"oracle"``).
    config : SupervisorConfig, optional
    params : VesselParams, optional
    candidate_params : dict, optional
        Keyword arguments of :func:`lookout.generate_candidates`.
    clock : callable, optional
        Wall clock for the measured latency (default ``time.perf_counter``).
    """

    def __init__(self, scene, voyage_plan: Path, selector=None, selector_name: str = "oracle",
                 config: SupervisorConfig | None = None, params: VesselParams | None = None,
                 candidate_params: dict | None = None, clock: Callable[[], float] = time.perf_counter):
        if not isinstance(voyage_plan, Path):
            raise TypeError(f"voyage_plan: expected a guidance.Path, got {type(voyage_plan).__name__}")
        self.scene = scene
        self.voyage_plan = voyage_plan
        self.selector = selector
        self.selector_name = getattr(selector, "name", None) or selector_name
        self.config = config or SupervisorConfig()
        self.params = params or milliampere()
        self.candidate_params = dict(candidate_params or {})
        self.clock = clock
        kn = self.config.fallback_speed_kn
        self.fallback_speed_m_s = self.params.speeds.anomaly_m_s if kn is None else kn * KNOT
        self.order = Order.VOYAGE
        self.path: Optional[Path] = voyage_plan
        self.station: Optional[np.ndarray] = None
        self.perception: Optional[Perception] = None
        self.fallback: Optional[Path] = None
        self.t_alert: Optional[float] = None
        self.t_decision: Optional[float] = None
        self._latency: Optional[float] = None  # decision latency [s], set with t_decision
        self.decided = False
        self.overridden = False
        self.events: list[dict] = []
        self.frames: list[Perception] = []     # every frame of this alert (the memory of earlier candidates)
        self.active: Optional[tuple] = None     # (Perception, choice_id, score) of the order being executed
        self._hazard_memory: dict = {}          # world-frozen hazards reported in earlier frames
        self._replan_pending: Optional[tuple] = None  # (t_arrive, Perception, s_cur) of a re-decision in flight
        self._next_frame_t: Optional[float] = None
        self._alert_prev = False
        self._alert_active = False
        self._js_prev = False
        self._hold_pending = False
        self._segmenter = None

    # ------------------------------------------------------------------ perception
    def _segment(self, render) -> np.ndarray:
        if self.config.segmentation == "ground_truth":
            return np.asarray(render.water_mask, dtype=bool)
        if self._segmenter is None:
            self._segmenter = ClassicalSegmenter(camera=render.camera)
        return self._segmenter.water_mask(render.image)

    def _hazards_body(self, render, pose_true) -> np.ndarray:
        """Hazards of this frame plus the world-frozen memory of earlier frames, in {b} of ``pose_true``."""
        for h in render.hazards:
            key = (str(h.get("kind", "hazard")), tuple(np.round(np.asarray(h["position_n"], dtype=float), 3)))
            self._hazard_memory[key] = np.asarray(h["position_n"], dtype=float)
        if not self._hazard_memory:
            return np.zeros((0, 2))
        return world_to_body(np.array(list(self._hazard_memory.values())), pose_true)

    def _make_selector(self, render, pose_true=None):
        if self.selector is not None:
            return self.selector
        if self.selector_name in ("oracle", "oracle-safe"):
            if pose_true is None:
                hz = np.array([h["position_body"] for h in render.hazards], dtype=float).reshape(-1, 2)
            else:
                hz = self._hazards_body(render, pose_true)
            if not len(hz):
                raise ConfigError(getattr(self.scene, "name", "scene"), "hazards",
                                  "the oracle selector needs at least one hazard in the scene")
            if self.selector_name == "oracle-safe":
                return SafetyFirstOracle(np.array(hz), horizon_s=self.config.oracle_horizon_s,
                                         speed_m_s=self.fallback_speed_m_s,
                                         late_horizon_s=max(60.0, self.config.oracle_horizon_s))
            return get_selector("oracle", hazards_body_m=np.array(hz), horizon_s=self.config.oracle_horizon_s,
                                speed_m_s=self.fallback_speed_m_s)
        return get_selector(self.selector_name)

    @property
    def candidate_model(self) -> str:
        return str(self.candidate_params.get("model", "straight"))

    def _latency_guess(self) -> float:
        """The decision latency the prediction assumes: the configured one, else the last measured (0 at first)."""
        lat = self.config.latency_s
        return float(lat if lat is not None else (self._latency or 0.0))

    def _predictor(self, nu, phase_a):
        """A :class:`hil.supervisor.predict.TrackPredictor` for a frame (dynamics-aware candidates)."""
        v = np.zeros(2) if nu is None else np.asarray(nu, dtype=float)[:2]
        # the oracle scores its horizon from the decision's arrival (lookout.risk.maneuver_start_s)
        lat = self._latency_guess()
        pred = TrackPredictor(v, lat, phase_a=phase_a, speed_m_s=self.fallback_speed_m_s,
                              horizon_s=lat + max(60.0, self.config.oracle_horizon_s))
        pred.turn_lookahead_delay_s = lat + float(self.config.replan_period_s or 0.0)
        return pred

    def _phase_a(self, pose_est) -> Optional[dict]:
        """The order in force, in {b} of ``pose_est``, for the predictor's phase A (None: hold at the frame pose)."""
        if self.order is Order.FALLBACK_PATH and self.path is not None:
            wp = world_to_body(self.path.waypoints[-2:], pose_est)
            return {"mode": "path", "wa": wp[0], "wb": wp[1], "speed_m_s": float(self.path.speeds_m_s[-1])}
        if self.station is not None and self.order in (Order.FALLBACK_STATION, Order.HOLD_AT_ALERT):
            st = world_to_body(self.station[None, :2], pose_est)[0]
            return {"mode": "hold", "station": st, "heading": float(wrap_angle(self.station[2] - pose_est[2]))}
        return None

    def perceive(self, t: float, pose_est, pose_true, nu=None, phase_a=None) -> Perception:
        """Render, segment, generate, overlay, select and freeze for one frame (the alert or a re-decision)."""
        t0 = self.clock()
        render = render_scene(self.scene, pose=np.asarray(pose_true, dtype=float))
        selector = self._make_selector(render, np.asarray(pose_true, dtype=float))
        try:
            mask = self._segment(render)
            no_water = getattr(self._segmenter, "last_reason", None) if self._segmenter is not None else None
            if no_water and self.config.segmentation != "ground_truth":
                # the frame holds no water the segmenter can trust: K = 0, and the log says why
                self._event(t, "no_plausible_water", reason=no_water)
            kw = {}
            cparams = dict(self.candidate_params)
            if self.candidate_model == "dynamics":
                kw["predictor"] = self._predictor(nu, phase_a)
                if self._turning(phase_a):
                    cparams["turn_primitives_deg"] = ()  # let a turn to look finish before offering another
            cands = generate_candidates(mask, render.camera, **cparams, **kw)
            overlay = draw_overlay(render.image, cands)
            decision = selector.select(cands, overlay)
        except Exception as exc:  # noqa: BLE001 - the loop never stops on a perception fault
            # a fault between the frame and the decision is a decision for station keeping,
            # said as such: no candidates, the selector named, the error in the event log
            _log.warning("t=%.2f s: perception failed (%s: %s); keeping station", t, type(exc).__name__, exc)
            self._event(t, "perception_failed", error=f"{type(exc).__name__}: {exc}")
            mask = np.zeros(render.image.shape[:2], dtype=bool)
            cands = CandidateSet(candidates=(), image_size=tuple(render.camera.image_size))
            overlay = render.image
            decision = Decision(choice_id=0, selector=getattr(selector, "name", self.selector_name), votes=(0,),
                                fallback_reason=FallbackReason.NO_CANDIDATES)
        plan = freeze(cands, pose_est, t_alert=t)
        wall = self.clock() - t0
        p = Perception(float(t), np.array(pose_est, dtype=float), render, mask, cands, overlay, plan,
                       decision, float(wall))
        self._selector_used = selector
        return p

    def _score(self, p: Perception, choice_id: int):
        """Hysteresis score of a choice of frame ``p`` (module docstring) and its kind."""
        sel = getattr(self, "_selector_used", None)
        if hasattr(sel, "standoffs") and hasattr(sel, "hazards_body_m"):
            try:
                d = float(sel.standoffs(p.candidates)[int(choice_id)])
                return self._normalise(d, sel), "relief_fraction"
            except Exception:  # noqa: BLE001 - a score that cannot be computed falls back to the confidence
                pass
        c = p.decision.confidence
        return float(0.0 if c is None else c), "confidence"

    def _normalise(self, standoff_m: float, sel) -> float:
        """(standoff after the horizon - standoff now) / (U H): the predicted relief as a fraction in [-1, 1]."""
        hz = np.asarray(sel.hazards_body_m, dtype=float).reshape(-1, 2)
        d_now = float(np.min(np.hypot(hz[:, 0], hz[:, 1])))
        reach = self.fallback_speed_m_s * float(sel.horizon_s)
        return float(np.clip((standoff_m - d_now) / reach, -1.0, 1.0)) if reach > 0 else 0.0

    @staticmethod
    def _turning(phase_a) -> bool:
        """The order in force is a station whose heading is still more than 5 deg away (a turn to look)."""
        return bool(phase_a is not None and phase_a.get("mode") == "hold"
                    and abs(phase_a.get("heading", 0.0)) > math.radians(5.0))

    def _continuation_score(self, p: Perception, kind: str, phase_a) -> float:
        """Score of the current order continued, seen from frame ``p``.

        The current order held for the horizon (the predictor's phase A
        extended); when it is a turn to look that has not finished (a station
        whose heading differs from the present one by more than 5 deg), the
        better of that and the look-ahead of the rest of the turn, scored as a
        new turn primitive would be (so turns compare with turns).
        """
        if kind == "confidence":
            d = self.active[0].decision if self.active is not None else None
            c = None if d is None else d.confidence
            return float(0.0 if c is None else c)
        sel = self._selector_used
        v = np.zeros(2) if self._nu is None else self._nu[:2]
        lat = self._latency_guess()
        H = float(sel.horizon_s)
        T = lat + H  # the new choice is scored H into its maneuver, which starts at the decision (lat)
        pred = TrackPredictor(v, T, phase_a=phase_a, speed_m_s=self.fallback_speed_m_s, horizon_s=T)
        hz = np.asarray(sel.hazards_body_m, dtype=float).reshape(-1, 2)
        x = pred.anchor_body_m  # where the current order puts the vessel at that time
        best = float(np.min(np.hypot(hz[:, 0] - x[0], hz[:, 1] - x[1])))
        if self._turning(phase_a):
            turn = TrackPredictor(v, lat, phase_a=phase_a, speed_m_s=self.fallback_speed_m_s,
                                  horizon_s=lat + max(60.0, H))
            phi = float(self.candidate_params.get("phi_max_rad", math.radians(35.0)))
            t, _, _, look = turn.turn_tracks([float(phase_a["heading"])], lat
                                             + float(self.config.replan_period_s or 0.0), phi)
            xl = np.array([np.interp(T, t, look[0, :, i]) for i in (0, 1)])
            best = max(best, float(np.min(np.hypot(hz[:, 0] - xl[0], hz[:, 1] - xl[1]))))
        return self._normalise(best, sel)

    def _apply_choice(self, p: Perception, choice_id: int):
        """Set the fallback order of ``choice_id`` of frame ``p``; returns the path (or None)."""
        cid = int(choice_id)
        path = fallback_path(p.plan, cid, self.fallback_speed_m_s, self.config.acceptance_radius_m,
                             candidates=p.candidates if cid else None)
        if path is not None:
            self._set(Order.FALLBACK_PATH, path, None)
            return path
        station = np.array(p.plan.station_pose, dtype=float)
        if cid:
            c = p.candidates.get(cid)
            if c.is_turn:
                station[2] = float(wrap_angle(station[2] + c.heading_change_rad))
        self._set(Order.FALLBACK_STATION, None, station)
        return None

    # ------------------------------------------------------------------ core
    def _set(self, order: Order, path=None, station=None):
        self.order, self.path = order, path
        self.station = None if station is None else np.array(station, dtype=float)

    def _event(self, t, name, **kw):
        self.events.append({"t": float(t), "event": name, **kw})

    def _replan(self, t, pose, pose_true, js) -> bool:
        """One step of the receding-horizon re-decision (module docstring); True when the order changed."""
        fallback_on = (self.order in (Order.FALLBACK_PATH, Order.FALLBACK_STATION) and self._alert_active
                       and not self.overridden and not js)
        if not fallback_on:
            self._replan_pending = None
            return False
        if self._replan_pending is not None and t >= self._replan_pending[0] - 1e-9:
            _, p, s_cur, kind = self._replan_pending
            self._replan_pending = None
            d = p.decision
            s_new, _ = self._score(p, d.choice_id) if kind != "confidence" else (
                float(0.0 if d.confidence is None else d.confidence), kind)
            margin = float(self.config.replan_margin)
            # a frame that failed or a selector that fell back to 0 (timeout, invalid reply, no candidates)
            # never replaces the order being executed: "I could not decide" is not a better choice
            reason = None if d.fallback_reason is None else str(getattr(d.fallback_reason, "value", d.fallback_reason))
            replace = replaces(s_new, s_cur, margin) and reason is None
            self._event(t, "redecision", t_frame=p.t_alert, choice_id=int(d.choice_id), selector=str(d.selector),
                        score_kind=kind, score_new=s_new, score_current=s_cur, margin=margin, replaced=replace,
                        K=int(p.candidates.K), fallback_reason=reason)
            if replace:
                path = self._apply_choice(p, d.choice_id)
                self.fallback = path
                self.active = (p, int(d.choice_id))
                self._event(t, "fallback_replaced", order=self.order.value, choice_id=int(d.choice_id),
                            t_frame=p.t_alert, path=None if path is None else path.waypoints.tolist(),
                            station=None if self.station is None else self.station.tolist())
                return True
            return False
        if self._replan_pending is None and self._next_frame_t is not None and t >= self._next_frame_t - 1e-9:
            phase_a = self._phase_a(pose)
            p = self.perceive(t, pose, pose_true, nu=self._nu, phase_a=phase_a)
            self.frames.append(p)
            _, kind = self._score(p, p.decision.choice_id)
            s_cur = self._continuation_score(p, kind, phase_a)
            lat = self.config.latency_s
            latency = float(p.decision.latency_s if lat is None else lat)
            self._replan_pending = (float(t) + latency, p, s_cur, kind)
            self._next_frame_t = float(t) + max(float(self.config.replan_period_s), latency)
            self._event(t, "redecision_frame", pose=np.asarray(pose).tolist(), K=int(p.candidates.K),
                        arrives_at=float(t) + latency)
        return False

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        alert = bool(inputs.get("alert", False))
        # float64 arrays are taken as they are (what np.asarray would return: the same object)
        pose = inputs["pose"]
        if type(pose) is not _NDARRAY or pose.dtype is not _F64:
            pose = np.asarray(pose, dtype=float)
        pose_true = inputs.get("pose_true")
        if pose_true is None:
            pose_true = pose
        elif type(pose_true) is not _NDARRAY or pose_true.dtype is not _F64:
            pose_true = np.asarray(pose_true, dtype=float)
        js = bool(inputs.get("joystick_active", False))
        nu = inputs.get("nu")
        if nu is not None and (type(nu) is not _NDARRAY or nu.dtype is not _F64):
            nu = np.asarray(nu, dtype=float)
        self._nu = nu
        changed = False
        # alert edges
        if alert and not self._alert_prev:
            self._alert_active = True
            self.t_alert = float(t)
            self.decided = False
            self.overridden = js
            self.fallback = None
            self.frames, self.active, self._replan_pending, self._next_frame_t = [], None, None, None
            p = self.perception = self.perceive(t, pose, pose_true, nu=self._nu)
            self.frames.append(p)
            lat = self.config.latency_s
            latency = float(p.decision.latency_s if lat is None else lat)
            self.t_decision = float(t) + latency
            self._latency = latency
            hz = [{"kind": h["kind"], "position_n": list(map(float, h["position_n"])),
                   "range_m": float(np.hypot(*h["position_body"])),
                   "bearing_deg": math.degrees(math.atan2(h["position_body"][1], h["position_body"][0]))}
                  for h in p.render.hazards]
            self._event(t, "alert", pose=pose.tolist(), hazards=hz, K=int(p.candidates.K))
            if not js:
                self._set(Order.HOLD_AT_ALERT, None, p.plan.station_pose)
                changed = True
        if not alert and self._alert_prev:
            self._alert_active = False
            self._event(t, "alert_cleared")
        self._alert_prev = alert
        # the decision arrives
        if self.t_decision is not None and not self.decided and t >= self.t_decision - 1e-9:
            self.decided = True
            d = self.perception.decision
            self._event(t, "decision", choice_id=int(d.choice_id), selector=str(d.selector),
                        latency_s=float(self._latency), measured_latency_s=float(d.latency_s),
                        fallback_reason=None if d.fallback_reason is None else str(getattr(
                            d.fallback_reason, "value", d.fallback_reason)),
                        see=d.see, implications=d.implications, action=d.action, confidence=d.confidence,
                        prompt_id=getattr(d, "prompt_id", None),
                        request_options=dict(getattr(d, "request_options", None) or {}))
            if self._alert_active and not self.overridden and not js:
                path = self._apply_choice(self.perception, d.choice_id)
                self.fallback = path
                self.active = (self.perception, int(d.choice_id))
                changed = True
                self._event(t, "fallback_started", order=self.order.value, choice_id=int(d.choice_id),
                            path=None if path is None else path.waypoints.tolist(),
                            station=None if self.station is None else self.station.tolist(),
                            speed_m_s=self.fallback_speed_m_s)
                if self.config.replan_period_s is not None:
                    self._next_frame_t = float(t) + float(self.config.replan_period_s)
        # receding-horizon re-decision
        if self.config.replan_period_s is not None:
            changed |= self._replan(t, pose, pose_true, js)
        # operator
        if js and not self._js_prev and self._alert_active:
            self.overridden = True
        if not js and self._js_prev and self._alert_active:
            self._hold_pending = True
        if js:
            self._hold_pending = False
        # hold where the operator left the vessel, set when the autonomy gets weight again (phase-out),
        # so the DP reference starts from the state the autonomy takes over
        phase_out = inputs.get("blend_phase") is BlendPhase.PHASE_OUT
        if self._hold_pending and self._alert_active and (phase_out or inputs.get("mode") is not Mode.MANUAL):
            self._hold_pending = False
            self._set(Order.HOLD_AT_RELEASE, None, pose)
            self._event(t, "hold_at_release", station=pose.tolist())
            changed = True
        # voyage plan resumes only when the alert has cleared and the operator has released
        if not self._alert_active and not js and self.order is not Order.VOYAGE:
            self._set(Order.VOYAGE, self.voyage_plan, None)
            self._event(t, "voyage_resumed")
            changed = True
        self._js_prev = js
        return {"order": self.order, "order_changed": changed, "path": self.path, "station": self.station,
                "alert_active": self._alert_active,
                "decision": self.perception.decision if self.decided else None,
                "t_decision": self.t_decision}


#: Flat real-valued outputs of :func:`flat_outputs` (for FMU / co-simulation adapters).
FLAT_OUTPUTS = ("order", "order_changed", "alert_active", "decided", "choice_id", "t_decision",
                "path_start_north", "path_start_east", "path_end_north", "path_end_east", "path_speed_m_s",
                "station_north", "station_east", "station_psi")

#: Codes of :class:`Order` in :func:`flat_outputs`.
ORDER_CODE = {Order.VOYAGE: 0, Order.HOLD_AT_ALERT: 1, Order.FALLBACK_PATH: 2, Order.FALLBACK_STATION: 3,
              Order.HOLD_AT_RELEASE: 4}


def flat_outputs(out: dict) -> dict:
    """The outputs of :meth:`Supervisor.step` as named floats (:data:`FLAT_OUTPUTS`), NaN where absent.

    A path is given by its first and last waypoint (fallback paths have two;
    for the voyage plan an adapter keeps the plan itself, order code 0).
    """
    nan = math.nan
    path, st, d = out["path"], out["station"], out["decision"]
    wp = None if path is None else path.waypoints
    return {
        "order": float(ORDER_CODE[out["order"]]),
        "order_changed": 1.0 if out["order_changed"] else 0.0,
        "alert_active": 1.0 if out["alert_active"] else 0.0,
        "decided": 0.0 if d is None else 1.0,
        "choice_id": nan if d is None else float(d.choice_id),
        "t_decision": nan if out["t_decision"] is None else float(out["t_decision"]),
        "path_start_north": nan if wp is None else float(wp[0, 0]),
        "path_start_east": nan if wp is None else float(wp[0, 1]),
        "path_end_north": nan if wp is None else float(wp[-1, 0]),
        "path_end_east": nan if wp is None else float(wp[-1, 1]),
        "path_speed_m_s": nan if path is None else float(path.speeds_m_s[-1]),
        "station_north": nan if st is None else float(st[0]),
        "station_east": nan if st is None else float(st[1]),
        "station_psi": nan if st is None else float(st[2]),
    }
