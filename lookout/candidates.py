"""Candidate fallback maneuvers: sampling, projection, pixel-space gating and thinning.

The paper's Algorithm 1, vectorised over all N_raw x N_l samples:

1. endpoints e_i in {b} on an annulus sector around the bow anchor a:
   ``e = a + r [cos phi, sin phi]`` with ``r in [R_min, R_max]``,
   ``|phi| <= phi_max`` (a deterministic low-discrepancy R2 sequence, so the
   same frame always gives the same candidates);
2. each straight line a -> e_i sampled at N_l points (t = 0 .. 1, both ends
   included) and projected on the water plane, ``u = Pi(K, R_cb (p_b - r_cb))``;
   a sample is visible when in front of the camera and inside the image;
3. gate: with k0 the first visible sample, every sample k0..N_l must be
   visible, on water, W(u_k) = 1, and have clearance D(u_k) >= d_min
   (pixel looked up at the nearest integer pixel); the endpoint must be
   visible;
4. farthest-point thinning of the survivors' endpoint pixels to K
   (Appendix Alg. "Farthest-point thinning", with the optional minimum
   separation delta_px); ids 1..K in selection order; id 0 = station keeping.

Default parameters and why (DEFAULT_CAMERA: 1280x720, f = 900 px, 2.2 m above
the water, pitched 6 deg down):

- ``r_min_m = 8``: the image bottom row sees the water 5.7 m ahead of the
  body origin, i.e. 1.7 m past the bow anchor; 8 m keeps every line long
  enough to have several visible samples and to be a real maneuver
  (about 16 s at 1 kn).
- ``r_max_m = 35``: endpoints stay about 50 px below the horizon (row 318 vs
  265 at 35 m ahead), so the d_min = 40 px margin can still hold there; a
  1 kn maneuver of 35 m takes about 70 s, beyond the risk-relief horizon of 60 s.
- ``phi_max = 35 deg``: every endpoint of the annulus is inside the frame
  (u <= 1219 px at 35 m, 35 deg); the camera's half field of view is 35.4 deg.
- ``n_raw = 1200`` endpoints (>= 1000), ``n_line = 48`` samples per line
  (>= 40; at most ~0.73 m between samples on the longest line, so at most a
  few pixels between projected samples).
- ``k = 15``, ``d_min_px = 40`` (the paper), ``delta_px = 0`` (no extra
  minimum separation, as in the paper's runs).

Candidate models (``model``)
----------------------------
``straight`` (default, the paper): the lines above, from the fixed bow anchor.

``dynamics``: where the vessel will actually be. A *track predictor* (any
object with ``anchor_body_m`` and ``predict(endpoints_body_m) ->
PredictedTracks``, e.g. :class:`hil.fallback.predict.TrackPredictor`, fitted
to the closed loop; passed in, so ``lookout`` does not depend on ``hil``)
gives the predicted turn-in point (where the vessel is when the decision
arrives, after braking) and, for every raw endpoint, the predicted track
from the frame on. The endpoints are sampled on the same annulus around the
predicted anchor; the straight legs from there are pre-gated as in the paper
(cheap); the first ``POOL_FACTOR * K`` survivors in farthest-point order (the
prefix that thinning picks from first) are gated again on their predicted
track samples, and the survivors of both gates are thinned to K; the overlay
draws the tracks (a curve where the track is curved); each
candidate keeps its track (``track_t_s``) and the set keeps the predicted
track of station keeping, which the ``oracle`` and the risk relief score
(:func:`lookout.risk.maneuver_positions`).

Turn-to-look primitives (``turn_primitives_deg``, e.g. ``[-60, -30, 30,
60]``; none by default, and only with ``dynamics``): station keeping at the
predicted anchor with a heading change, pre-approved motions numbered after
the gated candidates (K+1, ...), drawn as an arc at the bottom of the
overlay. They bring water outside the current camera view into view for a
re-decision (``supervisor.replan_period_s``). They are not gated (the vessel
stays where it is) and carry ``min_clearance_px = 0``; their polyline is the
track they open (the turn, then a leg straight ahead along the new heading
once a re-decision can act, toward the outer edge of the new camera fan,
``dpsi + sign(dpsi) phi_max``), which is what the ``oracle`` scores.
"""
from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass

