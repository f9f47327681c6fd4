"""``perception.mode``: camera-only gating (the paper) or metric gating on the BEV, all around the vessel.

The ``perception`` section of a demo scenario (every key optional)::

    perception:
      mode: bev              # bev | camera (default camera: the paper's pixel-margin gating)
      bev: {resolution_m: 0.25, size_m: 160}       # lookout.bev grid keys (lookout.bev.grid.GRID_KEYS) and
                                                   # use_camera, recentre_margin_m, min_valid_share, stale_s
      candidates: {k: 15, r_min_m: 8, r_max_m: 35, n_bearings: 72, margin_m: 1.0}   # lookout.bev.AroundParams
      background_period_s: 1.0    # BEV fusion period before an alert [s]
      bev_in_prompt: true         # bev mode: the VLM sees the camera overlay and the BEV side by side
      sensors:                    # the range sensors (lookout.sensors.config lists keys and ranges)
        lidar: {resolution_deg: 1.0, rate_hz: 5}
        radar: {max_range_m: 400}

(the scenario's own ``sensors`` section stays the navigation sensors'). The
range sensors and the BEV exist in both modes: the shield reads them. A bad
mode or key exits 2 with one line naming the file and the key.

``camera``: the candidates are the camera fan's, gated by the pixel margin
on the water mask (:func:`lookout.candidates.generate_candidates`), as in the
paper. ``bev``: :func:`lookout.bev.generate_around` on the supervisor's BEV:
endpoints on every bearing around the vessel (beams and astern included),
each kept only if the swept hull plus the margin stays in observed free
space; :func:`metric_candidate_set` turns them into the project's
:class:`lookout.CandidateSet` in {b} of the frame (straight legs from the
body origin, the paper's kinematics for the oracle; ``min_clearance_px``
holds the BEV free clearance in *metres*, so the ``clearance`` selector
maximises the metric clearance), numbered in the camera overlay where they
are visible and always in the BEV image (:func:`lookout.bev.render_bev`)
with the same numbers.

Prompt variant ``bev`` (``bev_in_prompt``, default on): the selector is
handed the numbered camera overlay and, as ``bev=``, the numbered BEV map; a
VLM built for a bev-mode scenario asks with the ``bev`` prompt of
:mod:`lookout.selector.prompts` (two images, the same numbers in both, paths
beside or behind the ferry only on the map). The offline selectors ignore the
map. :func:`side_by_side` puts the two images together for the ROC view and
the outputs.
"""
from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import cv2
import numpy as np

from lookout.bev import AroundParams, BevConfig, around_params, bev_config
from lookout.camera import world_to_body
from lookout.candidate_set import Candidate, CandidateSet
from vessel_model.config import ConfigError, as_float, reject_unknown

__all__ = [
    "PERCEPTION_KEYS",
    "PERCEPTION_MODES",
    "PerceptionConfig",
    "metric_candidate_set",
    "perception_config",
    "side_by_side",
]

PERCEPTION_MODES = ("camera", "bev")
PERCEPTION_KEYS = ("mode", "bev", "candidates", "background_period_s", "bev_in_prompt", "sensors")
_POLY_SAMPLES = 20


@dataclass(frozen=True)
class PerceptionConfig:
    """The parsed ``perception`` section (module docstring)."""

    mode: str = "camera"
    bev: BevConfig = field(default_factory=BevConfig)
    around: AroundParams = field(default_factory=AroundParams)
    background_period_s: float = 1.0
    bev_in_prompt: bool = True

    def __post_init__(self):
        if self.mode not in PERCEPTION_MODES:
            raise ValueError(f"mode: expected one of {list(PERCEPTION_MODES)}, got {self.mode!r}")


