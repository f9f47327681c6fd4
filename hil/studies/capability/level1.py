"""Level 1 rows: :class:`allocation.capability.StaticCapability` over directions and conditions."""
from __future__ import annotations

import numpy as np

from allocation.capability import DEFAULT_UTILISATION, StaticCapability, condition_names

__all__ = ["level1_rows", "directions_deg"]


def directions_deg(n: int) -> np.ndarray:
    """``n`` equally spaced directions [deg] from 0 (from ahead), clockwise."""
    return np.arange(n) * (360.0 / n)


def level1_rows(params, directions, current_m_s: float = 0.0, failure: str = "none",
                utilisation: float = DEFAULT_UTILISATION, max_wind_m_s: float = 60.0) -> list[dict]:
    """One row (:data:`hil.studies.capability.report.CSV_COLUMNS`) per condition and direction [deg]."""
    solver = StaticCapability(params, utilisation=utilisation, max_wind_m_s=max_wind_m_s)
    rows = []
    d = np.asarray(directions, dtype=float)
    for cond in condition_names(params.thrusters.n, failure):
        for deg, res in zip(d, solver.sweep(np.radians(d), current_m_s, cond)):
            rows.append({"condition": cond, "level": 1, "direction_deg": float(deg),
                         "max_wind_m_s": res.max_wind_m_s, "env_x_n": float(res.env[0]),
                         "env_y_n": float(res.env[1]), "env_n_nm": float(res.env[2]),
                         "limiting": res.limiting})
    return rows
