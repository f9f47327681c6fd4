"""Figures of an evaluation run (matplotlib, Agg, PNG).

- ``awareness_latency.png``: mean awareness vs mean per-call latency of the
  models, Pareto front drawn and labelled (no interval bars, as in the paper);
- ``alignment_latency.png``: Accept@1 and Best@1 vs mean decision latency,
  offline selectors included (at their ~0 s compute time), Pareto fronts;
- ``leaderboard_accept.png``, ``leaderboard_best.png``,
  ``leaderboard_awareness.png``: methods sorted by score with 95 % interval
  bars (Wilson for the rates, t for awareness);
- ``risk_relief.png``: mean Delta d(t) per method with a min-max band.

Every writer saves to a temporary name and renames, so a figure on disk is
always complete.
"""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from vessel_model.files import atomic_path

from .alignment import ALL
from .tables import pareto_front

__all__ = ["pyplot", "save_png", "plot_awareness_latency", "plot_alignment_latency", "plot_leaderboard", "plot_risk_relief"]


def pyplot():
    import matplotlib

    if not os.environ.get("MPLBACKEND"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig, path: Path) -> Path:
    path = Path(path)
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=120, bbox_inches="tight")
    pyplot().close(fig)
    return path


def _scatter_front(ax, names, lat, score, ylabel, title, offline=()):
    """Scatter with the Pareto front; offline selectors sit at 0 s (their compute time is negligible)."""
    lat = np.array([0.0 if n in offline else v for n, v in zip(names, lat)], dtype=float)
    score = np.asarray(score, dtype=float)
    front = pareto_front(lat, score)
    groups = {}
    for i, n in enumerate(names):
        if np.isfinite(lat[i]) and np.isfinite(score[i]):
            groups.setdefault((round(float(lat[i]), 6), round(float(score[i]), 6)), []).append(i)
    for (x, y), idx in groups.items():
        on = any(i in front for i in idx)
        off = all(names[i] in offline for i in idx)
        ax.scatter([x], [y], marker="s" if off else "o", s=50 if on else 30, alpha=1.0 if on else 0.4,
                   color="tab:gray" if off else "tab:blue", zorder=3)
        ax.annotate(", ".join(names[i] for i in idx), (x, y), textcoords="offset points", xytext=(5, 4),
                    fontsize=7, alpha=1.0 if on else 0.6)
    if front:
        ax.step(lat[front], score[front], where="post", color="tab:red", lw=1.2, label="Pareto front", zorder=2)
        ax.legend(loc="best", fontsize=8)
    ax.set_xlabel("mean latency [s] (offline selectors at 0)" if offline else "mean latency [s]")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.set_xlim(left=min(0.0, float(np.nanmin(lat)) if lat.size else 0.0) - 0.02 * max(float(np.nanmax(lat)), 1e-3)
                if lat.size else None)


def plot_awareness_latency(rows, path) -> Path | None:
    """Awareness vs per-call latency (rows: AwarenessRow, category ``all`` used)."""
    rows = [r for r in rows if r.category == ALL and r.n_calls > 0]
    if not rows:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    _scatter_front(ax, [r.method for r in rows], [r.latency_call_mean_s for r in rows],
                   [r.awareness_mean for r in rows], "mean awareness", "Scene understanding vs latency")
    ax.set_ylim(-0.02, 1.02)
    return save_png(fig, path)


def plot_alignment_latency(rows, path, offline=()) -> Path | None:
    """Accept@1 and Best@1 vs decision latency (rows: AlignmentRow, category ``all``)."""
    rows = [r for r in rows if r.category == ALL and r.n > 0]
    if not rows:
        return None
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    names = [r.method for r in rows]
    lat = [r.latency_mean_s for r in rows]
    _scatter_front(axes[0], names, lat, [r.accept_at_1 for r in rows], "Accept@1", "Accept@1 vs latency", offline)
    _scatter_front(axes[1], names, lat, [r.best_at_1 for r in rows], "Best@1", "Best@1 vs latency", offline)
    for ax in axes:
        ax.set_ylim(-0.02, 1.02)
    return save_png(fig, path)


def plot_leaderboard(names, values, lows, highs, path, xlabel, title, offline=()) -> Path | None:
    """Horizontal bars sorted by value with [low, high] interval bars."""
    v = np.asarray(values, dtype=float)
    if v.size == 0 or not np.any(np.isfinite(v)):
        return None
    lo = np.asarray(lows, dtype=float)
    hi = np.asarray(highs, dtype=float)
    order = np.argsort(np.where(np.isfinite(v), v, -np.inf))
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 0.45 * len(order) + 1.2))
    y = np.arange(len(order))
    vals = np.nan_to_num(v[order])
    err = np.vstack([np.nan_to_num(vals - lo[order]), np.nan_to_num(hi[order] - vals)]).clip(min=0)
    colours = ["tab:gray" if names[i] in offline else "tab:blue" for i in order]
    ax.barh(y, vals, xerr=err, color=colours, alpha=0.85, capsize=3, ecolor="black")
    ax.set_yticks(y, [names[i] for i in order], fontsize=8)
    ax.set_xlim(0, 1)
    ax.set_xlabel(xlabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, axis="x", alpha=0.3)
    return save_png(fig, path)


def plot_risk_relief(summaries, path) -> Path | None:
    """Mean Delta d(t) with min-max bands (summaries: RiskSummary list)."""
    summaries = [s for s in summaries if s.n > 0]
    if not summaries:
        return None
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for k, s in enumerate(summaries):
        colour = f"C{k % 10}"
        ax.plot(s.curve_t_s, s.curve_mean_m, color=colour, lw=1.6, label=f"{s.method} (n={s.n})")
        ax.fill_between(s.curve_t_s, s.curve_min_m, s.curve_max_m, color=colour, alpha=0.15)
    ax.axhline(0.0, color="black", lw=0.8)
    for h in summaries[0].horizons_s:
        ax.axvline(h, color="gray", lw=0.6, ls=":")
    ax.set_xlabel("time after the decision [s]")
    ax.set_ylabel(r"$\Delta d$ = change of distance to the hazard [m]")
    ax.set_title("Risk relief (mean, min-max band)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return save_png(fig, path)
