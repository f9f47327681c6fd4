"""Capability outputs: rows, ``capability.csv``, ``capability.json`` and the polar plot.

A row is one (condition, level, direction) with the columns of
:data:`CSV_COLUMNS`. Directions are where the wind (and the co-linear
current) comes from relative to the bow, clockwise: 0 = from ahead,
90 = from starboard, 180 = from astern, 270 = from port. The plot follows
the usual DP capability plot: the bow up, directions clockwise, the limiting
wind speed as the radius with the Beaufort scale's upper limits as rings.
"""
from __future__ import annotations

import csv
import io
import json
import math

import numpy as np

from vessel_model.files import atomic_path, atomic_write_text

__all__ = ["CSV_COLUMNS", "BEAUFORT_UPPER_M_S", "beaufort", "worst_failure", "level_ratios", "csv_text",
           "write_outputs", "plot_capability"]

CSV_COLUMNS = ("condition", "level", "direction_deg", "max_wind_m_s", "env_x_n", "env_y_n", "env_n_nm",
               "limiting")

#: Upper limits of Beaufort numbers 0..11 [m/s] (10 m mean wind, WMO); 12 is anything above.
BEAUFORT_UPPER_M_S = (0.2, 1.5, 3.3, 5.4, 7.9, 10.7, 13.8, 17.1, 20.7, 24.4, 28.4, 32.6)


def beaufort(speed_m_s: float) -> int:
    """Beaufort number whose range contains ``speed_m_s`` (the DP capability number of a limit)."""
    for b, hi in enumerate(BEAUFORT_UPPER_M_S):
        if speed_m_s <= hi:
            return b
    return 12


def worst_failure(rows, level: int):
    """The single-failure condition with the lowest limiting wind over all directions at ``level``
    (ties: the lower mean); None without failure conditions."""
    by = {}
    for r in rows:
        if r["level"] == level and r["condition"] != "intact":
            by.setdefault(r["condition"], []).append(r["max_wind_m_s"])
    if not by:
        return None
    return min(by, key=lambda c: (min(by[c]), float(np.mean(by[c]))))


def level_ratios(rows) -> dict:
    """Level 3 / Level 1 limiting wind per condition and direction: ``{condition: {direction_deg: ratio}}``."""
    l1 = {(r["condition"], r["direction_deg"]): r["max_wind_m_s"] for r in rows if r["level"] == 1}
    out = {}
    for r in rows:
        if r["level"] != 3:
            continue
        base = l1.get((r["condition"], r["direction_deg"]))
        if base:
            out.setdefault(r["condition"], {})[r["direction_deg"]] = r["max_wind_m_s"] / base
    return out


