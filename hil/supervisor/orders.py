"""The autonomy's orders and their flat (real-valued) form for FMU and co-simulation adapters."""
from __future__ import annotations

import enum
import math

__all__ = ["FLAT_OUTPUTS", "ORDER_CODE", "Order", "flat_outputs"]


class Order(enum.Enum):
    """What the autonomy is told to do."""

    VOYAGE = "voyage"                      # the voyage plan
    HOLD_AT_ALERT = "hold_at_alert"        # station keeping while the decision is in flight
    FALLBACK_PATH = "fallback_path"        # the chosen frozen polyline, by LOS
    FALLBACK_STATION = "fallback_station"  # decision 0: station keeping at the alert pose
    HOLD_AT_RELEASE = "hold_at_release"    # station keeping where the operator let go


#: Flat real-valued outputs of :func:`flat_outputs` (for FMU / co-simulation adapters).
FLAT_OUTPUTS = ("order", "order_changed", "alert_active", "decided", "choice_id", "t_decision",
                "path_start_north", "path_start_east", "path_end_north", "path_end_east", "path_speed_m_s",
                "station_north", "station_east", "station_psi")

#: Codes of :class:`Order` in :func:`flat_outputs`.
ORDER_CODE = {Order.VOYAGE: 0, Order.HOLD_AT_ALERT: 1, Order.FALLBACK_PATH: 2, Order.FALLBACK_STATION: 3,
              Order.HOLD_AT_RELEASE: 4}


def flat_outputs(out: dict) -> dict:
    """The outputs of :meth:`Supervisor.step` as named floats (:data:`FLAT_OUTPUTS`), NaN where absent.

    A path is given by its first and last waypoint (fallback paths have two;
    for the voyage plan an adapter keeps the plan itself, order code 0).
    """
    nan = math.nan
    path, st, d = out["path"], out["station"], out["decision"]
    wp = None if path is None else path.waypoints
    return {
        "order": float(ORDER_CODE[out["order"]]),
        "order_changed": 1.0 if out["order_changed"] else 0.0,
        "alert_active": 1.0 if out["alert_active"] else 0.0,
        "decided": 0.0 if d is None else 1.0,
        "choice_id": nan if d is None else float(d.choice_id),
        "t_decision": nan if out["t_decision"] is None else float(out["t_decision"]),
        "path_start_north": nan if wp is None else float(wp[0, 0]),
        "path_start_east": nan if wp is None else float(wp[0, 1]),
        "path_end_north": nan if wp is None else float(wp[-1, 0]),
        "path_end_east": nan if wp is None else float(wp[-1, 1]),
        "path_speed_m_s": nan if path is None else float(path.speeds_m_s[-1]),
        "station_north": nan if st is None else float(st[0]),
        "station_east": nan if st is None else float(st[1]),
        "station_psi": nan if st is None else float(st[2]),
    }
