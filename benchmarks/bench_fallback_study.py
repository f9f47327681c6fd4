"""Summary and plot of the fire-geometry study (the campaign scenarios/campaigns/fallback_fire_geometry.yaml).

Reads the campaign's cases.csv and prints one JSON object: per method
(straight single shot, dynamics-aware single shot, receding horizon) the
fraction of cases with closed-loop relief > 0 at 30 s and 60 s (over every
case and over the cases where relief is possible, ``relief_possible_60``),
the fraction above 0.1 m (a gain that is more than the DP settling back
onto the alert pose), the mean relief at 10 / 30 / 60 s, and the targets: receding-horizon relief
> 0 at 60 s in >= 80 % of the possible cases; dynamics-aware single shot
never worse than straight on the mean (at 30 and 60 s). Writes the plot
(``--plot``, default docs/fallback_study.png).

    semantic-lookout campaign scenarios/campaigns/fallback_fire_geometry.yaml --out out/fire_study
    python benchmarks/bench_fallback_study.py out/fire_study [--plot docs/fallback_study.png]

Without a folder the campaign is run first (through the Python API of
:mod:`hil.studies.campaign`, into out/fire_study; about 20 min on 2 cores; a rerun
resumes).
"""
from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import numpy as np

METHODS = ("straight", "dynamics", "replan")
LABELS = {"straight": "single shot, straight (paper)", "dynamics": "single shot, dynamics-aware",
          "replan": "receding horizon"}


def _f(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return float("nan")


def summarise(rows) -> dict:
    ok = [r for r in rows if r["status"] == "ok"]
    poss = np.array([str(r["relief_possible_60"]).lower() == "true" for r in ok])
    out = {"cases": len(rows), "ok": len(ok), "possible_60": int(poss.sum()), "methods": {}}
    for m in METHODS:
        rel = {h: np.array([_f(r[f"relief_{h}_{m}"]) for r in ok]) for h in (10, 30, 60)}
        if not all(np.isfinite(v).all() for v in rel.values()):
            continue
        out["methods"][m] = {
            "fraction_positive_30": float(np.mean(rel[30] > 0)), "fraction_positive_60": float(np.mean(rel[60] > 0)),
            "fraction_positive_60_of_possible": float(np.mean(rel[60][poss] > 0)) if poss.any() else None,
            "fraction_above_0_1_m_60": float(np.mean(rel[60] > 0.1)),
            "fraction_above_0_1_m_60_of_possible": float(np.mean(rel[60][poss] > 0.1)) if poss.any() else None,
            "mean_relief_10_m": float(rel[10].mean()), "mean_relief_30_m": float(rel[30].mean()),
            "mean_relief_60_m": float(rel[60].mean()), "min_relief_60_m": float(rel[60].min()),
            "min_distance_mean_m": float(np.mean([_f(r[f"min_distance_{m}"]) for r in ok]))}
    ms = out["methods"]
    if "replan" in ms:
        f = ms["replan"]["fraction_positive_60_of_possible"]
        out["target_replan_positive_60_of_possible_ge_0_8"] = None if f is None else bool(f >= 0.8)
    if "dynamics" in ms and "straight" in ms:
        out["target_dynamics_mean_ge_straight"] = bool(
            ms["dynamics"]["mean_relief_30_m"] >= ms["straight"]["mean_relief_30_m"]
            and ms["dynamics"]["mean_relief_60_m"] >= ms["straight"]["mean_relief_60_m"])
    pr = np.array([_f(r.get("prediction_rms_m_dynamics")) for r in ok])
    if np.isfinite(pr).any():
        out["prediction_rms_m_dynamics"] = {"mean": float(np.nanmean(pr)), "max": float(np.nanmax(pr)),
                                            "target_max_1_0": bool(np.nanmax(pr) <= 1.0)}
    return out


def plot(rows, summary, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in rows if r["status"] == "ok"]
    ms = [m for m in METHODS if m in summary["methods"]]
    fig, axes = plt.subplots(1, 3, figsize=(14.5, 4.3))
    ax = axes[0]
    x = np.arange(len(ms))
    for j, (h, key) in enumerate(((30, "fraction_positive_30"), (60, "fraction_positive_60"),
                                  ("60 | possible", "fraction_positive_60_of_possible"))):
        vals = [summary["methods"][m][key] or 0.0 for m in ms]
        ax.bar(x + (j - 1) * 0.27, vals, 0.27, label=f"relief > 0 at {h} s" if isinstance(h, int)
               else "relief > 0 at 60 s, where possible")
    ax.axhline(0.8, color="0.3", ls=":", lw=0.9)
    ax.set_xticks(x, [LABELS[m].replace(", ", ",\n") for m in ms], fontsize=7.5)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("fraction of cases")
    ax.set_title(f"{summary['ok']} geometries ({summary['possible_60']} with relief possible by 60 s)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    ax = axes[1]
    for m in ms:
        ax.scatter([_f(r["hazard_bearing_deg"]) for r in ok], [_f(r[f"relief_60_{m}"]) for r in ok], s=16,
                   alpha=0.8, label=LABELS[m])
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("fire bearing at the alert [deg] (+ starboard)")
    ax.set_ylabel("closed-loop relief at 60 s [m]")
    ax.legend(fontsize=7)
    ax = axes[2]
    for m in ms:
        ax.scatter([_f(r["latency_s"]) for r in ok], [_f(r[f"relief_60_{m}"]) for r in ok], s=16, alpha=0.8,
                   label=LABELS[m])
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("decision latency [s]")
    ax.set_ylabel("closed-loop relief at 60 s [m]")
    for a in axes:
        a.grid(True, alpha=0.3)
    fig.suptitle("Fire-geometry study: closed-loop relief of the fallback (oracle deciding)", fontsize=10)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("campaign_out", type=Path, nargs="?", default=None,
                    help="the campaign's --out folder (with cases.csv); default: run it into out/fire_study")
    ap.add_argument("--plot", type=Path, default=Path(__file__).resolve().parents[1] / "docs" / "fallback_study.png")
    args = ap.parse_args()
    if args.campaign_out is None:
        from hil.studies.campaign import load_campaign, run_campaign
        root = Path(__file__).resolve().parents[1]
        args.campaign_out = root / "out" / "fire_study"
        run_campaign(load_campaign(root / "scenarios" / "campaigns" / "fallback_fire_geometry.yaml"),
                     args.campaign_out, progress=False)
    rows = list(csv.DictReader(open(args.campaign_out / "cases.csv")))
    s = summarise(rows)
    plot(rows, s, args.plot)
    s["plot"] = str(args.plot)
    print(json.dumps(s))


if __name__ == "__main__":
    main()
