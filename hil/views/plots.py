"""PNG plots of a closed-loop log: track, speeds, thrusters, wrench.

All figures use matplotlib's Agg backend and are written atomically
(temporary file + rename) by :func:`write_plots`.
"""
from __future__ import annotations

import math
from pathlib import Path as FilePath

import numpy as np

from lookout.camera import body_to_world
from vessel_model.files import atomic_path

__all__ = ["pyplot", "write_plots", "plot_track", "plot_speeds", "plot_thrusters", "plot_wrench",
           "vessel_outline", "save_figure", "place_labels", "break_wraps"]


def pyplot():
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    return plt


def vessel_outline(north: float, east: float, psi: float, length: float, beam: float) -> np.ndarray:
    """Closed hull outline in {n} [east, north] for plotting, shape (6, 2) (a pointed box)."""
    L, B = length / 2.0, beam / 2.0
    body = np.array([[L, 0.0], [0.6 * L, B], [-L, B], [-L, -B], [0.6 * L, -B], [L, 0.0]])  # (x, y) in {b}
    return body_to_world(body, (north, east, psi))[:, ::-1]


def save_figure(fig, path) -> None:
    """Save ``fig`` as a PNG at ``path`` (110 dpi) through a temporary file in the same directory and a rename."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")


def place_labels(ax, points, texts, fontsize: float = 6.5, color="0.25", avoid=(), leader_color="0.55") -> list:
    """Write short labels near ``points`` (data coordinates) so that no two overlap.

    Each label goes at the first free place of a ring of offsets around its point (nearest first); a
    label moved off its point gets a thin leader line. ``avoid``: more data points (markers) that
    labels keep clear of. Call it once the axis limits and aspect are final. Returns the boxes
    (display pixels) of the labels written.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    if not len(pts):
        return []
    to_px = ax.transData.transform
    px = to_px(pts)
    dpi = ax.figure.dpi
    char_w, char_h = 0.62 * fontsize * dpi / 72.0, 1.0 * fontsize * dpi / 72.0
    boxes = [(x - 3, y - 3, x + 3, y + 3) for x, y in (to_px(np.asarray(avoid, dtype=float).reshape(-1, 2))
                                                       if len(avoid) else [])]
    boxes += [(x - 2, y - 2, x + 2, y + 2) for x, y in px]            # every point stays visible

    def free(b):
        return all(b[2] < o[0] or b[0] > o[2] or b[3] < o[1] or b[1] > o[3] for o in boxes)

    written = []
    rings = [(0.0, 0.0)] + [(r * np.cos(a), r * np.sin(a)) for r in (1.0, 1.8, 2.8, 4.0)
                            for a in np.radians([45, 135, -45, -135, 90, -90, 0, 180, 22, 158, -22, -158])]
    for (x, y), text in zip(px, texts):
        w, h = char_w * len(str(text)) + 2, char_h + 2
        for dx, dy in rings:
            cx, cy = x + 4 + dx * (w + 4), y + 4 + dy * (h + 4)
            b = (cx, cy, cx + w, cy + h)
            if free(b) or (dx, dy) == rings[-1]:
                break
        boxes.append(b)
        written.append(b)
        tx, ty = ax.transData.inverted().transform((b[0], b[1]))
        ax.annotate(str(text), (tx, ty), fontsize=fontsize, color=color, ha="left", va="bottom",
                    annotation_clip=True, zorder=9)
        if (dx, dy) != (0.0, 0.0):
            lx, ly = ax.transData.inverted().transform((b[0] if b[0] > x else b[2], b[1] if b[1] > y else b[3]))
            ax.plot([pts[len(written) - 1][0], lx], [pts[len(written) - 1][1], ly], "-", color=leader_color,
                    lw=0.4, zorder=8)
    return written


def break_wraps(angle_deg, jump_deg: float = 180.0) -> np.ndarray:
    """``angle_deg`` as float with NaN where it wraps (a step over ``jump_deg``): no vertical line is drawn there."""
    a = np.asarray(angle_deg, dtype=float).copy()
    if a.size > 1:
        jumps = np.abs(np.diff(a)) > jump_deg
        a[1:][jumps] = np.nan
    return a


