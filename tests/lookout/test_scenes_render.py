"""The synthetic harbour renderer: shapes, determinism, geometry through the camera model, ground truth."""
import math

import numpy as np
import pytest

from lookout.camera import DEFAULT_CAMERA, Camera, world_to_body
from lookout.scenes import (SceneRenderer, hazard_ground_truth, load_scene, render_scene, scene_from_dict)
from vessel_model.config import ConfigError

from scenes_helpers import scene_files, transitions, wall_scene

W, H = DEFAULT_CAMERA.image_size


@pytest.fixture(scope="session")
def shipped():
    """Every shipped scene rendered from its pose and from a displaced pose (rendered once per session)."""
    out = {}
    for f in scene_files():
        s = load_scene(f)
        r = SceneRenderer(s)
        displaced = s.pose + np.array([12.0, -6.0, math.radians(25.0)])
        out[s.name] = (s, r.render(), r.render(displaced))
    return out


def test_every_shipped_scene_renders(shipped):
    assert len(shipped) >= 12
    for name, (s, a, b) in shipped.items():
        for fr in (a, b):
            assert fr.image.shape == (H, W, 3) and fr.image.dtype == np.uint8
            assert fr.water_mask.shape == (H, W) and fr.water_mask.dtype == bool
            assert fr.sky_mask.shape == (H, W) and fr.sky_mask.dtype == bool
            assert not np.any(fr.water_mask & fr.sky_mask)
            assert 0.2 < fr.water_mask.mean() < 0.95, name
            assert fr.water_mask[-1, W // 2], name            # open water under the bow
            assert len(fr.hazards) == len(s.hazards)
        np.testing.assert_allclose(a.pose, s.pose)


def test_shipped_hazards_visible_from_their_pose(shipped):
    for name, (s, a, _) in shipped.items():
        for h in a.hazards:
            assert h["visible"], (name, h)
            assert h["pixel"] is not None
            assert h["visible_px"] >= 40, (name, h)


def test_hazard_records_match_camera_model(shipped):
    """pixel = camera.project(world_to_body(position)); body position from the pose."""
    for name, (s, a, b) in shipped.items():
        for fr in (a, b):
            for h, hz in zip(fr.hazards, s.hazards):
                pb = world_to_body(hz.position[None], fr.pose)[0]
                np.testing.assert_allclose(h["position_body"], pb, rtol=0, atol=1e-9)
                np.testing.assert_allclose(h["position_n"], hz.position, rtol=0, atol=0)
                pix, valid = fr.camera.project(pb)
                if valid:
                    np.testing.assert_allclose(h["pixel"], pix, rtol=0, atol=1e-9)
                else:
                    assert h["pixel"] is None


def test_hazard_drawn_at_its_pixel(shipped):
    """The unoccluded pixels of a water-borne hazard surround its projected base point."""
    for name, (s, a, _) in shipped.items():
        for h in a.hazards:
            if h["kind"] not in ("mob", "flag"):
                continue
            u0, v0, u1, v1 = h["bbox"]
            u, v = h["pixel"]
            assert u0 - 2 <= u <= u1 + 2 and v0 - 2 <= v <= v1 + 2, (name, h)


def test_determinism_and_seed():
    data = wall_scene(hazards=[{"kind": "fire", "position": [49.0, 5.0]}, {"kind": "mob", "position": [20.0, -3.0]}])
    a = SceneRenderer(scene_from_dict(data)).render()
    b = SceneRenderer(scene_from_dict(data)).render()
    np.testing.assert_array_equal(a.image, b.image)
    np.testing.assert_array_equal(a.water_mask, b.water_mask)
    data["seed"] = 6
    c = SceneRenderer(scene_from_dict(data)).render()
    assert np.any(c.image != a.image)                       # ripples and flames follow the seed
    u0, v0, u1, v1 = a.hazards[0]["bbox"]
    outside = np.ones((H, W), bool)
    outside[v0:v1 + 1, u0:u1 + 1] = False
    np.testing.assert_array_equal(c.water_mask[outside], a.water_mask[outside])  # geometry does not


@pytest.mark.parametrize("y", [-25.0, -8.0, 0.0, 12.0, 30.0])
def test_quay_edge_where_camera_model_says(y):
    """The water ends at the projection of the wall's waterline point (50, y) in {b}."""
    fr = render_scene(scene_from_dict(wall_scene(n_wall=50.0)))
    (u, v), valid = DEFAULT_CAMERA.project(np.array([50.0, y]))
    assert valid
    col = fr.water_mask[:, int(round(u))]
    edge = transitions(col)
    assert len(edge) == 1
    assert abs(edge[0] + 0.5 - v) <= 1.5, (edge, v)
    # and the wall top at the quay height projects where the wall ends (above it: quay top or sky)
    (ut, vt), ok = DEFAULT_CAMERA.project_body(np.array([50.0, y, -1.6]))
    assert ok and vt < v
    # the upper part of the wall (above the dark waterline strip) is one flat colour, unlike rippled water
    wall = fr.image[int(round(vt)) + 2:int(round(vt + 0.5 * (v - vt))), int(round(u))].astype(float)
    assert len(wall) >= 3
    assert wall.std(axis=0).max() < 3.0
    assert not fr.water_mask[int(round(vt)) + 2:int(round(v)) - 1, int(round(u))].any()


def test_quay_edge_from_a_rotated_pose():
    """Same wall, vessel turned 20 deg to starboard and moved: edge pixels still follow the camera model."""
    pose = np.array([5.0, -3.0, math.radians(20.0)])
    fr = render_scene(scene_from_dict(wall_scene(n_wall=60.0)), pose)
    for e in (-10.0, 0.0, 15.0):
        pb = world_to_body(np.array([[60.0, e]]), pose)[0]
        (u, v), valid = DEFAULT_CAMERA.project(pb)
        assert valid
        edge = transitions(fr.water_mask[:, int(round(u))])
        assert abs(edge[0] + 0.5 - v) <= 1.5


def test_water_mask_excludes_objects_and_sky():
    data = wall_scene(extra={"boats": [{"position": [25.0, 0.0], "heading_deg": 90.0, "length_m": 8, "beam_m": 3}]},
                      hazards=[{"kind": "mob", "position": [15.0, -6.0]}])
    fr = render_scene(scene_from_dict(data))
    # no water above the horizon
    hz = DEFAULT_CAMERA.horizon_row()
    rows = np.arange(H)[:, None]
    assert not np.any(fr.water_mask & (rows < hz[None, :] - 1))
    # the boat's hull side (a point on its near side, 0.4 m above the water) is not water
    (u, v), ok = DEFAULT_CAMERA.project_body(np.array([25.0 - 1.5, 0.0, -0.4]))
    assert ok and not fr.water_mask[int(v), int(u)]
    # the person's head is not water, and water surrounds the person
    (u, v), ok = DEFAULT_CAMERA.project_body(np.array([15.0, -6.0, -0.32]))
    assert ok and not fr.water_mask[int(v), int(u)]
    assert fr.water_mask[int(v) + 40, int(u)]
    mob = fr.hazards[0]
    assert mob["visible"] and mob["visible_px"] > 50


def test_occluded_hazard_not_visible():
    """A person behind a boat (seen from the vessel) is in view but not visible."""
    data = wall_scene(extra={"boats": [{"position": [20.0, 0.0], "heading_deg": 90.0, "length_m": 10, "beam_m": 3,
                                        "freeboard_m": 1.5}]},
                      hazards=[{"kind": "mob", "position": [23.0, 0.0], "arms_up": False}])
    fr = render_scene(scene_from_dict(data))
    h = fr.hazards[0]
    assert h["pixel"] is not None
    assert not h["visible"]
    gt = hazard_ground_truth(scene_from_dict(data))
    assert gt[0]["in_view"] and gt[0]["range_m"] == pytest.approx(23.0)


def test_hazard_behind_vessel():
    data = wall_scene(hazards=[{"kind": "flag", "position": [-20.0, 0.0]}])
    fr = render_scene(scene_from_dict(data))
    assert fr.hazards[0]["pixel"] is None and not fr.hazards[0]["visible"]
    np.testing.assert_allclose(fr.hazards[0]["position_body"], [-20.0, 0.0])


def test_near_plane_clipping_close_to_a_wall():
    """A quay wall 2 m to starboard of the camera and reaching behind it renders without gaps or errors."""
    data = {"name": "close", "pose": [0.0, 0.0, 0.0],
            "quays": [{"polygon": [[-50.0, 2.0], [60.0, 2.0], [60.0, 100.0], [-50.0, 100.0]]}]}
    fr = render_scene(scene_from_dict(data))
    # the starboard half of the lower image is quay, the port half water
    assert fr.water_mask[H - 5, 50]
    assert not fr.water_mask[H - 5, W - 50]


def test_distorted_camera_agrees_with_projection():
    cam = Camera(K=DEFAULT_CAMERA.K, image_size=DEFAULT_CAMERA.image_size, R_cb=DEFAULT_CAMERA.R_cb,
                 r_cb=DEFAULT_CAMERA.r_cb, distortion=np.array([-0.12, 0.03, 0.0, 0.0, 0.0]))
    data = wall_scene(n_wall=50.0, hazards=[{"kind": "flag", "position": [20.0, -12.0]}])
    data["camera"] = cam.to_dict()
    fr = render_scene(scene_from_dict(data))
    for y in (-25.0, 0.0, 25.0):
        (u, v), valid = cam.project(np.array([50.0, y]))
        edge = transitions(fr.water_mask[:, int(round(u))])
        assert abs(edge[0] + 0.5 - v) <= 2.0
    h = fr.hazards[0]
    u0, v0, u1, v1 = h["bbox"]
    assert u0 - 2 <= h["pixel"][0] <= u1 + 2 and v0 - 2 <= h["pixel"][1] <= v1 + 2


def test_bad_pose_and_scene_type():
    s = scene_from_dict(wall_scene())
    with pytest.raises(ConfigError, match="pose"):
        render_scene(s, [0.0, 1.0])
    with pytest.raises(ConfigError, match="finite"):
        render_scene(s, [0.0, np.nan, 0.0])
    with pytest.raises(ConfigError):
        render_scene(42)


def test_render_from_path_and_cache():
    f = scene_files()[0]
    a = render_scene(f)
    s = load_scene(f)
    b = render_scene(s)
    c = render_scene(s)
    np.testing.assert_array_equal(a.image, b.image)
    np.testing.assert_array_equal(b.image, c.image)


def test_scene_camera_block_matches_render_scene():
    from lookout.scenes import SceneCamera
    s = scene_from_dict(wall_scene(hazards=[{"kind": "mob", "position": [18.0, 2.0]}]))
    cam = SceneCamera(s)
    x = np.array([1.0, -0.5, math.radians(4.0), 0.5, 0.0, 0.0])
    out = cam.step(0.0, 0.05, {"x": x})
    ref = render_scene(s, x[:3])
    np.testing.assert_array_equal(out["image"], ref.image)
    np.testing.assert_array_equal(out["water_mask"], ref.water_mask)
    assert out["hazards"][0]["position_body"] == pytest.approx(list(world_to_body(np.array([[18.0, 2.0]]), x[:3])[0]))
    with pytest.raises(ConfigError, match="inputs"):
        cam.step(0.0, 0.05, {})


def _colour_at(fr, point_b):
    (u, v), ok = DEFAULT_CAMERA.project_body(np.asarray(point_b, float))
    assert ok
    return fr.image[int(round(v)), int(round(u))].astype(float)


def test_painter_order_fire_in_front_of_building():
    """A fire at the quay edge in front of a tall warehouse is drawn over the warehouse."""
    data = wall_scene(n_wall=50.0, hazards=[{"kind": "fire", "position": [51.0, -20.0], "size_m": 4.0}],
                      extra={"buildings": [{"polygon": [[53, -45], [90, -45], [90, -5], [53, -5]], "height_m": 12,
                                            "colour": "navy"}]})
    fr = render_scene(scene_from_dict(data))
    h = fr.hazards[0]
    assert h["visible"] and h["visible_px"] > 300
    r, g, b = _colour_at(fr, [51.0, -20.0, -1.6 - 1.0])     # 1 m above the quay inside the flames
    assert r > 180 and r > 1.5 * b                           # flame colours, not the navy wall


@pytest.mark.parametrize("east, boat_in_front", [(6.5, True), (14.5, False)])
def test_painter_order_boat_alongside_pier(east, boat_in_front):
    """A boat moored on the near side of a pier hides it; on the far side the pier hides its hull."""
    data = wall_scene(n_wall=120.0, extra={
        "piers": [{"start": [10.0, 10.0], "end": [70.0, 10.0], "width_m": 3.0, "height_m": 1.0, "colour": "wood"}],
        "boats": [{"position": [35.0, east], "heading_deg": 0.0, "length_m": 9, "beam_m": 3, "freeboard_m": 0.9,
                   "hull_colour": "red", "cabin_height_m": 0.0}]})
    fr = render_scene(scene_from_dict(data))
    side = east - 1.5                                         # the boat's side facing the camera
    # near the gunwale when in front (where the pier's far part is seen behind it), low when behind
    r, g, b = _colour_at(fr, [35.0, side, -0.8 if boat_in_front else -0.25])
    is_red = r > 1.8 * g and r > 1.8 * b
    assert is_red == boat_in_front
