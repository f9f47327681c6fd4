"""Small hand-made evaluation datasets (scene folders) for the evaluation tests."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from lookout.camera import DEFAULT_CAMERA
from lookout.candidate_set import Candidate, CandidateSet

ANCHOR = (4.0, 0.0)
SIZE = (160, 90)
CAMERA = DEFAULT_CAMERA.scaled(*SIZE)


def candidate(cid, endpoint, clearance=50.0, n=12) -> Candidate:
    """A straight candidate anchor -> endpoint, pixels projected with the small test camera."""
    a, p = np.asarray(ANCHOR, float), np.asarray(endpoint, float)
    s = np.linspace(0.0, 1.0, n)[:, None]
    poly = a + s * (p - a)
    px, _ = CAMERA.project(poly)
    return Candidate(id=cid, endpoint_body_m=p, endpoint_px=px[-1], polyline_body_m=poly, polyline_px=px,
                     min_clearance_px=float(clearance), first_visible=0)


def candidate_set(endpoints, clearances=None) -> CandidateSet:
    clearances = clearances or [50.0 + 10 * i for i in range(len(endpoints))]
    return CandidateSet(candidates=tuple(candidate(i + 1, e, c) for i, (e, c) in
                                         enumerate(zip(endpoints, clearances))), image_size=SIZE)


#: three candidates: ahead-port, straight ahead, ahead-starboard (20 m from the anchor)
THREE = [(4.0 + 20 * np.cos(np.radians(b)), 20 * np.sin(np.radians(b))) for b in (-30, 0, 30)]


def write_scene(root, sid, *, endpoints=THREE, raters=None, category="fire", policy="Fire on the quay: keep away.",
                hazard=(24.0, 10.0), synthetic=False, image=True, ratings=True, candidates=True,
                overlay=True, seed=0, extra_meta=None) -> Path:
    """Write one scene folder; flags switch single files off for bad-input tests."""
    import cv2

    d = Path(root) / sid
    d.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 255, size=(SIZE[1], SIZE[0], 3), dtype=np.uint8)
    if image:
        cv2.imwrite(str(d / "image.png"), img[:, :, ::-1])
    if overlay:
        cv2.imwrite(str(d / "overlay.png"), img[:, :, ::-1])
    CAMERA.to_yaml(d / "camera.yaml")
    if candidates:
        candidate_set(endpoints).to_json(d / "candidates.json")
    if ratings:
        raters = raters if raters is not None else [{"accept": [0, 1], "best": 1}] * 5
        (d / "ratings.json").write_text(json.dumps({"raters": raters}))
    meta = {"category": category, "policy": policy, "synthetic": synthetic}
    if hazard is not None:
        meta["hazard_body_m"] = list(hazard)
    meta.update(extra_meta or {})
    (d / "meta.json").write_text(json.dumps(meta))
    return d