def _finish(fig, axes, path, **legend) -> None:
    """Grid and legend (font size 8, ``legend`` keywords) on each of ``axes``, then lay out, save and close."""
    for a in axes:
        a.grid(True, alpha=0.3)
        a.legend(fontsize=8, **legend)
    fig.tight_layout()
    save_figure(fig, path)
    pyplot().close(fig)


def plot_track(log, scenario, params, path):
    """Track in {n} (east right, north up, equal axes) over waypoints/set-point, hull outlines."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.plot(log["east"], log["north"], "-", color="tab:blue", lw=1.5, label="true track")
    ax.plot(log["east_hat"], log["north_hat"], ":", color="tab:orange", lw=1.0, label="estimate")
    if scenario.path is not None:
        wp = scenario.path.waypoints
        R = scenario.path.acceptance_radius
        ax.plot(wp[:, 1], wp[:, 0], "k--", lw=1.0, label="path")
        for i, (n, e) in enumerate(wp):
            ax.add_patch(plt.Circle((e, n), R, fill=False, ls=":", color="gray"))
            ax.annotate(f"wp{i}", (e, n), textcoords="offset points", xytext=(6, 6), fontsize=8)
    if scenario.is_dp:
        sp = scenario.control.setpoint
        ax.plot(sp[1], sp[0], "r+", ms=14, mew=2, label="set-point")
    h = params.hull
    n_rows = len(log)
    if n_rows:
        # Outlines at intervals of time, skipping those that would overlap the last one drawn.
        every = max(1, n_rows // 12)
        picks, last = [], None
        for k in list(range(0, n_rows, every)) + [n_rows - 1]:
            p = (log["north"][k], log["east"][k])
            if last is None or k == n_rows - 1 or math.hypot(p[0] - last[0], p[1] - last[1]) > 0.8 * h.length_m:
                picks.append(k)
                last = p
        for k in picks:
            o = vessel_outline(log["north"][k], log["east"][k], log["psi"][k], h.length_m, h.beam_m)
            ax.plot(o[:, 0], o[:, 1], color="tab:blue", lw=0.8, alpha=0.6)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_title(f"{scenario.name}: track in {{n}}")
    _finish(fig, [ax], path, loc="best")


def plot_speeds(log, scenario, path):
    """Surge/sway speed (true, estimate, command), yaw rate, heading vs desired, cross-track."""
    plt = pyplot()
    t = log["t"]
    fig, axs = plt.subplots(4, 1, figsize=(9, 9), sharex=True)
    axs[0].plot(t, log["u"], label="u")
    axs[0].plot(t, log["u_hat"], ":", label="u_hat")
    axs[0].plot(t, log["U_d"], "--", label="U_d")
    axs[0].plot(t, log["v"], label="v")
    axs[0].set_ylabel("[m/s]")
    axs[1].plot(t, np.degrees(log["r"]), label="r")
    axs[1].set_ylabel("[deg/s]")
    axs[2].plot(t, np.degrees(log["psi"]), label="psi")
    axs[2].plot(t, np.degrees(log["psi_d"]), "--", label="psi_d")
    axs[2].set_ylabel("[deg]")
    if scenario.is_dp:
        sp = scenario.control.setpoint
        axs[3].plot(t, np.hypot(log["north"] - sp[0], log["east"] - sp[1]), label="position error")
    else:
        axs[3].plot(t, log["cross_track_m"], label="cross-track (active leg)")
    axs[3].set_ylabel("[m]")
    axs[3].set_xlabel("t [s]")
    axs[0].set_title(f"{scenario.name}: speeds, heading, errors")
    _finish(fig, axs, path, loc="upper right")


def plot_thrusters(log, params, path):
    """Thrust [N] and azimuth [deg] of each thruster (actual and command), with limits, and where each sits.

    Azimuths are drawn in [-180, 180) deg without the vertical line of a wrap (the curve breaks there);
    the panel on the right is the hull seen from above with the thrusters numbered at their positions.
    """
    plt = pyplot()
    t = log["t"]
    tp = params.thrusters
    fig = plt.figure(figsize=(11, 7))
    gs = fig.add_gridspec(2, 2, width_ratios=(4.2, 1.0))
    axs = [fig.add_subplot(gs[0, 0])]
    axs.append(fig.add_subplot(gs[1, 0], sharex=axs[0]))
    top = fig.add_subplot(gs[:, 1])
    colours = []
    for i in range(1, tp.n + 1):
        line, = axs[0].plot(t, log[f"f{i}"], label=f"f{i}")
        colours.append(line.get_color())
        axs[0].plot(t, log[f"f_cmd{i}"], ":", color=line.get_color())
        a = (np.degrees(np.asarray(log[f"a{i}"], dtype=float)) + 180.0) % 360.0 - 180.0
        axs[1].plot(t, break_wraps(a), color=line.get_color(), label=f"a{i}")
    for lim in (tp.thrust_max_n, -tp.thrust_max_n):
        axs[0].axhline(lim, color="r", lw=0.8, ls="--")
    axs[0].set_ylabel("thrust [N] (dotted: command)")
    axs[1].set_ylabel("azimuth [deg] (0 ahead, + to starboard)")
    axs[1].set_ylim(-190, 190)
    axs[1].set_yticks(range(-180, 181, 90))
    axs[1].set_xlabel("t [s]")
    # the thrusters on the hull, from above: x (forward) up, y (starboard) right
    h = params.hull
    o = vessel_outline(0.0, 0.0, 0.0, h.length_m, h.beam_m)        # (east, north) = (y, x) at psi = 0
    top.fill(o[:, 0], o[:, 1], color="0.9", ec="0.4", lw=1.0)
    for i, ((x, y), c) in enumerate(zip(tp.positions_m, colours), start=1):
        top.plot(y, x, "o", ms=11, color=c, mec="k")
        top.annotate(f"{i}", (y, x), ha="center", va="center", fontsize=7, color="white", weight="bold")
        top.annotate(f"({x:+.1f}, {y:+.1f}) m", (y, x), xytext=(0, 11 if x >= 0 else -11),
                     textcoords="offset points", ha="right" if y < 0 else "left", va="center", fontsize=6.5,
                     color="0.2")
    top.annotate("bow", (0.0, h.length_m / 2), xytext=(0, 4), textcoords="offset points", ha="center", fontsize=7)
    top.set_aspect("equal")
    top.set_xlim(-1.6 * h.beam_m, 1.6 * h.beam_m)
    top.set_ylim(-0.75 * h.length_m, 0.75 * h.length_m)
    top.set_xlabel("y [m] (starboard)", fontsize=8)
    top.set_ylabel("x [m] (forward)", fontsize=8)
    top.tick_params(labelsize=7)
    top.set_title("thrusters i at (x, y)", fontsize=8)
    top.grid(True, alpha=0.3)
    _finish(fig, axs, path, loc="upper right", ncol=4)


def plot_wrench(log, path):
    """Desired wrench (after arbitration) vs what the allocation achieves and what acts."""
    plt = pyplot()
    t = log["t"]
    fig, axs = plt.subplots(3, 1, figsize=(9, 7), sharex=True)
    for a, key, unit in zip(axs, "xyn", ("X [N]", "Y [N]", "N [N m]")):
        a.plot(t, log[f"tau_d_{key}"], "k-", lw=1.0, label="desired")
        a.plot(t, log[f"tau_alloc_{key}"], "--", label="allocated")
        a.plot(t, log[f"tau_{key}"], ":", label="acting (thruster state)")
        a.set_ylabel(unit)
    axs[-1].set_xlabel("t [s]")
    _finish(fig, axs, path, loc="upper right")


def write_plots(out_dir, log, scenario, params) -> dict:
    """Write ``track.png``, ``speeds.png``, ``thrusters.png`` and ``wrench.png``; returns the paths."""
    out_dir = FilePath(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {k: out_dir / f"{k}.png" for k in ("track", "speeds", "thrusters", "wrench")}
    plot_track(log, scenario, params, paths["track"])
    plot_speeds(log, scenario, paths["speeds"])
    plot_thrusters(log, params, paths["thrusters"])
    plot_wrench(log, paths["wrench"])
    return paths
