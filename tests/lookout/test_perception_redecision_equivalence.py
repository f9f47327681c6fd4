"""The faster re-decision path gives the same frames' results as before.

Two optimisations of the re-decision (render + segment + candidates + select),
checked against a reference path and against values pinned from the code
before them (same poses as ``benchmarks/bench_fallback_redecision.py``: along
the late-operator replan demo's fallback, fire scene):

- the clearance map transforms only the rows from the last all-non-water row
  down (exact: that row shields the pixels below it from the rows above);
- the classical segmenter shares its working-resolution frame between the
  plausibility check and the mask, caches its horizon masks, and writes the
  cluster distance's 3-channel dot product out instead of a thin BLAS call.
"""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from hil.supervisor.predict import TrackPredictor
from lookout.camera import world_to_body
from lookout.candidates import generate_candidates
from lookout.clearance import banded_water, water_clearance
from lookout.scenes import load_scene, render_scene
from lookout.segmentation import ClassicalSegmenter
from lookout.risk import candidate_standoffs

ROOT = Path(__file__).resolve().parents[2]

# (frame i, water pixels, K, oracle choice, first three endpoints {b} [m], their min clearance [px],
#  last point of candidate 1's predicted track {b} [m]): recorded with the code before the optimisation
PINNED = [
    (0, 535274, 19, 0, [[37.196, -8.257], [14.048, 5.933], [31.721, -20.51]], [42.0, 49.98, 40.012], [37.175, -8.253]),
    (3, 560224, 19, 2, [[29.447, 16.704], [32.162, -20.952], [12.425, -0.544]], [53.0, 51.0, 166.0], [29.436, 16.696]),
    (6, 559154, 19, 2, [[29.447, 16.704], [32.162, -20.952], [12.425, -0.544]], [53.0, 47.0, 162.89], [29.436, 16.696]),
    (9, 562386, 19, 8, [[12.425, -0.544], [29.447, 16.704], [10.532, -5.701]], [166.0, 69.0, 130.269], [12.425, -0.544]),
]


def _reference_clearance(mask, band=None):
    """The full-frame exact transform (the code before the optimisation)."""
    water = banded_water(mask, band)
    if water.all():
        return np.full(water.shape, float(np.hypot(*water.shape)), dtype=np.float32)
    return cv2.distanceTransform(water.astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)


@pytest.fixture(scope="module")
def frames():
    scene = load_scene(ROOT / "scenarios" / "scenes" / "harbour_demo_fire.yaml")
    hazard_n = np.asarray(scene.hazards[0].position, dtype=float)
    seg = None
    out = []
    for i, *_ in PINNED:
        pose = np.array([148.1 + 0.4 * i, 32.0 - 0.6 * i, np.radians(-5.0 * (i % 12))])
        r = render_scene(scene, pose=pose)
        seg = seg or ClassicalSegmenter(camera=r.camera)
        out.append((i, pose, r, seg.water_mask(r.image), hazard_n))
    return out


def _predictor():
    pred = TrackPredictor([0.51, 0.0], 8.0,
                          phase_a={"mode": "path", "wa": (0.0, 0.0), "wb": (20.0, -8.0), "speed_m_s": 0.5144})
    pred.turn_lookahead_delay_s = 12.0
    return pred


def test_clearance_equals_full_frame_transform(frames):
    for *_, mask, _ in frames:
        got = water_clearance(mask)
        assert np.array_equal(got, _reference_clearance(mask))
    rng = np.random.default_rng(3)
    h, w = 60, 80
    cases = [np.zeros((h, w), bool), np.ones((h, w), bool)]
    for top in (0, 1, 2, 30, 59):
        m = rng.random((h, w)) > 0.2
        m[:top] = False
        cases.append(m)
    one = np.zeros((h, w), bool)
    one[45, 10] = True        # a single water pixel far below an all-sky top
    cases.append(one)
    for m in cases:
        for band in (0, None, 5):
            assert np.array_equal(water_clearance(m, band), _reference_clearance(m, band)), (band, m.sum())


