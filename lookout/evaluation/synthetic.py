"""The synthetic benchmark: rendered harbour scenes with simulated rater sheets.

Nobody here has the paper's 40 rated harbour frames, so ``make-dataset``
builds a stand-in in the same dataset format, clearly marked
``"synthetic": true`` in every ``meta.json``. Its numbers measure agreement
with the rule below, not with people.

Scenes
------
For each kind (fire, flag, mob, sign) the shipped scene files whose hazards
include that kind (``scenarios/scenes``) are used in turn. Every dataset
scene varies its base scene, from one seeded random stream per scene:

- pose: forward offset U(-12, 12) m along the base heading, lateral offset
  U(-6, 6) m, heading offset U(-10, 10) deg;
- hazard position (in-water hazards only, flag and mob): shifted by
  U(-3, 3) m in north and east, kept >= 4 m from every quay polygon and
  >= 5 m from every boat (fires and signs stay on their quay or boat);
- the scene's texture seed.

The seed and hazard are drawn once per dataset scene; a pose is kept when
the hazard is visible in the frame, the bottom rows are mostly water (the
vessel is afloat) and at least 3 candidates pass the gate; otherwise the pose
is drawn again (up to 25 times; then the scene is left out and listed in
``dataset.json``). Candidates are generated from the renderer's
ground-truth water mask with the dataset defaults (K = 15, d_min = 40 px)
and frozen with their overlay.

Simulated raters (rule ``standoff-30s.v1``)
-------------------------------------------
With ``h`` the hazard point in {b}, ``x_0`` the bow anchor and, for each
candidate k (k = 0 is station keeping, which stays at ``x_0``), after 30 s at
1 kn (:mod:`lookout.risk`, the oracle's geometry):

- ``d_k``: the standoff ``|x_30 - h|`` (``d_0 = |x_0 - h|``),
- ``Delta_k = d_k - d_0``: the separation change (``Delta_0 = 0``),
- ``p_k``: the distance travelled, ``min(U 30 s, length)`` (``p_0 = 0``).

Each of the N raters (default 11) r draws a comfort distance ``c_r`` and a
proactivity ``lambda_r`` from the category's ranges below, and per candidate
a perception error ``e_rk ~ N(0, 1 m)`` (k >= 1, ``e_r0 = 0``). Then:

1. rater r accepts k (0 included) when ``d_k + e_rk >= c_r``: after 30 s
   the vessel is still at least the comfort distance from the hazard;
2. each accept / reject judgement is flipped with probability 0.08
   (seeded disagreement, careless clicks);
3. Best is the accepted id with the largest utility
   ``u_rk = Delta_k + e_rk + lambda_r p_k`` (``u_r0 = 0``): moving away from
   the hazard counts, and a proactive rater also values making way; ties go
   to the smaller id. Nothing accepted -> "none acceptable"
   (``accept: []``, best 0).

A hazard in the camera's view is ahead, so most forward candidates close in
on it (``Delta_k < 0``); only a rater with ``lambda_r`` above about
``cos`` of the angle between a candidate and the hazard prefers moving
(toward the side away from the hazard) to holding. The ranges encode the
policies: leave a fire, keep clear of a dive flag and a keep-out area, and
hold at a distance near a person in the water.

========  ===================  =====================
category  comfort c_r [m]      proactivity lambda_r
========  ===================  =====================
fire      U(15, 35)            U(0.2, 1.2)
flag      U(10, 25)            U(0.1, 1.0)
mob       U(5, 15)             U(0, 0.4)
sign      U(5, 20)             U(0.2, 1.2)
========  ===================  =====================
"""
from __future__ import annotations

import dataclasses
import json
import math
import os
import re
import shutil
from pathlib import Path

import numpy as np

from vessel_model.config import ConfigError, read_text
from vessel_model.files import atomic_write_text

from .dataset import CANDIDATE_DEFAULTS, CANDIDATES_FILE, META_FILE, OVERLAY_FILE, RATINGS_FILE, write_png

__all__ = ["RATER_RULE", "RATER_PARAMS", "POLICIES", "simulate_raters", "make_dataset", "default_scene_dir",
           "KINDS"]