def csv_text(rows) -> str:
    """``capability.csv`` text: :data:`CSV_COLUMNS`, one row each."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(CSV_COLUMNS)
    for r in rows:
        w.writerow([r["condition"], r["level"], f"{r['direction_deg']:g}", f"{r['max_wind_m_s']:.4f}",
                    f"{r['env_x_n']:.3f}", f"{r['env_y_n']:.3f}", f"{r['env_n_nm']:.3f}", r["limiting"]])
    return buf.getvalue()


def plot_capability(path, rows, title: str, settings: dict) -> None:
    """Polar DP capability plot: one curve per condition and level, the worst single failure highlighted."""
    import matplotlib
    import matplotlib.ticker
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    levels = sorted({r["level"] for r in rows})
    fig = plt.figure(figsize=(9.6, 7.4))
    ax = fig.add_axes([0.07, 0.06, 0.58, 0.80], projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    vmax = max([r["max_wind_m_s"] for r in rows] + [1.0])
    top = next((b for b in BEAUFORT_UPPER_M_S if b >= vmax), 5.0 * math.ceil(vmax / 5.0))
    # rings at the Beaufort upper limits, no closer than 4 % of the plot radius
    rings = []
    for b in BEAUFORT_UPPER_M_S:
        if b <= top and (not rings or b - rings[-1] >= 0.04 * top):
            rings.append(b)
    if rings[-1] != top:
        rings.append(top)
    ax.set_ylim(0, top * 1.02)
    ax.set_yticks(rings)
    ax.set_rlabel_position(202.5)
    ax.tick_params(axis="y", labelsize=7)
    ax.yaxis.set_major_formatter(matplotlib.ticker.FuncFormatter(
        lambda b, _: f"Bf {beaufort(b)}: {b:g}" if b in BEAUFORT_UPPER_M_S else f"{b:g} m/s"))
    ax.set_axisbelow(True)
    ax.set_xticks(np.radians(np.arange(0, 360, 30)))
    ax.set_xticklabels(["0\nahead", "30", "60", "90\nstbd", "120", "150", "180\nastern", "210", "240",
                        "270\nport", "300", "330"], fontsize=8)
    styles = {1: "-", 3: "--"} if len(levels) > 1 else {levels[0]: "-"}
    for level in levels:
        worst = worst_failure(rows, level)
        conds = []
        for r in rows:
            if r["level"] == level and r["condition"] not in conds:
                conds.append(r["condition"])
        for cond in conds:
            sel = sorted((r for r in rows if r["level"] == level and r["condition"] == cond),
                         key=lambda r: r["direction_deg"])
            th = np.radians([r["direction_deg"] for r in sel] + [sel[0]["direction_deg"]])
            v = [r["max_wind_m_s"] for r in sel] + [sel[0]["max_wind_m_s"]]
            label = f"L{level} {cond.replace('_', ' ')}"
            if cond == "intact":
                kw = dict(color="tab:blue", lw=2.4)
            elif cond == worst:
                kw = dict(color="tab:red", lw=2.4)
                label += " (worst single failure)"
            else:
                kw = dict(color="0.55", lw=1.0)
            ax.plot(th, v, styles.get(level, "-"), label=label, zorder=3, **kw)
    util = settings.get("utilisation")
    sub = [f"current {settings.get('current_m_s', 0):g} m/s co-linear"]
    if util is not None:
        sub.append(f"L1 thrust utilisation {util:g}")
    if 3 in levels:
        sub.append(f"L3: radius {settings.get('radius_m'):g} m, heading +-{settings.get('heading_band_deg'):g} deg, "
                   f"{settings.get('gust_spectrum')} gusts")
    ax.set_title(f"{title}\n" + "; ".join(sub), fontsize=10, pad=18)
    ax.legend(loc="upper left", bbox_to_anchor=(1.08, 1.0), fontsize=8, frameon=False)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110)
    plt.close(fig)


def write_outputs(out_dir, rows, meta: dict, plot: bool = True, title: str = "DP capability") -> None:
    """Write ``capability.csv``, ``capability.json`` (``meta`` + worst failures + ratios + rows)
    and ``capability.png`` into ``out_dir`` (atomically; the JSON last)."""
    from pathlib import Path
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "capability.csv", csv_text(rows))
    if plot:
        plot_capability(out / "capability.png", rows, title, meta.get("settings", {}))
    doc = dict(meta)
    levels = sorted({r["level"] for r in rows})
    doc["worst_single_failure"] = {f"level_{lv}": worst_failure(rows, lv) for lv in levels}
    doc["minimum_max_wind_m_s"] = {
        f"level_{lv}": {c: min(r["max_wind_m_s"] for r in rows if r["level"] == lv and r["condition"] == c)
                        for c in dict.fromkeys(r["condition"] for r in rows if r["level"] == lv)}
        for lv in levels}
    ratios = level_ratios(rows)
    if ratios:
        doc["level3_over_level1"] = {c: {f"{d:g}": round(v, 4) for d, v in m.items()} for c, m in ratios.items()}
    doc["rows"] = [dict(r, beaufort=beaufort(r["max_wind_m_s"])) for r in rows]
    atomic_write_text(out / "capability.json", json.dumps(_clean(doc), indent=2) + "\n")


def _clean(obj):
    if isinstance(obj, dict):
        return {str(k): _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        v = float(obj)
        return v if math.isfinite(v) else None
    if isinstance(obj, np.integer):
        return int(obj)
    return obj