def perception_config(data: Mapping | None, source=None) -> PerceptionConfig:
    """:class:`PerceptionConfig` from the ``perception`` mapping of a scenario file ``source``.

    Raises
    ------
    ConfigError
        An unknown mode or key, a value out of range (naming the file and the key).
    """
    data = {} if data is None else data
    if not isinstance(data, Mapping):
        raise ConfigError(source, "perception", f"expected a mapping, got {data!r}")
    reject_unknown(data, set(PERCEPTION_KEYS), source, "perception.")
    mode = data.get("mode", "camera")
    if mode not in PERCEPTION_MODES:
        raise ConfigError(source, "perception.mode", f"expected one of {list(PERCEPTION_MODES)}, got {mode!r}")
    bev = bev_config(data.get("bev"), data.get("sensors"), source, prefix="perception.bev.",
                     sensors_prefix="perception.sensors.")
    around = around_params(data.get("candidates"), source, prefix="perception.candidates.")
    kw = {}
    if "background_period_s" in data:
        kw["background_period_s"] = as_float(data["background_period_s"], "perception.background_period_s", source,
                                             positive=True, max_value=bev.stale_s)
    if "bev_in_prompt" in data:
        if not isinstance(data["bev_in_prompt"], bool):
            raise ConfigError(source, "perception.bev_in_prompt", f"expected true or false, got {data['bev_in_prompt']!r}")
        kw["bev_in_prompt"] = data["bev_in_prompt"]
    return PerceptionConfig(mode=mode, bev=bev, around=around, **kw)


def metric_candidate_set(mset, camera, params: dict | None = None) -> tuple[CandidateSet, CandidateSet]:
    """The project's candidate sets of a :class:`lookout.bev.MetricCandidateSet` (module docstring).

    Returns
    -------
    all_set : CandidateSet
        Every candidate, ids as in the BEV, in {b} of ``mset.pose`` (what the selector chooses from).
    visible : CandidateSet
        Those whose endpoint the camera sees (what the camera overlay numbers).
    """
    pose = np.asarray(mset.pose, dtype=float)
    out, vis = [], []
    for c in mset.candidates:
        end_b = world_to_body(np.asarray(c.endpoint_n, dtype=float)[None], pose)[0]
        poly = np.linspace(0.0, 1.0, _POLY_SAMPLES)[:, None] * end_b[None, :]
        px, ok = camera.project(poly)
        first = len(poly)
        for i in range(len(poly) - 1, -1, -1):      # the visible tail of the polyline (endpoint side)
            if not ok[i]:
                break
            first = i
        seen = first < len(poly)
        cand = Candidate(id=int(c.id), endpoint_body_m=end_b, endpoint_px=px[-1] if seen else np.array([-1.0, -1.0]),
                         polyline_body_m=poly, polyline_px=px[first:] if seen else np.zeros((0, 2)),
                         min_clearance_px=max(0.0, float(c.min_clearance_m)),
                         first_visible=min(first, len(poly) - 1))
        out.append(cand)
        if seen:
            vis.append(cand)
    p = dict(params or {})
    p.update({"model": "bev", "margin_m": mset.params.margin_m, "station_clear": bool(mset.station_clear),
              "min_clearance_unit": "m"})
    size = tuple(camera.image_size)
    return (CandidateSet(candidates=tuple(out), image_size=size, params=p),
            CandidateSet(candidates=tuple(vis), image_size=size, params=p))


def side_by_side(camera_image: np.ndarray, bev_image: np.ndarray) -> np.ndarray:
    """The camera overlay with the BEV map to its right, the map scaled to the camera image's height."""
    h = camera_image.shape[0]
    b = bev_image
    if b.shape[0] != h:
        w = int(round(b.shape[1] * h / b.shape[0]))
        b = cv2.resize(b, (w, h), interpolation=cv2.INTER_AREA)
    return np.ascontiguousarray(np.concatenate([camera_image, b], axis=1))


def finite_or_none(v):
    """``float(v)`` when finite, else None (JSON-safe figures)."""
    v = float(v)
    return v if math.isfinite(v) else None
