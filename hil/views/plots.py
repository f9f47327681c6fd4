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
           "vessel_outline", "save_figure"]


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
    """Thrust [N] and azimuth [deg] of each thruster (actual and command), with limits."""
    plt = pyplot()
    t = log["t"]
    tp = params.thrusters
    fig, axs = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for i in range(1, tp.n + 1):
        line, = axs[0].plot(t, log[f"f{i}"], label=f"f{i}")
        axs[0].plot(t, log[f"f_cmd{i}"], ":", color=line.get_color())
        axs[1].plot(t, np.degrees(log[f"a{i}"]), color=line.get_color(), label=f"a{i}")
    for lim in (tp.thrust_max_n, -tp.thrust_max_n):
        axs[0].axhline(lim, color="r", lw=0.8, ls="--")
    axs[0].set_ylabel("thrust [N] (dotted: command)")
    axs[1].set_ylabel("azimuth [deg]")
    axs[1].set_xlabel("t [s]")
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