import numpy as np

from .camera import Camera
from .candidate_set import Candidate, CandidateSet
from .clearance import bottom_band_rows, water_clearance

__all__ = ["CandidateParams", "generate_candidates", "sample_endpoints", "farthest_point_thinning",
           "gate_lines", "PredictedTracks", "CANDIDATE_MODELS"]

#: Candidate models (``candidates.model``).
CANDIDATE_MODELS = ("straight", "dynamics")
#: Dynamics model: tracks are predicted for the first POOL_FACTOR * K endpoints in farthest-point order.
POOL_FACTOR = 4


@dataclass(frozen=True)
class PredictedTracks:
    """What a track predictor returns for n endpoints (positions in {b} of the frame pose).

    Attributes
    ----------
    t_s : ndarray, shape (T,)
        Times from the frame [s], increasing, ``t_s[0] = 0``.
    tracks_body_m : ndarray, shape (n, T, 2)
        Predicted position of the vessel reference point for each endpoint's leg [m].
    headings_rad : ndarray, shape (n, T) or None
        Predicted heading relative to the frame heading [rad].
    station_body_m : ndarray, shape (T, 2)
        Predicted track of station keeping (id 0) [m].
    anchor_body_m : ndarray, shape (2,)
        The predicted turn-in point: the start of every leg [m].
    t_anchor_s : float
        When the vessel is there (the decision arrives) [s].
    """

    t_s: np.ndarray
    tracks_body_m: np.ndarray
    headings_rad: np.ndarray | None
    station_body_m: np.ndarray
    anchor_body_m: np.ndarray
    t_anchor_s: float


