"""Water segmentation behind one interface: ``Segmenter.water_mask(image_rgb) -> bool (H, W)``.

Three segmenters:

- :class:`OnnxSegmenter`: an eWaSR ONNX export run through onnxruntime
  (input 1x3x384x512 RGB, /255 then ImageNet mean and std; logits for the
  classes 0 obstacle, 1 water, 2 sky; logits resized back to the frame,
  argmax, water = class 1).
- :class:`ClassicalSegmenter`: the offline default without learned weights
  (horizon from the camera attitude, colour clustering in CIE Lab below the
  horizon, connectivity to the bottom centre, morphological clean-up).
- :class:`MaskFileSegmenter`: a mask the user drew or produced elsewhere
  (PNG, 255 = water).

Images are RGB uint8 arrays (H, W, 3); masks are bool (H, W), True = water.
"""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from vessel_model.config import ConfigError

from .camera import Camera

__all__ = ["Segmenter", "OnnxSegmenter", "ClassicalSegmenter", "MaskFileSegmenter", "make_segmenter",
           "load_image_rgb", "load_mask", "EWASR_INPUT_HW", "IMAGENET_MEAN", "IMAGENET_STD", "WATER_CLASS"]

EWASR_INPUT_HW = (384, 512)
IMAGENET_MEAN = np.array([0.485, 0.456, 0.406], dtype=np.float32)
IMAGENET_STD = np.array([0.229, 0.224, 0.225], dtype=np.float32)
WATER_CLASS = 1
N_CLASSES = 3  # obstacle, water, sky


def _check_rgb(image) -> np.ndarray:
    img = np.asarray(image)
    if img.ndim != 3 or img.shape[2] != 3 or img.dtype != np.uint8 or img.size == 0:
        raise ValueError(f"expected an RGB uint8 image of shape (H, W, 3), got {img.dtype} {img.shape}")
    return img


def load_image_rgb(path) -> np.ndarray:
    """Read an image file as RGB uint8 (H, W, 3); ConfigError if unreadable or empty."""
    from .images import read_image

    return read_image(path, what="image (expected a complete PNG or JPEG)")


def load_mask(path, expected_size=None) -> np.ndarray:
    """Read a water mask PNG (nonzero / > 127 = water) as bool (H, W).

    Parameters
    ----------
    path : path-like
    expected_size : tuple (w, h), optional
        The frame size the mask must have.
    """
    from .images import read_image

    path = Path(path)
    m = read_image(path, grayscale=True, what="water mask (expected a PNG, 255 = water, 0 = not water)")
    if expected_size is not None and (m.shape[1], m.shape[0]) != tuple(expected_size):
        raise ConfigError(path, None, f"mask is {m.shape[1]}x{m.shape[0]} px, expected {expected_size[0]}x{expected_size[1]} "
                          "(the size of the image and of the calibration)")
    return m > 127


class Segmenter:
    """Interface: ``water_mask(image_rgb) -> ndarray of bool, shape (H, W)``."""

    name = "segmenter"

    def water_mask(self, image_rgb) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError


# ---------------------------------------------------------------------------------- ONNX (eWaSR)
class OnnxSegmenter(Segmenter):
    """eWaSR-style ONNX segmentation through onnxruntime.

    Parameters
    ----------
    path : path-like
        The ONNX file. It must have one image input of shape (1, 3, 384, 512)
        (dynamic batch / spatial dimensions allowed: the frame is resized to
        384x512) and an output of shape (1, 3, h, w): per-pixel logits of
        obstacle, water, sky at any resolution.
    providers : list of str, optional
        onnxruntime execution providers (default ``["CPUExecutionProvider"]``).

    Raises
    ------
    ConfigError
        Unreadable file, or a model whose inputs / outputs do not look like
        this (the message says what was found and what was expected).
    """

    name = "onnx"

    def __init__(self, path, providers=None):
        import onnxruntime as ort

        self.path = Path(path)
        if not self.path.is_file():
            raise ConfigError(self.path, None, "ONNX model file not found")
        opts = ort.SessionOptions()
        opts.log_severity_level = 3
        try:
            self.session = ort.InferenceSession(str(self.path), sess_options=opts,
                                                providers=providers or ["CPUExecutionProvider"])
        except Exception as exc:  # onnxruntime raises its own exception types
            raise ConfigError(self.path, None, f"not a loadable ONNX model: {str(exc).splitlines()[0][:200]}") from None
        inputs = self.session.get_inputs()
        expected_in = "one image input of shape [1, 3, 384, 512] (RGB, normalised)"
        if len(inputs) != 1:
            raise ConfigError(self.path, "inputs", f"found {len(inputs)} inputs {[i.name for i in inputs]}; expected {expected_in}")
        inp = inputs[0]
        shape = list(inp.shape)
        if len(shape) != 4:
            raise ConfigError(self.path, f"input '{inp.name}'", f"has shape {shape}; expected {expected_in}")
        want = [1, 3, EWASR_INPUT_HW[0], EWASR_INPUT_HW[1]]
        for dim, (got, exp) in enumerate(zip(shape, want)):
            if isinstance(got, int) and got != exp:
                raise ConfigError(self.path, f"input '{inp.name}'", f"has shape {shape} (dimension {dim} is {got}, not {exp}); "
                                  f"expected {expected_in}")
        if "float" not in str(inp.type):
            raise ConfigError(self.path, f"input '{inp.name}'", f"has type {inp.type}; expected a float tensor")
        self.input_name = inp.name
        self.input_shape = shape
        outputs = self.session.get_outputs()
        picked = None
        for out in outputs:
            oshape = list(out.shape)
            if len(oshape) == 4 and (not isinstance(oshape[1], int) or oshape[1] == N_CLASSES):
                picked = out
                break
        if picked is None:
            found = {o.name: list(o.shape) for o in outputs}
            raise ConfigError(self.path, "outputs", f"found {found}; expected a segmentation output of shape [1, 3, h, w] "
                              "(logits of obstacle, water, sky)")
        self.output_name = picked.name

    def logits(self, image_rgb) -> np.ndarray:
        """Class logits at the frame's resolution, shape (H, W, 3) float32."""
        img = _check_rgb(image_rgb)
        h, w = img.shape[:2]
        x = cv2.resize(img, (EWASR_INPUT_HW[1], EWASR_INPUT_HW[0]), interpolation=cv2.INTER_LINEAR)
        x = (x.astype(np.float32) / 255.0 - IMAGENET_MEAN) / IMAGENET_STD
        x = np.ascontiguousarray(x.transpose(2, 0, 1)[None])
        try:
            out = self.session.run([self.output_name], {self.input_name: x})[0]
        except Exception as exc:
            raise ConfigError(self.path, None, f"running the model failed: {str(exc).splitlines()[0][:200]}") from None
        out = np.asarray(out)
        if out.ndim != 4 or out.shape[0] != 1 or out.shape[1] != N_CLASSES:
            raise ConfigError(self.path, f"output '{self.output_name}'",
                              f"produced shape {list(out.shape)}; expected [1, 3, h, w] (obstacle, water, sky logits)")
        chw = out[0].astype(np.float32)
        return cv2.resize(np.ascontiguousarray(chw.transpose(1, 2, 0)), (w, h), interpolation=cv2.INTER_LINEAR)

    def water_mask(self, image_rgb) -> np.ndarray:
        return np.argmax(self.logits(image_rgb), axis=2) == WATER_CLASS


# ------------------------------------------------------------------------------------- mask file
class MaskFileSegmenter(Segmenter):
    """A fixed user-given mask (PNG, 255 = water); the image must have the mask's size."""

    name = "mask-file"

    def __init__(self, path):
        self.path = Path(path)
        self.mask = load_mask(self.path)

    def water_mask(self, image_rgb) -> np.ndarray:
        img = _check_rgb(image_rgb)
        if img.shape[:2] != self.mask.shape:
            raise ConfigError(self.path, None, f"mask is {self.mask.shape[1]}x{self.mask.shape[0]} px but the image is "
                              f"{img.shape[1]}x{img.shape[0]} px; expected the same size")
        return self.mask.copy()


