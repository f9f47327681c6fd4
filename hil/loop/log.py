"""Closed-loop log: a preallocated table, its CSV and the run summary.

:class:`Log` preallocates one float64 table of ``n_rows x n_columns`` and
writes one row per control step in place (no ``vstack`` per step);
:attr:`Log.data` is the filled part as a numpy *structured* array (one named
float field per column). Integer-valued columns (codes, counters, flags) are
stored as floats and written to CSV as integers.

Files (:func:`write_results`), always written atomically (temporary name in
the same directory, then ``os.replace``):

- ``log.csv``: header row + one row per control step;
- ``summary.json``: :func:`summarize` (the keys of issue 2 plus ``complete``).

A run that stopped early still gets both files with what was logged and
``"complete": false`` plus ``"error"``; it is never passed off as complete.

Codes
-----
``mode``: 0 = path following, 1 = station keeping (:data:`MODE_CODES`);
``alloc_mode``: 0 = transit, 1 = dp (:data:`ALLOC_CODES`).
"""
from __future__ import annotations

import json
import math
from pathlib import Path as FilePath
from struct import error as _StructError
from struct import pack_into as _pack_into

import numpy as np

from vessel_model import wrap_angle
from vessel_model.files import atomic_write_text
from vessel_model.limits import check_log_size

__all__ = ["Log", "jsonable", "dp_window_errors", "base_columns", "summarize", "write_results", "atomic_write_text", "MODE_CODES",
           "ALLOC_CODES", "INT_COLUMNS", "SUMMARY_KEYS", "DP_WINDOW_S"]

MODE_CODES = {"path_following": 0, "station_keeping": 1}
ALLOC_CODES = {"transit": 0, "dp": 1}
#: Window at the end of a DP scenario over which the DP error RMS is taken [s].
DP_WINDOW_S = 60.0

SUMMARY_KEYS = ("scenario", "duration_s", "real_time_factor", "thrust_limit_violations",
                "azimuth_rate_violations", "allocation_residual_max", "dp_position_error_rms_m",
                "dp_heading_error_rms_deg", "waypoints_reached", "waypoints_total",
                "cross_track_rms_m", "complete")


def base_columns(n_thrusters: int) -> list[str]:
    """Column names of the closed-loop log for ``n_thrusters`` thrusters.

    Row k holds values at t_k: the true state and actuator state, the
    measurements and estimate, and the commands computed from them (see
    :mod:`hil.loop.closed_loop` for the step order).
    """
    n = range(1, n_thrusters + 1)
    return (["t", "north", "east", "psi", "u", "v", "r",
             "north_hat", "east_hat", "psi_hat", "u_hat", "v_hat", "r_hat",
             "tau_x", "tau_y", "tau_n"]
            + [f"f{i}" for i in n] + [f"a{i}" for i in n]
            + ["tau_m_x", "tau_m_y", "tau_m_n", "tau_d_x", "tau_d_y", "tau_d_n",
               "tau_alloc_x", "tau_alloc_y", "tau_alloc_n"]
            + [f"f_cmd{i}" for i in n] + [f"a_cmd{i}" for i in n]
            + ["feasible", "alloc_ok", "mode", "alloc_mode", "psi_d", "U_d", "cross_track_m",
               "wp_index", "waypoints_reached", "station_north", "station_east", "station_psi",
               "gnss_north", "gnss_east", "compass_psi"])


INT_COLUMNS = frozenset({"feasible", "alloc_ok", "mode", "alloc_mode", "wp_index", "waypoints_reached"})