@dataclass(frozen=True)
class CandidateParams:
    """Every parameter of candidate generation (SI units, radians).

    Attributes
    ----------
    k : int
        Target number of candidates K after thinning.
    d_min_px : float
        Minimum clearance D of every visible sample [px].
    anchor_body_m : tuple (x, y)
        Bow anchor in {b} [m], the start of every line.
    r_min_m, r_max_m : float
        Annulus radii measured from the anchor [m].
    phi_max_rad : float
        Half-angle of the annulus sector about the body x axis [rad].
    n_raw : int
        Number of sampled endpoints N_raw.
    n_line : int
        Samples per line N_l (anchor and endpoint included).
    delta_px : float
        Optional minimum separation of thinned endpoint pixels [px] (0 = none).
    bottom_band_px : int or None
        Bottom rows counted as water for the clearance (None: 2 % of the height).
    model : str
        ``"straight"`` (the paper) or ``"dynamics"`` (predicted tracks; needs a predictor).
    turn_primitives_deg : tuple of float
        Heading changes of the turn-to-look primitives [deg] (``dynamics`` only; none by default).
    """

    k: int = 15
    d_min_px: float = 40.0
    anchor_body_m: tuple = (4.0, 0.0)
    r_min_m: float = 8.0
    r_max_m: float = 35.0
    phi_max_rad: float = math.radians(35.0)
    n_raw: int = 1200
    n_line: int = 48
    delta_px: float = 0.0
    bottom_band_px: int | None = None
    model: str = "straight"
    turn_primitives_deg: tuple = ()

    def __post_init__(self):
        if self.model not in CANDIDATE_MODELS:
            raise ValueError(f"model: expected one of {list(CANDIDATE_MODELS)}, got {self.model!r}")
        prims = tuple(float(v) for v in (self.turn_primitives_deg or ()))
        if any(not (math.isfinite(v) and 0.0 < abs(v) <= 180.0) for v in prims):
            raise ValueError(f"turn_primitives_deg: expected heading changes in [-180, 180] deg, not 0, got {prims}")
        if prims and self.model != "dynamics":
            raise ValueError("turn_primitives_deg: turn-to-look primitives need model 'dynamics'")
        from .candidate_set import MAX_CANDIDATES
        if prims and self.k + len(prims) > MAX_CANDIDATES:
            raise ValueError(f"turn_primitives_deg: k + {len(prims)} primitives exceeds the {MAX_CANDIDATES} ids the "
                             f"overlay numbers (k = {self.k})")
        object.__setattr__(self, "turn_primitives_deg", prims)
        if int(self.k) != self.k or self.k < 0:
            raise ValueError(f"k must be a non-negative integer, got {self.k}")
        if not (self.d_min_px >= 0 and math.isfinite(self.d_min_px)):
            raise ValueError(f"d_min_px must be finite and >= 0, got {self.d_min_px}")
        if len(self.anchor_body_m) != 2:
            raise ValueError(f"anchor_body_m must be (x, y), got {self.anchor_body_m}")
        if not (0 < self.r_min_m <= self.r_max_m and math.isfinite(self.r_max_m)):
            raise ValueError(f"expected 0 < r_min_m <= r_max_m, got {self.r_min_m}, {self.r_max_m}")
        if not (0 <= self.phi_max_rad <= math.pi):
            raise ValueError(f"phi_max_rad must lie in [0, pi], got {self.phi_max_rad}")
        if int(self.n_raw) != self.n_raw or self.n_raw < 1:
            raise ValueError(f"n_raw must be a positive integer, got {self.n_raw}")
        if int(self.n_line) != self.n_line or self.n_line < 2:
            raise ValueError(f"n_line must be an integer >= 2, got {self.n_line}")
        if not self.delta_px >= 0:
            raise ValueError(f"delta_px must be >= 0, got {self.delta_px}")
        object.__setattr__(self, "k", int(self.k))
        object.__setattr__(self, "n_raw", int(self.n_raw))
        object.__setattr__(self, "n_line", int(self.n_line))
        object.__setattr__(self, "anchor_body_m", tuple(float(v) for v in self.anchor_body_m))

    @classmethod
    def from_kwargs(cls, **kwargs) -> "CandidateParams":
        """Build from keyword arguments; ``d_min`` is accepted as an alias of ``d_min_px``.

        Raises
        ------
        TypeError
            For an unrecognised keyword.
        """
        if "d_min" in kwargs:
            if "d_min_px" in kwargs:
                raise TypeError("give d_min_px or its alias d_min, not both")
            kwargs["d_min_px"] = kwargs.pop("d_min")
        names = {f.name for f in dataclasses.fields(cls)}
        for key in kwargs:
            if key not in names:
                raise TypeError(f"unrecognized keyword: {key} (expected one of {sorted(names)})")
        return cls(**kwargs)

    @classmethod
    def from_record(cls, params: dict) -> "CandidateParams":
        """The parameters stored in a ``CandidateSet.params`` / ``candidates.json`` record.

        Informational entries (``phi_max_deg``, counts, ``segmenter``, ...) are
        skipped; regenerate with ``generate_candidates(mask, camera, **vars_of_this)``.
        """
        names = {f.name for f in dataclasses.fields(cls)}
        kw = {k: v for k, v in dict(params).items() if k in names}
        if "anchor_body_m" in kw:
            kw["anchor_body_m"] = tuple(kw["anchor_body_m"])
        if "turn_primitives_deg" in kw:
            kw["turn_primitives_deg"] = tuple(kw["turn_primitives_deg"])
        return cls(**kw)

    def to_kwargs(self) -> dict:
        """Keyword arguments of :func:`generate_candidates` for these parameters."""
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}

    def to_dict(self, image_height: int | None = None) -> dict:
        """JSON-ready parameters (``phi_max_deg`` added for readers; band resolved if the height is known)."""
        d = dataclasses.asdict(self)
        d["anchor_body_m"] = list(self.anchor_body_m)
        d["turn_primitives_deg"] = list(self.turn_primitives_deg)
        d["phi_max_deg"] = math.degrees(self.phi_max_rad)
        if image_height is not None:
            d["bottom_band_px"] = bottom_band_rows(image_height, self.bottom_band_px)
        d["sampling"] = "R2 low-discrepancy sequence over (r, phi), uniform in r"
        d["pixel_lookup"] = "nearest integer pixel"
        return d


