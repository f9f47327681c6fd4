"""Scene polygons checked on load: finite, at least three points, non-zero area, a simple outline.

The scene schema checks every polygon it reads with :func:`validate_polygon`
(quays, buildings); :mod:`lookout.geometry` builds its obstacles on the same
check (and re-exports it), so a polygon the renderer accepts is one the
contact model and the range sensors can use.
"""
from __future__ import annotations

import numpy as np
import shapely

from vessel_model.config import ConfigError

__all__ = ["signed_area", "validate_polygon"]


def signed_area(poly: np.ndarray) -> float:
    """Signed area [m^2] of ``poly`` (n, 2) with the (N, E) axes: positive when N -> E turns clockwise on a map.

    The sign convention only matters relative to ``ccw`` of :mod:`lookout.geometry.shapes`, which orders a
    polygon so that this is positive.
    """
    p = np.asarray(poly, float)
    return float(0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def validate_polygon(poly, source=None, key: str | None = None, min_area_m2: float = 1e-6) -> np.ndarray:
    """A checked float copy (n, 2) of a polygon, or a :class:`ConfigError` naming ``source`` and ``key``.

    Checks: numbers of shape (n, 2) with n >= 3, all finite, non-zero area, and a simple outline
    (no edge crosses or touches another except its neighbours at the shared vertex), tested with shapely.
    """
    try:
        p = np.array(poly, dtype=float)
    except (TypeError, ValueError):
        raise ConfigError(source, key, f"expected a polygon [[N, E], ...] of numbers, got {poly!r}") from None
    if p.ndim != 2 or p.shape[1] != 2 or len(p) < 3:
        raise ConfigError(source, key, f"expected a polygon of at least 3 [N, E] points, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ConfigError(source, key, "expected finite polygon coordinates (found NaN or inf)")
    if abs(signed_area(p)) < min_area_m2:
        raise ConfigError(source, key, "polygon has zero area")
    ring = shapely.LinearRing(p)
    if not ring.is_simple:
        reason = shapely.is_valid_reason(shapely.Polygon(p))      # e.g. "Self-intersection[5 0]"
        where = reason[reason.find("["):] if "[" in reason else ""
        raise ConfigError(source, key, f"polygon is self-intersecting{' at ' + where if where else ''}; expected a "
                                       "simple outline (edges meet only at consecutive vertices)")
    return p
