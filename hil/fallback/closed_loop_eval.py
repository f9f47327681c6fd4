"""``evaluate DATASET --closed-loop``: every method's choice executed by the closed loop.

For every scene with a hazard point (and in ``--risk-categories`` if given)
and every method that decided it, the chosen id of the scene's frozen
candidate set is run through :func:`hil.fallback.execute.run_fallback`: the
full closed loop from the scene's camera pose (the body frame of the frame;
the plant sees no obstacle, so the world pose does not change the result)
moving at U0 when the alert is raised, with the configured decision
latency. Runs are shared between methods that chose the same id.

Outputs (added to the evaluation's folder):

- ``risk_relief_closed_loop.csv``: ``scene, category, method, horizon_s,
  delta_d_kinematic_m, delta_d_closed_loop_m, min_distance_m`` (the minimum
  over [t_alert, t_alert + 60 s] of the closed-loop run);
- ``risk_relief_closed_loop.png``: closed-loop against kinematic relief, one
  panel per horizon, one colour per method;
- ``skipped.json``: scenes without a hazard point are added with
  ``"stage": "closed_loop"`` and the reason;
- a "Closed-loop risk relief" section appended to ``report.md`` with the
  mean gap (closed loop minus kinematic) per method and horizon.
"""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from hil.fallback.execute import HORIZONS_S, run_fallback
from lookout.evaluation.plots import pyplot, save_png
from lookout.evaluation.report import fmt, write_csv, write_json, write_text
from lookout.evaluation.risk_relief import relief_curve
from vessel_model import KNOT

__all__ = ["CLOSED_LOOP_COLUMNS", "closed_loop_rows", "write_closed_loop", "gap_table"]

CLOSED_LOOP_COLUMNS = ("scene", "category", "method", "horizon_s", "delta_d_kinematic_m", "delta_d_closed_loop_m",
                       "min_distance_m")


def closed_loop_rows(scenes, decisions: dict, methods, *, initial_speed_kn: float = 2.0, latency_s: float = 8.0,
                     categories=None, progress: bool = False):
    """Rows of ``risk_relief_closed_loop.csv`` and the skipped scenes.

    Parameters
    ----------
    scenes : sequence of lookout.evaluation.dataset.Scene
    decisions : dict
        ``{method: {scene_id: Decision}}`` (the evaluation's outcome).
    methods : sequence of str
    initial_speed_kn : float
        U0 [kn] > 0.
    latency_s : float
        Decision latency [s] >= 0.
    categories : sequence of str, optional
    progress : bool

    Returns
    -------
    rows : list of tuple
    skipped : list of dict ``{"scene", "reason", "stage"}``
    """
    if not (initial_speed_kn > 0.0 and math.isfinite(initial_speed_kn)):
        raise ValueError(f"--initial-speed-kn: expected a positive speed [kn], got {initial_speed_kn!r}")
    if not (latency_s >= 0.0 and math.isfinite(latency_s)):
        raise ValueError(f"--decision-latency: expected a number >= 0 [s], got {latency_s!r}")
    skipped, use = [], []
    for s in scenes:
        if categories is not None and s.category.value not in categories:
            continue
        if s.hazard_body_m is None:
            skipped.append({"scene": s.scene_id, "stage": "closed_loop",
                            "reason": "no hazard point (meta.json hazard_body_m): closed-loop relief undefined"})
        else:
            use.append(s)
    jobs = [(s, m, int(decisions[m][s.scene_id].choice_id)) for s in use for m in methods
            if s.scene_id in decisions.get(m, {})]
    bar = None
    if progress:
        import sys

        from tqdm import tqdm
        bar = tqdm(total=len(jobs), desc="closed-loop relief", unit="run", file=sys.stderr,
                   disable=not sys.stderr.isatty())
    runs, rows = {}, []
    for s, m, cid in jobs:
        key = (s.scene_id, cid)
        if key not in runs:
            runs[key] = run_fallback(s.candidates, cid, s.hazard_body_m, initial_speed_m_s=initial_speed_kn * KNOT,
                                     latency_s=latency_s, selector=m)
        run = runs[key]
        kin = relief_curve(s.candidates, cid, s.hazard_body_m, HORIZONS_S)
        for i, H in enumerate(HORIZONS_S):
            rows.append((s.scene_id, s.category.value, m, H, float(kin[i]), float(run.relief_m[H]),
                         float(run.min_distance_m)))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    return rows, skipped


