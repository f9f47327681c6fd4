"""Pose-independent raster helpers of the synthetic harbour camera (:mod:`lookout.scenes.renderer`).

The world-to-camera transform, the near-plane clip, the seeded ripple
texture and its wrapped lookup, and the per-pixel ray geometry of a pinhole
camera (cached per camera object). Frames as in ARCHITECTURE.md: world NED
{n}, body {b} (x forward, y starboard, z down), camera {c} as in OpenCV.
"""
from __future__ import annotations

import math

import cv2
import numpy as np

from ..camera import Camera

__all__ = ["NEAR", "MAX_PX", "SHIFT", "LUT_STEP_DEG", "LUT_N", "world_to_camera", "ripple_texture",
           "remap_wrapped", "rows_where", "clip_near", "camera_geometry"]

NEAR = 0.1          # near plane [m] in front of the camera
MAX_PX = 4.0e6      # clamp for projected coordinates before fillPoly
SHIFT = 4           # fillPoly sub-pixel bits


def world_to_camera(camera: Camera, pose):
    """(M, t) with p_c = M p_n + t: p_b = R_bn (p_n - [N, E, 0]), p_c = R_cb (p_b - r_cb)."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    R_bn = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    M = camera.R_cb @ R_bn
    t = -camera.R_cb @ (R_bn @ np.array([pose[0], pose[1], 0.0]) + camera.r_cb)
    return M, t


def ripple_texture(seed: int, n: int, texel_m: float, wavelength_m: float) -> np.ndarray:
    """Tileable (n, n) float32 ripple field, zero mean, about unit amplitude; axis 1 = wave direction."""
    rng = np.random.default_rng(seed)
    noise = rng.standard_normal((n, n))
    kx = np.fft.fftfreq(n, d=texel_m)[None, :]
    ky = np.fft.fftfreq(n, d=texel_m)[:, None]
    k0 = 1.0 / wavelength_m
    # wind ripples: energy around k0 in a fan of directions about the wave heading (short-crested
    # sea), plus a weaker band of shorter capillary ripples in all directions
    spec = np.zeros((n, n))
    for ang, w in ((0.0, 1.0), (0.6, 0.55), (-0.6, 0.55)):
        kp = kx * math.cos(ang) + ky * math.sin(ang)
        kq = -kx * math.sin(ang) + ky * math.cos(ang)
        spec += w * np.exp(-((np.abs(kp) - k0) / (0.45 * k0)) ** 2 - (kq / (0.45 * k0)) ** 2)
    kr = np.hypot(kx, ky)
    spec += 0.25 * np.exp(-((kr - 2.5 * k0) / (0.8 * k0)) ** 2)
    field = np.real(np.fft.ifft2(np.fft.fft2(noise) * spec))
    field /= 2.5 * field.std() + 1e-12
    return np.clip(field, -1, 1).astype(np.float32)


def remap_wrapped(tex: np.ndarray, mx: np.ndarray, my: np.ndarray) -> np.ndarray:
    """Bilinear lookup of a tileable 256 x 256 texture at arbitrary (large) texel coordinates.

    The maps are converted to OpenCV's fixed-point form (integer part + 1/32 texel) and the integer
    parts wrapped with a bit mask (256 is a power of two), which is several times faster than
    letting ``BORDER_WRAP`` handle coordinates far outside the texture.
    """
    np.clip(mx, -32000.0, 32000.0, out=mx)
    np.clip(my, -32000.0, 32000.0, out=my)
    m1, m2 = cv2.convertMaps(mx, my, cv2.CV_16SC2)
    np.bitwise_and(m1, 255, out=m1)
    return cv2.remap(tex, m1, m2, cv2.INTER_LINEAR, borderMode=cv2.BORDER_WRAP)


def rows_where(a: np.ndarray, keep: np.ndarray) -> list:
    """``a.tolist()`` with the rows where ``keep`` is False left as None (the loops read the kept rows only)."""
    out = [None] * len(a)
    for k, row in zip(np.flatnonzero(keep).tolist(), a[keep].tolist()):
        out[k] = row
    return out


def clip_near(P: np.ndarray, near: float):
    """Sutherland-Hodgman clip of a camera-frame polygon (n, 3) to z >= near."""
    out = []
    n = len(P)
    for i in range(n):
        a, b = P[i], P[(i + 1) % n]
        ina, inb = a[2] >= near, b[2] >= near
        if ina:
            out.append(a)
        if ina != inb:
            t = (near - a[2]) / (b[2] - a[2])
            out.append(a + t * (b - a))
    return np.array(out) if len(out) >= 3 else None


LUT_STEP_DEG = 0.005
LUT_N = int(round(180.0 / LUT_STEP_DEG)) + 1
_GEOMETRY: dict = {}


def camera_geometry(cam: Camera) -> dict:
    """Per-pixel ray quantities of a pinhole camera (cached per camera object).

    ``water`` (H, W) bool: the ray reaches the water plane; ``v0``: first image row with water;
    ``lut_index`` (H, W): ray elevation bin; ``x``, ``y`` (H - v0, W) float32: body-frame hit point
    on the water [m] (clamped to 3 km, zero off the water).
    """
    key = id(cam)
    hit = _GEOMETRY.get(key)
    if hit is not None and hit[0] is cam:
        return hit[1]
    W, H = cam.image_size
    uu, vv = np.meshgrid(np.arange(W, dtype=np.float64), np.arange(H, dtype=np.float64))
    rays = cam.rays_body(np.stack([uu, vv], axis=-1))
    dz = rays[..., 2]
    water = dz > 1e-5
    rows = np.nonzero(water.any(axis=1))[0]
    v0 = int(rows[0]) if len(rows) else H
    elev_deg = np.degrees(np.arcsin(np.clip(-dz, -1.0, 1.0)))
    lut_index = np.clip(np.round((elev_deg + 90.0) / LUT_STEP_DEG), 0, LUT_N - 1).astype(np.int32)
    r = rays[v0:]
    wz = water[v0:]
    lam = np.where(wz, -cam.r_cb[2] / np.where(wz, r[..., 2], 1.0), 0.0)
    x = cam.r_cb[0] + lam * r[..., 0]
    y = cam.r_cb[1] + lam * r[..., 1]
    far = np.hypot(x, y)
    scale = np.where(far > 3000.0, 3000.0 / np.maximum(far, 1e-9), 1.0) * wz
    # the same on a half-resolution grid of the water rows (pixel centres u = 2j + 0.5, v = v0 + 2i + 0.5)
    hh, wh = (H - v0 + 1) // 2, (W + 1) // 2
    uh, vh = np.meshgrid(2.0 * np.arange(wh) + 0.5, v0 + 2.0 * np.arange(hh) + 0.5)
    rh = cam.rays_body(np.stack([uh, vh], axis=-1))
    wh_ = rh[..., 2] > 1e-5
    lamh = np.where(wh_, -cam.r_cb[2] / np.where(wh_, rh[..., 2], 1.0), 0.0)
    xh = cam.r_cb[0] + lamh * rh[..., 0]
    yh = cam.r_cb[1] + lamh * rh[..., 1]
    farh = np.hypot(xh, yh)
    scaleh = np.where(farh > 3000.0, 3000.0 / np.maximum(farh, 1e-9), 1.0) * wh_
    elevh = np.degrees(np.arcsin(np.clip(-rh[..., 2], -1.0, 1.0)))
    geo = {"water": water, "v0": v0, "lut_index": lut_index,
           "xh": np.ascontiguousarray(xh * scaleh, dtype=np.float32),
           "yh": np.ascontiguousarray(yh * scaleh, dtype=np.float32),
           "lut_index_h": np.clip(np.round((elevh + 90.0) / LUT_STEP_DEG), 0, LUT_N - 1).astype(np.int32)}
    del x, y, scale
    if len(_GEOMETRY) > 8:
        _GEOMETRY.clear()
    _GEOMETRY[key] = (cam, geo)
    return geo