def test_segmenter_plausibility_unchanged_by_shared_frame(frames):
    _, _, r, _, _ = frames[0]
    seg = ClassicalSegmenter(camera=r.camera)
    assert seg.implausible(r.image) is None
    noise = np.random.default_rng(0).integers(0, 256, r.image.shape, dtype=np.uint8)
    assert "horizon" in seg.implausible(noise)
    assert not seg.water_mask(noise).any() and "horizon" in seg.last_reason
    assert seg.water_mask(r.image).sum() == PINNED[0][1] and seg.last_reason is None


@pytest.mark.parametrize("k", range(len(PINNED)))
def test_redecision_matches_pinned_and_reference(frames, k):
    i, pose, r, mask, hazard_n = frames[k]
    _, n_water, K, choice, ends, minc, track_end = PINNED[k]
    assert int(mask.sum()) == n_water
    kw = dict(model="dynamics", turn_primitives_deg=(-60.0, -30.0, 30.0, 60.0))
    fast = generate_candidates(mask, r.camera, predictor=_predictor(), **kw)
    ref = generate_candidates(mask, r.camera, predictor=_predictor(), clearance=_reference_clearance(mask), **kw)
    assert fast.K == ref.K == K
    for a, b in zip(fast.candidates, ref.candidates):
        assert a.id == b.id and a.min_clearance_px == b.min_clearance_px
        np.testing.assert_array_equal(a.polyline_body_m, b.polyline_body_m)
        np.testing.assert_array_equal(a.polyline_px, b.polyline_px)
    np.testing.assert_allclose([c.endpoint_body_m for c in fast.candidates[:3]], ends, atol=1e-3)
    np.testing.assert_allclose([c.min_clearance_px for c in fast.candidates[:3]], minc, atol=1e-3)
    np.testing.assert_allclose(fast.candidates[0].polyline_body_m[-1], track_end, atol=1e-3)
    # the pinned choice: the largest standoff 30 s after the frame (the oracle's score when it was recorded; the
    # oracle now counts its horizon from the decision's arrival, lookout.risk.maneuver_start_s)
    d = candidate_standoffs(fast, world_to_body(hazard_n[None], pose), 30.0, 0.5144)
    assert max(d, key=lambda c: (d[c], -c)) == choice


@pytest.mark.parametrize("anchor", [(4.0, 0.0), (2.25, 0.0), (0.7, -0.4)])
def test_endpoint_first_gate_equals_the_full_gate(frames, anchor):
    """Lines are projected in full only where the endpoint passes: the survivors, their pixels, first samples
    and clearances are those of the full projection and gate."""
    from lookout.candidates import CandidateParams, _gate_raw_lines, _prepare, _raw_lines, gate_lines
    for _, _, r, mask, _ in frames:
        q = CandidateParams(anchor_body_m=anchor)
        _, _, water, clr = _prepare(mask, r.camera, None, q)
        _, lines = _raw_lines(q)
        pix, vis = r.camera.project(lines)
        keep, first, minc = gate_lines(pix, vis, water, clr, q.d_min_px)
        end_pix, end_vis, idx, spix, sfirst, sminc = _gate_raw_lines(lines, r.camera, water, clr, q.d_min_px)
        assert 0 < len(idx) < len(lines)
        np.testing.assert_array_equal(idx, np.flatnonzero(keep))
        np.testing.assert_array_equal(spix, pix[keep])
        np.testing.assert_array_equal(sfirst, first[keep])
        np.testing.assert_array_equal(sminc, minc[keep])
        np.testing.assert_array_equal(end_pix, pix[:, -1])
        np.testing.assert_array_equal(end_vis, vis[:, -1])