# --------------------------------------------------------------------------------------- classical
#: Horizon geometry of a calibration at a working size (rows, side masks, below-horizon masks), shared by
#: every ClassicalSegmenter: keyed by the calibration's values, so a segmenter made for each alert (one per
#: supervisor) finds the geometry of the same camera already computed. Bounded: cleared when it fills.
_HORIZON_GEOMETRY: dict = {}
_HORIZON_GEOMETRY_MAX = 64


def _calibration_key(camera: Camera) -> tuple:
    """The values the horizon geometry of ``camera`` depends on (intrinsics, size, mounting, distortion)."""
    return (np.asarray(camera.K, float).tobytes(), tuple(camera.image_size), np.asarray(camera.R_cb, float).tobytes(),
            np.asarray(camera.r_cb, float).tobytes(), np.asarray(camera.distortion, float).tobytes())


def _argmin_rows(d2: np.ndarray) -> np.ndarray:
    """``np.argmin(d2, axis=0)`` of a finite (k, n) array (the first minimum), as k - 1 passes along the pixels
    (numpy's argmin over the first axis of a C-ordered array walks it with a stride of n)."""
    best = d2[0].copy()
    idx = np.zeros(d2.shape[1], dtype=np.intp)
    for j in range(1, d2.shape[0]):
        row = d2[j]
        idx[row < best] = j             # strictly smaller: a tie keeps the earlier cluster
        np.minimum(best, row, out=best)
    return idx


class _HorizonCache:
    """The per-segmenter view of :data:`_HORIZON_GEOMETRY`: ``get``/``[]``/``in`` of keys prefixed by the
    calibration of the segmenter's current camera."""

    __slots__ = ("_owner",)

    def __init__(self, owner):
        self._owner = owner

    def _key(self, key):
        return (_calibration_key(self._owner.camera),) + tuple(key)

    def get(self, key, default=None):
        return _HORIZON_GEOMETRY.get(self._key(key), default)

    def __contains__(self, key):
        return self._key(key) in _HORIZON_GEOMETRY

    def __getitem__(self, key):
        return _HORIZON_GEOMETRY[self._key(key)]

    def __setitem__(self, key, value):
        if len(_HORIZON_GEOMETRY) >= _HORIZON_GEOMETRY_MAX:
            _HORIZON_GEOMETRY.clear()
        _HORIZON_GEOMETRY[self._key(key)] = value


_DENOISE = {
    "median": lambda img: cv2.medianBlur(img, 3),
    "bilateral": lambda img: cv2.bilateralFilter(img, 5, 20, 3),
    None: lambda img: img,
}


