"""The synthetic harbour camera's renderer: one scene, any vessel pose (see :mod:`lookout.scenes.render`).

:class:`SceneRenderer` caches all pose-independent work of a scene (faces,
footprints, the background look-up tables, the distortion map) and renders a
:class:`SceneRender` per pose; the helpers it shares with nothing else live
in :mod:`lookout.scenes.raster`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import cv2
import numpy as np

from vessel_model.config import as_array

from ..camera import Camera, body_to_world, world_to_body
from .conditions import frame_noise
from .geometry import Layer, billboard_faces, build_objects
from .ordering import FootprintSet, draw_order
from .raster import (LUT_N, LUT_STEP_DEG, MAX_PX, NEAR, SHIFT, camera_geometry, clip_near, remap_wrapped,
                     ripple_texture, rows_where, world_to_camera)
from .schema import Scene

__all__ = ["SceneRender", "SceneRenderer", "camera_world_position"]

_MIN_VISIBLE_PX = 4  # a hazard with fewer unoccluded pixels counts as not visible


@dataclass(frozen=True)
class SceneRender:
    """One rendered frame with its ground truth.

    Attributes
    ----------
    image : ndarray, shape (H, W, 3), uint8
        RGB camera image.
    water_mask : ndarray, shape (H, W), bool
        True where the water surface is visible and not covered by any object.
    sky_mask : ndarray, shape (H, W), bool
        True where the ray points above the water plane and no object covers it.
    hazards : tuple of dict
        One per scene hazard, in file order: ``kind`` (str), ``position_n``
        [N, E] world [m], ``position_body`` [x, y] in {b} [m] at ``pose``,
        ``visible`` (bool: at least a few unoccluded pixels of the hazard are
        drawn), ``pixel`` [u, v] = ``camera.project(position_body)`` where that
        projection is valid else None, ``visible_px`` (int) and ``bbox`` [u0, v0,
        u1, v1] of its unoccluded pixels or None.
    camera : Camera
        The calibration the image was rendered with.
    pose : ndarray, shape (3,)
        Vessel pose [N, E, psi] [m, m, rad].
    """

    image: np.ndarray
    water_mask: np.ndarray
    sky_mask: np.ndarray
    hazards: tuple
    camera: Camera
    pose: np.ndarray


def camera_world_position(camera: Camera, pose) -> np.ndarray:
    """Camera centre in {n} [m] (z down) for vessel ``pose`` = [N, E, psi]."""
    r = camera.r_cb
    return np.append(body_to_world(r[:2], pose)[0], r[2])


class SceneRenderer:
    """Renders one scene from any vessel pose; caches all pose-independent work.

    Parameters
    ----------
    scene : Scene
    camera : Camera, optional
        Overrides the scene's calibration.
    """

    def __init__(self, scene: Scene, camera: Camera | None = None):
        self.scene = scene
        self.camera = camera if camera is not None else scene.camera
        cam = self.camera
        self._pin = cam if cam.rectified else Camera(K=cam.K, image_size=cam.image_size, R_cb=cam.R_cb,
                                                     r_cb=cam.r_cb, name=cam.name)
        self._objects = build_objects(scene)
        self._prepare_faces()
        self._prepare_background()
        self._prepare_distortion()

    # ----------------------------------------------------------- statics
    def _prepare_faces(self):
        verts, starts, meta = [], [], []
        k = 0
        for oi, o in enumerate(self._objects):
            for fi, f in enumerate(o.faces):
                starts.append(k)
                verts.append(f.verts)
                k += len(f.verts)
                meta.append((oi, fi))
        self._V = np.concatenate(verts) if verts else np.zeros((0, 3))
        self._starts = np.array(starts, dtype=np.intp)
        self._counts = np.diff(np.r_[self._starts, k]).astype(np.intp)
        self._face_index = {m: i for i, m in enumerate(meta)}
        self._starts_list, self._counts_list = self._starts.tolist(), self._counts.tolist()
        normals = np.array([f.normal if (f.normal is not None and f.cull) else [np.nan] * 3
                            for o in self._objects for f in o.faces]).reshape(-1, 3)
        self._normals = normals
        self._cull = ~np.isnan(normals[:, 0])
        self._fv0 = self._V[self._starts] if len(self._starts) else np.zeros((0, 3))
        self._centroids = (np.add.reduceat(self._V, self._starts, axis=0) / self._counts[:, None]
                           if len(self._starts) else np.zeros((0, 3)))
        self._colours = np.array([f.colour for o in self._objects for f in o.faces]).reshape(-1, 3)
        self._emissive = np.array([f.emissive for o in self._objects for f in o.faces], dtype=bool)
        # footprints for depth sorting: edges of every object's footprint
        a, b, owner = [], [], []
        for oi, o in enumerate(self._objects):
            fp = np.asarray(o.footprint, float)
            if len(fp) == 1:
                fp = np.vstack([fp, fp])
            nxt = np.roll(fp, -1, axis=0) if len(fp) > 2 else fp[::-1]
            a.append(fp)
            b.append(nxt)
            owner.append(np.full(len(fp), oi))
        self._ea = np.concatenate(a) if a else np.zeros((0, 2))
        self._eb = np.concatenate(b) if b else np.zeros((0, 2))
        owner = np.concatenate(owner) if owner else np.zeros(0, int)
        self._edge_starts = np.searchsorted(owner, np.arange(len(self._objects)))
        self._layers = np.array([o.layer for o in self._objects])
        self._face_owner = np.array([oi for oi, _ in meta], dtype=np.intp)
        if np.any(np.diff(self._face_owner) < 0):  # pragma: no cover - _prepare_faces stores them object by object
            raise RuntimeError("faces must be stored object by object (the screen boxes reduce per object)")
        n_faces = np.bincount(self._face_owner, minlength=len(self._objects)) if len(meta) else \
            np.zeros(len(self._objects), dtype=np.intp)
        self._obj_has_faces = n_faces > 0
        self._obj_first_face = np.searchsorted(self._face_owner, np.flatnonzero(self._obj_has_faces))
        self._fs = FootprintSet([o.footprint for o in self._objects], [o.group for o in self._objects])
        self._hazard_proxies = []
        self._hazard_objects = {o.hazard_index: (i, o) for i, o in enumerate(self._objects) if o.hazard_index is not None}
        for oi, o in enumerate(self._objects):
            if o.hazard_index is None:
                continue
            r, top = o.extent
            c = np.asarray(o.hazard.position, float)
            corners = np.array([[c[0] + dx, c[1] + dy, z] for dx in (-r, r) for dy in (-r, r) for z in (0.0, -top)])
            self._hazard_proxies.append((oi, corners))
        self._bias = np.array([o.sort_bias for o in self._objects])
        self._textures = {}

    def _prepare_background(self):
        cam, sc = self._pin, self.scene
        W, H = cam.image_size
        g = camera_geometry(cam)
        water = g["water"]
        self._water_region = water
        v0 = g["v0"]
        self._v0 = v0
        # every background quantity is a function of the ray's elevation only: tabulate it
        elev = np.deg2rad(np.arange(LUT_N) * LUT_STEP_DEG - 90.0)          # ray elevation, + up
        dz = -np.sin(elev)                                                   # ray z in {b} (down)
        below = dz > 1e-7
        hdist = np.where(below, -cam.r_cb[2] * np.cos(elev) / np.where(below, dz, 1.0), np.inf)
        sky_h = np.asarray(sc.sky.horizon, float)
        sky_z = np.asarray(sc.sky.zenith, float)
        haze = np.asarray(sc.haze.colour if sc.haze.colour is not None else sc.sky.horizon, float)
        b = sc.light.brightness

        def sky_colour(e):
            t = np.clip(e / math.radians(40.0), 0.0, 1.0) ** 0.6
            return sky_h[None] * (1 - t[:, None]) + sky_z[None] * t[:, None]

        sky = sky_colour(np.maximum(elev, 0.0)) * min(1.25, 0.75 + 0.3 * b)
        # water: fresnel mix of the water body colour and the reflected sky, hazed with distance
        cos_i = np.clip(dz, 0.0, 1.0)
        F = np.clip((0.02 + 0.98 * (1.0 - cos_i) ** 5) * sc.water.reflectivity, 0.0, 1.0)
        refl = sky_colour(np.arcsin(cos_i)) * 0.82
        wcol = np.asarray(sc.water.colour, float)[None] * (0.55 + 0.45 * b)
        wat = (1 - F[:, None]) * wcol + F[:, None] * refl
        fog = np.where(below, 1.0 - np.exp(-np.minimum(hdist, 1e7) / sc.haze.visibility_m), 1.0)
        wat = wat * (1 - fog[:, None]) + haze[None] * b * fog[:, None]
        lut = np.where(below[:, None], wat, sky).astype(np.float32)
        refl_lut = (np.where(below, F, 0.0) * sc.water.reflections).astype(np.float32)
        idx = g["lut_index"]
        bg = lut[idx]                                                        # (H, W, 3)
        amp = sc.water.ripple_amplitude
        d = np.minimum(hdist, 1e7)
        famp_lut = (amp * 0.5 * (1 - np.exp(-d / 40.0)) * np.exp(-d / 900.0) * below).astype(np.float32)
        fine_lut = (amp * np.exp(-d / 22.0) * below).astype(np.float32)
        coarse_lut = (amp * 0.7 * np.exp(-d / 110.0) * (1 - np.exp(-d / 8.0)) * below).astype(np.float32)
        # far-field streaks (sky reflected on long low swells), static in the image
        rng = np.random.default_rng(sc.seed + 77)
        nrow = max(H - v0, 1)
        streak = cv2.resize(rng.standard_normal((nrow, 24)).astype(np.float32), (W, nrow),
                            interpolation=cv2.INTER_CUBIC)
        wb = bg[v0:]
        wb *= (1.0 + streak * famp_lut[idx[v0:]])[..., None]
        self._bg_sky = np.clip(bg[:v0], 0, 255).astype(np.uint8)
        self._bg_water = np.ascontiguousarray(wb)
        self._water_x, self._water_y = g["xh"], g["yh"]
        self._refl_alpha = refl_lut[idx[v0:]]
        self._amp_fine = fine_lut[g["lut_index_h"]]
        self._amp_coarse = coarse_lut[g["lut_index_h"]]
        self._texel_m = sc.water.ripple_scale_m / 12.0
        self._tex_fine = ripple_texture(sc.seed, 256, self._texel_m, sc.water.ripple_scale_m)
        self._tex_coarse = ripple_texture(sc.seed + 1, 256, self._texel_m * 4, sc.water.ripple_scale_m * 6)
        self._haze = haze * b

    def _prepare_distortion(self):
        cam = self.camera
        self._dmap = None
        if cam.rectified:
            return
        W, H = cam.image_size
        uu, vv = np.meshgrid(np.arange(W, dtype=np.float32), np.arange(H, dtype=np.float32))
        pts = np.stack([uu.ravel(), vv.ravel()], axis=-1).reshape(-1, 1, 2)
        ideal = cv2.undistortPoints(pts, cam.K, cam.distortion, R=None, P=cam.K,
                                    criteria=(cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-6))
        ideal = ideal.reshape(H, W, 2).astype(np.float32)
        self._dmap = (ideal[..., 0].copy(), ideal[..., 1].copy())

    # ------------------------------------------------------------ render
    def render(self, pose=None) -> SceneRender:
        """Render the camera frame at vessel ``pose`` = [N, E, psi] [m, m, rad] (default: the scene's pose)."""
        sc = self.scene
        pose = sc.pose.copy() if pose is None else as_array(pose, "pose", (3,), "render_scene")
        cam = self._pin
        W, H = cam.image_size
        v0 = self._v0

        # ---- background: sky (static) + water with world-anchored ripples
        img = np.empty((H, W, 3), np.uint8)
        img[:v0] = self._bg_sky
        self._ripple = None
        if v0 < H:
            # texture coordinates are affine in the body-frame hit point (x, y):
            # along = ((N0 + c x - s y) cos th + (E0 + s x + c y) sin th) / texel
            th = sc.water.ripple_heading
            tx = self._texel_m
            a_x, a_y = math.cos(th - pose[2]) / tx, math.sin(th - pose[2]) / tx
            a_0 = (pose[0] * math.cos(th) + pose[1] * math.sin(th)) / tx % 256.0
            b_0 = (-pose[0] * math.sin(th) + pose[1] * math.cos(th)) / tx % 256.0
            x, y = self._water_x, self._water_y
            along = cv2.addWeighted(x, a_x, y, a_y, a_0)
            across = cv2.addWeighted(x, -a_y, y, a_x, b_0)
            r = remap_wrapped(self._tex_fine, along, across)
            r = cv2.multiply(r, self._amp_fine)
            r2 = remap_wrapped(self._tex_coarse, cv2.multiply(along, 0.25), cv2.multiply(across, 0.25))
            r = cv2.add(r, cv2.multiply(r2, self._amp_coarse))
            r = cv2.add(r, 1.0)
            r = cv2.resize(r, (W, H - v0), interpolation=cv2.INTER_LINEAR)
            self._ripple = r
            # the product rounded and saturated to uint8 in one pass (the values are >= 0), into the frame
            cv2.multiply(self._bg_water, cv2.cvtColor(r, cv2.COLOR_GRAY2RGB), dst=img[v0:], dtype=cv2.CV_8U)

        labels = np.zeros((H, W), np.uint16)
        bboxes = {}
        self._draw_objects(img, labels, pose, bboxes)

        water_region = self._water_region
        if self._dmap is not None:
            mx, my = self._dmap
            img = cv2.remap(img, mx, my, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
            labels = cv2.remap(labels, mx, my, cv2.INTER_NEAREST, borderMode=cv2.BORDER_REPLICATE)
            water_region = cv2.remap(water_region.astype(np.uint8), mx, my, cv2.INTER_NEAREST,
                                     borderMode=cv2.BORDER_REPLICATE).astype(bool)
            bboxes = None
        if sc.conditions.noise_std > 0:       # a night frame: the camera's high-gain sensor noise
            frame_noise(img, sc.conditions.noise_std, sc.seed, pose)
        free = labels == 0
        water_mask = water_region & free
        sky_mask = ~water_region & free
        hazards = self._hazard_records(pose, labels, bboxes)
        return SceneRender(image=img, water_mask=water_mask, sky_mask=sky_mask, hazards=tuple(hazards),
                           camera=self.camera, pose=np.asarray(pose, float))

    def _draw_objects(self, img, labels, pose, bboxes):
        cam = self._pin
        W, H = cam.image_size
        objs = self._objects
        if not objs:
            return
        M, t = world_to_camera(cam, pose)
        cam_n = camera_world_position(cam, pose)
        K = cam.K
        Vc = self._V @ M.T + t
        zc = Vc[:, 2]
        zmax = np.maximum.reduceat(zc, self._starts) if len(zc) else np.zeros(0)
        zmin = np.minimum.reduceat(zc, self._starts) if len(zc) else np.zeros(0)
        with np.errstate(divide="ignore", invalid="ignore"):
            zs = np.where(zc > NEAR, zc, np.nan)
            proj = np.column_stack([(K[0, 0] * Vc[:, 0] + K[0, 1] * Vc[:, 1]) / zs + K[0, 2],
                                    K[1, 1] * Vc[:, 1] / zs + K[1, 2]])
        front = np.einsum("ij,ij->i", np.nan_to_num(self._normals), cam_n[None] - self._fv0) > 0
        show = (zmax > NEAR) & (~self._cull | front)
        # haze by distance to the face centroid
        d = np.linalg.norm(self._centroids - cam_n[None], axis=1)
        fog = 1.0 - np.exp(-d / self.scene.haze.visibility_m)
        fog = np.where(self._emissive, fog * 0.3, fog)
        cols = self._colours * (1 - fog[:, None]) + self._haze[None] * fog[:, None]
        col_t = list(map(tuple, cols.tolist()))
        # fixed-point pixel coordinates of every vertex in front of the near plane (1/16 px)
        okv = np.isfinite(proj).all(axis=1)
        ipa = np.zeros((len(proj), 2), np.int32)
        ipa[okv] = np.round(np.clip(proj[okv], -MAX_PX, MAX_PX) * (1 << SHIFT))

        # distance key: nearest footprint point to the camera
        p = cam_n[:2]
        ab = self._eb - self._ea
        tt = np.clip(np.einsum("ij,ij->i", p[None] - self._ea, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-12),
                     0, 1)
        ed = np.linalg.norm(self._ea + tt[:, None] * ab - p[None], axis=1)
        od = np.minimum.reduceat(ed, self._edge_starts) + self._bias
        boxes, fb = self._object_boxes(proj, zmin, zmax, show, M, t, W, H)
        show &= (fb[:, 2] >= 0) & (fb[:, 0] <= W - 1) & (fb[:, 3] >= 0) & (fb[:, 1] <= H - 1)
        order = []
        for layer in (Layer.SKYLINE, Layer.LAND_TOP, Layer.LAND, Layer.WATER):
            members = np.nonzero((self._layers == layer) & (boxes[:, 2] >= 0) & (boxes[:, 0] <= W - 1)
                                 & (boxes[:, 3] >= 0) & (boxes[:, 1] <= H - 1))[0]
            if layer in (Layer.LAND, Layer.WATER):
                order += draw_order(self._fs, members, boxes, p, od)
            else:
                order += members[np.argsort(-od[members], kind="stable")].tolist()

        # the camera-facing faces of hazards, built once per frame (the reflections mirror the same ones)
        light = self.scene.light
        billboards = {oi: billboard_faces(objs[oi], cam_n, light) for oi in order
                      if objs[oi].hazard_index is not None}
        if self.scene.water.reflections > 0 and self._v0 < H:
            self._draw_reflections(img, order, M, t, cam_n, col_t, billboards)

        fidx = self._face_index
        # per-face scalars as Python lists (the loop below reads them one by one)
        show_l, zmin_l, fb_l = show.tolist(), zmin.tolist(), rows_where(fb, show)
        starts_l, counts_l = self._starts_list, self._counts_list
        for oi in order:
            o = objs[oi]
            oid = int(oi) + 1
            box = [W, H, -1, -1]
            for fi, f in enumerate(o.faces):
                k = fidx[(oi, fi)]
                if not show_l[k]:
                    continue
                a, n = starts_l[k], counts_l[k]
                if zmin_l[k] > NEAR:
                    ip = ipa[a:a + n].reshape(-1, 1, 2)
                    cv2.fillPoly(img, [ip], col_t[k], cv2.LINE_AA, SHIFT)
                    if o.occludes_water:
                        cv2.fillPoly(labels, [ip], oid, cv2.LINE_8, SHIFT)
                        bu0, bv0, bu1, bv1 = fb_l[k]
                        box[0] = min(box[0], max(0, int(bu0)))
                        box[1] = min(box[1], max(0, int(bv0)))
                        box[2] = max(box[2], min(W - 1, int(math.ceil(bu1))))
                        box[3] = max(box[3], min(H - 1, int(math.ceil(bv1))))
                    if f.texture is not None:
                        self._draw_texture(img, f, proj[a:a + n], cols[k] / np.maximum(f.colour, 1.0))
                else:
                    clipped = clip_near(Vc[a:a + n], NEAR)
                    if clipped is None:
                        continue
                    q = clipped @ K.T
                    pts = q[:, :2] / q[:, 2:3]
                    self._fill(img, labels, pts, cols[k], oid if o.occludes_water else 0, box)
            if o.hazard_index is not None:
                faces, blobs = billboards[oi]
                for f in faces:
                    Pc = f.verts @ M.T + t
                    if Pc[:, 2].max() <= NEAR:
                        continue
                    if Pc[:, 2].min() <= NEAR:
                        Pc = clip_near(Pc, NEAR)
                        if Pc is None:
                            continue
                    q = Pc @ K.T
                    dd = float(np.linalg.norm(f.verts.mean(axis=0) - cam_n))
                    fg = (1.0 - math.exp(-dd / self.scene.haze.visibility_m)) * (0.3 if f.emissive else 1.0)
                    col = f.colour * (1 - fg) + self._haze * fg
                    self._fill(img, labels, q[:, :2] / q[:, 2:3], col, oid, box)
                if blobs:
                    self._draw_smoke(img, blobs, M, t, o.rng_seed)
                bboxes[oi] = box

    def _draw_reflections(self, img, order, M, t, cam_n, col_t, billboards):
        """Mirror the scene in the water plane and blend it into the water, fresnel-weighted and rippled.

        ``billboards``: ``{object index: billboard_faces(...)}`` of this frame's hazards in ``order``."""
        if not len(self._starts):
            return
        cam = self._pin
        K = cam.K
        W, H = cam.image_size
        v0w = self._v0
        flip = np.array([1.0, 1.0, -1.0])
        Vc = (self._V * flip) @ M.T + t
        zc = Vc[:, 2]
        zmax = np.maximum.reduceat(zc, self._starts)
        zmin = np.minimum.reduceat(zc, self._starts)
        with np.errstate(divide="ignore", invalid="ignore"):
            zs = np.where(zc > NEAR, zc, np.nan)
            proj = np.column_stack([(K[0, 0] * Vc[:, 0] + K[0, 1] * Vc[:, 1]) / zs + K[0, 2],
                                    K[1, 1] * Vc[:, 1] / zs + K[1, 2]])
        front = np.einsum("ij,ij->i", np.nan_to_num(self._normals) * flip, cam_n[None] - self._fv0 * flip) > 0
        show = (zmax > NEAR) & (~self._cull | front) & (zmin > NEAR)
        canvas = img[v0w:].copy()
        box = [W, H, -1, -1]
        off = np.array([0.0, float(v0w)])
        fidx = self._face_index
        okv = np.isfinite(proj).all(axis=1)
        ipa = np.zeros((len(proj), 2), np.int32)
        ipa[okv] = np.round(np.clip(proj[okv] - off, -MAX_PX, MAX_PX) * (1 << SHIFT))
        with np.errstate(invalid="ignore"):
            fbm = np.column_stack([np.fmin.reduceat(proj[:, 0], self._starts), np.fmin.reduceat(proj[:, 1], self._starts),
                                   np.fmax.reduceat(proj[:, 0], self._starts), np.fmax.reduceat(proj[:, 1], self._starts)])
        fbm[:, 1] -= off[1]
        fbm[:, 3] -= off[1]
        show &= (fbm[:, 3] >= 0) & (fbm[:, 2] >= 0) & (fbm[:, 0] <= W - 1) & (fbm[:, 1] <= H - 1)
        show_l, fbm_l = show.tolist(), rows_where(fbm, show)
        starts_l, counts_l = self._starts_list, self._counts_list
        for oi in order:
            o = self._objects[oi]
            # quay tops face away from their mirror image; the skyline's reflection lies behind the quays
            if o.layer == Layer.LAND_TOP or o.layer == Layer.SKYLINE:
                continue
            for fi in range(len(o.faces)):
                k = fidx[(oi, fi)]
                if not show_l[k]:
                    continue
                a, n = starts_l[k], counts_l[k]
                cv2.fillPoly(canvas, [ipa[a:a + n].reshape(-1, 1, 2)], col_t[k], cv2.LINE_8, SHIFT)
                u0, vv0, u1, vv1 = fbm_l[k]
                box = [min(box[0], u0), min(box[1], vv0), max(box[2], u1), max(box[3], vv1)]
            if o.hazard_index is not None and o.hazard.kind.value == "fire":
                faces, _ = billboards[oi]
                for f in faces:
                    Pc = (f.verts * flip) @ M.T + t
                    if Pc[:, 2].min() <= NEAR:
                        continue
                    q = Pc @ K.T
                    pts = q[:, :2] / q[:, 2:3] - off
                    ip = np.round(np.clip(pts, -MAX_PX, MAX_PX) * (1 << SHIFT)).astype(np.int32).reshape(-1, 1, 2)
                    cv2.fillPoly(canvas, [ip], tuple(float(c) for c in f.colour), cv2.LINE_8, SHIFT)
                    u0, vv0 = pts.min(axis=0)
                    u1, vv1 = pts.max(axis=0)
                    box = [min(box[0], u0), min(box[1], vv0), max(box[2], u1), max(box[3], vv1)]
        hw = H - v0w
        u0, r0 = int(max(0, math.floor(box[0]))), int(max(0, math.floor(box[1])))
        u1, r1 = int(min(W, math.ceil(box[2]) + 1)), int(min(hw, math.ceil(box[3]) + 4))
        if u1 <= u0 or r1 <= r0:
            return
        src = canvas[r0:r1, u0:u1]
        src = cv2.blur(src, (3, 7))                 # ripples smear reflections vertically
        dst = img[v0w + r0:v0w + r1, u0:u1]
        a = self._refl_alpha[r0:r1, u0:u1]
        if self._ripple is not None:   # a (1 - 4 (r - 1)): ripples break the mirror image up
            rr = self._ripple[r0:r1, u0:u1]
            a = cv2.multiply(a, cv2.addWeighted(rr, -4.0, rr, 0.0, 5.0))
            a = cv2.min(cv2.max(a, 0.0), 1.0)
        a = np.ascontiguousarray(a, dtype=np.float32)
        dst[:] = cv2.blendLinear(src, np.ascontiguousarray(dst), a, cv2.subtract(1.0, a) + 1e-6)

    def _object_boxes(self, proj, zmin, zmax, show, M, t, W, H):
        """Screen boxes (n_obj, 4) [u0, v0, u1, v1] of every object's visible faces (conservative)."""
        n_obj = len(self._objects)
        boxes = np.tile(np.array([np.inf, np.inf, -np.inf, -np.inf]), (n_obj, 1))
        fb = np.zeros((0, 4))
        if len(self._starts):
            with np.errstate(invalid="ignore"):
                fb = np.column_stack([np.fmin.reduceat(proj[:, 0], self._starts), np.fmin.reduceat(proj[:, 1], self._starts),
                                      np.fmax.reduceat(proj[:, 0], self._starts), np.fmax.reduceat(proj[:, 1], self._starts)])
            crossing = show & (zmin <= NEAR)
            fb[crossing] = [-np.inf, -np.inf, np.inf, np.inf]
            fb[~show] = [np.inf, np.inf, -np.inf, -np.inf]
            # faces are stored object by object: one reduceat per side over the objects that have faces
            has, first = self._obj_has_faces, self._obj_first_face
            boxes[has, 0] = np.minimum.reduceat(fb[:, 0], first)
            boxes[has, 1] = np.minimum.reduceat(fb[:, 1], first)
            boxes[has, 2] = np.maximum.reduceat(fb[:, 2], first)
            boxes[has, 3] = np.maximum.reduceat(fb[:, 3], first)
        K = self._pin.K
        for oi, corners in self._hazard_proxies:
            pc = corners @ M.T + t
            if pc[:, 2].max() <= NEAR:
                continue
            if pc[:, 2].min() <= NEAR:
                b = [-np.inf, -np.inf, np.inf, np.inf]
            else:
                q = pc @ K.T
                uv = q[:, :2] / q[:, 2:3]
                b = [uv[:, 0].min(), uv[:, 1].min(), uv[:, 0].max(), uv[:, 1].max()]
            boxes[oi] = [min(boxes[oi, 0], b[0]), min(boxes[oi, 1], b[1]), max(boxes[oi, 2], b[2]),
                         max(boxes[oi, 3], b[3])]
        return boxes, fb

    @staticmethod
    def _fill(img, labels, pts, colour, label, box, bbox=None):
        W, H = img.shape[1], img.shape[0]
        if bbox is None:
            u0, v0 = pts.min(axis=0)
            u1, v1 = pts.max(axis=0)
        else:
            u0, v0, u1, v1 = bbox
        if u1 < 0 or v1 < 0 or u0 > W - 1 or v0 > H - 1:
            return
        if u0 < -MAX_PX or v0 < -MAX_PX or u1 > MAX_PX or v1 > MAX_PX:
            pts = np.clip(pts, -MAX_PX, MAX_PX)
        ip = np.round(pts * (1 << SHIFT)).astype(np.int32).reshape(-1, 1, 2)
        cv2.fillPoly(img, [ip], tuple(float(c) for c in colour), cv2.LINE_AA, SHIFT)
        if label:
            cv2.fillPoly(labels, [ip], int(label), cv2.LINE_8, SHIFT)
            box[0] = min(box[0], max(0, int(u0)))
            box[1] = min(box[1], max(0, int(v0)))
            box[2] = max(box[2], min(W - 1, int(math.ceil(u1))))
            box[3] = max(box[3], min(H - 1, int(math.ceil(v1))))

    def _draw_texture(self, img, face, pts, gain):
        W, H = img.shape[1], img.shape[0]
        u0, v0 = np.floor(pts.min(axis=0)).astype(int)
        u1, v1 = np.ceil(pts.max(axis=0)).astype(int)
        u0c, v0c, u1c, v1c = max(u0, 0), max(v0, 0), min(u1, W - 1), min(v1, H - 1)
        if u1c - u0c < 3 or v1c - v0c < 2:
            return
        width_px = max(float(np.linalg.norm(pts[1] - pts[0])), 1.0)
        key = id(face)
        pyr = self._textures.get(key)
        if pyr is None:
            pyr = [face.texture]
            while pyr[-1].shape[1] > 16:
                pyr.append(cv2.pyrDown(pyr[-1]))
            self._textures[key] = pyr
        tex = pyr[0]
        for level in pyr:
            if level.shape[1] >= width_px:
                tex = level
        th, tw = tex.shape[:2]
        src = np.float32([[0, 0], [tw - 1, 0], [tw - 1, th - 1], [0, th - 1]])
        dst = (pts - np.array([u0c, v0c])).astype(np.float32)
        Hm = cv2.getPerspectiveTransform(src, dst)
        roi = img[v0c:v1c + 1, u0c:u1c + 1]
        texg = np.clip(tex.astype(np.float32) * np.asarray(gain, np.float32)[None, None], 0, 255).astype(np.uint8)
        cv2.warpPerspective(texg, Hm, (roi.shape[1], roi.shape[0]), dst=roi, flags=cv2.INTER_LINEAR,
                            borderMode=cv2.BORDER_TRANSPARENT)

    def _draw_smoke(self, img, blobs, M, t, seed):
        """Composite a soft smoke plume: puffs drawn at 1/4 scale, blurred, alpha-blended (premultiplied)."""
        K = self._pin.K
        H, W = img.shape[:2]
        items = []
        for bl in blobs:
            pc = M @ bl.centre + t
            if pc[2] <= NEAR + bl.radius:
                continue
            u = K[0, 0] * pc[0] / pc[2] + K[0, 1] * pc[1] / pc[2] + K[0, 2]
            v = K[1, 1] * pc[1] / pc[2] + K[1, 2]
            items.append((u, v, K[0, 0] * bl.radius / pc[2], bl))
        if not items:
            return
        rmax = max(r for _, _, r, _ in items)
        pad = 0.6 * rmax + 4
        u0 = int(max(0, min(u - r for u, _, r, _ in items) - pad))
        v0 = int(max(0, min(v - r for _, v, r, _ in items) - pad))
        u1 = int(min(W, max(u + r for u, _, r, _ in items) + pad))
        v1 = int(min(H, max(v + r for _, v, r, _ in items) + pad))
        if u1 - u0 < 2 or v1 - v0 < 2:
            return
        s = 0.25
        w, h = max(2, int((u1 - u0) * s)), max(2, int((v1 - v0) * s))
        A = np.zeros((h, w), np.float32)
        P = np.zeros((h, w, 3), np.float32)
        for u, v, r, bl in sorted(items, key=lambda it: it[3].alpha):
            c = (int(round((u - u0) * s * 16)), int(round((v - v0) * s * 16)))
            rr = max(1, int(round(r * s * 16)))
            cv2.circle(A, c, rr, float(bl.alpha), -1, cv2.LINE_AA, 4)
            cv2.circle(P, c, rr, tuple(float(x) * bl.alpha for x in bl.colour), -1, cv2.LINE_AA, 4)
        sigma = max(0.8, 0.3 * float(np.median([r for _, _, r, _ in items])) * s)
        A = cv2.GaussianBlur(A, (0, 0), sigma)
        P = cv2.GaussianBlur(P, (0, 0), sigma)
        # billowing: a seeded low-frequency modulation of the density
        rng = np.random.default_rng(seed)
        n = cv2.resize(rng.random((7, 7)).astype(np.float32), (w, h), interpolation=cv2.INTER_CUBIC)
        mod = np.clip(0.65 + 0.6 * n, 0.4, 1.25)
        A *= mod
        np.clip(A, 0, 0.92, out=A)
        P *= mod[..., None]
        A = cv2.resize(A, (u1 - u0, v1 - v0), interpolation=cv2.INTER_LINEAR)
        P = cv2.resize(P, (u1 - u0, v1 - v0), interpolation=cv2.INTER_LINEAR)
        roi = img[v0:v1, u0:u1]
        # roi * (1 - A) + P in float32, clipped to [0, 255] and truncated to uint8. The float32 products and
        # sums are correctly rounded whether numpy or OpenCV forms them; OpenCV's run on (h, w, 3) arrays
        # without numpy's broadcast of A over the channels, and the clip as two in-place thresholds
        ia = np.subtract(1.0, A, dtype=np.float32)
        out = cv2.multiply(roi.astype(np.float32), cv2.merge((ia, ia, ia)))
        cv2.add(out, P, dst=out)
        cv2.threshold(out, 0.0, 0.0, cv2.THRESH_TOZERO, dst=out)
        cv2.threshold(out, 255.0, 255.0, cv2.THRESH_TRUNC, dst=out)
        roi[...] = out

    def _hazard_records(self, pose, labels, bboxes):
        out = []
        hz_objs = self._hazard_objects
        for idx, h in enumerate(self.scene.hazards):
            pb = world_to_body(h.position[None], pose)[0]
            pix, valid = self.camera.project(pb)
            oi, _ = hz_objs[idx]
            box = bboxes.get(oi) if bboxes is not None else None
            if box is not None and box[2] >= box[0] and box[3] >= box[1]:
                sub = labels[box[1]:box[3] + 1, box[0]:box[2] + 1] == oi + 1
            else:
                sub = labels == oi + 1
            count = int(np.count_nonzero(sub))
            bbox = None
            if count:
                rr, cc = np.nonzero(sub)
                ox, oy = (box[0], box[1]) if (box is not None and box[2] >= box[0]) else (0, 0)
                bbox = [int(cc.min() + ox), int(rr.min() + oy), int(cc.max() + ox), int(rr.max() + oy)]
            out.append({"kind": h.kind.value, "position_n": [float(h.position[0]), float(h.position[1])],
                        "position_body": [float(pb[0]), float(pb[1])], "visible": count >= _MIN_VISIBLE_PX,
                        "pixel": [float(pix[0]), float(pix[1])] if bool(valid) else None,
                        "visible_px": count, "bbox": bbox})
        return out
