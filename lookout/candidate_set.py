"""Candidate maneuvers as data: the contract between perception, selection and guidance.

The JSON form (``candidates.json``) is::

    {"image_size": [w, h], "d_min_px": 40, "station_keeping_id": 0,
     "candidates": [{"id": 1, "endpoint_body_m": [x, y], "endpoint_px": [u, v],
                     "polyline_body_m": [[x, y], ...], "polyline_px": [[u, v], ...],
                     "min_clearance_px": 57.2, "min_clearance_m": 3.1}, ...],
     "params": {...generation parameters...}}

``polyline_px`` holds the projections of the visible part of
``polyline_body_m`` (same sampling); ``first_visible`` is the index in
``polyline_body_m`` of the first visible sample. Ids run 1..K in selection
order; id 0 is station keeping and never appears in the list.

Dynamics-aware candidates (``candidates.model: dynamics``,
:func:`lookout.candidates.generate_candidates` with a predicted track) add,
per candidate, ``anchor_body_m`` (the start of the commanded path: the
predicted turn-in point, where the vessel is when the decision arrives) and
``track_t_s`` (the time of every ``polyline_body_m`` sample from the frame
[s]: the polyline *is* the predicted track, braking and turn-in included);
turn-to-look primitives add ``heading_change_rad`` (station keeping at the
anchor with that heading change; their endpoint is the anchor). The set adds
``station_track_body_m`` / ``station_track_t_s``: the predicted track of id
0. Straight candidates have none of these (the paper's set). BEV-gated
candidates (:meth:`lookout.bev.MetricCandidateSet.to_candidate_set`) add
``min_clearance_m``, the metric clearance of the swept hull along the track.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vessel_model.files import atomic_write_text
from vessel_model.config import ConfigError, as_array, as_float, load_json, reject_unknown, require

__all__ = ["Candidate", "CandidateSet", "STATION_KEEPING_ID", "MAX_CANDIDATES"]

STATION_KEEPING_ID = 0

#: The most candidates one set may hold: ids 1..20 stay legible as two-digit markers on a
#: 640x480 overlay (the paper's sets have K <= 15). ``--k`` is capped at this value.
MAX_CANDIDATES = 20

CANDIDATE_KEYS = ("id", "endpoint_body_m", "endpoint_px", "polyline_body_m", "polyline_px", "min_clearance_px",
                  "first_visible", "anchor_body_m", "track_t_s", "heading_change_rad", "min_clearance_m")
SET_KEYS = ("image_size", "d_min_px", "station_keeping_id", "candidates", "params", "station_track_body_m",
            "station_track_t_s")


@dataclass(frozen=True)
class Candidate:
    """One maneuver in {b}: a straight line from the bow anchor (the paper), a predicted track, or a turn to look.

    Attributes
    ----------
    id : int
        1..K in thinning order.
    endpoint_body_m : ndarray, shape (2,)
        Endpoint in {b} [m].
    endpoint_px : ndarray, shape (2,)
        Endpoint pixel (u, v).
    polyline_body_m : ndarray, shape (N_l, 2)
        All samples from the anchor to the endpoint in {b} [m].
    polyline_px : ndarray, shape (M, 2)
        Pixels of the visible samples ``polyline_body_m[first_visible:]``.
    min_clearance_px : float
        Smallest clearance D over the visible samples [px].
    first_visible : int
        Index of the first visible sample.
    anchor_body_m : ndarray, shape (2,), or None
        Start of the commanded leg in {b} [m] (dynamics-aware: the predicted
        turn-in point); None: the first polyline sample (the straight set).
    track_t_s : ndarray, shape (N_l,), or None
        Time of every polyline sample from the frame [s] when the polyline is a
        predicted track; None for a straight line.
    heading_change_rad : float or None
        Turn-to-look primitive: station keeping with this heading change [rad]
        (its polyline is the track it opens); None for a leg.
    min_clearance_m : float or None
        Metric clearance of the swept hull to anything the BEV did not observe free along the
        track [m] (a lower bound, :class:`lookout.bev.TrackGate`); None for the camera-gated sets.
    """

    id: int
    endpoint_body_m: np.ndarray
    endpoint_px: np.ndarray
    polyline_body_m: np.ndarray
    polyline_px: np.ndarray
    min_clearance_px: float
    first_visible: int = 0
    anchor_body_m: np.ndarray | None = None
    track_t_s: np.ndarray | None = None
    heading_change_rad: float | None = None
    min_clearance_m: float | None = None

    @property
    def anchor(self) -> np.ndarray:
        """Start of the commanded path in {b} [m]: ``anchor_body_m``, else the first polyline sample."""
        return np.asarray(self.polyline_body_m[0] if self.anchor_body_m is None else self.anchor_body_m, dtype=float)

    @property
    def is_turn(self) -> bool:
        """A turn-to-look primitive (station keeping with a heading change)."""
        return self.heading_change_rad is not None

    @property
    def bearing_rad(self) -> float:
        """Bearing of the endpoint from the anchor in {b} [rad], positive to starboard (a turn: its heading change)."""
        if self.is_turn:
            return float(self.heading_change_rad)
        d = self.endpoint_body_m - self.anchor
        return float(np.arctan2(d[1], d[0]))

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(self.endpoint_body_m - self.anchor))

    def to_dict(self) -> dict:
        return {"id": int(self.id),
                "endpoint_body_m": [float(v) for v in self.endpoint_body_m],
                "endpoint_px": [float(v) for v in self.endpoint_px],
                "polyline_body_m": np.round(self.polyline_body_m, 4).tolist(),
                "polyline_px": np.round(self.polyline_px, 3).tolist(),
                "min_clearance_px": round(float(self.min_clearance_px), 3),
                "first_visible": int(self.first_visible),
                **({} if self.anchor_body_m is None else {"anchor_body_m": [float(v) for v in self.anchor_body_m]}),
                **({} if self.track_t_s is None else {"track_t_s": np.round(self.track_t_s, 3).tolist()}),
                **({} if self.heading_change_rad is None else {"heading_change_rad": float(self.heading_change_rad)}),
                **({} if self.min_clearance_m is None else {"min_clearance_m": round(float(self.min_clearance_m), 4)})}

    @classmethod
    def from_dict(cls, d: dict, source="<memory>", index: int = 0) -> "Candidate":
        key = f"candidates[{index}]"
        if not isinstance(d, dict):
            raise ConfigError(source, key, f"expected an object, got {type(d).__name__}")
        reject_unknown(d, CANDIDATE_KEYS, source, prefix=f"{key}.")
        for name in ("id", "endpoint_body_m", "endpoint_px", "polyline_body_m", "polyline_px", "min_clearance_px"):
            require(d, name, source, prefix=f"{key}.")
        cid = d["id"]
        if isinstance(cid, bool) or not isinstance(cid, (int, np.integer)):
            raise ConfigError(source, f"{key}.id", f"expected an integer id 1..K, got {cid!r}")
        poly_b = as_array(d["polyline_body_m"], f"{key}.polyline_body_m", (None, 2), source)
        # an empty list: the candidate is out of the camera's view (a BEV candidate astern)
        poly_px = np.zeros((0, 2)) if d["polyline_px"] == [] else as_array(d["polyline_px"], f"{key}.polyline_px",
                                                                           (None, 2), source)
        if len(poly_b) < 2:
            raise ConfigError(source, f"{key}.polyline_body_m", "expected at least 2 samples (anchor to endpoint)")
        if len(poly_px) > len(poly_b):
            raise ConfigError(source, f"{key}.polyline_px",
                              f"has {len(poly_px)} samples but polyline_body_m only {len(poly_b)}")
        first = d.get("first_visible", len(poly_b) - len(poly_px))
        if isinstance(first, bool) or not isinstance(first, (int, np.integer)) or not 0 <= first < len(poly_b):
            raise ConfigError(source, f"{key}.first_visible",
                              f"expected an integer index 0..{len(poly_b) - 1}, got {first!r}")
        return cls(id=int(cid),
                   endpoint_body_m=as_array(d["endpoint_body_m"], f"{key}.endpoint_body_m", (2,), source),
                   endpoint_px=as_array(d["endpoint_px"], f"{key}.endpoint_px", (2,), source),
                   polyline_body_m=poly_b, polyline_px=poly_px,
                   min_clearance_px=as_float(d["min_clearance_px"], f"{key}.min_clearance_px", source, min_value=0.0),
                   first_visible=int(first),
                   anchor_body_m=None if d.get("anchor_body_m") is None
                   else as_array(d["anchor_body_m"], f"{key}.anchor_body_m", (2,), source),
                   track_t_s=None if d.get("track_t_s") is None
                   else as_array(d["track_t_s"], f"{key}.track_t_s", (len(poly_b),), source),
                   heading_change_rad=None if d.get("heading_change_rad") is None
                   else as_float(d["heading_change_rad"], f"{key}.heading_change_rad", source),
                   min_clearance_m=None if d.get("min_clearance_m") is None
                   else as_float(d["min_clearance_m"], f"{key}.min_clearance_m", source))


@dataclass(frozen=True)
class CandidateSet:
    """The gated, thinned candidates of one frame (possibly empty: K = 0 means station keeping)."""

    candidates: tuple
    image_size: tuple
    d_min_px: float = 40.0
    params: dict = field(default_factory=dict)
    station_keeping_id: int = STATION_KEEPING_ID
    station_track_body_m: np.ndarray | None = None
    station_track_t_s: np.ndarray | None = None

    @property
    def model(self) -> str:
        """``"straight"`` (the paper's set) or ``"dynamics"`` (predicted tracks), from ``params``."""
        return str(self.params.get("model", "straight"))

    @property
    def K(self) -> int:
        return len(self.candidates)

    @property
    def ids(self) -> list:
        return [c.id for c in self.candidates]

    def __len__(self) -> int:
        return len(self.candidates)

    def __iter__(self):
        return iter(self.candidates)

    def get(self, cid: int) -> Candidate:
        """The candidate with id ``cid`` (1..K); ``KeyError`` otherwise."""
        for c in self.candidates:
            if c.id == cid:
                return c
        raise KeyError(f"no candidate with id {cid} (ids are {self.ids})")

    def to_dict(self) -> dict:
        return {"image_size": [int(v) for v in self.image_size], "d_min_px": self.d_min_px,
                "station_keeping_id": self.station_keeping_id,
                "candidates": [c.to_dict() for c in self.candidates],
                "params": self.params,
                **({} if self.station_track_body_m is None else {
                    "station_track_body_m": np.round(self.station_track_body_m, 4).tolist(),
                    "station_track_t_s": np.round(self.station_track_t_s, 3).tolist()})}

    def to_json(self, path) -> None:
        """Write ``candidates.json`` atomically (no half-written file under its name)."""
        atomic_write_text(path, json.dumps(self.to_dict(), indent=1, allow_nan=False))

    @classmethod
    def from_dict(cls, d: dict, source="<memory>") -> "CandidateSet":
        if not isinstance(d, dict):
            raise ConfigError(source, None, "expected a JSON object with 'candidates'")
        reject_unknown(d, SET_KEYS, source)
        for key in ("image_size", "candidates"):
            require(d, key, source)
        if not isinstance(d["candidates"], list):
            raise ConfigError(source, "candidates", "expected a list")
        if len(d["candidates"]) > MAX_CANDIDATES:
            raise ConfigError(source, "candidates", f"expected at most {MAX_CANDIDATES} candidates (the most the "
                                                    f"overlay numbers legibly), got {len(d['candidates'])}")
        size = d["image_size"]
        if (not isinstance(size, list) or len(size) != 2
                or any(isinstance(v, bool) or not isinstance(v, int) or v < 1 for v in size)):
            raise ConfigError(source, "image_size", f"expected [width, height] in px (two integers >= 1), got {size!r}")
        cands = tuple(Candidate.from_dict(c, source, i) for i, c in enumerate(d["candidates"]))
        ids = [c.id for c in cands]
        if sorted(ids) != list(range(1, len(ids) + 1)):
            raise ConfigError(source, "candidates", f"expected ids 1..{len(ids)}, got {ids}")
        sk = d.get("station_keeping_id", STATION_KEEPING_ID)
        if isinstance(sk, bool) or sk != STATION_KEEPING_ID:
            raise ConfigError(source, "station_keeping_id",
                              f"expected {STATION_KEEPING_ID} (id 0 is always station keeping), got {sk!r}")
        params = d.get("params", {})
        if not isinstance(params, dict):
            raise ConfigError(source, "params", f"expected an object, got {type(params).__name__}")
        return cls(candidates=cands, image_size=(int(size[0]), int(size[1])),
                   d_min_px=as_float(d.get("d_min_px", 40.0), "d_min_px", source, min_value=0.0),
                   params=dict(params), station_keeping_id=STATION_KEEPING_ID,
                   station_track_body_m=None if d.get("station_track_body_m") is None
                   else as_array(d["station_track_body_m"], "station_track_body_m", (None, 2), source),
                   station_track_t_s=None if d.get("station_track_t_s") is None
                   else as_array(d["station_track_t_s"], "station_track_t_s", (None,), source))

    @classmethod
    def from_json(cls, path) -> "CandidateSet":
        path = Path(path)
        if not path.is_file():
            raise ConfigError(path, None, "file not found (expected candidates.json written by 'semantic-lookout candidates')")
        data = load_json(path, "candidates.json written by 'semantic-lookout candidates'")
        return cls.from_dict(data, source=str(path))