def sample_endpoints(params: CandidateParams) -> np.ndarray:
    """Endpoints of the raw candidates in {b}, shape (n_raw, 2) [m].

    The R2 sequence (Roberts 2018, generalised golden ratio g = 1.32472)
    ``s_i = frac(0.5 + i / g), t_i = frac(0.5 + i / g^2)`` is mapped to
    ``r = R_min + s (R_max - R_min)``, ``phi = phi_max (2 t - 1)``:
    deterministic, evenly spread, any count.
    """
    g = 1.324717957244746  # plastic number, root of x^3 = x + 1
    i = np.arange(params.n_raw, dtype=float)
    s = np.mod(0.5 + i / g, 1.0)
    t = np.mod(0.5 + i / (g * g), 1.0)
    r = params.r_min_m + s * (params.r_max_m - params.r_min_m)
    phi = params.phi_max_rad * (2.0 * t - 1.0)
    a = np.asarray(params.anchor_body_m)
    return np.column_stack([a[0] + r * np.cos(phi), a[1] + r * np.sin(phi)])


@functools.lru_cache(maxsize=8)
def _raw_lines(params: CandidateParams):
    """Endpoints (n_raw, 2) and sampled lines (n_raw, n_line, 2) in {b} [m]; read-only, cached per parameters."""
    ends = sample_endpoints(params)
    t = np.linspace(0.0, 1.0, params.n_line)
    anchor = np.asarray(params.anchor_body_m)
    lines = anchor + t[None, :, None] * (ends - anchor)[:, None, :]
    ends.setflags(write=False)
    lines.setflags(write=False)
    return ends, lines


def farthest_point_thinning(points, k: int, delta_px: float = 0.0) -> np.ndarray:
    """Farthest-point thinning of 2-D points (the paper's appendix algorithm).

    Parameters
    ----------
    points : array_like, shape (n, 2)
        Endpoint pixels u_i [px].
    k : int
        Target count K.
    delta_px : float
        Optional minimum separation [px]; 0 disables it.

    Returns
    -------
    ndarray of int, shape (K',)
        Indices into ``points`` in selection order, ``K' <= min(K, n)``.

    Notes
    -----
    If ``n <= K`` and ``delta_px == 0`` all indices are returned in input order.
    Otherwise the first pick is the most isolated point,
    ``argmax_i min_{j != i} d2_ij``; then repeatedly the point whose squared
    distance to the selected set, ``m_i = min_{j in I} d2_ij``, is largest,
    stopping early when ``delta_px > 0`` and ``m_i* < delta_px^2``. Ties go to
    the lowest index (``argmax``). The nearest-neighbour step uses a k-d tree
    and recomputes the squared distance of each found pair, so the result is
    the same as with the full n x n matrix.
    """
    u = np.asarray(points, dtype=float).reshape(-1, 2)
    n = len(u)
    k = int(k)
    if n == 0 or k <= 0:
        return np.zeros(0, dtype=int)
    if n <= k and delta_px == 0:
        return np.arange(n)
    if n == 1:
        first = 0
    else:
        from scipy.spatial import cKDTree

        _, nn = cKDTree(u).query(u, k=2)
        own = np.arange(n)
        other = np.where(nn[:, 0] == own, nn[:, 1], nn[:, 0])  # duplicates may come first
        diff = u - u[other]
        iso = diff[:, 0] * diff[:, 0] + diff[:, 1] * diff[:, 1]
        first = int(np.argmax(iso))
    selected = [first]
    ux, uy = np.ascontiguousarray(u[:, 0]), np.ascontiguousarray(u[:, 1])
    dx, dy = ux - ux[first], uy - uy[first]
    m = dx * dx + dy * dy
    m[first] = -np.inf  # removed from U
    delta2 = float(delta_px) ** 2
    while len(selected) < k and len(selected) < n:
        i_star = int(np.argmax(m))
        if delta_px > 0 and m[i_star] < delta2:
            break
        selected.append(i_star)
        np.subtract(ux, ux[i_star], out=dx)
        np.subtract(uy, uy[i_star], out=dy)
        np.multiply(dx, dx, out=dx)
        np.multiply(dy, dy, out=dy)
        np.add(dx, dy, out=dx)
        np.minimum(m, dx, out=m)   # the selected stay at -inf (min with -inf)
        m[i_star] = -np.inf
    return np.asarray(selected, dtype=int)