def gap_table(rows) -> list:
    """``[(method, horizon_s, n, mean kinematic, mean closed loop, mean gap)]`` (gap = closed loop - kinematic) [m]."""
    out = {}
    for _, _, m, H, k, c, _ in rows:
        out.setdefault((m, H), []).append((k, c))
    table = []
    for (m, H), v in out.items():
        a = np.asarray(v, dtype=float)
        table.append((m, H, len(a), float(a[:, 0].mean()), float(a[:, 1].mean()), float((a[:, 1] - a[:, 0]).mean())))
    return table


def _plot(rows, methods, path: Path):
    plt = pyplot()
    fig, axes = plt.subplots(1, len(HORIZONS_S), figsize=(4.2 * len(HORIZONS_S), 4.0), squeeze=False)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for j, H in enumerate(HORIZONS_S):
        ax = axes[0, j]
        lim = [0.0, 0.0]
        for i, m in enumerate(methods):
            pts = np.array([(r[4], r[5]) for r in rows if r[2] == m and r[3] == H], dtype=float).reshape(-1, 2)
            if not len(pts):
                continue
            ax.scatter(pts[:, 0], pts[:, 1], s=18, alpha=0.8, color=colours[i % len(colours)], label=m)
            lim = [min(lim[0], pts.min()), max(lim[1], pts.max())]
        ax.plot(lim, lim, color="0.5", lw=0.8, ls="--", label="closed loop = kinematic")
        ax.axhline(0.0, color="0.8", lw=0.6)
        ax.set_xlabel("kinematic relief (paper) [m]")
        ax.set_ylabel("closed-loop relief [m]")
        ax.set_title(f"H = {H:g} s")
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    return save_png(fig, path)


def write_closed_loop(res, out_dir, *, initial_speed_kn: float = 2.0, latency_s: float = 8.0, categories=None,
                      plots: bool = True, progress: bool = False) -> dict:
    """Run :func:`closed_loop_rows` on an :class:`~lookout.evaluation.EvaluationResult` and write its outputs.

    Returns ``{file name: path}``.
    """
    out = Path(out_dir)
    methods = list(res.outcome.decisions)
    rows, skipped = closed_loop_rows(res.scenes, res.outcome.decisions, methods, initial_speed_kn=initial_speed_kn,
                                     latency_s=latency_s, categories=categories, progress=progress)
    files = {"risk_relief_closed_loop.csv": write_csv(out / "risk_relief_closed_loop.csv", CLOSED_LOOP_COLUMNS,
                                                      rows)}
    sk_path = out / "skipped.json"
    prev = json.loads(sk_path.read_text()) if sk_path.is_file() else []
    files["skipped.json"] = write_json(sk_path, prev + skipped)
    if plots and rows:
        p = _plot(rows, methods, out / "risk_relief_closed_loop.png")
        if p is not None:
            files["risk_relief_closed_loop.png"] = p
    gaps = gap_table(rows)
    L = ["", "## Closed-loop risk relief", "",
         f"Every method's choice executed by the full closed loop (plant, navigation, LOS/DP, allocation) from the "
         f"scene's camera pose moving at {initial_speed_kn:g} kn when the alert is raised, decision latency "
         f"{latency_s:g} s (`hil.fallback.execute`). Scenes: {len({r[0] for r in rows})} with a hazard point; "
         f"{len(skipped)} without one skipped (skipped.json). Gap = closed loop - kinematic (the paper's formula).", "",
         "| method | H [s] | n | kinematic mean [m] | closed loop mean [m] | mean gap [m] |",
         "|---|---|---|---|---|---|"]
    for m, H, n, k, c, g in gaps:
        L.append(f"| {m} | {H:g} | {n} | {fmt(k)} | {fmt(c)} | {fmt(g)} |")
    if gaps:
        allg = np.array([r[5] - r[4] for r in rows], dtype=float)
        L += ["", f"Mean gap over every method, scene and horizon: {fmt(float(allg.mean()))} m."]
    if "risk_relief_closed_loop.png" in files:
        L += ["", "![Closed-loop against kinematic relief](risk_relief_closed_loop.png)"]
    rep = out / "report.md"
    if rep.is_file():
        files["report.md"] = write_text(rep, rep.read_text() + "\n".join(L) + "\n")
    return files
