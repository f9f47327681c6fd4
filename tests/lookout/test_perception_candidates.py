"""Camera round trips, clearance, the pixel-space gate and farthest-point thinning."""
import math

import cv2
import numpy as np
import pytest

from lookout import DEFAULT_CAMERA, Camera, CandidateSet, generate_candidates, mount_rotation
from lookout.candidates import CandidateParams, farthest_point_thinning, sample_endpoints
from lookout.clearance import banded_water, bottom_band_rows, water_clearance

from perception_fixtures import draw_harbour


# ------------------------------------------------------------------------------ independent pinhole
def pinhole(points_b, K, R_cb, r_cb, size):
    """p_c = R_cb (p_b - r_cb), u = (K p_c)[:2] / (K p_c)[2]; visible: z > 0 and inside the image."""
    p = np.atleast_2d(np.asarray(points_b, float))
    if p.shape[1] == 2:
        p = np.column_stack([p, np.zeros(len(p))])
    pix, vis = [], []
    for q in p:
        pc = np.asarray(R_cb) @ (q - np.asarray(r_cb))
        hom = np.asarray(K) @ pc
        u, v = hom[0] / hom[2], hom[1] / hom[2]
        pix.append((u, v))
        vis.append(bool(pc[2] > 0 and 0 <= u <= size[0] - 1 and 0 <= v <= size[1] - 1))
    return np.array(pix), np.array(vis)


@pytest.fixture(scope="module")
def harbour():
    img, water = draw_harbour(DEFAULT_CAMERA, seed=1, variant=0)
    return img, water


# ------------------------------------------------------------------------------------- camera
def test_project_backproject_round_trip(rng):
    cam = DEFAULT_CAMERA
    pts = np.column_stack([rng.uniform(6, 80, 200), rng.uniform(-20, 20, 200)])
    pix, valid = cam.project(pts)
    assert valid.sum() > 100
    back, ok = cam.backproject(pix[valid])
    assert ok.all()
    np.testing.assert_allclose(back, pts[valid], rtol=0, atol=1e-8)


def test_backproject_project_round_trip(rng):
    cam = Camera(K=[[800, 0, 650], [0, 820, 350], [0, 0, 1]], image_size=(1280, 720),
                 R_cb=mount_rotation(pitch_deg=8.0, roll_deg=2.0, yaw_deg=-5.0), r_cb=[1.0, 0.3, -3.0])
    pix = np.column_stack([rng.uniform(0, 1279, 300), rng.uniform(0, 719, 300)])
    below = pix[:, 1] > cam.horizon_row(pix[:, 0]) + 1.0
    xy, ok = cam.backproject(pix[below])
    assert ok.all()
    again, vis = cam.project(xy)
    assert vis.all()
    np.testing.assert_allclose(again, pix[below], rtol=0, atol=1e-6)
    # pixels above the horizon do not reach the water
    _, ok_above = cam.backproject(pix[pix[:, 1] < cam.horizon_row(pix[:, 0]) - 1.0])
    assert not ok_above.any()


def test_projection_matches_independent_pinhole(rng):
    cam = DEFAULT_CAMERA
    pts = np.column_stack([rng.uniform(-5, 60, 100), rng.uniform(-30, 30, 100)])
    pix, vis = cam.project(pts)
    ref, ref_vis = pinhole(pts, cam.K, cam.R_cb, cam.r_cb, cam.image_size)
    np.testing.assert_array_equal(vis, ref_vis)
    front = ~np.isnan(pix[:, 0])
    np.testing.assert_allclose(pix[front], ref[front], rtol=0, atol=1e-9)


def test_horizon_row_is_the_limit_of_far_points():
    cam = Camera(K=[[900, 0, 640], [0, 900, 360], [0, 0, 1]], image_size=(1280, 720),
                 R_cb=mount_rotation(pitch_deg=6.0, roll_deg=3.0), r_cb=[1.5, 0.0, -2.2])
    far = np.array([[1e6, y] for y in (-3e5, 0.0, 4e5)])
    pix, _ = cam.project(far)
    np.testing.assert_allclose(cam.horizon_row(pix[:, 0]), pix[:, 1], atol=1e-2)
    # DEFAULT_CAMERA: v_h = cy - f tan(6 deg)
    np.testing.assert_allclose(DEFAULT_CAMERA.horizon_row([0.0, 640.0]), 360 - 900 * math.tan(math.radians(6)),
                               rtol=0, atol=1e-9)


