"""The live camera of the ROC page: the scene rendered at the vessel's pose, with the world-frozen candidates.

:class:`CameraStreamer` runs in its own thread at ``fps`` frames per wall
second: it takes the pose of the newest state snapshot, renders the synthetic
scene there (:func:`lookout.scenes.render_scene`, the camera the supervisor
uses), draws the numbered overlay and hands a JPEG to the sink. Nothing here
slows the loop: a frame that is late is simply the next one.

The overlay (:func:`draw_live_overlay`) is the frozen fallback plan seen from
where the vessel is now: each candidate's world polyline projected into the
current view with its numbered endpoint in the colour the selector's overlay
gave it (:func:`lookout.overlay.candidate_colour`), while the selector
decides; after the decision the chosen path alone, thick, and a badge naming
the choice (0: keep station, the station point marked). Hazards in view get
a red box. The exact frame the selector was given (its own overlay) is sent
once per alert as a ``selector_view`` image. In bev perception mode the
newest copy of the supervisor's BEV (:mod:`hil.views.roc_live.bev`) is sent
as a ``bev`` image whenever the loop has taken a new one.

Where the frames are drawn: ``process=True`` (what ``roc`` uses) renders,
draws and encodes in one worker process of its own (spawned, the scene sent
once), so the tens of milliseconds of a frame never hold the server's GIL:
the loop thread and the websocket sends go on while a frame is drawn (with
the camera in the server's threads, a busy machine stretched the state and
event delivery several times over). ``process=False`` draws in this thread.
"""
from __future__ import annotations

import logging
import multiprocessing
import threading
import time
from typing import Optional

import cv2
import numpy as np

from lookout.camera import world_to_body
from lookout.overlay import candidate_colour

from .bev import render_snapshot

__all__ = ["CameraStreamer", "draw_live_overlay", "encode_jpeg", "render_frame"]

_log = logging.getLogger("hil.views.roc_live")
_FONT = cv2.FONT_HERSHEY_SIMPLEX


def encode_jpeg(rgb: np.ndarray, quality: int = 75) -> bytes:
    """JPEG bytes of an RGB uint8 image."""
    ok, buf = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise ValueError("JPEG encoding failed")
    return buf.tobytes()


def _text(img, text, org, scale, colour=(255, 255, 255), thick=2):
    cv2.putText(img, text, org, _FONT, scale, (0, 0, 0), thick + 3, cv2.LINE_AA)
    cv2.putText(img, text, org, _FONT, scale, colour, thick, cv2.LINE_AA)


def _project_polyline(camera, poly_n, pose, n_dense: int = 24):
    """Pixels (m, 2) int32 of the part of a world polyline ahead of the camera (None if fewer than 2)."""
    poly = np.asarray(poly_n, dtype=float)
    if len(poly) == 2:
        s = np.linspace(0.0, 1.0, n_dense)[:, None]
        poly = poly[0] + s * (poly[1] - poly[0])
    pb = world_to_body(poly, pose)
    ahead = pb[:, 0] > float(camera.r_cb[0]) + 1.0
    if ahead.sum() < 2:
        return None
    px, _ = camera.project(pb[ahead])
    ok = np.isfinite(px).all(axis=1)
    if ok.sum() < 2:
        return None
    w, h = camera.image_size
    return np.clip(px[ok], [-4.0 * w, -4.0 * h], [5.0 * w, 5.0 * h]).astype(np.int32)


