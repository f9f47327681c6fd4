"""The BEV on the live map (bev perception mode): copies of the supervisor's grid taken in the loop thread,
rendered by lookout.bev.render_bev with the numbered candidates, sent as ``bev`` frames; none without a BEV."""
import time
import types
from pathlib import Path

import cv2
import numpy as np

from hil.views.roc_live.bev import BEV_EXTENT_M, BEV_SIZE_PX, BevSnapshots, bev_grid, render_snapshot
from lookout.bev import BevPerception, bev_config, generate_around
from lookout.geometry import hull_shape, obstacles_from_scene
from lookout.overlay import candidate_colour
from lookout.scenes import load_scene
from vessel_model.params import milliampere

ROOT = Path(__file__).resolve().parents[2]
HULL = hull_shape(milliampere())
POSE = np.array([148.0, 32.0, 0.0])


def _fused_bev(scene):
    bev = BevPerception(bev_config({}, {}), HULL, POSE[:2], obstacles_from_scene(scene), seed=2)
    for k in range(10):
        bev.step(0.1 * k, 0.1, {"pose": POSE})
    return bev


class _Clock:
    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_no_bev_without_bev_perception_mode():
    snaps = BevSnapshots()
    grid_owner = types.SimpleNamespace(grid=object())
    assert bev_grid(types.SimpleNamespace()) is None                                  # camera mode supervisor
    assert bev_grid(types.SimpleNamespace(bev_mode=False, bev=grid_owner)) is None    # a shield BEV, camera mode
    assert bev_grid(types.SimpleNamespace(bev_mode=True, bev=None)) is None           # not built yet
    assert snaps.take(1.0, types.SimpleNamespace(bev_mode=False, bev=grid_owner), POSE) is None
    assert snaps.latest is None


def test_snapshot_is_a_copy_taken_at_most_every_period_and_drawn_with_the_numbered_candidates():
    scene = load_scene(ROOT / "scenarios/scenes/harbour_demo_fire.yaml")
    bev = _fused_bev(scene)
    mset = generate_around(bev.grid, HULL, POSE)
    chosen = mset.candidates[0].id
    perception = types.SimpleNamespace(bev_candidates=mset, decision=types.SimpleNamespace(choice_id=chosen))
    sup = types.SimpleNamespace(bev_mode=True, bev=bev, hull=HULL, perception=perception, decided=False)
    clock = _Clock()
    snaps = BevSnapshots(period_s=0.5, clock=clock)
    first = snaps.take(2.0, sup, POSE)
    assert first is not None and first.seq == 1 and first.t == 2.0 and first.chosen is None
    assert first.grid is not bev.grid and np.array_equal(first.grid.cells, bev.grid.cells)
    before = first.grid.cells.copy()
    bev.grid.cells[:] = 0                                  # the loop goes on changing its grid: the copy stays
    assert np.array_equal(first.grid.cells, before)
    clock.now += 0.2
    assert snaps.take(2.2, sup, POSE) is None             # not due yet
    sup.decided = True
    assert snaps.take(2.2, sup, POSE, force=True).chosen == chosen    # a new plan or decision: at once
    clock.now += 0.6
    assert snaps.take(2.8, sup, POSE).seq == 3

    header, png = render_snapshot(first)
    assert header["kind"] == "bev" and header["mime"] == "image/png" and header["t"] == 2.0
    assert header["extent_m"] == BEV_EXTENT_M
    img = cv2.cvtColor(cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    assert img.shape == (BEV_SIZE_PX, BEV_SIZE_PX, 3)
    # the candidates whose endpoints fall inside the square carry their overlay colour there
    px_per_m = BEV_SIZE_PX / BEV_EXTENT_M
    checked = 0
    for c in mset.candidates:
        d = c.endpoint_n - POSE[:2]
        u, v = int(round(BEV_SIZE_PX / 2 + d[1] * px_per_m)), int(round(BEV_SIZE_PX / 2 - d[0] * px_per_m))
        if not (8 <= u < BEV_SIZE_PX - 8 and 8 <= v < BEV_SIZE_PX - 8):
            continue
        patch = img[v - 6:v + 7, u - 6:u + 7].reshape(-1, 3).astype(int)
        assert (np.abs(patch - candidate_colour(c.id)).sum(axis=1) < 40).any(), c.id
        checked += 1
    assert checked >= 3


def test_a_live_session_in_bev_mode_sends_bev_frames_from_its_camera_thread():
    from hil.loop import load_demo
    from hil.views.roc_live.camera import CameraStreamer
    from hil.views.roc_live.session import LiveSession

    setup = load_demo(ROOT / "scenarios" / "demo_harbour.yaml")
    session = LiveSession(setup, speed=10.0, scripted_alert=False)
    sup = session.supervisor
    if not getattr(sup, "bev_mode", False):
        # this supervisor has no bev perception mode: give it the attributes bev mode exposes
        sup.bev_mode, sup.bev, sup.hull = True, _fused_bev(setup.scene), HULL
    frames = []
    camera = CameraStreamer(session, fps=5.0)
    camera.sink = types.SimpleNamespace(frame=lambda header, payload: frames.append((header, payload)))
    session.start()
    camera.start()
    try:
        end = time.monotonic() + 30.0
        while time.monotonic() < end and sum(h["kind"] == "bev" for h, _ in frames) < 2:
            if sup.bev is None and session.last_state["t"] > 1.0:
                session.command("alert", **{"raise": True})     # a bev supervisor builds its BEV at the alert
            time.sleep(0.1)
    finally:
        camera.stop()
        session.stop()
    bev = [(h, p) for h, p in frames if h["kind"] == "bev"]
    assert len(bev) >= 2, [h["kind"] for h, _ in frames]
    assert bev[1][0]["seq"] > bev[0][0]["seq"] and bev[1][0]["t"] > bev[0][0]["t"]
    assert all(p[:8] == b"\x89PNG\r\n\x1a\n" for _, p in bev)
    assert any(h["kind"] == "camera" for h, _ in frames)