def _reference_thinning(points, k, delta_px=0.0):
    """Farthest-point thinning as written before the in-place loop (the full n x n first pick)."""
    u = np.asarray(points, dtype=float).reshape(-1, 2)
    n = len(u)
    if n == 0 or k <= 0:
        return np.zeros(0, dtype=int)
    if n <= k and delta_px == 0:
        return np.arange(n)
    d2 = ((u[:, None, :] - u[None, :, :]) ** 2).sum(axis=2)
    np.fill_diagonal(d2, np.inf)
    first = int(np.argmax(d2.min(axis=1))) if n > 1 else 0
    selected = [first]
    diff = u - u[first]
    m = diff[:, 0] * diff[:, 0] + diff[:, 1] * diff[:, 1]
    m[first] = -np.inf
    while len(selected) < k and len(selected) < n:
        i_star = int(np.argmax(m))
        if delta_px > 0 and m[i_star] < delta_px ** 2:
            break
        selected.append(i_star)
        diff = u - u[i_star]
        m = np.minimum(m, diff[:, 0] * diff[:, 0] + diff[:, 1] * diff[:, 1])
        m[selected] = -np.inf
    return np.asarray(selected, dtype=int)


@pytest.mark.parametrize("seed", range(6))
def test_thinning_equals_the_reference(seed):
    from lookout.candidates import farthest_point_thinning
    rng = np.random.default_rng(seed)
    n = int(rng.integers(20, 900))
    pts = rng.uniform(0, 1280, (n, 2))
    pts[: n // 10] = np.round(pts[: n // 10] / 40.0) * 40.0       # exact duplicates and ties
    for k, delta in ((15, 0.0), (60, 0.0), (15, 25.0), (n + 3, 0.0), (n + 3, 10.0)):
        np.testing.assert_array_equal(farthest_point_thinning(pts, k, delta), _reference_thinning(pts, k, delta))


def _reference_contrast(seg, image):
    """The plausibility check's horizon contrast as computed before (float32 boolean-mask means)."""
    small = seg._small(image)
    hs, ws = small.shape[:2]
    hrow = seg.camera.scaled(ws, hs).horizon_row()
    rows = np.arange(hs)[:, None]
    above, below = rows < hrow[None, :] - 1, rows > hrow[None, :] + 1
    lab = cv2.cvtColor(cv2.medianBlur(small, 3), cv2.COLOR_RGB2LAB).astype(np.float32)
    return float(np.linalg.norm(lab[above].mean(axis=0) - lab[below].mean(axis=0)))


def test_horizon_contrast_in_double_keeps_every_verdict(frames):
    """cv2.mean (double) instead of float32 means: the same verdicts, the same contrast to 1e-3 Lab units."""
    import re
    _, _, r, _, _ = frames[0]
    seg = ClassicalSegmenter(camera=r.camera)
    grey = np.full_like(r.image, 128)
    images = [f[2].image for f in frames]
    # fog: the frame faded toward grey, down to a contrast around the threshold (5 Lab units) and below
    images += [cv2.addWeighted(r.image, a, grey, 1.0 - a, 0.0) for a in (0.3, 0.12, 0.08, 0.05, 0.02)]
    images.append(np.random.default_rng(1).integers(0, 256, r.image.shape, dtype=np.uint8))
    verdicts = set()
    for im in images:
        d_ref = _reference_contrast(seg, im)
        reason = seg.implausible(im)
        if reason is not None and "no water horizon" not in reason:
            continue                         # a check before the contrast (uniform, exposure) decided
        verdicts.add(d_ref < seg.MIN_HORIZON_CONTRAST)
        assert (reason is not None) == (d_ref < seg.MIN_HORIZON_CONTRAST), d_ref
        if reason is not None:
            d_new = float(re.search(r"differs by ([0-9.]+) Lab", reason).group(1))
            assert d_new == pytest.approx(round(d_ref, 1), abs=0.051)
        small = seg._small(im)
        hs, ws = small.shape[:2]
        above, below, _, _ = seg._horizon_sides(ws, hs)
        lab = cv2.cvtColor(cv2.medianBlur(small, 3), cv2.COLOR_RGB2LAB)
        d_new = float(np.linalg.norm(np.subtract(cv2.mean(lab, above)[:3], cv2.mean(lab, below)[:3])))
        assert abs(d_new - d_ref) < 1e-3
    assert verdicts == {True, False}