def _label(img, centre, cid, colour, r):
    c = (int(centre[0]), int(centre[1]))
    cv2.circle(img, c, r + 2, (0, 0, 0), -1, cv2.LINE_AA)
    cv2.circle(img, c, r, colour, -1, cv2.LINE_AA)
    cv2.circle(img, c, r, (255, 255, 255), 2, cv2.LINE_AA)
    text = str(cid)
    scale = 0.7 * r / 18.0
    (tw, th), _ = cv2.getTextSize(text, _FONT, scale, 2)
    light = 0.299 * colour[0] + 0.587 * colour[1] + 0.114 * colour[2] > 160
    fg = (0, 0, 0) if light else (255, 255, 255)
    cv2.putText(img, text, (c[0] - tw // 2, c[1] + th // 2), _FONT, scale, fg, 2, cv2.LINE_AA)


def draw_live_overlay(render, plan: Optional[dict], choice_id: Optional[int], deciding: bool) -> np.ndarray:
    """The live overlay on one render (module docstring); returns a new RGB image.

    Parameters
    ----------
    render : SceneRender
        ``image``, ``camera``, ``pose`` and ``hazards`` of the frame.
    plan : dict or None
        :meth:`LiveSession.plan_message` (candidates with world polylines, station point).
    choice_id : int or None
        The decision, once it has arrived.
    deciding : bool
        The selector is deciding (all candidates drawn).
    """
    img = np.ascontiguousarray(render.image.copy())
    cam, pose = render.camera, np.asarray(render.pose, dtype=float)
    w, h = cam.image_size
    for hz in render.hazards:
        if hz.get("bbox") is not None and hz.get("visible"):
            u0, v0, u1, v1 = [int(round(v)) for v in hz["bbox"]]
            cv2.rectangle(img, (u0 - 4, v0 - 4), (u1 + 4, v1 + 4), (255, 40, 40), 2, cv2.LINE_AA)
            rng = float(np.hypot(*np.asarray(hz["position_body"], dtype=float)))
            _text(img, f"{str(hz['kind']).upper()} {rng:.0f} m", (max(5, u0 - 4), max(20, v0 - 12)), 0.6,
                  (255, 215, 205))
    if plan and plan.get("candidates"):
        show = plan["candidates"] if (deciding or choice_id is None) else [
            c for c in plan["candidates"] if c["id"] == choice_id]
        labels = []
        for c in reversed(show):
            px = _project_polyline(cam, c["path"], pose)
            if px is None:
                continue
            col = candidate_colour(c["id"])
            width = 6 if (choice_id is not None and not deciding) else 3
            cv2.polylines(img, [px.reshape(-1, 1, 2)], False, (0, 0, 0), width + 4, cv2.LINE_AA)
            cv2.polylines(img, [px.reshape(-1, 1, 2)], False, col, width, cv2.LINE_AA)
            end = px[-1]
            if 0 <= end[0] < w and 0 <= end[1] < h:
                labels.append((end, c["id"], col))
        for end, cid, col in labels:
            _label(img, end, cid, col, 22 if (choice_id is not None and not deciding) else 18)
        if choice_id == 0 and not deciding:
            sp = plan.get("station_point")
            if sp is not None:
                pb = world_to_body(np.asarray([sp], dtype=float), pose)
                px, valid = cam.project(pb)
                if bool(valid[0]):
                    _label(img, px[0], 0, (40, 40, 40), 22)
        if deciding:
            badge = f"selector deciding: {len(plan['candidates'])} candidates, 0 = keep station"
        elif choice_id is None:
            badge = "candidates (no decision)"
        else:
            badge = "decision: keep station (0)" if choice_id == 0 else f"decision: path {choice_id}"
        (tw, th), base = cv2.getTextSize(badge, _FONT, 0.7, 2)
        cv2.rectangle(img, (8, 8), (8 + tw + 16, 8 + th + base + 16), (30, 30, 34), -1)
        _text(img, badge, (16, 16 + th), 0.7)
    return img


_WORKER_SCENE = None


def _worker_init(scene) -> None:
    global _WORKER_SCENE
    cv2.setNumThreads(1)
    _WORKER_SCENE = scene


def _worker_render(pose, plan, choice, deciding, quality):
    return render_frame(_WORKER_SCENE, pose, plan, choice, deciding, quality)


def render_frame(scene, pose, plan, choice, deciding, quality: int = 75) -> tuple[bytes, int, int]:
    """One live frame: the scene rendered at ``pose``, the overlay drawn, JPEG-encoded: ``(jpeg, w, h)``."""
    from lookout.scenes import render_scene

    render = render_scene(scene, np.asarray(pose, dtype=float))
    img = draw_live_overlay(render, plan, choice, deciding)
    return encode_jpeg(img, quality), int(img.shape[1]), int(img.shape[0])


class CameraStreamer:
    """Render, overlay and publish the live camera at ``fps`` (module docstring).

    Parameters
    ----------
    session : LiveSession
    fps : float
        Frames per wall second.
    quality : int
        JPEG quality (1..100).
    process : bool
        Draw the frames in a worker process (module docstring).
    """

    def __init__(self, session, fps: float = 8.0, quality: int = 75, process: bool = False):
        self.session = session
        self.process = bool(process)
        self._pool = None
        self.fps = float(fps)
        self.quality = int(quality)
        self.seq = 0
        self.render_s: list[float] = []
        self._stop = threading.Event()
        self._thread: Optional[threading.Thread] = None
        self._last_key = None
        self._selector_view_sent = None
        self._bev_sent = None
        self.sink = None   # frame(kind, header, payload)

    def start(self) -> None:
        if self.process and self._pool is None:
            self._pool = self._new_pool()        # spawned now: it imports while the server comes up
        self._thread = threading.Thread(target=self.run, name="roc-live-camera", daemon=True)
        self._thread.start()

    def stop(self, timeout: float = 5.0) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout)
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()
            self._pool = None

    def _new_pool(self):
        ctx = multiprocessing.get_context("spawn")
        return ctx.Pool(1, initializer=_worker_init, initargs=(self.session.setup.scene,))

    def _draw(self, pose, plan, choice, deciding) -> tuple[bytes, int, int]:
        if not self.process:
            return render_frame(self.session.setup.scene, pose, plan, choice, deciding, self.quality)
        if self._pool is None:
            self._pool = self._new_pool()
        return self._pool.apply(_worker_render, (pose, plan, choice, deciding, self.quality))

    def frame_now(self):
        """Render one frame of the newest state; returns ``(header, jpeg)`` or None when nothing changed."""
        s = self.session
        st = s.last_state
        plan = s.plan_message() if s.supervisor.perception is not None else None
        deciding = st.get("order") == "hold_at_alert" and not st.get("decided")
        choice = st.get("choice_id")
        pose = np.asarray(st["x"][:3], dtype=float)
        key = (tuple(np.round(pose, 4)), None if plan is None else plan.get("t_alert"), choice, deciding)
        if key == self._last_key:
            return None
        self._last_key = key
        t0 = time.perf_counter()
        jpg, width, height = self._draw(pose, plan, choice, deciding)
        self.render_s.append(time.perf_counter() - t0)
        if len(self.render_s) > 2000:
            del self.render_s[:1000]
        self.seq += 1
        return {"kind": "camera", "seq": self.seq, "t": float(st["t"]), "tw": time.time() * 1000.0,
                "width": width, "height": height}, jpg

    def selector_view(self):
        """The overlay the selector was given at the latest alert frame, once per frame; or None."""
        p = self.session.supervisor.perception
        if p is None or self._selector_view_sent is p:
            return None
        self._selector_view_sent = p
        return {"kind": "selector_view", "seq": self.seq, "t": float(p.t_alert), "tw": time.time() * 1000.0,
                "K": int(p.candidates.K)}, encode_jpeg(np.asarray(p.overlay), 85)

    def bev_view(self):
        """The newest BEV copy of the loop (bev perception mode), once per copy; or None."""
        snap = self.session.bev.latest
        if snap is None or snap is self._bev_sent:
            return None
        self._bev_sent = snap
        return render_snapshot(snap)

    def run(self) -> None:
        period = 1.0 / self.fps
        nxt = time.perf_counter()
        while not self._stop.is_set():
            try:
                sv = self.selector_view()
                if sv is not None and self.sink is not None:
                    self.sink.frame(*sv)
                fr = self.frame_now()
                if fr is not None and self.sink is not None:
                    self.sink.frame(*fr)
                bv = self.bev_view()
                if bv is not None and self.sink is not None:
                    self.sink.frame(*bv)
            except Exception:  # noqa: BLE001 - a frame that fails is skipped, the stream goes on
                _log.exception("live camera: frame failed")
            nxt += period
            delay = nxt - time.perf_counter()
            if delay < -period:        # far behind (a slow render): start the schedule again from now
                nxt = time.perf_counter()
                delay = 0.0
            self._stop.wait(max(0.0, delay))