class ClassicalSegmenter(Segmenter):
    """Offline water segmentation without learned weights.

    Steps, at a reduced working resolution (``work_width`` columns, INTER_AREA):

    1. horizon: rows above ``camera.horizon_row`` (the camera attitude; the
       camera is rescaled to the frame) are never water; without a camera the
       horizon is estimated as the row of strongest change of the row-mean
       colour in the upper 70 % of the frame;
    2. seed: a patch at the bottom centre of the frame (rows 88..100 %,
       columns 35..65 %), assumed to be water just ahead of the bow;
    3. region growing: a 4-connected flood fill from the seed over the
       median-filtered CIE Lab image in which each step to a neighbour may
       change every channel by at most ``tol``; ``tol`` is
       ``flood_tolerance`` (3) or, if larger, the water's own texture in the
       seed patch (90th percentile of neighbour steps + 1, capped at
       ``max_flood_tolerance``). This follows the smooth brightening of water
       towards the horizon (haze, sky reflection) and stops at the sharp
       edges of quays, hulls and shores;
    4. colour clustering: k-means (``n_clusters``, seeded, deterministic) in
       Lab of the smoothed pixels below the horizon (lightness weighted by
       ``lightness_weight``); the clusters holding at least ``seed_share`` of
       the seed patch are water colours, and their pixels within
       ``cluster_reach_px`` of the grown region join it (fills ripples and
       glints the fill stepped around; ``None`` = no distance limit);
    5. clean-up: morphological opening and closing (3x3), only the connected
       components that touch the seed, holes smaller than
       ``max_hole_fraction`` of the frame filled (glints, foam);
    6. the mask is resized back to the frame (bilinear, threshold 0.5) and
       cut at the full-resolution horizon.

    Limits: the seed must be water (a bow or a quay at the bottom centre of
    the frame defeats it); objects whose colour blends into the water through
    a soft edge (haze at a distance, low-contrast piers) may be taken as
    water; reflections of boats count as not water when their colour differs.

    Parameters
    ----------
    camera : Camera, optional
        Calibration of the frames (its attitude gives the horizon).
    work_width : int
        Columns of the working resolution [px] (320).
    n_clusters : int
        k of the k-means (6).
    lightness_weight : float
        Weight of Lab L against a, b in the clustering (0.5).
    seed_share : float
        Share of the seed patch a cluster must hold to be a water colour (0.12).
    max_hole_fraction : float
        Holes up to this fraction of the frame are filled (2e-4).
    flood_tolerance : float
        Smallest per-channel neighbour step of the fill [Lab units] (3).
    cluster_reach_px : int or None
        Working pixels from the filled region within which water-coloured
        cluster pixels join (2; None = anywhere).
    adaptive_tolerance : bool
        Raise the tolerance to the seed patch's texture (True).
    max_flood_tolerance : float
        Cap of the adaptive tolerance [Lab units] (8).
    denoise : {"median", "bilateral", None}
        Edge-preserving filter before the fill ("median", 3x3).
    seed : int
        Seed of the k-means initialisation (0).
    """

    name = "classical"

    def __init__(self, camera: Camera | None = None, *, work_width: int = 320, n_clusters: int = 6,
                 lightness_weight: float = 0.5, seed_share: float = 0.12,
                 max_hole_fraction: float = 2e-4, flood_tolerance: float = 3.0, cluster_reach_px: int | None = 2,
                 adaptive_tolerance: bool = True, max_flood_tolerance: float = 8.0,
                 denoise: str | None = "median", seed: int = 0):
        self.camera = camera
        self.work_width = int(work_width)
        self.n_clusters = int(n_clusters)
        self.lightness_weight = float(lightness_weight)
        self.seed_share = float(seed_share)
        self.max_hole_fraction = float(max_hole_fraction)
        self.flood_tolerance = float(flood_tolerance)
        self.cluster_reach_px = cluster_reach_px
        self.adaptive_tolerance = bool(adaptive_tolerance)
        self.max_flood_tolerance = float(max_flood_tolerance)
        self.last_flood_tolerance = None
        self.last_reason = None          # why the last frame had no plausible water (None: it had)
        self._horizon_cache = _HorizonCache(self)   # used only with a camera
        if denoise not in _DENOISE:
            raise ValueError(f"denoise must be one of {sorted(map(str, _DENOISE))}, got {denoise!r}")
        if self.work_width < 8 or self.n_clusters < 1:
            raise ValueError(f"expected work_width >= 8 and n_clusters >= 1, got {work_width}, {n_clusters}")
        self.denoise = denoise
        self.seed = int(seed)

    # -- horizon
    def _horizon(self, w: int, h: int, lab=None) -> np.ndarray:
        """Horizon row [px] at each column of a w x h frame."""
        if self.camera is not None:
            key = ("row", w, h)
            row = self._horizon_cache.get(key)
            if row is None:
                row = self.camera.scaled(w, h).horizon_row()
                row.setflags(write=False)
                self._horizon_cache[key] = row
            return row
        rows = lab.mean(axis=1)  # (h, 3)
        top = max(3, int(0.7 * h))
        jump = np.linalg.norm(np.diff(rows[:top], axis=0), axis=1)
        k = int(np.argmax(jump)) if len(jump) else 0
        return np.full(w, k + 0.5)

    def _denoise(self, small):
        return _DENOISE[self.denoise](small)

    @staticmethod
    def _texture(lab, seed) -> float:
        """Neighbour-to-neighbour colour step of the water in the seed patch (90th percentile, Lab units)."""
        ys, xs = np.nonzero(seed)
        y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
        patch = lab[y0:y1, x0:x1].astype(np.int16)
        steps = [np.abs(np.diff(patch, axis=a)).max(axis=2).ravel() for a in (0, 1) if patch.shape[a] > 1]
        if not steps:
            return 0.0
        return float(np.percentile(np.concatenate(steps), 90)) + 1.0

    def _flood(self, lab, seed, below) -> np.ndarray:
        """Region grown from the seed patch, each step within ``flood_tolerance`` of its neighbour.

        Follows the smooth brightening of water towards the horizon that a
        global colour cluster misses, and stops at the sharp edges of quays,
        hulls and shores.
        """
        hs, ws = below.shape
        img = lab.copy()
        ff = np.zeros((hs + 2, ws + 2), np.uint8)
        ff[1:-1, 1:-1][~below] = 1  # never flood above the horizon
        tol = self.flood_tolerance
        if self.adaptive_tolerance:
            tol = max(tol, min(self.max_flood_tolerance, self._texture(lab, seed)))
        self.last_flood_tolerance = tol
        ys, xs = np.nonzero(seed)
        pick = np.linspace(0, len(ys) - 1, min(len(ys), 9)).astype(int)
        flags = 4 | cv2.FLOODFILL_MASK_ONLY | (255 << 8)
        for y, x in zip(ys[pick], xs[pick]):
            if ff[y + 1, x + 1] == 0:
                cv2.floodFill(img, ff, (int(x), int(y)), 0, (tol, tol, tol), (tol, tol, tol), flags)
        return ff[1:-1, 1:-1] == 255

    #: Below this standard deviation of the frame's lightness [0..255] the frame is uniform.
    UNIFORM_STD = 3.0
    #: Share of pixels at the ends of the lightness range (<= 5 or >= 250) above which a frame is unusable.
    SATURATED_SHARE = 0.9
    #: Smallest difference [CIE Lab units] of the mean colour above and below the camera's horizon;
    #: the shipped synthetic scenes give 40..95, noise and uniform frames 0..1.
    MIN_HORIZON_CONTRAST = 5.0

    def implausible(self, image_rgb) -> str | None:
        """Why ``image_rgb`` shows no plausible water (None when it may): checked before segmenting.

        A uniform frame (covered lens, black or white), an under- or over-exposed one, and
        (with a camera) a frame that looks the same above and below the camera's horizon
        (noise, thick fog, a frame from another camera) hold no water this segmenter can
        trust; the mask is then empty, so K = 0 and the selector keeps station.
        """
        return self._implausible_small(self._small(_check_rgb(image_rgb)))

    def _small(self, img) -> np.ndarray:
        """The frame at the working resolution (INTER_AREA), shared by the plausibility check and the mask."""
        H, W = img.shape[:2]
        ws = min(W, self.work_width)
        hs = max(8, int(round(H * ws / W)))
        return cv2.resize(img, (ws, hs), interpolation=cv2.INTER_AREA) if ws != W else img

    def _horizon_sides(self, ws: int, hs: int):
        """Pixels above (< row - 1) and below (> row + 1) the camera's horizon at the working size, as uint8 masks
        for ``cv2.mean``, and their counts (cached)."""
        key = ("sides", ws, hs)
        hit = self._horizon_cache.get(key)
        if hit is None:
            hrow = self.camera.scaled(ws, hs).horizon_row()
            rows = np.arange(hs)[:, None]
            above, below = rows < hrow[None, :] - 1, rows > hrow[None, :] + 1
            above_u8, below_u8 = above.astype(np.uint8), below.astype(np.uint8)
            above_u8.setflags(write=False)
            below_u8.setflags(write=False)
            hit = (above_u8, below_u8, int(above.sum()), int(below.sum()))
            self._horizon_cache[key] = hit
        return hit

    def _implausible_small(self, small) -> str | None:
        hs, ws = small.shape[:2]
        grey = cv2.cvtColor(small, cv2.COLOR_RGB2GRAY)
        if float(grey.std()) < self.UNIFORM_STD:
            return f"uniform frame (lightness std {float(grey.std()):.1f} of 255): no horizon, no water"
        sat = float(np.mean((grey <= 5) | (grey >= 250)))
        if sat > self.SATURATED_SHARE:
            return f"frame under- or over-exposed ({100 * sat:.0f} % of pixels at black or white): no plausible water"
        if self.camera is not None:
            lab = cv2.cvtColor(cv2.medianBlur(small, 3), cv2.COLOR_RGB2LAB)
            self._median_lab = (small, lab)   # the mask's edge-preserving LAB when denoise is "median"
            above, below, n_above, n_below = self._horizon_sides(ws, hs)
            if n_above >= 10 and n_below >= 10:
                # mean colours accumulated in double (cv2.mean): the float32 means they replace differ by
                # about 1e-6 Lab units, far below the 5-unit threshold and the message's 0.1
                d = float(np.linalg.norm(np.subtract(cv2.mean(lab, above)[:3], cv2.mean(lab, below)[:3])))
                if d < self.MIN_HORIZON_CONTRAST:
                    return (f"no water horizon: the frame looks the same above and below the camera's horizon "
                            f"(mean colour differs by {d:.1f} Lab units, expected >= {self.MIN_HORIZON_CONTRAST:g}): "
                            "noise, fog or a covered lens")
        return None

    def water_mask(self, image_rgb) -> np.ndarray:
        img = _check_rgb(image_rgb)
        H, W = img.shape[:2]
        small = self._small(img)
        self.last_reason = self._implausible_small(small)
        if self.last_reason is not None:
            return np.zeros((H, W), dtype=bool)
        hs, ws = small.shape[:2]
        cached = getattr(self, "_median_lab", None)
        if self.denoise == "median" and cached is not None and cached[0] is small:
            lab_sharp = cached[1]           # the plausibility check's median-filtered LAB of this very frame
        else:
            lab_sharp = cv2.cvtColor(self._denoise(small), cv2.COLOR_RGB2LAB)
        self._median_lab = None
        lab = cv2.cvtColor(cv2.GaussianBlur(small, (5, 5), 0), cv2.COLOR_RGB2LAB).astype(np.float32)
        horizon = self._horizon(ws, hs, lab)
        below = np.arange(hs, dtype=float)[:, None] > horizon[None, :] + 0.5
        if not below.any():
            return np.zeros((H, W), dtype=bool)

        seed = np.zeros((hs, ws), dtype=bool)
        seed[int(0.88 * hs):, int(0.35 * ws):int(np.ceil(0.65 * ws))] = True
        seed &= below
        if not seed.any():
            return np.zeros((H, W), dtype=bool)

        sel = below.ravel()
        # the weighted features of the pixels below the horizon (gathered, then weighted: the same values)
        data = lab.reshape(-1, 3)[sel] * np.array([self.lightness_weight, 1.0, 1.0], dtype=np.float32)
        step = max(1, len(data) // 6000)
        cv2.setRNGSeed(self.seed)
        k = min(self.n_clusters, len(data[::step]))
        criteria = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 20, 0.5)
        _, _, centres = cv2.kmeans(np.ascontiguousarray(data[::step]), k, None, criteria, 1, cv2.KMEANS_PP_CENTERS)
        # d2_ki = |c_k|^2 - 2 x_i . c_k, the dot product written out per channel (float32, no BLAS call:
        # a (n, 3) x (3, k) product is too thin for BLAS, whose threads only spin on a shared machine), laid
        # out (k, n) so that every operation runs along the pixels; argmin over k keeps the first minimum
        x = np.ascontiguousarray(data.T)
        dot = centres[:, 0:1] * x[0][None, :]
        dot += centres[:, 1:2] * x[1][None, :]
        dot += centres[:, 2:3] * x[2][None, :]
        d2 = (centres * centres).sum(axis=1)[:, None] - 2.0 * dot
        lab_idx = np.full(hs * ws, -1, dtype=np.int32)
        lab_idx[sel] = _argmin_rows(d2)
        labels = lab_idx.reshape(hs, ws)

        share = np.bincount(labels[seed], minlength=k) / max(1, seed.sum())
        water_c = set(np.flatnonzero(share >= self.seed_share).tolist()) or {int(np.argmax(share))}
        clustered = np.isin(labels, sorted(water_c)) & below
        flood = self._flood(lab_sharp, seed, below)
        if self.cluster_reach_px is None:
            cand = clustered | flood
        else:
            reach = 2 * int(self.cluster_reach_px) + 1
            near = cv2.dilate(flood.astype(np.uint8), cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (reach, reach))) > 0
            cand = flood | (clustered & near)

        m = cand.astype(np.uint8)
        kern = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))
        m = cv2.morphologyEx(m, cv2.MORPH_OPEN, kern)
        m = cv2.morphologyEx(m, cv2.MORPH_CLOSE, kern)
        n_cc, cc = cv2.connectedComponents(m, connectivity=4)
        keep_ids = np.unique(cc[seed & (m > 0)])
        keep_ids = keep_ids[keep_ids > 0]
        water = np.isin(cc, keep_ids)
        # fill small holes (components of non-water not touching the frame border)
        holes = (~water).astype(np.uint8)
        n_h, hc, stats, _ = cv2.connectedComponentsWithStats(holes, connectivity=4)
        max_hole = self.max_hole_fraction * hs * ws
        x, y, bw, bh, area = stats.T
        small_hole = (area <= max_hole) & (x > 0) & (y > 0) & (x + bw < ws) & (y + bh < hs)
        small_hole[0] = False  # label 0 is the water itself
        water |= small_hole[hc]
        water &= below

        if (ws, hs) != (W, H):
            up = cv2.resize(water.astype(np.uint8) * 255, (W, H), interpolation=cv2.INTER_LINEAR) > 127
        else:
            up = water
        if self.camera is not None:
            up &= self._below_horizon(W, H)
        else:
            up[: int(np.ceil(float(horizon.mean()) * H / hs)), :] = False
        return up

    def _below_horizon(self, w: int, h: int) -> np.ndarray:
        """Pixels strictly below the camera's horizon in a w x h frame (cached per size)."""
        key = ("below", w, h)
        hit = self._horizon_cache.get(key)
        if hit is None:
            hrow = self.camera.scaled(w, h).horizon_row()
            hit = np.arange(h, dtype=float)[:, None] > hrow[None, :]
            hit.setflags(write=False)
            self._horizon_cache[key] = hit
        return hit


def make_segmenter(spec: str, camera: Camera | None = None) -> Segmenter:
    """A segmenter from a command-line spec: ``classical`` or ``onnx:PATH``.

    Raises
    ------
    ConfigError
        An unknown spec, or an ONNX file that cannot be used.
    """
    if spec == "classical":
        return ClassicalSegmenter(camera)
    if spec.startswith("onnx:") and len(spec) > len("onnx:"):
        return OnnxSegmenter(spec[len("onnx:"):])
    raise ConfigError("--segmenter", None, f"unknown segmenter '{spec}'; expected 'classical' or 'onnx:PATH'")
