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
  frame (the water and what stands on it) below ``min_contrast`` (default 6);
- ``fogged``: the edge energy relative to the brightness, mean |Laplacian(Y)|
  / mean Y, below ``min_edge_ratio`` (default 0.04). Fog fades every edge
  into the fog colour while it brightens the frame; on the 19 shipped scenes
  (``benchmarks/bench_bev.py`` prints the figures) the ratio is 0.047-0.094
  by clear day and 0.11 at most at dusk, and 0.031 at most at 40 m and 0.037
  at 60 m of visibility (``lookout.scenes.conditions``).
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .scan import Scan, SensorKind

__all__ = ["FrameHealth", "frame_health", "scan_health"]


@dataclass(frozen=True)
class FrameHealth:
    """Verdict on one camera frame: ``usable`` and, when not, ``reason`` (``black``, ``dark``, ``low_contrast``,
    ``fogged``), with the statistics it was decided on (0..255 luma)."""

    usable: bool
    reason: str
    luma_p99: float
    luma_median: float
    contrast: float
    edge_ratio: float = float("nan")

    def to_dict(self) -> dict:
        return {"usable": self.usable, "reason": self.reason, "luma_p99": round(self.luma_p99, 2),
                "luma_median": round(self.luma_median, 2), "contrast": round(self.contrast, 3),
                "edge_ratio": round(self.edge_ratio, 4)}


def frame_health(image, black_luma: float = 12.0, dark_luma: float = 35.0, min_contrast: float = 6.0,
                 min_edge_ratio: float = 0.04) -> FrameHealth:
    """Check a frame (H, W, 3) uint8 RGB (or (H, W) grey); thresholds on 0..255 luma (module docstring)."""
    img = np.asarray(image)
    if img.ndim not in (2, 3) or img.shape[0] < 8 or img.shape[1] < 8:
        raise ValueError(f"expected a frame (H, W, 3) or (H, W) of at least 8 x 8 pixels, got shape {img.shape}")
    sub = np.ascontiguousarray(img[::4, ::4])
    if sub.ndim == 3:
        y = cv2.cvtColor(sub.astype(np.uint8), cv2.COLOR_RGB2GRAY).astype(np.float32)
    else:
        y = sub.astype(np.float32)
    p99 = float(np.percentile(y, 99))
    med = float(np.median(y))
    contrast = float(y[y.shape[0] // 2:].std())
    edges = float(np.abs(cv2.Laplacian(y, cv2.CV_32F)).mean()) / max(float(y.mean()), 1.0)
    stats = (p99, med, contrast, edges)
    if p99 < black_luma:
        return FrameHealth(False, "black", *stats)
    if med < dark_luma:
        return FrameHealth(False, "dark", *stats)
    if contrast < min_contrast:
        return FrameHealth(False, "low_contrast", *stats)
    if edges < min_edge_ratio:
        return FrameHealth(False, "fogged", *stats)
    return FrameHealth(True, "", *stats)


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