class Log:
    """Preallocated closed-loop log.

    Parameters
    ----------
    columns : sequence of str
        Column names (unique).
    n_rows : int
        Capacity (number of control steps).
    int_columns : set of str, optional
        Columns written to CSV as integers.
    """

    def __init__(self, columns, n_rows: int, int_columns=INT_COLUMNS):
        self.columns = list(columns)
        if len(set(self.columns)) != len(self.columns):
            dup = sorted({c for c in self.columns if self.columns.count(c) > 1})
            raise ValueError(f"duplicate log columns: {dup}")
        self.index = {c: i for i, c in enumerate(self.columns)}

        check_log_size(n_rows, len(self.columns))        # before allocating: one message, not a MemoryError
        self._buf = np.full((int(n_rows), len(self.columns)), np.nan)
        self.n = 0
        self.int_columns = set(int_columns)
        self._row_format = f"{len(self.columns)}d"   # one row as native doubles (struct)
        self._row_bytes = 8 * len(self.columns)

    def append(self, row) -> None:
        """Write the next row (a sequence of ``len(columns)`` numbers)."""
        n = self.n
        if n >= self._buf.shape[0]:
            raise IndexError(f"log full ({self._buf.shape[0]} rows)")
        if type(row) is list:
            # a list of numbers: packed straight into the row's bytes (the same doubles numpy would
            # store, at a third of the cost); anything else numpy would take (or reject) goes to numpy
            try:
                _pack_into(self._row_format, self._buf, n * self._row_bytes, *row)
            except (_StructError, TypeError, ValueError, OverflowError):
                self._buf[n] = row        # numpy converts the whole row (or refuses it: the row does not count)
        else:
            self._buf[n] = row
        self.n = n + 1

    @property
    def table(self) -> np.ndarray:
        """Filled rows as a plain 2-D float array, shape (n, n_columns) (a view)."""
        return self._buf[: self.n]

    @property
    def data(self) -> np.ndarray:
        """Filled rows as a structured array with one float64 field per column (a view)."""
        dtype = np.dtype([(c, "f8") for c in self.columns])
        return np.ascontiguousarray(self._buf[: self.n]).view(dtype).reshape(-1)

    def __getitem__(self, column: str) -> np.ndarray:
        return self._buf[: self.n, self.index[column]]

    def __len__(self) -> int:
        return self.n

    def to_csv_text(self) -> str:
        """The CSV text: header row, then one row per step."""
        fmt = ["%d" if c in self.int_columns else "%.10g" for c in self.columns]
        lines = [",".join(self.columns)]
        tab = self.table
        for k in range(tab.shape[0]):
            row = tab[k]
            lines.append(",".join(
                ("nan" if not math.isfinite(v) else (f % v)) for f, v in zip(fmt, row.tolist())))
        return "\n".join(lines) + "\n"


def _rms(x) -> float | None:
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    return float(np.sqrt(np.mean(x * x))) if x.size else None


def _infeasible_details(log: Log, tp, n: int, dt: float, feas, scenario) -> dict:
    """Infeasible allocation steps by mode and whether an actuator limit was active (see :func:`summarize`)."""
    rows = len(log)
    infeas = ~feas
    transit = log["alloc_mode"] == ALLOC_CODES["transit"]
    at_limit = np.zeros(rows, dtype=bool)
    step_max = 0.99 * tp.azimuth_rate_max_rad_s * dt
    edge = float(tp.transit_sector_half_width_rad) - 1e-3
    a0 = scenario.initial.azimuth_deg
    for i in range(1, n + 1):
        at_limit |= np.abs(log[f"f_cmd{i}"]) >= 0.999 * tp.thrust_max_n
        a = log[f"a_cmd{i}"]
        if rows:
            a_init = math.radians(a0[i - 1]) if a0 is not None else tp.transit_angles_rad[i - 1]
            da = np.abs(wrap_angle(np.diff(a, prepend=a_init)))
            at_limit |= da >= step_max
            at_limit |= transit & (np.abs(wrap_angle(a - tp.transit_angles_rad[i - 1])) >= edge)
    res = np.sqrt(sum((log[f"tau_alloc_{a}"] - log[f"tau_d_{a}"]) ** 2 for a in "xyn"))
    return {"allocation_infeasible_transit_steps": int((infeas & transit).sum()),
            "allocation_infeasible_dp_steps": int((infeas & ~transit).sum()),
            "allocation_infeasible_at_limit_steps": int((infeas & at_limit).sum()),
            "allocation_shortfall_max": float(res[infeas].max()) if infeas.any() else 0.0}