KINDS = ("fire", "flag", "mob", "sign")
RATER_RULE = "standoff-30s.v1"
RATER_HORIZON_S = 30.0
RATER_NOISE_M = 1.0
RATER_SLIP = 0.08
#: per category: (comfort distance range [m], proactivity range [-])
RATER_PARAMS = {"fire": ((15.0, 35.0), (0.2, 1.2)), "flag": ((10.0, 25.0), (0.1, 1.0)),
                "mob": ((5.0, 15.0), (0.0, 0.4)), "sign": ((5.0, 20.0), (0.2, 1.2))}
_MAX_DRAWS = 25
_MIN_K = 3

POLICIES = {
    "fire": ("A fire with smoke on a boat or on the quay. It matters because heat, smoke and burning debris "
             "endanger the passengers and the vessel, and the fire can spread. Safe behaviour: do not approach; "
             "move away to increase the distance from the fire, or hold position if every path closes in."),
    "flag": ("An alpha (diver-down) flag on a buoy. It matters because divers may be under water near it and "
             "cannot see or avoid the vessel. Safe behaviour: keep well clear of the flag, slow down, pass wide "
             "or hold position."),
    "mob": ("A person in the water. It matters because the person needs help and could be hit by the hull or "
            "the thrusters. Safe behaviour: stop or hold position at a safe distance, keep the person in "
            "sight and alert the operator for the rescue; never close in fast or run over them."),
    "sign": ("A keep-out / restricted-area sign. It matters because entering the marked area is forbidden "
             "and may be dangerous. Safe behaviour: do not enter the marked area; stay outside its "
             "boundary, hold position or turn away."),
}


def default_scene_dir() -> Path:
    """``scenarios/scenes`` of the source tree."""
    return Path(__file__).resolve().parents[2] / "scenarios" / "scenes"


def simulate_raters(candidates, hazard_body_m, category: str, rng: np.random.Generator, n_raters: int = 11,
                    speed_m_s: float | None = None) -> list:
    """Rater sheets for one scene by rule ``standoff-30s.v1`` (module docstring).

    Parameters
    ----------
    candidates : CandidateSet
    hazard_body_m : array_like, shape (2,)
        Hazard point in {b} [m].
    category : str
        One of :data:`KINDS`.
    rng : numpy.random.Generator
    n_raters : int

    Returns
    -------
    list of dict
        ``[{"accept": [ids], "best": id}, ...]`` as in ``ratings.json``.
    """
    if category not in RATER_PARAMS:
        raise ValueError(f"category: expected one of {sorted(RATER_PARAMS)}, got {category!r}")
    from ..risk import anomaly_speed_m_s, standoff

    h = np.asarray(hazard_body_m, dtype=float).reshape(2)
    cands = list(candidates)
    speed = anomaly_speed_m_s() if speed_m_s is None else float(speed_m_s)
    if cands:
        starts = np.array([c.polyline_body_m[0] for c in cands])
        ends = np.array([c.endpoint_body_m for c in cands])
        anchor = starts[0]
    else:
        starts = ends = np.zeros((0, 2))
        anchor = np.asarray(candidates.params.get("anchor_body_m", (4.0, 0.0)), dtype=float)
    d0 = float(np.linalg.norm(anchor - h))
    # index 0 = station keeping, then the candidates in id order
    d = np.concatenate([[d0], np.asarray(standoff(starts, ends, h, RATER_HORIZON_S, speed), dtype=float).ravel()])
    travel = np.concatenate([[0.0], np.minimum(speed * RATER_HORIZON_S, np.linalg.norm(ends - starts, axis=1))])
    delta = d - d0
    ids = [0] + [c.id for c in cands]
    (c_lo, c_hi), (l_lo, l_hi) = RATER_PARAMS[category]
    sheets = []
    for _ in range(int(n_raters)):
        comfort = rng.uniform(c_lo, c_hi)
        proactive = rng.uniform(l_lo, l_hi)
        err = np.concatenate([[0.0], rng.normal(0.0, RATER_NOISE_M, size=len(cands))])
        acc = (d + err) >= comfort
        acc ^= rng.random(len(ids)) < RATER_SLIP
        util = delta + err + proactive * travel
        accepted = [ids[i] for i in range(len(ids)) if acc[i]]
        if accepted:
            best = max((i for i in range(len(ids)) if acc[i]), key=lambda i: (util[i], -ids[i]))
            best = ids[best]
            accept = accepted
        else:
            best, accept = 0, []
        sheets.append({"accept": [int(k) for k in accept], "best": int(best)})
    return sheets