def gate_lines(pixels, visible, water, clearance, d_min_px: float):
    """Pixel-space gate of sampled lines (vectorised over lines and samples).

    Parameters
    ----------
    pixels : ndarray, shape (n, N_l, 2)
        Projected samples (u, v) [px] (NaN allowed where not visible).
    visible : ndarray of bool, shape (n, N_l)
    water : ndarray of bool, shape (H, W)
        Water mask W (bottom band included).
    clearance : ndarray, shape (H, W)
        Clearance map D [px].
    d_min_px : float

    Returns
    -------
    keep : ndarray of bool, shape (n,)
        The line passes the gate.
    first_visible : ndarray of int, shape (n,)
        Index k0 of the first visible sample (0 where none is visible).
    min_clearance : ndarray, shape (n,)
        Smallest D over samples k0..N_l (-inf where a sample there is not visible).
    """
    n, n_l = visible.shape
    h, w = water.shape
    first = np.argmax(visible, axis=1)
    any_vis = visible.any(axis=1)
    in_seg = np.arange(n_l)[None, :] >= first[:, None]
    with np.errstate(invalid="ignore"):
        uu = np.clip(np.where(visible, np.rint(pixels[..., 0]), 0), 0, w - 1).astype(np.intp)
        vv = np.clip(np.where(visible, np.rint(pixels[..., 1]), 0), 0, h - 1).astype(np.intp)
    flat = vv * w + uu
    d = np.where(visible, np.asarray(clearance).ravel()[flat], -np.inf)
    on_water = visible & np.asarray(water).ravel()[flat]
    sample_ok = on_water & (d >= d_min_px)
    keep = any_vis & visible[:, -1] & np.all(sample_ok | ~in_seg, axis=1)
    min_clear = np.where(in_seg, d, np.inf).min(axis=1)
    return keep, first, min_clear


def _gate_raw_lines(lines, camera: Camera, water, clearance, d_min_px: float):
    """:func:`gate_lines` of the raw lines, projecting the full lines only of those whose endpoint passes.

    A line passes the gate only if its endpoint is visible, on water and at
    least ``d_min_px`` from non-water (the endpoint is always in the gated
    segment), so the endpoints are checked first and the lines are projected
    and gated for the survivors only (about a third of the work on the shipped
    scenes). The projection is row-wise, so every value is the one the full
    projection gives.

    Returns
    -------
    end_pix, end_vis : ndarray, shapes (n, 2) and (n,)
        Endpoint pixels and visibility of every line.
    idx : ndarray of int
        Lines that pass the gate, increasing.
    pix : ndarray, shape (len(idx), N_l, 2)
        Their projected samples.
    first, min_clear : ndarray, shape (len(idx),)
        Their first visible sample and smallest clearance (as :func:`gate_lines`).
    """
    h, w = water.shape
    end_pix, end_vis = camera.project(lines[:, -1])
    with np.errstate(invalid="ignore"):
        uu = np.clip(np.where(end_vis, np.rint(end_pix[:, 0]), 0), 0, w - 1).astype(np.intp)
        vv = np.clip(np.where(end_vis, np.rint(end_pix[:, 1]), 0), 0, h - 1).astype(np.intp)
    flat = vv * w + uu
    ok = end_vis & np.asarray(water).ravel()[flat] & (np.asarray(clearance).ravel()[flat] >= d_min_px)
    cand = np.flatnonzero(ok)
    pix, vis = camera.project(lines[cand])
    keep, first, min_clear = gate_lines(pix, vis, water, clearance, d_min_px)
    return end_pix, end_vis, cand[keep], pix[keep], first[keep], min_clear[keep]