def test_distorted_projection_matches_opencv(rng):
    dist = np.array([-0.2, 0.05, 0.001, -0.002, 0.0])
    cam = Camera(K=DEFAULT_CAMERA.K, image_size=(1280, 720), R_cb=DEFAULT_CAMERA.R_cb, r_cb=DEFAULT_CAMERA.r_cb,
                 distortion=dist)
    pts = np.column_stack([rng.uniform(8, 40, 50), rng.uniform(-10, 10, 50), np.zeros(50)])
    pix, _ = cam.project_body(pts)
    pc = (pts - cam.r_cb) @ cam.R_cb.T
    ref, _ = cv2.projectPoints(pc, np.zeros(3), np.zeros(3), cam.K, dist)
    np.testing.assert_allclose(pix, ref.reshape(-1, 2), rtol=0, atol=1e-6)


# ------------------------------------------------------------------------------------- clearance
def test_clearance_is_euclidean_distance_to_non_water():
    mask = np.ones((60, 80), bool)
    mask[20, 30] = False
    d = water_clearance(mask, bottom_band_px=0)
    assert d[20, 30] == 0
    np.testing.assert_allclose(d[20, 40], 10.0, atol=1e-4)
    np.testing.assert_allclose(d[26, 38], 10.0, atol=1e-4)  # 6-8-10 triangle
    np.testing.assert_allclose(d[0, 0], math.hypot(20, 30), atol=1e-3)


def test_bottom_band_counts_as_water():
    mask = np.ones((100, 50), bool)
    mask[-5:, :] = False  # e.g. the bow in the frame
    mask[:10, :] = False
    assert bottom_band_rows(100) == 2 and bottom_band_rows(720) == 14
    d = water_clearance(mask, bottom_band_px=5)
    assert banded_water(mask, 5)[-5:].all()
    np.testing.assert_allclose(d[60, 25], 51.0, atol=1e-4)  # nearest obstacle: row 9 (the top band)
    d0 = water_clearance(mask, bottom_band_px=0)
    np.testing.assert_allclose(d0[90, 25], 5.0, atol=1e-4)
    # an all-water frame has finite clearance (the diagonal)
    assert np.isfinite(water_clearance(np.ones((10, 10), bool))).all()


# ------------------------------------------------------------------------------------- sampling
def test_default_endpoints_are_visible_and_in_the_annulus():
    p = CandidateParams()
    ends = sample_endpoints(p)
    assert ends.shape == (p.n_raw, 2) and p.n_raw >= 1000 and p.n_line >= 40
    rel = ends - np.array(p.anchor_body_m)
    r = np.hypot(rel[:, 0], rel[:, 1])
    phi = np.arctan2(rel[:, 1], rel[:, 0])
    assert r.min() >= p.r_min_m - 1e-9 and r.max() <= p.r_max_m + 1e-9
    assert np.abs(phi).max() <= p.phi_max_rad + 1e-12
    assert r.max() - r.min() > 0.95 * (p.r_max_m - p.r_min_m)
    assert np.abs(phi).max() > 0.95 * p.phi_max_rad
    _, vis = DEFAULT_CAMERA.project(ends)
    assert vis.all()
    np.testing.assert_array_equal(ends, sample_endpoints(CandidateParams()))  # deterministic


def test_unknown_parameter_is_a_type_error():
    mask = np.ones((720, 1280), bool)
    with pytest.raises(TypeError, match="unrecognized keyword: n_samples"):
        generate_candidates(mask, DEFAULT_CAMERA, n_samples=3)
    with pytest.raises(ValueError, match="shape"):
        generate_candidates(np.ones((360, 640), bool), DEFAULT_CAMERA)
    with pytest.raises(ValueError, match="r_min_m"):
        CandidateParams(r_min_m=10, r_max_m=5)