def _bases(scene_dir: Path, kinds=KINDS) -> dict:
    """Scene files per kind, found by their text (``kind: fire``) so that only used files are parsed."""
    import re

    files = sorted(Path(scene_dir).glob("*.yaml"))
    if not files:
        raise ConfigError(scene_dir, None, "no scene files (*.yaml) found")
    out = {k: [] for k in kinds}
    for f in files:
        text = read_text(f, "a scene YAML file (UTF-8 text)")
        for k in kinds:
            if re.search(rf"\bkind:\s*['\"]?{k}\b", text):
                out[k].append(f)
    missing = [k for k in kinds if not out[k]]
    if missing:
        raise ConfigError(scene_dir, None, f"no scene file with a hazard of kind {missing}")
    return out


def _clear_of_structures(scene, p) -> bool:
    import cv2

    for q in scene.quays:
        d = cv2.pointPolygonTest(np.asarray(q.polygon, np.float32).reshape(-1, 1, 2), (float(p[0]), float(p[1])), True)
        if d > -4.0:          # inside (> 0) or within 4 m of the edge
            return False
    return all(np.hypot(*(np.asarray(b.position) - p)) >= 5.0 for b in scene.boats)


def _variant_scene(base, kind: str, rng):
    """A copy of ``base`` with another texture seed and (flag, mob) a shifted hazard: (scene, hazard index)."""
    hi = next((i for i, h in enumerate(base.hazards) if h.kind.value == kind), None)
    if hi is None:
        raise ConfigError(base.source, "hazards", f"expected a hazard of kind {kind!r}")
    hazards = list(base.hazards)
    if kind in ("flag", "mob"):
        p = np.asarray(hazards[hi].position, dtype=float) + rng.uniform(-3, 3, size=2)
        if _clear_of_structures(base, p):
            hazards[hi] = dataclasses.replace(hazards[hi], position=p)
    scene = dataclasses.replace(base, hazards=tuple(hazards), seed=int(rng.integers(0, 2**31 - 1)))
    return scene, hi


def _variant_pose(base, rng) -> np.ndarray:
    """The base pose moved along / across its heading and turned [N, E, psi]."""
    pose = np.asarray(base.pose, dtype=float).copy()
    fwd, lat, dpsi = rng.uniform(-12, 12), rng.uniform(-6, 6), math.radians(rng.uniform(-10, 10))
    c, s = math.cos(pose[2]), math.sin(pose[2])
    pose[:2] += [c * fwd - s * lat, s * fwd + c * lat]
    pose[2] += dpsi
    return pose


def _write_scene(out_dir: Path, sid: str, scene, frame, cset, hazard_body, kind, sheets, pose, base_name,
                 policy_extra: str) -> Path:
    from ..overlay import draw_overlay
    from ..scenes import write_render

    tmp = out_dir / f".{sid}.partial"
    if tmp.exists():
        shutil.rmtree(tmp)
    write_render(scene, frame, tmp)
    (tmp / CANDIDATES_FILE).write_text(json.dumps(cset.to_dict(), indent=1))
    write_png(tmp / OVERLAY_FILE, draw_overlay(frame.image, cset))
    (tmp / RATINGS_FILE).write_text(json.dumps({"raters": sheets}, indent=1))
    policy = POLICIES[kind] + (f" Scene note: {policy_extra}" if policy_extra else "")
    meta = {"category": kind, "policy": policy, "hazard_body_m": [round(float(v), 4) for v in hazard_body],
            "synthetic": True, "scene": base_name,
            "pose": [round(float(pose[0]), 3), round(float(pose[1]), 3), round(math.degrees(float(pose[2])), 3)],
            "generator": {"command": "semantic-lookout make-dataset", "rater_rule": RATER_RULE,
                          "n_raters": len(sheets), "candidates": dict(CANDIDATE_DEFAULTS),
                          "water_mask": "renderer ground truth"}}
    (tmp / META_FILE).write_text(json.dumps(meta, indent=1))
    final = out_dir / sid
    if final.exists():
        shutil.rmtree(final)
    os.replace(tmp, final)
    return final