def generate_candidates(water_mask, camera: Camera, *, clearance=None, predictor=None, **params) -> CandidateSet:
    """Gated, thinned candidate maneuvers for one frame.

    Parameters
    ----------
    water_mask : ndarray of bool, shape (H, W)
        Water mask of the (rectified) frame, (W, H) = ``camera.image_size``.
    camera : Camera
        The calibration of that frame.
    clearance : ndarray, shape (H, W), optional
        A precomputed clearance map (:func:`lookout.clearance.water_clearance`
        with the same ``bottom_band_px``); computed here when omitted.
    predictor : object, optional
        Track predictor of the ``dynamics`` model (module notes): ``anchor_body_m``
        (2,) and ``predict(endpoints_body_m) -> PredictedTracks``; with turn
        primitives also ``turn_tracks(heading_changes_rad, delay_s)``.
    **params
        Fields of :class:`CandidateParams` (``k``, ``d_min_px`` or ``d_min``,
        ``anchor_body_m``, ``r_min_m``, ``r_max_m``, ``phi_max_rad``,
        ``n_raw``, ``n_line``, ``delta_px``, ``bottom_band_px``).

    Returns
    -------
    CandidateSet
        Up to K candidates with ids 1..K in thinning order (possibly none),
        ``params`` holding every generation parameter and the counts
        ``n_visible_endpoints`` and ``n_survivors`` (lines that passed the gate).

    Raises
    ------
    ValueError
        A mask of the wrong shape, or model ``dynamics`` without a predictor;
        TypeError for an unknown parameter.
    """
    p = CandidateParams.from_kwargs(**params)
    if p.model == "dynamics":
        if predictor is None:
            raise ValueError("model 'dynamics' needs a track predictor (predictor=...)")
        return _generate_dynamics(water_mask, camera, clearance, predictor, p)
    w, h, water, clearance = _prepare(water_mask, camera, clearance, p)

    ends, lines = _raw_lines(p)
    _, end_vis, idx, pix, first, min_clear = _gate_raw_lines(lines, camera, water, clearance, p.d_min_px)

    sel = farthest_point_thinning(pix[:, -1], p.k, p.delta_px)   # positions in idx
    cands = []
    for cid, j in enumerate(sel, start=1):
        i, k0 = int(idx[j]), int(first[j])
        cands.append(Candidate(id=cid, endpoint_body_m=ends[i].copy(), endpoint_px=pix[j, -1].copy(),
                               polyline_body_m=lines[i].copy(), polyline_px=pix[j, k0:].copy(),
                               min_clearance_px=float(min_clear[j]), first_visible=k0))
    info = p.to_dict(image_height=h)
    info["n_visible_endpoints"] = int(end_vis.sum())
    info["n_survivors"] = int(len(idx))
    return CandidateSet(candidates=tuple(cands), image_size=(w, h), d_min_px=float(p.d_min_px), params=info)


def _prepare(water_mask, camera: Camera, clearance, p: CandidateParams):
    """Checked inputs of both candidate models: ``(w, h, water, clearance)``, the water mask with the
    bottom band set to water and the clearance map (computed when ``None``); ValueError on a wrong shape."""
    w, h = camera.image_size
    mask = np.asarray(water_mask)
    if mask.shape != (h, w):
        raise ValueError(f"water mask has shape {mask.shape}, expected (H, W) = {(h, w)} from the camera's image_size")
    band = bottom_band_rows(h, p.bottom_band_px)
    water = mask.astype(bool, copy=True)
    if band:
        water[-band:, :] = True
    if clearance is None:
        clearance = water_clearance(mask, band)
    elif np.shape(clearance) != (h, w):
        raise ValueError(f"clearance map has shape {np.shape(clearance)}, expected {(h, w)}")
    return w, h, water, clearance


def _turn_arc_px(dpsi: float, w: int, h: int, n: int = 12) -> np.ndarray:
    """Overlay arc of a turn primitive: from the bottom centre, turning by ``dpsi`` (radius grows with |dpsi|)."""
    r = (0.10 + 0.10 * min(abs(dpsi), math.pi) / math.radians(60.0)) * h
    a = np.linspace(0.0, dpsi, n)
    cx, cy = 0.5 * w, h - 0.04 * h
    return np.column_stack([cx + r * np.sin(a), cy - r * np.cos(a) + r - 0.12 * h])


