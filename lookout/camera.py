"""Pinhole camera of the lookout, mounted on the vessel.

Frames (ARCHITECTURE.md): body {b} x forward, y starboard, z down; camera {c}
as in OpenCV (x right, y down, z forward); world {n} NED.

    p_c = R_cb (p_b - r_cb)          body -> camera
    u   = (K p_c)[:2] / (K p_c)[2]   valid where p_c[2] > 0 and u inside the image
    p_n = [N, E] + R(psi) p_b[:2]    body -> world (planar)

The water plane is z = 0 in {b} (the waterline). The calibration YAML keys:

``image_size: [w, h]``, ``camera_matrix: 3x3``, ``distortion: [k1, k2, p1, p2, k3]``
(optional; absent or zeros = rectified), either ``R_cb: 3x3`` or
``mount: {pitch_deg, roll_deg, yaw_deg}`` (pitch positive looking down), and
``r_cb_m: [x, y, z]`` (camera position in {b}; z negative above the waterline).
Optional ``name`` (free text).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from vessel_model.config import ConfigError, as_array, as_float, load_yaml, reject_unknown, require

__all__ = ["Camera", "mount_rotation", "body_to_world", "world_to_body", "undistort_image", "DEFAULT_CAMERA"]

# body-like axes (x fwd, y right, z down) -> OpenCV optical axes (x right, y down, z fwd)
_R_OPTICAL = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _ry(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rz(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def mount_rotation(pitch_deg: float = 0.0, roll_deg: float = 0.0, yaw_deg: float = 0.0) -> np.ndarray:
    """Body-to-camera rotation R_cb for a camera looking ahead.

    The camera's body-like axes are the body axes turned by yaw (about z,
    positive to starboard), then pitched down by ``pitch_deg`` (positive
    looking down), then rolled by ``roll_deg`` (about the viewing axis,
    positive starboard side down): ``R_bc' = Rz(yaw) Ry(-pitch) Rx(roll)`` and
    ``R_cb = R_optical R_bc'^T``.
    """
    R_bc = _rz(np.deg2rad(yaw_deg)) @ _ry(-np.deg2rad(pitch_deg)) @ _rx(np.deg2rad(roll_deg))
    return _R_OPTICAL @ R_bc.T


def body_to_world(points_b, pose) -> np.ndarray:
    """Planar body points (N, 2) [m] to world NED (N, 2) for ``pose`` = [N, E, psi]."""
    p = np.atleast_2d(np.asarray(points_b, dtype=float))
    n, e, psi = float(pose[0]), float(pose[1]), float(pose[2])
    c, s = np.cos(psi), np.sin(psi)
    return np.column_stack([n + c * p[:, 0] - s * p[:, 1], e + s * p[:, 0] + c * p[:, 1]])


def world_to_body(points_n, pose) -> np.ndarray:
    """World NED points (N, 2) [m] to planar body coordinates (N, 2) for ``pose`` = [N, E, psi]."""
    p = np.atleast_2d(np.asarray(points_n, dtype=float))
    dn, de = p[:, 0] - float(pose[0]), p[:, 1] - float(pose[1])
    c, s = np.cos(pose[2]), np.sin(pose[2])
    return np.column_stack([c * dn + s * de, -s * dn + c * de])


@dataclass(frozen=True)
class Camera:
    """Calibrated camera mounted on the vessel.

    Parameters
    ----------
    K : ndarray, shape (3, 3)
        Intrinsic matrix [px].
    image_size : tuple (w, h)
        Image width and height [px].
    R_cb : ndarray, shape (3, 3)
        Rotation from {b} to {c}.
    r_cb : ndarray, shape (3,)
        Camera position in {b} [m] (z negative above the waterline).
    distortion : ndarray, shape (5,)
        OpenCV distortion [k1, k2, p1, p2, k3]; zeros = rectified.
    """

    K: np.ndarray
    image_size: tuple
    R_cb: np.ndarray
    r_cb: np.ndarray
    distortion: np.ndarray = field(default_factory=lambda: np.zeros(5))
    name: str = "camera"
    source: str = "<memory>"

    def __post_init__(self):
        src = self.source
        K = as_array(self.K, "camera_matrix", (3, 3), src)
        if abs(np.linalg.det(K)) < 1e-9 or K[0, 0] <= 0 or K[1, 1] <= 0 or not np.allclose(K[2], [0, 0, 1]):
            raise ConfigError(src, "camera_matrix",
                              "expected a non-singular intrinsic matrix [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0")
        R = as_array(self.R_cb, "R_cb", (3, 3), src)
        if not np.allclose(R @ R.T, np.eye(3), atol=1e-6) or np.linalg.det(R) < 0:
            raise ConfigError(src, "R_cb", "expected a proper rotation matrix (orthonormal, det = +1)")
        size = tuple(int(v) for v in as_array(self.image_size, "image_size", (2,), src))
        if min(size) <= 0:
            raise ConfigError(src, "image_size", f"expected positive [w, h], got {list(size)}")
        r = as_array(self.r_cb, "r_cb_m", (3,), src)
        dist = as_array(self.distortion, "distortion", (5,), src)
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "R_cb", R)
        object.__setattr__(self, "r_cb", r)
        object.__setattr__(self, "image_size", size)
        object.__setattr__(self, "distortion", dist)
        # the optical axis must look ahead: the camera sees the bow, not the wake
        forward_b = R.T @ np.array([0.0, 0.0, 1.0])
        if forward_b[0] <= 0.0:
            raise ConfigError(src, "R_cb", "the camera looks backwards (optical axis has no forward component in {b}); "
                              "expected a forward-looking camera")
        if r[2] >= 0.0:
            raise ConfigError(src, "r_cb_m", f"expected the camera above the waterline (z < 0 in body frame), got z = {r[2]}")

    # ----------------------------------------------------------------- io
    @classmethod
    def from_yaml(cls, path) -> "Camera":
        """Load a calibration file (keys in the module docstring)."""
        data = load_yaml(path)
        return cls.from_dict(data, source=str(path))

    @classmethod
    def from_dict(cls, data, source="<memory>") -> "Camera":
        reject_unknown(data, {"name", "image_size", "camera_matrix", "distortion", "R_cb", "mount", "r_cb_m"}, source)
        K = as_array(require(data, "camera_matrix", source), "camera_matrix", (3, 3), source)
        size = as_array(require(data, "image_size", source), "image_size", (2,), source)
        if "R_cb" in data and "mount" in data:
            raise ConfigError(source, "mount", "give either R_cb or mount, not both")
        if "R_cb" in data:
            R = as_array(data["R_cb"], "R_cb", (3, 3), source)
        elif "mount" in data:
            m = data["mount"]
            if not isinstance(m, dict):
                raise ConfigError(source, "mount", "expected a mapping {pitch_deg, roll_deg, yaw_deg}")
            reject_unknown(m, {"pitch_deg", "roll_deg", "yaw_deg"}, source, "mount.")
            R = mount_rotation(*(as_float(m.get(k, 0.0), f"mount.{k}", source)
                                 for k in ("pitch_deg", "roll_deg", "yaw_deg")))
        else:
            raise ConfigError(source, "R_cb", "missing: give R_cb (3x3) or mount {pitch_deg, roll_deg, yaw_deg}")
        r = as_array(require(data, "r_cb_m", source), "r_cb_m", (3,), source)
        dist = data.get("distortion")
        dist = np.zeros(5) if dist is None else as_array(dist, "distortion", (5,), source)
        return cls(K=K, image_size=tuple(int(v) for v in size), R_cb=R, r_cb=r, distortion=dist,
                   name=str(data.get("name", "camera")), source=source)

    def to_dict(self) -> dict:
        return {"name": self.name, "image_size": list(self.image_size),
                "camera_matrix": self.K.tolist(), "distortion": self.distortion.tolist(),
                "R_cb": self.R_cb.tolist(), "r_cb_m": self.r_cb.tolist()}

    def to_yaml(self, path) -> None:
        import yaml
        Path(path).write_text(yaml.safe_dump(self.to_dict(), sort_keys=False))

    # ------------------------------------------------------------ geometry
    @property
    def width(self) -> int:
        return self.image_size[0]

    @property
    def height(self) -> int:
        return self.image_size[1]

    @property
    def rectified(self) -> bool:
        return not np.any(self.distortion)

    def scaled(self, width: int, height: int) -> "Camera":
        """The same camera for an image resized to (width, height)."""
        sx, sy = width / self.width, height / self.height
        K = self.K.copy()
        K[0] *= sx
        K[1] *= sy
        K[2] = [0, 0, 1]
        return Camera(K=K, image_size=(width, height), R_cb=self.R_cb, r_cb=self.r_cb,
                      distortion=self.distortion, name=self.name, source=self.source)

    def undistorted(self) -> "Camera":
        """The same calibration with zero distortion: the camera of :func:`undistort_image`'s output."""
        return Camera(K=self.K, image_size=self.image_size, R_cb=self.R_cb, r_cb=self.r_cb,
                      distortion=np.zeros(5), name=self.name, source=self.source)

    def project_body(self, points_b) -> tuple[np.ndarray, np.ndarray]:
        """Project body-frame 3-D points.

        Parameters
        ----------
        points_b : array_like, shape (..., 3)
            Points in {b} [m].

        Returns
        -------
        pixels : ndarray, shape (..., 2)
            Pixel coordinates (u, v) [px]; NaN where the point is behind the camera.
        valid : ndarray of bool, shape (...)
            In front of the camera (p_c[2] > 0) and inside the image.
        """
        p = np.asarray(points_b, dtype=float)
        # p_c = R_cb (p_b - r_cb), row-wise
        return self._pixels(p @ self.R_cb.T - self.R_cb @ self.r_cb)

    def _pixels(self, pc) -> tuple[np.ndarray, np.ndarray]:
        """Pixels and visibility of camera-frame points ``pc`` (..., 3)."""
        z = pc[..., 2]
        front = z > 1e-6
        inv_z = np.divide(1.0, z, out=np.full(z.shape, np.nan), where=front)
        xn = pc[..., 0] * inv_z
        yn = pc[..., 1] * inv_z
        if not self.rectified:
            k1, k2, p1, p2, k3 = self.distortion
            r2 = xn * xn + yn * yn
            radial = 1 + k1 * r2 + k2 * r2 ** 2 + k3 * r2 ** 3
            xd = xn * radial + 2 * p1 * xn * yn + p2 * (r2 + 2 * xn * xn)
            yd = yn * radial + p1 * (r2 + 2 * yn * yn) + 2 * p2 * xn * yn
            xn, yn = xd, yd
        K = self.K
        pix = np.empty(z.shape + (2,))
        u, v = pix[..., 0], pix[..., 1]
        np.multiply(xn, K[0, 0], out=u)
        if K[0, 1] != 0.0:
            u += K[0, 1] * yn
        u += K[0, 2]
        np.multiply(yn, K[1, 1], out=v)
        v += K[1, 2]
        with np.errstate(invalid="ignore"):
            inside = front & (u >= 0) & (u <= self.width - 1) & (v >= 0) & (v <= self.height - 1)
        return pix, inside

    def project(self, points_body_xy) -> tuple[np.ndarray, np.ndarray]:
        """Project points on the water plane (z = 0 in {b}).

        Parameters
        ----------
        points_body_xy : array_like, shape (..., 2)
            Planar body coordinates (x forward, y starboard) [m].

        Returns
        -------
        pixels, valid : as :meth:`project_body`.
        """
        p = np.asarray(points_body_xy, dtype=float)
        # z = 0: p_c = R_cb[:, :2] p_xy - R_cb r_cb
        return self._pixels(p @ self.R_cb[:, :2].T - self.R_cb @ self.r_cb)

    def rays_body(self, pixels) -> np.ndarray:
        """Unit viewing rays in {b} for (undistorted) pixels, shape (..., 3)."""
        pix = np.asarray(pixels, dtype=float)
        Kinv = np.linalg.inv(self.K)
        h = np.concatenate([pix, np.ones(pix.shape[:-1] + (1,))], axis=-1)
        d_c = h @ Kinv.T
        d_b = d_c @ self.R_cb  # R_cb^T d_c, row-wise
        return d_b / np.linalg.norm(d_b, axis=-1, keepdims=True)

    def backproject(self, pixels) -> tuple[np.ndarray, np.ndarray]:
        """Intersect the viewing rays of (rectified) pixels with the water plane z = 0.

        Returns
        -------
        points_body_xy : ndarray, shape (..., 2)
            Planar body coordinates [m]; NaN where the ray does not reach the water.
        valid : ndarray of bool, shape (...)
            The ray points down to the water (below the horizon).
        """
        d = self.rays_body(pixels)
        dz = d[..., 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            lam = -self.r_cb[2] / dz
        valid = dz > 1e-9
        lam = np.where(valid, lam, np.nan)
        xy = self.r_cb[:2] + lam[..., None] * d[..., :2]
        return xy, valid

    def horizon_row(self, u=None) -> np.ndarray:
        """Image row [px] of the horizon (rays parallel to the water plane) at columns ``u``.

        Returns the rows of the horizon line at each column (default: every
        column of the image). Rows may lie outside the image.
        """
        cols = np.arange(self.width, dtype=float) if u is None else np.asarray(u, dtype=float)
        # a far point in direction (cos b, sin b, 0) projects onto the horizon line;
        # take two directions and interpolate the line through them in pixels
        pts = []
        for bearing in (-0.3, 0.3):
            d_b = np.array([np.cos(bearing), np.sin(bearing), 0.0])
            d_c = self.R_cb @ d_b
            q = self.K @ d_c
            pts.append(q[:2] / q[2])
        (u0, v0), (u1, v1) = pts
        return v0 + (cols - u0) * (v1 - v0) / (u1 - u0)


def undistort_image(image, camera: Camera, nearest: bool = False):
    """Remove lens distortion from a frame, keeping the camera matrix K.

    Parameters
    ----------
    image : ndarray, shape (H, W) or (H, W, C)
        Frame (or mask) of size ``camera.image_size``.
    camera : Camera
        Calibration with ``distortion`` [k1, k2, p1, p2, k3].
    nearest : bool
        Nearest-neighbour resampling (for masks) instead of bilinear.

    Returns
    -------
    image : ndarray
        The undistorted frame, same size and dtype (the input itself when the
        camera is already rectified); pixels that map outside the source are 0.
    camera : Camera
        ``camera.undistorted()``: pixels of the output follow the plain pinhole model.
    """
    if camera.rectified:
        return image, camera
    import cv2

    w, h = camera.image_size
    map1, map2 = cv2.initUndistortRectifyMap(camera.K, camera.distortion, None, camera.K, (w, h), cv2.CV_32FC1)
    out = cv2.remap(np.asarray(image), map1, map2, cv2.INTER_NEAREST if nearest else cv2.INTER_LINEAR,
                    borderMode=cv2.BORDER_CONSTANT, borderValue=0)
    return out, camera.undistorted()


def _default_camera() -> Camera:
    w, h = 1280, 720
    f = 900.0
    K = np.array([[f, 0, w / 2], [0, f, h / 2], [0, 0, 1]])
    return Camera(K=K, image_size=(w, h), R_cb=mount_rotation(pitch_deg=6.0),
                  r_cb=np.array([1.5, 0.0, -2.2]), name="milliAmpere1 forward EO (synthetic default)")


DEFAULT_CAMERA = _default_camera()