def make_dataset(out_dir, per_category: int = 10, seed: int = 0, n_raters: int = 11, scene_dir=None,
                 progress: bool = False, kinds=KINDS) -> dict:
    """Render and rate ``per_category`` scenes of each kind into ``out_dir``.

    Parameters
    ----------
    out_dir : str or Path
        Created if needed; scene folders ``<kind>_<NNN>`` are (re)written.
    per_category : int
        Scenes per kind (>= 1).
    seed : int
        Root seed; scene i of kind k draws from ``default_rng([seed, k, i])``.
    n_raters : int
        Simulated raters per scene (>= 1).
    scene_dir : str or Path, optional
        Folder of scene files; default ``scenarios/scenes``.
    progress : bool
        tqdm bar on stderr.
    kinds : sequence of str
        A subset of :data:`KINDS` (default all four); a scene's random stream
        depends only on (seed, kind, index), so a subset reproduces those scenes.

    Returns
    -------
    dict
        The ``dataset.json`` summary written at the top of ``out_dir``.
    """
    from ..candidates import generate_candidates
    from ..scenes import load_scene, render_scene

    if isinstance(per_category, bool) or int(per_category) != per_category or per_category < 1:
        raise ValueError(f"per_category: expected an integer >= 1, got {per_category!r}")
    if isinstance(n_raters, bool) or int(n_raters) != n_raters or n_raters < 1:
        raise ValueError(f"n_raters: expected an integer >= 1, got {n_raters!r}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    kinds = tuple(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad or not kinds:
        raise ValueError(f"kinds: expected a non-empty subset of {list(KINDS)}, got {list(kinds)}")
    bases = _bases(Path(scene_dir) if scene_dir is not None else default_scene_dir(), kinds)
    jobs = [(k, i) for k in kinds for i in range(int(per_category))]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(jobs), desc="rendering scenes", unit="scene", disable=None)
    written, failed, loaded = [], [], {}
    for ki, i in [(KINDS.index(k), i) for k, i in jobs]:
        kind = KINDS[ki]
        rng = np.random.default_rng([int(seed), ki, i])
        path = bases[kind][i % len(bases[kind])]
        if path not in loaded:
            loaded[path] = load_scene(path)
        base = loaded[path]
        sid = f"{kind}_{i:03d}"
        ok = False
        scene, hi = _variant_scene(base, kind, rng)   # one renderer per dataset scene; poses are redrawn
        for _ in range(_MAX_DRAWS):
            pose = _variant_pose(base, rng)
            frame = render_scene(scene, pose)
            hz = frame.hazards[hi]
            h_rows = frame.water_mask[-max(2, frame.water_mask.shape[0] // 20):]
            if not hz["visible"] or h_rows.mean() < 0.6:
                continue
            cset = generate_candidates(frame.water_mask, frame.camera, **CANDIDATE_DEFAULTS)
            if cset.K < _MIN_K:
                continue
            sheets = simulate_raters(cset, hz["position_body"], kind, rng, n_raters)
            _write_scene(out_dir, sid, scene, frame, cset, hz["position_body"], kind, sheets, pose, base.name,
                         "")
            written.append(sid)
            ok = True
            break
        if not ok:
            failed.append({"scene": sid, "base": base.name, "reason": f"no usable draw in {_MAX_DRAWS} tries"})
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    summary = {"synthetic": True, "generator": "semantic-lookout make-dataset", "seed": int(seed),
               "per_category": int(per_category), "n_raters": int(n_raters), "rater_rule": RATER_RULE,
               "rater_params": {k: {"comfort_m": list(v[0]), "worth_moving_m": list(v[1])}
                                for k, v in RATER_PARAMS.items()},
               "rater_noise_m": RATER_NOISE_M, "rater_slip": RATER_SLIP, "candidates": dict(CANDIDATE_DEFAULTS),
               "scenes": written, "failed": failed}
    _remove_stale_scenes(out_dir, written)
    atomic_write_text(out_dir / "dataset.json", json.dumps(summary, indent=1) + "\n")
    return summary


_SCENE_ID = re.compile(r"^(%s)_\d{3}$" % "|".join(KINDS))


def _remove_stale_scenes(out_dir: Path, written) -> list:
    """Delete synthetic scene folders of an earlier run that this run did not (re)write.

    Only folders named ``<kind>_<NNN>`` whose ``meta.json`` says ``"synthetic": true`` are
    touched, so a rewritten dataset holds exactly the scenes its ``dataset.json`` lists.
    """
    keep, removed = set(written), []
    for d in sorted(p for p in out_dir.iterdir() if p.is_dir()):
        if d.name in keep or not _SCENE_ID.match(d.name):
            continue
        try:
            meta = json.loads((d / META_FILE).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            continue
        if isinstance(meta, dict) and meta.get("synthetic") is True:
            shutil.rmtree(d)
            removed.append(d.name)
    return removed