def _generate_dynamics(water_mask, camera: Camera, clearance, predictor, p: CandidateParams) -> CandidateSet:
    """The ``dynamics`` model (module notes): endpoints around the predicted anchor, gated on predicted tracks."""
    w, h, water, clearance = _prepare(water_mask, camera, clearance, p)
    anchor = np.asarray(predictor.anchor_body_m, dtype=float).reshape(2)
    q = dataclasses.replace(p, anchor_body_m=(float(anchor[0]), float(anchor[1])), model="straight",
                            turn_primitives_deg=())
    # pre-gate: the straight legs from the predicted anchor (cheap, the paper's gate); farthest-point order of
    # the survivors' endpoints; the first POOL_FACTOR * K of that order are predicted and gated on their
    # tracks; the survivors of both gates are thinned to K (the FPS prefix is what thinning would pick first)
    ends_all, lines = _raw_lines(q)
    end_pix, end_vis, pre_idx, pre_pix, _, _ = _gate_raw_lines(lines, camera, water, clearance, p.d_min_px)
    pool = pre_idx[farthest_point_thinning(pre_pix[:, -1], POOL_FACTOR * max(p.k, 1), p.delta_px)]
    ends = ends_all[pool]
    pred = predictor.predict(ends)
    tracks = np.asarray(pred.tracks_body_m, dtype=float)
    t_s = np.asarray(pred.t_s, dtype=float)
    if tracks.shape != (len(ends), len(t_s), 2):
        raise ValueError(f"predictor: expected tracks of shape {(len(ends), len(t_s), 2)}, got {tracks.shape}")
    pix, vis = camera.project(tracks)
    keep, first, min_clear = gate_lines(pix, vis, water, clearance, p.d_min_px)
    epx = end_pix[pool]
    evis = end_vis
    idx = np.flatnonzero(keep)
    order = idx[farthest_point_thinning(epx[idx], p.k, p.delta_px)]
    cands = []
    for cid, i in enumerate(order, start=1):
        k0 = int(first[i])
        cands.append(Candidate(id=cid, endpoint_body_m=ends[i].copy(), endpoint_px=epx[i].copy(),
                               polyline_body_m=tracks[i].copy(), polyline_px=pix[i, k0:].copy(),
                               min_clearance_px=float(min_clear[i]), first_visible=k0,
                               anchor_body_m=anchor.copy(), track_t_s=t_s.copy()))
    if p.turn_primitives_deg:
        dps = np.radians(np.asarray(p.turn_primitives_deg, dtype=float))
        delay = float(getattr(predictor, "turn_lookahead_delay_s", 0.0))
        tt, trk, _, look = predictor.turn_tracks(dps, delay, p.phi_max_rad)
        for j, dpsi in enumerate(dps):
            arc = _turn_arc_px(float(dpsi), w, h)
            cands.append(Candidate(id=len(cands) + 1, endpoint_body_m=anchor.copy(), endpoint_px=arc[-1],
                                   polyline_body_m=np.asarray(look[j], dtype=float),
                                   polyline_px=arc, min_clearance_px=0.0, first_visible=0,
                                   anchor_body_m=anchor.copy(), track_t_s=np.asarray(tt, dtype=float),
                                   heading_change_rad=float(dpsi)))
    info = p.to_dict(image_height=h)
    info["anchor_body_m"] = anchor.tolist()
    info["t_anchor_s"] = float(pred.t_anchor_s)
    info["n_visible_endpoints"] = int(evis.sum())
    info["n_straight_survivors"] = int(len(pre_idx))
    info["n_predicted"] = int(len(pool))
    info["n_survivors"] = int(len(idx))
    info["n_turn_primitives"] = len(p.turn_primitives_deg)
    return CandidateSet(candidates=tuple(cands), image_size=(w, h), d_min_px=float(p.d_min_px), params=info,
                        station_track_body_m=np.asarray(pred.station_body_m, dtype=float).copy(),
                        station_track_t_s=t_s.copy())