def summarize(log: Log, scenario, params, *, wall_time_s: float, complete: bool = True,
              error: str | None = None, n_thrusters: int | None = None) -> dict:
    """Figures of one run (keys :data:`SUMMARY_KEYS` plus details).

    - ``thrust_limit_violations``: steps where a commanded or actual thrust
      magnitude exceeds ``thrust_max_n`` (1e-6 N tolerance);
    - ``azimuth_rate_violations``: steps where a commanded or actual azimuth
      moved more than ``azimuth_rate_max_rad_s * dt`` since the previous step
      (relative tolerance 1e-6);
    - ``allocation_residual_max``: max |tau_alloc - tau_d| (Euclidean norm of
      [X, Y, N]) over the steps the allocator reported feasible;
    - ``dp_*`` (DP scenarios; else null): RMS of the true position distance
      [m] and heading error [deg] to the set-point over the last 60 s;
    - ``waypoints_*``, ``cross_track_rms_m`` (path scenarios; else null):
      the waypoints reached (the start one included) of all waypoints, and
      the RMS of the LOS cross-track error of the active leg while path
      following; ``path_deviation_rms_m`` is the RMS of the true distance
      to the polyline over the same steps;
    - ``path_finished_at_s`` (path scenarios): the first time the path
      follower finished its active path by itself, i.e. reached the last
      waypoint and switched to station keeping there (a station-keeping row
      whose ``waypoints_reached`` is ``wp_index + 1``: every waypoint of the
      path, the last one included). Station keeping ordered from outside in
      the middle of a path (e.g. the demo's hold at an alert) is not a
      finished path; null if no path was finished. In a plain closed-loop run
      the active path is the voyage plan; in the demo it can be a fallback path;
    - ``allocation_infeasible_steps``: steps where the allocated wrench misses
      ``tau_d`` by more than the allocator's tolerance (``feasible`` = 0),
      split by allocation mode (``allocation_infeasible_transit_steps``,
      ``allocation_infeasible_dp_steps``); ``allocation_infeasible_at_limit_steps``
      counts those with an actuator limit active in that step (a thrust command
      within 0.1 % of ``thrust_max_n``, an azimuth command step of at least 99 %
      of ``azimuth_rate_max_rad_s * dt``, or in transit an azimuth at the edge
      of its virtual-rudder sector), i.e. the wrench was out of reach rather
      than missed; ``allocation_shortfall_max`` is the largest
      |tau_alloc - tau_d| (Euclidean) over the infeasible steps [N, N m mixed].
    """
    tp = params.thrusters
    n = tp.n if n_thrusters is None else n_thrusters
    dt = scenario.dt_s
    rows = len(log)
    out = {"scenario": scenario.name, "duration_s": float(rows * dt), "real_time_factor": None}
    if wall_time_s > 0 and rows:
        out["real_time_factor"] = float(rows * dt / wall_time_s)
    fmax = tp.thrust_max_n + 1e-6
    rate = tp.azimuth_rate_max_rad_s * dt * (1.0 + 1e-6) + 1e-12
    thrust_bad = np.zeros(rows, dtype=bool)
    rate_bad = np.zeros(rows, dtype=bool)
    for i in range(1, n + 1):
        thrust_bad |= np.abs(log[f"f_cmd{i}"]) > fmax
        thrust_bad |= np.abs(log[f"f{i}"]) > fmax
        for col in (f"a_cmd{i}", f"a{i}"):
            a = log[col]
            if rows > 1:
                rate_bad[1:] |= np.abs(wrap_angle(np.diff(a))) > rate
        if rows:
            a0 = scenario.initial.azimuth_deg
            a_init = math.radians(a0[i - 1]) if a0 is not None else tp.transit_angles_rad[i - 1]
            rate_bad[0] |= abs(wrap_angle(log[f"a_cmd{i}"][0] - a_init)) > rate
    out["thrust_limit_violations"] = int(thrust_bad.sum())
    out["azimuth_rate_violations"] = int(rate_bad.sum())
    feas = log["feasible"] > 0.5
    if feas.any():
        res = np.sqrt(sum((log[f"tau_alloc_{a}"] - log[f"tau_d_{a}"]) ** 2 for a in "xyn"))
        out["allocation_residual_max"] = float(res[feas].max())
    else:
        out["allocation_residual_max"] = None
    out["dp_position_error_rms_m"] = None
    out["dp_heading_error_rms_deg"] = None
    out["waypoints_reached"] = None
    out["waypoints_total"] = None
    out["cross_track_rms_m"] = None
    if scenario.is_dp:
        window = dp_window_errors(log, scenario)
        if window is not None:
            dist, dpsi = window
            out["dp_position_error_rms_m"] = _rms(dist)
            out["dp_heading_error_rms_deg"] = _rms(dpsi)
            out["dp_position_error_max_m"] = float(np.max(dist))
    else:
        path = scenario.path
        out["waypoints_total"] = int(path.n_waypoints)
        out["waypoints_reached"] = int(np.nanmax(log["waypoints_reached"])) if rows else 0
        follow = log["mode"] == MODE_CODES["path_following"]
        out["cross_track_rms_m"] = _rms(log["cross_track_m"][follow])
        if follow.any():
            pts = np.column_stack([log["north"][follow], log["east"][follow]])
            dev = path.distances_to(pts)
            out["path_deviation_rms_m"] = _rms(dev)
            out["path_deviation_max_m"] = float(dev.max())
            out["cross_track_max_m"] = float(np.nanmax(np.abs(log["cross_track_m"][follow])))
        out["path_finished_at_s"] = None
        wp = log["wp_index"]
        done = np.flatnonzero((log["mode"] == MODE_CODES["station_keeping"]) & (wp >= 1)
                              & (log["waypoints_reached"] == wp + 1))
        if done.size:
            out["path_finished_at_s"] = float(log["t"][done[0]])
    out["allocation_infeasible_steps"] = int((~feas).sum())
    out.update(_infeasible_details(log, tp, n, dt, feas, scenario))
    out["allocation_failures"] = int((log["alloc_ok"] < 0.5).sum())
    out["steps"] = rows
    out["dt_s"] = dt
    out["wall_time_s"] = float(wall_time_s)
    out["source"] = scenario.source
    out["complete"] = bool(complete)
    if error is not None:
        out["error"] = str(error)
    return out


