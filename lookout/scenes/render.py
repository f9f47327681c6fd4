"""Synthetic harbour camera: renders a scene through the lookout's camera model.

The image is built in two passes:

1. **Background, per pixel.** Every pixel's viewing ray in {b}
   (:meth:`lookout.camera.Camera.rays_body`) either points above the water
   plane (sky: a gradient from the horizon colour to the zenith colour by ray
   elevation) or hits the plane z = 0 at a body point (``Camera.backproject``).
   Water is shaded by a fresnel-like mix of the water colour and the
   reflected sky (grazing rays reflect more), hazed with distance, and
   modulated by a seeded ripple texture sampled at the hit point's *world*
   coordinates (so ripples stay put on the water while the vessel moves).
   Everything except the ripple lookup depends on the camera only and is
   cached.
2. **Objects, painter's algorithm.** Quays, piers, buildings, boats, buoys
   and hazards are planar 3-D polygons in {n} (:mod:`lookout.scenes.geometry`).
   Each frame, their vertices go world -> body -> camera with the camera's own
   ``R_cb``, ``r_cb`` and ``K`` (the same equations as ``Camera.project_body``),
   are clipped against a near plane, back-face culled and filled with
   ``cv2.fillPoly`` in layer order (skyline, land tops, land, water) and far
   to near within a layer. The same polygons are filled into an object-id
   buffer; the ground-truth water mask is the water pixels that no object
   covers.

With a distorted calibration the pinhole rendering is warped once at the end
with the camera's distortion, so ``Camera.project`` of a point lands where
the point is drawn.

The renderer itself is :mod:`lookout.scenes.renderer` (with its helpers in
:mod:`lookout.scenes.raster`); this module is the public entry point.
"""
from __future__ import annotations

import math
import weakref
from pathlib import Path

import numpy as np

from vessel_model.config import ConfigError, as_array

from ..camera import Camera, world_to_body
from .renderer import SceneRender, SceneRenderer, camera_world_position
from .schema import Scene, load_scene

__all__ = ["SceneRender", "SceneRenderer", "SceneCamera", "render_scene", "hazard_ground_truth",
           "camera_world_position"]


_CACHE: "weakref.WeakKeyDictionary[Scene, SceneRenderer]" = weakref.WeakKeyDictionary()


def _renderer(scene: Scene) -> SceneRenderer:
    r = _CACHE.get(scene)
    if r is None:
        r = SceneRenderer(scene)
        _CACHE[scene] = r
    return r


def render_scene(scene, pose=None) -> SceneRender:
    """Render a scene from a vessel pose.

    Parameters
    ----------
    scene : Scene or str or Path
        A loaded scene or the path of a scene file.
    pose : array_like, shape (3,), optional
        Vessel pose [N, E, psi] in {n} [m, m, rad]; default: the scene's ``pose``.

    Returns
    -------
    SceneRender
        Image, ground-truth water and sky masks, hazards with world, body and pixel positions.
    """
    if isinstance(scene, (str, Path)):
        scene = load_scene(scene)
    if not isinstance(scene, Scene):
        raise ConfigError("render_scene", "scene", f"expected a Scene or a scene file path, got {type(scene).__name__}")
    return _renderer(scene).render(pose)


def hazard_ground_truth(scene: Scene, pose=None, camera: Camera | None = None) -> list[dict]:
    """Hazards' world and body positions at ``pose`` without rendering (occlusion not checked).

    Returns
    -------
    list of dict
        ``kind``, ``position_n`` [N, E] [m], ``position_body`` [x, y] [m],
        ``range_m``, ``bearing`` (rad, positive to starboard), ``in_view``
        (``camera.project`` valid) and ``pixel`` [u, v] or None.
    """
    pose = scene.pose if pose is None else as_array(pose, "pose", (3,), "hazard_ground_truth")
    camera = camera or scene.camera
    out = []
    for h in scene.hazards:
        pb = world_to_body(h.position[None], pose)[0]
        pix, valid = camera.project(pb)
        out.append({"kind": h.kind.value, "position_n": [float(h.position[0]), float(h.position[1])],
                    "position_body": [float(pb[0]), float(pb[1])], "range_m": float(np.hypot(*pb)),
                    "bearing": float(math.atan2(pb[1], pb[0])), "in_view": bool(valid),
                    "pixel": [float(pix[0]), float(pix[1])] if bool(valid) else None})
    return out


class SceneCamera:
    """The synthetic camera as a closed-loop block: ``step(t, dt, {"x": state}) -> frame``.

    A pure core in the project's block convention: no file access; the frame
    is a function of the scene and the vessel pose only, so ``t`` and ``dt``
    are accepted and ignored.

    Parameters
    ----------
    scene : Scene
    camera : Camera, optional
        Overrides the scene's calibration.
    """

    def __init__(self, scene: Scene, camera: Camera | None = None):
        self.renderer = SceneRenderer(scene, camera)

    @property
    def camera(self) -> Camera:
        return self.renderer.camera

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Render the frame for ``inputs["x"]`` (state [N, E, psi, ...]) or ``inputs["pose"]`` ([N, E, psi]).

        Returns
        -------
        dict
            ``image`` (H, W, 3) uint8, ``water_mask`` (H, W) bool, ``hazards`` (tuple of dict),
            ``frame`` (the :class:`SceneRender`).
        """
        if "pose" in inputs:
            pose = inputs["pose"]
        elif "x" in inputs:
            pose = np.asarray(inputs["x"], dtype=float)[:3]
        else:
            raise ConfigError("SceneCamera.step", "inputs", "expected 'x' (state [N, E, psi, u, v, r]) or 'pose'")
        frame = self.renderer.render(pose)
        return {"image": frame.image, "water_mask": frame.water_mask, "hazards": frame.hazards, "frame": frame}