# ------------------------------------------------------------------------------------- gate
def independent_gate(lines, cam, mask, d_min, band):
    """Re-check Algorithm 1's gate for each line with the independent pinhole and a fresh distance transform."""
    water = mask.copy()
    water[-band:, :] = True
    dist = cv2.distanceTransform(water.astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    out = []
    for line in lines:
        pix, vis = pinhole(line, cam.K, cam.R_cb, cam.r_cb, cam.image_size)
        if not vis[-1]:
            out.append(False)
            continue
        k0 = int(np.argmax(vis))
        ok = True
        for (u, v), s in zip(pix[k0:], vis[k0:]):
            if not s:
                ok = False
                break
            col, row = int(np.rint(u)), int(np.rint(v))
            if not (water[row, col] and dist[row, col] >= d_min):
                ok = False
                break
        out.append(ok)
    return np.array(out)


def test_gate_matches_independent_recheck(harbour):
    _, water = harbour
    p = CandidateParams(n_raw=400, n_line=40)
    everything = generate_candidates(water, DEFAULT_CAMERA, k=100000, n_raw=400, n_line=40)
    ends = sample_endpoints(p)
    t = np.linspace(0, 1, p.n_line)
    lines = np.array(p.anchor_body_m) + t[None, :, None] * (ends - np.array(p.anchor_body_m))[:, None, :]
    ref = independent_gate(lines, DEFAULT_CAMERA, water, 40.0, bottom_band_rows(720))
    assert 0 < ref.sum() < len(ref)  # the scene rejects some lines and keeps others
    got = {tuple(np.round(c.endpoint_body_m, 9)) for c in everything}
    want = {tuple(np.round(e, 9)) for e in ends[ref]}
    assert got == want
    # n <= K and delta = 0: all survivors in input order
    assert everything.ids == list(range(1, len(want) + 1))


def test_candidates_json_rechecked_with_independent_projection(harbour, tmp_path):
    _, water = harbour
    cset = generate_candidates(water, DEFAULT_CAMERA)
    assert 1 <= cset.K <= 15 and cset.ids == list(range(1, cset.K + 1))
    cset.to_json(tmp_path / "candidates.json")
    data = CandidateSet.from_json(tmp_path / "candidates.json")
    band = data.params["bottom_band_px"]
    wb = water.copy()
    wb[-band:, :] = True
    dist = cv2.distanceTransform(wb.astype(np.uint8), cv2.DIST_L2, cv2.DIST_MASK_PRECISE)
    cam = DEFAULT_CAMERA
    for c in data:
        np.testing.assert_allclose(c.polyline_body_m[0], data.params["anchor_body_m"], atol=1e-9)
        pix, vis = pinhole(c.polyline_body_m, cam.K, cam.R_cb, cam.r_cb, cam.image_size)
        k0 = len(c.polyline_body_m) - len(c.polyline_px)
        assert k0 == c.first_visible
        assert not vis[:k0].any() and vis[k0:].all()
        np.testing.assert_allclose(pix[k0:], c.polyline_px, rtol=0, atol=0.05)
        np.testing.assert_allclose(c.endpoint_px, c.polyline_px[-1], atol=1e-2)
        cols = np.rint(c.polyline_px[:, 0]).astype(int)
        rows = np.rint(c.polyline_px[:, 1]).astype(int)
        assert wb[rows, cols].all()
        d = dist[rows, cols]
        assert d.min() >= data.d_min_px
        np.testing.assert_allclose(c.min_clearance_px, d.min(), atol=2e-3)
        rel = c.endpoint_body_m - np.array(data.params["anchor_body_m"])
        assert data.params["r_min_m"] - 1e-6 <= np.hypot(*rel) <= data.params["r_max_m"] + 1e-6


def test_no_water_gives_an_empty_set():
    cset = generate_candidates(np.zeros((720, 1280), bool), DEFAULT_CAMERA)
    assert cset.K == 0 and cset.ids == [] and cset.params["n_survivors"] == 0


def test_larger_d_min_never_adds_candidates(harbour):
    _, water = harbour
    n = [generate_candidates(water, DEFAULT_CAMERA, k=100000, d_min_px=d).params["n_survivors"] for d in (0, 20, 40, 80)]
    assert n == sorted(n, reverse=True) and n[0] > n[-1]


def test_thinning_inside_generation_is_the_reference_algorithm(harbour):
    _, water = harbour
    everything = generate_candidates(water, DEFAULT_CAMERA, k=100000)
    pts = np.array([c.endpoint_px for c in everything])
    thinned = generate_candidates(water, DEFAULT_CAMERA)
    order = reference_fpt(pts, 15)
    np.testing.assert_allclose(np.array([c.endpoint_px for c in thinned]), pts[order], atol=0)


# ------------------------------------------------------------------------------------- thinning
def reference_fpt(points, K, delta=0.0):
    """The paper's Algorithm (appendix) written out literally with the full d2 matrix."""
    u = np.asarray(points, float)
    n = len(u)
    if n == 0:
        return []
    if n <= K and delta == 0:
        return list(range(n))
    diff = u[:, None, :] - u[None, :, :]
    d2 = diff[..., 0] ** 2 + diff[..., 1] ** 2          # d2_ij = |u_i - u_j|^2
    np.fill_diagonal(d2, np.inf)
    i1 = int(np.argmax(d2.min(axis=1)))                # most isolated
    selected = [i1]
    remaining = [i for i in range(n) if i != i1]
    while len(selected) < K and remaining:
        m = d2[np.ix_(remaining, selected)].min(axis=1)  # m_i = min_{j in I} d2_ij
        j = int(np.argmax(m))                            # farthest from the selected set
        if delta > 0 and m[j] < delta ** 2:
            break
        selected.append(remaining.pop(j))
    return selected


def test_thinning_hand_made_square():
    # corners of a square and its centre: the centre is least isolated, a corner is picked first
    pts = np.array([[0, 0], [10, 0], [10, 10], [0, 10], [5, 5], [5.5, 5]], float)
    sel = farthest_point_thinning(pts, 4)
    assert list(sel) == reference_fpt(pts, 4)
    assert list(sel) == [0, 2, 1, 3]  # most isolated = first corner; then the opposite one
    assert list(farthest_point_thinning(pts, 10)) == [0, 1, 2, 3, 4, 5]  # n <= K, delta = 0
    assert list(farthest_point_thinning(pts, 0)) == []
    assert list(farthest_point_thinning(np.zeros((0, 2)), 5)) == []


def test_thinning_min_separation_stops_early():
    pts = np.array([[0, 0], [100, 0], [0, 1], [1, 0], [100, 1], [50, 50]], float)
    sel = farthest_point_thinning(pts, 6, delta_px=5.0)
    assert list(sel) == reference_fpt(pts, 6, 5.0)
    assert len(sel) == 3  # the near-duplicates are within 5 px of a selected point
    sel2 = farthest_point_thinning(pts[:3], 5, delta_px=5.0)  # n <= K but delta > 0: still thinned
    assert list(sel2) == reference_fpt(pts[:3], 5, 5.0) and len(sel2) == 2


def test_thinning_with_duplicates_and_lines():
    pts = np.array([[3, 3], [3, 3], [0, 0], [9, 0], [9, 0], [4, 8]], float)
    assert list(farthest_point_thinning(pts, 4)) == reference_fpt(pts, 4)
    line = np.column_stack([np.arange(20.0) ** 1.5, np.zeros(20)])
    assert list(farthest_point_thinning(line, 5)) == reference_fpt(line, 5)


@pytest.mark.parametrize("seed", range(8))
def test_thinning_matches_reference_on_random_sets(seed):
    r = np.random.default_rng(seed)
    n = int(r.integers(1, 60))
    pts = np.round(r.uniform(0, 200, (n, 2)), 1 if seed % 2 else 0)  # rounding makes ties
    K = int(r.integers(1, 20))
    delta = float(r.choice([0.0, 0.0, 15.0]))
    assert list(farthest_point_thinning(pts, K, delta)) == reference_fpt(pts, K, delta)


def test_undistort_image_moves_points_to_the_pinhole_projection():
    from lookout import undistort_image

    dist = np.array([-0.15, 0.02, 0.0, 0.0, 0.0])
    cam = Camera(K=DEFAULT_CAMERA.K, image_size=(1280, 720), R_cb=DEFAULT_CAMERA.R_cb, r_cb=DEFAULT_CAMERA.r_cb,
                 distortion=dist)
    targets = np.array([[12.0, -6.0], [20.0, 7.0], [9.0, 3.0]])
    img = np.zeros((720, 1280, 3), np.uint8)
    pix_d, vis = cam.project(targets)
    assert vis.all()
    for u, v in pix_d:
        cv2.circle(img, (int(round(u)), int(round(v))), 6, (255, 255, 255), -1)
    out, rect = undistort_image(img, cam)
    assert rect.rectified and np.allclose(rect.K, cam.K)
    pix_r, _ = rect.project(targets)
    for u, v in pix_r:
        patch = out[int(v) - 3:int(v) + 4, int(u) - 3:int(u) + 4, 0]
        assert patch.mean() > 200  # the blob moved to the rectified projection
    same, cam2 = undistort_image(img, DEFAULT_CAMERA)
    assert same is img and cam2 is DEFAULT_CAMERA


def test_parameters_round_trip_through_the_record(harbour):
    _, water = harbour
    first = generate_candidates(water, DEFAULT_CAMERA, k=6, d_min_px=30.0, n_raw=1000, n_line=40, delta_px=5.0)
    params = CandidateParams.from_record(first.params)
    assert params.k == 6 and params.d_min_px == 30.0 and params.bottom_band_px == 14
    again = generate_candidates(water, DEFAULT_CAMERA, **params.to_kwargs())
    assert again.ids == first.ids
    np.testing.assert_array_equal([c.endpoint_px for c in again], [c.endpoint_px for c in first])
