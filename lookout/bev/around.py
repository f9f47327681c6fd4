"""Candidate maneuvers all around the vessel, gated metrically on the BEV grid, with a ground-truth audit.

Endpoints lie on ``n_bearings`` bearings relative to the heading (every
``360 / n_bearings`` deg, straight ahead, both beams and astern included) at
``n_radii`` distances in ``[r_min_m, r_max_m]`` from the vessel's reference
point. Each endpoint's maneuver is a kinematic leg (:func:`~lookout.bev.gating.leg_track`:
turn on the spot to the bearing, then straight to the endpoint), and all the
endpoints of one bearing share the prefix of the leg to ``r_max_m``: one
gated track per bearing says how far along it the hull plus the margin stays
in observed free space (its *reach*), and an endpoint survives when its
distance is within the reach. The survivors are thinned by farthest-point
thinning on their world endpoints (:func:`lookout.candidates.farthest_point_thinning`)
to K, numbered 1..K in selection order; 0 stays station keeping.

With a track predictor (``generate_around(..., predictor=...)``) the
candidates are dynamics-aware: the kinematic legs from the predicted turn-in
point pre-gate the endpoints, and each candidate's whole predicted track is
gated (the function's docstring).

:func:`audit_against_truth` replays the same legs against the scene's
polygons (the contact model) and counts the raw endpoints the gate accepted
although the hull plus the margin would touch an object (must be none) and
those it rejected although the truth was clear (the false rejects).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import partial
from typing import Mapping

import numpy as np

from vessel_model.config import ConfigError, as_array, as_float, reject_unknown
from vessel_model.params import KNOT

from ..camera import Camera, body_to_world, world_to_body
from ..candidate_set import Candidate, CandidateSet
from ..candidates import PredictedTracks, farthest_point_thinning
from ..geometry.contact import DEFAULT_MARGIN_M, ContactModel
from ..geometry.hull import HullShape
from .gating import TrackGate, densify_track, leg_track, wrap_angle
from .grid import OccupancyGrid

__all__ = ["AroundParams", "around_params", "MetricCandidate", "MetricCandidateSet", "generate_around",
           "audit_against_truth", "TruthAudit", "gate_predicted", "PredictedVerdicts", "predicted_poses",
           "OFF_IMAGE_PX", "POOL_FACTOR", "CLEARANCE_CAP_M"]

#: Candidate clearances are exact up to and reported capped at this value [m] (the ranking range).
CLEARANCE_CAP_M = 5.0
#: Dynamics-aware sets: how many pre-gated endpoints per candidate are predicted and gated on their tracks.
POOL_FACTOR = 3
#: The ``endpoint_px`` of a candidate out of the camera's view (drawn nowhere on the overlay).
OFF_IMAGE_PX = (-10000.0, -10000.0)


@dataclass(frozen=True)
class AroundParams:
    """Candidates around the vessel (SI units; the ``_deg`` key of the file is converted).

    Attributes
    ----------
    k : int
        Candidates after thinning, 1..20.
    r_min_m, r_max_m : float
        Endpoint distances from the reference point [m], 0 < r_min <= r_max.
    n_bearings, n_radii : int
        Bearings (equally spaced around the vessel, 0 = ahead) and distances per bearing.
    margin_m : float
        Clearance of the hull to anything not observed free [m].
    spacing_m : float
        Largest disk motion between gated samples [m].
    turn_rate_rad_s, speed_m_s : float
        Kinematics of the legs (for the sample times) [rad/s, m/s]; default 1 kn.
    astern : bool
        Legs abaft the beam run stern first (no turn of more than 90 deg).
    min_separation_m : float
        Minimum distance between thinned endpoints [m] (0: none).
    """

    k: int = 15
    r_min_m: float = 8.0
    r_max_m: float = 35.0
    n_bearings: int = 72
    n_radii: int = 4
    margin_m: float = DEFAULT_MARGIN_M
    spacing_m: float = 0.2
    turn_rate_rad_s: float = 0.2
    speed_m_s: float = 1.0 * KNOT
    astern: bool = False
    min_separation_m: float = 0.0


_INT_KEYS = {"k": (1, 20), "n_bearings": (4, 720), "n_radii": (1, 50)}
_FLOAT_KEYS = {"r_min_m": (0.0, 500.0, True), "r_max_m": (0.0, 500.0, True), "margin_m": (0.0, 20.0, False),
               "spacing_m": (0.0, 2.0, True), "turn_rate_rad_s": (0.0, 2.0, True), "speed_m_s": (0.0, 10.0, True),
               "min_separation_m": (0.0, 500.0, False)}


def around_params(data: Mapping | None, source=None, prefix: str = "perception.candidates.") -> AroundParams:
    """:class:`AroundParams` from a mapping; a bad value raises :class:`ConfigError` naming the key and range."""
    if data is None:
        data = {}
    if not isinstance(data, Mapping):
        raise ConfigError(source, prefix.rstrip("."), f"expected a mapping, got {data!r}")
    reject_unknown(data, set(_INT_KEYS) | set(_FLOAT_KEYS) | {"astern"}, source, prefix)
    kw = {}
    for key, (lo, hi) in _INT_KEYS.items():
        if key in data:
            v = data[key]
            if isinstance(v, bool) or not isinstance(v, int) or not lo <= v <= hi:
                raise ConfigError(source, f"{prefix}{key}", f"expected an integer in [{lo}, {hi}], got {v!r}")
            kw[key] = v
    for key, (lo, hi, open_lo) in _FLOAT_KEYS.items():
        if key in data:
            v = as_float(data[key], f"{prefix}{key}", source)
            if (v <= lo if open_lo else v < lo) or v > hi:
                raise ConfigError(source, f"{prefix}{key}",
                                  f"expected a number in {'(' if open_lo else '['}{lo:g}, {hi:g}], got {data[key]!r}")
            kw[key] = v
    if "astern" in data:
        if not isinstance(data["astern"], bool):
            raise ConfigError(source, f"{prefix}astern", f"expected true or false, got {data['astern']!r}")
        kw["astern"] = data["astern"]
    p = AroundParams(**kw)
    if p.r_min_m > p.r_max_m:
        raise ConfigError(source, f"{prefix}r_min_m", f"expected r_min_m <= r_max_m = {p.r_max_m:g}, got {p.r_min_m:g}")
    return p


@dataclass(frozen=True)
class MetricCandidate:
    """One gated maneuver in {n}.

    Attributes
    ----------
    id : int
        1..K (thinning order).
    endpoint_n : ndarray, shape (2,)
        Endpoint [N, E] [m].
    bearing_rad : float
        Bearing of the endpoint from the start, relative to the start heading (+ to starboard) [rad].
    length_m : float
        Distance from the start to the endpoint [m].
    poses : ndarray, shape (T, 3)
        The gated track (turn, then the leg) [N, E, psi].
    t_s : ndarray, shape (T,)
        Time of every pose from the start [s].
    min_clearance_m : float
        Smallest free clearance along the track (a lower bound) [m], capped at :data:`CLEARANCE_CAP_M`.
    """

    id: int
    endpoint_n: np.ndarray
    bearing_rad: float
    length_m: float
    poses: np.ndarray
    t_s: np.ndarray
    min_clearance_m: float

    def endpoint_body(self, pose) -> np.ndarray:
        """Endpoint in {b} of ``pose`` [m]."""
        c, s = math.cos(pose[2]), math.sin(pose[2])
        d = self.endpoint_n - np.asarray(pose[:2], float)
        return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])


@dataclass(frozen=True)
class MetricCandidateSet:
    """The candidates of one decision and what the gate saw.

    Attributes
    ----------
    candidates : tuple of MetricCandidate
    pose : ndarray, shape (3,)
        Start pose [N, E, psi].
    station_clear : bool
        Station keeping (the hull plus the margin where it is) is in observed free space.
    bearings_rad : ndarray, shape (n_bearings,)
        Bearings relative to the heading [rad].
    radii_m : ndarray, shape (n_radii,)
    reach_m : ndarray, shape (n_bearings,)
        How far along each bearing the gate lets the vessel go [m] (-1: not even the turn).
    accepted : ndarray, shape (n_bearings, n_radii), bool
        The raw endpoints that survived the gate.
    params : AroundParams
    anchor_body_m : ndarray, shape (2,), or None
        Dynamics-aware sets: the predicted turn-in point in {b} of ``pose`` where every leg starts
        (the decision's arrival); None: the legs start at ``pose``.
    t_anchor_s : float
        When the vessel is at the anchor, from ``pose``'s time [s] (0 for the kinematic legs).
    station_poses, station_t_s : ndarray, shapes (T, 3) and (T,), or None
        Dynamics-aware sets: the predicted track of station keeping (id 0) in {n} and its times.
    """

    candidates: tuple
    pose: np.ndarray
    station_clear: bool
    bearings_rad: np.ndarray
    radii_m: np.ndarray
    reach_m: np.ndarray
    accepted: np.ndarray
    params: AroundParams = field(default_factory=AroundParams)
    anchor_body_m: np.ndarray | None = None
    t_anchor_s: float = 0.0
    station_poses: np.ndarray | None = None
    station_t_s: np.ndarray | None = None

    @property
    def K(self) -> int:
        return len(self.candidates)

    def __len__(self) -> int:
        return len(self.candidates)

    def __iter__(self):
        return iter(self.candidates)

    @property
    def ids(self) -> list:
        return [c.id for c in self.candidates]

    def get(self, cid: int) -> MetricCandidate:
        for c in self.candidates:
            if c.id == cid:
                return c
        raise KeyError(f"no candidate with id {cid} (ids are {[c.id for c in self.candidates]})")

    def clearances(self) -> dict:
        """``{id: min_clearance_m}`` of every candidate (the BEV clearance the offline selectors rank by)."""
        return {c.id: c.min_clearance_m for c in self.candidates}

    def to_candidate_set(self, camera: Camera | None = None, image_size=None) -> CandidateSet:
        """The set as a :class:`~lookout.candidate_set.CandidateSet` in {b} of the start pose (same ids).

        Every candidate's polyline is its gated track (``track_t_s`` its times, the anchor the start
        pose), with ``min_clearance_m`` the BEV clearance, so the offline selectors and the oracle read
        it like a dynamics-aware set. With a ``camera``, the visible tail of each track is projected
        (``polyline_px``, ``endpoint_px``) for the camera overlay; a candidate whose endpoint is out of
        view gets no pixels (an empty ``polyline_px`` and an off-image ``endpoint_px``: it is numbered
        in the BEV image only). ``min_clearance_px`` is 0 (no camera gating).
        """
        if camera is not None:
            size = tuple(int(v) for v in camera.image_size)
        else:
            size = tuple(int(v) for v in (image_size or (640, 480)))
        out = []
        for c in self.candidates:
            poly_b = world_to_body(c.poses[:, :2], self.pose)
            end_px, poly_px, first = np.array(OFF_IMAGE_PX), np.zeros((0, 2)), len(poly_b) - 1
            if camera is not None:
                pix, vis = camera.project(poly_b)
                if vis[-1]:
                    hidden = np.flatnonzero(~vis)
                    first = int(hidden[-1]) + 1 if len(hidden) else 0
                    poly_px, end_px = pix[first:], pix[-1]
            anchor = np.zeros(2) if self.anchor_body_m is None else np.asarray(self.anchor_body_m, float)
            out.append(Candidate(id=c.id, endpoint_body_m=world_to_body(c.endpoint_n[None], self.pose)[0],
                                 endpoint_px=end_px, polyline_body_m=poly_b, polyline_px=poly_px,
                                 min_clearance_px=0.0, first_visible=first, anchor_body_m=anchor,
                                 track_t_s=np.asarray(c.t_s, float), min_clearance_m=c.min_clearance_m))
        T = max([float(c.t_s[-1]) for c in self.candidates], default=0.0)
        params = {"model": "bev" if self.anchor_body_m is None else "bev-dynamics", "t_anchor_s": self.t_anchor_s,
                  "k": self.params.k, "r_min_m": self.params.r_min_m, "r_max_m": self.params.r_max_m,
                  "n_bearings": self.params.n_bearings, "n_radii": self.params.n_radii,
                  "margin_m": self.params.margin_m, "station_clear": self.station_clear}
        if self.anchor_body_m is not None:
            params["anchor_body_m"] = [float(v) for v in self.anchor_body_m]
        if self.station_poses is not None:
            st_b, st_t = world_to_body(self.station_poses[:, :2], self.pose), np.asarray(self.station_t_s, float)
        else:
            st_b, st_t = np.zeros((2, 2)), np.array([0.0, max(T, 1.0)])
        return CandidateSet(candidates=tuple(out), image_size=size, d_min_px=0.0, params=params,
                            station_track_body_m=st_b, station_track_t_s=st_t)


def _bearing_legs(pose, params: AroundParams, hull: HullShape):
    """Dense legs to r_max for every bearing: poses (concatenated), owner bearing, along-leg distance, times."""
    n = params.n_bearings
    bearings = wrap_angle(np.arange(n) * (2 * math.pi / n))
    chunks, owner, along, times = [], [], [], []
    for j, b in enumerate(bearings):
        end = pose[:2] + params.r_max_m * np.array([math.cos(pose[2] + b), math.sin(pose[2] + b)])
        key, tk = leg_track(pose, end, params.turn_rate_rad_s, params.speed_m_s, params.astern)
        dense = densify_track(key[:3], hull, params.spacing_m)
        s = np.hypot(dense[:, 0] - pose[0], dense[:, 1] - pose[1])
        t_turn = tk[1]
        # during the turn the position stays; the time of a turn sample is its share of the heading change
        dpsi = abs(float(key[1, 2] - key[0, 2]))
        frac = np.where(dpsi > 0, np.abs(dense[:, 2] - pose[2]) / max(dpsi, 1e-12), 1.0)
        t = np.where(s <= 1e-9, np.clip(frac, 0, 1) * t_turn, t_turn + s / params.speed_m_s)
        chunks.append(dense)
        owner.append(np.full(len(dense), j))
        along.append(s)
        times.append(t)
    return bearings, np.concatenate(chunks), np.concatenate(owner), np.concatenate(along), np.concatenate(times)


def generate_around(grid: OccupancyGrid, hull: HullShape, pose, params: AroundParams | None = None,
                    predictor=None) -> MetricCandidateSet:
    """Gate endpoints all around the vessel on ``grid`` and thin the survivors to K (module docstring).

    Parameters
    ----------
    grid : OccupancyGrid
        The fused BEV (read, not changed).
    hull : HullShape
    pose : array_like, shape (3,)
        Where the maneuvers start [N, E, psi] (the vessel's pose, or its predicted turn-in point).
    params : AroundParams, optional
    predictor : object, optional
        A track predictor (the interface of :func:`lookout.candidates.generate_candidates`: ``anchor_body_m``
        and ``predict(endpoints_body_m) -> PredictedTracks`` in {b} of ``pose``, e.g. the closed loop's
        ``TrackPredictor``). Then the candidates are dynamics-aware: the endpoints lie around the predicted
        anchor, the kinematic legs from the anchor pre-gate them, the first ``3 K`` of their
        farthest-point order are predicted, and a candidate survives only if its whole predicted track
        (the hold until the decision arrives, braking, turn-in, the leg) keeps the hull plus the margin
        in observed free space; the survivors are thinned to K.
    """
    params = params or AroundParams()
    pose = as_array(pose, "pose", (3,), "generate_around")
    if predictor is not None:
        return _generate_predicted(grid, hull, pose, params, predictor)
    gate = TrackGate(grid, hull, params.margin_m, params.spacing_m, CLEARANCE_CAP_M)
    station = gate.check(pose[None], dense=True)
    bearings, P, owner, along, times = _bearing_legs(pose, params, hull)
    cl, _ = gate.clearance(P, dense=True)
    ok = cl >= gate.required_m
    radii = np.linspace(params.r_min_m, params.r_max_m, params.n_radii)
    n = params.n_bearings
    reach = np.full(n, -1.0)
    starts = np.searchsorted(owner, np.arange(n))
    ends = np.append(starts[1:], len(owner))
    for j in range(n):
        okj = ok[starts[j]:ends[j]]
        bad = np.flatnonzero(~okj)
        if len(bad) == 0:
            reach[j] = params.r_max_m + 1e-9
        elif bad[0] > 0:
            reach[j] = float(along[starts[j] + bad[0] - 1])
    accepted = (radii[None, :] <= reach[:, None] + 1e-9) & station.clear
    jj, ii = np.nonzero(accepted)
    ends_n = pose[:2] + radii[ii, None] * np.column_stack([np.cos(pose[2] + bearings[jj]),
                                                           np.sin(pose[2] + bearings[jj])])
    order = farthest_point_thinning(ends_n, params.k, params.min_separation_m)
    cands = []
    for cid, o in enumerate(order, start=1):
        j, i = int(jj[o]), int(ii[o])
        sl = slice(starts[j], ends[j])
        keep = along[sl] <= radii[i] + 1e-9
        poses = np.vstack([P[sl][keep], [[ends_n[o][0], ends_n[o][1], P[sl][keep][-1, 2]]]])
        t = np.append(times[sl][keep], times[sl][keep][-1] + (radii[i] - along[sl][keep][-1]) / params.speed_m_s)
        cands.append(MetricCandidate(id=cid, endpoint_n=ends_n[o], bearing_rad=float(bearings[j]),
                                     length_m=float(radii[i]), poses=poses, t_s=t,
                                     min_clearance_m=float(cl[sl][keep].min())))
    return MetricCandidateSet(candidates=tuple(cands), pose=pose, station_clear=bool(station.clear),
                              bearings_rad=bearings, radii_m=radii, reach_m=reach, accepted=accepted, params=params)


@dataclass(frozen=True)
class TruthAudit:
    """The gate's verdicts against the scene polygons (one decision).

    Attributes
    ----------
    raw : int
        Raw endpoints (bearings x radii).
    accepted, truth_clear : int
        Endpoints the gate accepted; endpoints whose leg keeps the hull plus the margin clear of every
        object by the polygons.
    unsafe_accepts : int
        Accepted although the truth is not clear (the number that must be 0).
    false_rejects : int
        Rejected although the truth is clear.
    false_reject_rate : float or None
        ``false_rejects / truth_clear`` (None when nothing is truly clear).
    min_true_clearance_m : float
        Smallest true clearance along the K thinned candidates' tracks [m] (inf without candidates).
    nearest_object : str
        The object of that smallest clearance.
    """

    raw: int
    accepted: int
    truth_clear: int
    unsafe_accepts: int
    false_rejects: int
    false_reject_rate: float | None
    min_true_clearance_m: float
    nearest_object: str

    def to_dict(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) and math.isfinite(v) else v)
                for k, v in self.__dict__.items()}


def audit_against_truth(result: MetricCandidateSet, model: ContactModel, hull: HullShape | None = None
                        ) -> TruthAudit:
    """Replay the raw legs of ``result`` against the scene polygons (module docstring)."""
    params = result.params
    hull = hull or model.hull
    bearings, P, owner, along, _ = _bearing_legs(result.pose, params, hull)
    truth = model.clearance_many(P)
    ok = truth >= params.margin_m
    n = params.n_bearings
    reach = np.full(n, -1.0)
    starts = np.searchsorted(owner, np.arange(n))
    ends = np.append(starts[1:], len(owner))
    for j in range(n):
        bad = np.flatnonzero(~ok[starts[j]:ends[j]])
        if len(bad) == 0:
            reach[j] = params.r_max_m + 1e-9
        elif bad[0] > 0:
            reach[j] = float(along[starts[j] + bad[0] - 1])
    true_clear = result.radii_m[None, :] <= reach[:, None] + 1e-9
    acc = result.accepted
    min_c, obj = math.inf, ""
    for c in result.candidates:
        tc = model.clearance_many(c.poses)
        k = int(np.argmin(tc))
        if tc[k] < min_c:
            min_c = float(tc[k])
            obj = model.clearance(c.poses[k]).name
    tcn = int(true_clear.sum())
    fr = int((true_clear & ~acc).sum())
    return TruthAudit(raw=int(acc.size), accepted=int(acc.sum()), truth_clear=tcn,
                      unsafe_accepts=int((acc & ~true_clear).sum()), false_rejects=fr,
                      false_reject_rate=(fr / tcn) if tcn else None, min_true_clearance_m=min_c, nearest_object=obj)


@dataclass(frozen=True)
class PredictedVerdicts:
    """The gate's verdicts on predicted tracks (one per endpoint of a :class:`~lookout.candidates.PredictedTracks`).

    Attributes
    ----------
    clear : ndarray, shape (n,), bool
        The track keeps the hull plus the margin in observed free space over its whole horizon.
    min_clearance_m : ndarray, shape (n,)
        Smallest free clearance along each track [m] (a lower bound).
    station_clear : bool
        The station-keeping track (id 0) is clear.
    station_clearance_m : float
    """

    clear: np.ndarray
    min_clearance_m: np.ndarray
    station_clear: bool
    station_clearance_m: float


def predicted_poses(pose, track_body_m, heading_rel_rad=None) -> np.ndarray:
    """World poses (T, 3) of a predicted track in {b} of ``pose`` (T, 2), headings relative to its heading (T,).

    Without headings each sample takes the direction of motion (the start heading while at rest).
    """
    pose = np.asarray(pose, float)
    pts = body_to_world(np.asarray(track_body_m, float), pose)
    if heading_rel_rad is not None:
        return np.column_stack([pts, pose[2] + np.asarray(heading_rel_rad, float)])
    d = np.diff(pts, axis=0)
    moving = np.hypot(d[:, 0], d[:, 1]) > 1e-6
    ang = np.arctan2(d[:, 1], d[:, 0])
    psi = np.full(len(pts), float(pose[2]))
    for i in range(1, len(pts)):
        psi[i] = ang[i - 1] if moving[i - 1] else psi[i - 1]
    return np.column_stack([pts, psi])


def _generate_predicted(grid, hull, pose, params: AroundParams, predictor) -> MetricCandidateSet:
    """:func:`generate_around` with a track predictor (its docstring)."""
    anchor_b = np.asarray(predictor.anchor_body_m, float).reshape(2)
    a_n = body_to_world(anchor_b[None], pose)[0]
    a_pose = np.array([a_n[0], a_n[1], pose[2] + float(getattr(predictor, "anchor_heading_rad", 0.0))])
    pre = generate_around(grid, hull, a_pose, replace(params, k=POOL_FACTOR * params.k))
    gate = TrackGate(grid, hull, params.margin_m, params.spacing_m, CLEARANCE_CAP_M)
    pool = list(pre.candidates)
    ends_b = world_to_body(np.array([c.endpoint_n for c in pool]).reshape(-1, 2), pose)
    pred = predictor.predict(ends_b)
    t_s = np.asarray(pred.t_s, float)
    tracks = np.asarray(pred.tracks_body_m, float).reshape(len(pool), len(t_s), 2)
    heads = None if pred.headings_rad is None else np.asarray(pred.headings_rad, float)
    world = [predicted_poses(pose, tracks[i], None if heads is None else heads[i]) for i in range(len(pool))]
    station_poses = predicted_poses(pose, np.asarray(pred.station_body_m, float))
    # every track resampled, then one distance field over the window they all reach
    dense = [gate.densify(w) for w in world] + [gate.densify(station_poses)]
    cl, _ = gate.clearance(np.concatenate(dense), dense=True)
    parts = np.split(cl, np.cumsum([len(d) for d in dense])[:-1])
    mins = np.array([float(c.min()) if len(c) else math.inf for c in parts])
    clear = mins >= gate.required_m
    station_clear = bool(clear[-1])
    ok = np.flatnonzero(clear[:-1])
    order = ok[farthest_point_thinning(np.array([pool[i].endpoint_n for i in ok]).reshape(-1, 2), params.k,
                                       params.min_separation_m)] if len(ok) else ok
    cands = []
    for cid, i in enumerate(order, start=1):
        c = pool[int(i)]
        cands.append(MetricCandidate(id=cid, endpoint_n=c.endpoint_n, bearing_rad=c.bearing_rad, length_m=c.length_m,
                                     poses=world[int(i)], t_s=t_s.copy(), min_clearance_m=float(mins[int(i)])))
    return MetricCandidateSet(candidates=tuple(cands), pose=pose, station_clear=station_clear,
                              bearings_rad=pre.bearings_rad, radii_m=pre.radii_m, reach_m=pre.reach_m,
                              accepted=pre.accepted, params=params, anchor_body_m=anchor_b,
                              t_anchor_s=float(pred.t_anchor_s), station_poses=station_poses, station_t_s=t_s.copy())


def gate_predicted(gate: TrackGate, pose, tracks: PredictedTracks) -> PredictedVerdicts:
    """Gate dynamics-aware predicted tracks (braking, turn-in and leg as the vessel model predicts them).

    Parameters
    ----------
    gate : TrackGate
        The gate on the latest grid.
    pose : array_like, shape (3,)
        The frame pose [N, E, psi] the tracks are relative to.
    tracks : PredictedTracks
        Positions in {b} of ``pose`` (n, T, 2) and headings relative to its heading (n, T), or None
        (then each sample's heading is the direction of motion, the start heading while at rest).
    """
    pose = as_array(pose, "pose", (3,), "gate_predicted")
    world = partial(predicted_poses, pose)

    tb = np.asarray(tracks.tracks_body_m, float)
    hd = None if tracks.headings_rad is None else np.asarray(tracks.headings_rad, float)
    clear = np.zeros(len(tb), bool)
    mins = np.full(len(tb), -np.inf)
    for i in range(len(tb)):
        v = gate.check(world(tb[i], None if hd is None else hd[i]))
        clear[i], mins[i] = v.clear, v.min_clearance_m
    st = gate.check(world(np.asarray(tracks.station_body_m, float), None))
    return PredictedVerdicts(clear=clear, min_clearance_m=mins, station_clear=st.clear,
                             station_clearance_m=st.min_clearance_m)
