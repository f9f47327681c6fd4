"""The numbered overlay and the chosen-candidate rendering."""
import cv2
import numpy as np
import pytest

from lookout import DEFAULT_CAMERA, draw_choice, draw_overlay, encode_png, generate_candidates
from lookout.overlay import PALETTE, candidate_colour

from perception_fixtures import draw_harbour


@pytest.fixture(scope="module")
def scene():
    img, water = draw_harbour(DEFAULT_CAMERA, seed=5, variant=0)
    return img, generate_candidates(water, DEFAULT_CAMERA)


def test_overlay_draws_every_endpoint_in_its_colour(scene):
    img, cset = scene
    before = img.copy()
    ov = draw_overlay(img, cset)
    np.testing.assert_array_equal(img, before)  # input untouched
    assert ov.shape == img.shape and ov.dtype == np.uint8
    for c in cset:
        u, v = np.rint(c.endpoint_px).astype(int)
        r = 14  # inside the disc (radius 18 at 1280x720), off the digits
        ring = ov[v - r:v + r + 1, u - r:u + r + 1].reshape(-1, 3).astype(int)
        dist = np.abs(ring - np.array(candidate_colour(c.id))).sum(axis=1)
        assert (dist < 30).sum() > 50, f"disc of candidate {c.id} not in its colour"
    assert len(set(PALETTE)) == 15


def test_overlay_at_half_resolution(scene):
    img, cset = scene
    half = cv2.resize(img, (640, 360), interpolation=cv2.INTER_AREA)
    ov = draw_overlay(half, cset)
    assert ov.shape == (360, 640, 3)
    for c in cset:
        u, v = np.rint(c.endpoint_px / 2).astype(int)
        patch = ov[v - 8:v + 9, u - 8:u + 9].reshape(-1, 3).astype(int)
        dist = np.abs(patch - np.array(candidate_colour(c.id))).sum(axis=1)
        assert (dist < 30).sum() > 20


def test_choice_highlights_one_and_station_keeping(scene):
    img, cset = scene
    chosen = draw_choice(img, cset, 3)
    c3 = cset.get(3)
    u, v = np.rint(c3.endpoint_px).astype(int)
    patch = chosen[v - 20:v + 21, u - 20:u + 21].reshape(-1, 3).astype(int)
    assert (np.abs(patch - np.array(candidate_colour(3))).sum(axis=1) < 30).sum() > 200
    other = cset.get(1)
    u1, v1 = np.rint(other.endpoint_px).astype(int)
    p1 = chosen[v1 - 6:v1 + 7, u1 - 6:u1 + 7].reshape(-1, 3).astype(int)
    assert (np.abs(p1 - np.array(candidate_colour(1))).sum(axis=1) < 30).sum() == 0  # greyed out
    keep = draw_choice(img, cset, 0)
    assert (keep[:60, :400] != img[:60, :400]).any()  # the badge
    assert (keep != chosen).any()
    with pytest.raises(KeyError):
        draw_choice(img, cset, 99)


def test_encode_png_round_trip(scene):
    img, cset = scene
    ov = draw_overlay(img, cset)
    data = encode_png(ov)
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    back = cv2.cvtColor(cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    np.testing.assert_array_equal(back, ov)
    with pytest.raises(ValueError, match="RGB uint8"):
        draw_overlay(np.zeros((10, 10)), cset)