def write_results(out_dir, log: Log, summary: dict) -> dict:
    """Write ``log.csv`` and ``summary.json`` into ``out_dir`` (atomically); returns the paths."""
    out_dir = FilePath(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {"log": out_dir / "log.csv", "summary": out_dir / "summary.json"}
    atomic_write_text(paths["log"], log.to_csv_text())
    atomic_write_text(paths["summary"], json.dumps(summary, indent=2, allow_nan=False) + "\n")
    return paths


def jsonable(o):
    """A JSON-safe copy: numpy types to Python, non-finite floats to None, enums to their value."""
    if isinstance(o, dict):
        return {str(k): jsonable(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [jsonable(v) for v in o]
    if isinstance(o, np.ndarray):
        return jsonable(o.tolist())
    if isinstance(o, np.generic):
        o = o.item()
    if isinstance(o, float):
        return o if math.isfinite(o) else None
    if isinstance(o, (str, int, bool)) or o is None:
        return o
    if hasattr(o, "value"):
        return jsonable(o.value)
    return str(o)


def dp_window_errors(log, scenario):
    """Position distance [m] and signed heading error [deg] to the DP set-point over the last
    :data:`DP_WINDOW_S` of the run, or None when the run has no step in that window (the summary's DP figures
    and the tuning metrics read the same window)."""
    t = log["t"]
    sel = t >= (scenario.duration_s - DP_WINDOW_S) - 1e-9
    if not sel.any():
        return None
    sp = scenario.control.setpoint
    dist = np.hypot(log["north"][sel] - sp[0], log["east"][sel] - sp[1])
    return dist, np.degrees(wrap_angle(log["psi"][sel] - sp[2]))
