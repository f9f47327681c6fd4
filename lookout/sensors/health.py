"""Is a sensor's output trustworthy? Cheap checks of a camera frame and of a range scan.

The BEV fuses only what passes: a camera frame that is black (a failed
camera or cable), too dark (night without light) or without contrast (thick
fog, a wet lens) adds no free space; a scan with too few valid rays (LiDAR
dropout, a radar in heavy sea clutter) adds none either. The consumer decides
what to do (fuse the other sensors, or keep station when nothing remains)
and records an event with the reason.

Camera checks on the luma Y = 0.299 R + 0.587 G + 0.114 B (0..255) of a
frame sub-sampled 4x:

- ``black``: the 99th percentile of Y below ``black_luma`` (default 12);
- ``dark``: the median Y below ``dark_luma`` (default 35);
- ``low_contrast``: the standard deviation of Y in the lower half of the
  frame (the water and what stands on it) below ``min_contrast`` (default 6).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .scan import Scan, SensorKind

__all__ = ["FrameHealth", "frame_health", "scan_health"]


@dataclass(frozen=True)
class FrameHealth:
    """Verdict on one camera frame: ``usable`` and, when not, ``reason`` (``black``, ``dark``, ``low_contrast``)."""

    usable: bool
    reason: str
    luma_p99: float
    luma_median: float
    contrast: float


def frame_health(image, black_luma: float = 12.0, dark_luma: float = 35.0, min_contrast: float = 6.0) -> FrameHealth:
    """Check a frame (H, W, 3) uint8 RGB (or (H, W) grey); thresholds on 0..255 luma (module docstring)."""
    img = np.asarray(image)
    if img.ndim == 3:
        sub = img[::4, ::4].astype(np.float32)
        y = 0.299 * sub[..., 0] + 0.587 * sub[..., 1] + 0.114 * sub[..., 2]
    else:
        y = img[::4, ::4].astype(np.float32)
    p99 = float(np.percentile(y, 99))
    med = float(np.median(y))
    contrast = float(y[y.shape[0] // 2:].std())
    if p99 < black_luma:
        return FrameHealth(False, "black", p99, med, contrast)
    if med < dark_luma:
        return FrameHealth(False, "dark", p99, med, contrast)
    if contrast < min_contrast:
        return FrameHealth(False, "low_contrast", p99, med, contrast)
    return FrameHealth(True, "", p99, med, contrast)


def scan_health(scan: Scan, min_valid_share: float = 0.5, max_echoes_per_bearing: float = 2.0) -> tuple[bool, str]:
    """``(ok, reason)``: is a scan trustworthy?

    A scan is trusted when at least ``min_valid_share`` of its rays are valid (a return or a clear
    "no return"; LiDAR dropout and a radar blinded close in fail this) and, for a radar sweep, when it
    holds at most ``max_echoes_per_bearing`` echoes per bearing on average: a target gives one echo per
    bearing (the first; what lies behind is in its shadow), so many more is sea clutter (or rain) that
    the sweep cannot tell from targets.
    """
    share = scan.valid_share()
    if share < min_valid_share:
        return False, f"{scan.kind.value}: {share:.0%} valid rays (< {min_valid_share:.0%})"
    if scan.kind is SensorKind.RADAR and scan.n:
        per = len(scan.echo_ray) / scan.n
        if per > max_echoes_per_bearing:
            return False, f"radar: clutter, {per:.1f} echoes per bearing (> {max_echoes_per_bearing:g})"
    return True, ""
