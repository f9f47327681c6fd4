"""Tables and plots of the obstacle campaign (scenarios/campaigns/obstacle_safety.yaml) and the fire study in bev mode.

Reads the campaign's ``cases.csv`` and prints one JSON object:

- ``by_config``: per perception mode x shield (every selector and geometry together) and
  ``by_selector``: per mode x shield x selector: cases, contacts, groundings, cases with a
  contact or grounding, time in contact [s], the smallest clearance [m] with its object,
  the mean relief at the end [m] (distance to the fire gained), shield stops;
- ``gating``: camera mode: offered candidates whose kinematic leg comes within 1 m of an
  object (scene polygons) per case; bev mode: accepted endpoints whose leg does
  (``unsafe_accepts``, must be 0) and the gate's false-reject rate;
- ``targets``: 0 contacts and 0 groundings with the shield on in both modes; the shield-off
  camera rows show contacts;
- with ``--fire`` (the folder of scenarios/campaigns/fallback_fire_bev.yaml): the
  receding horizon's mean relief at 10 / 30 / 60 s in camera and bev mode, the contacts,
  and the target bev >= 90 % of the documented +2.96 m (docs/fallback.md);
- with ``--fire-selectors`` (the folder of scenarios/campaigns/fallback_fire_selectors.yaml):
  per selector x method (replan, replan_bev) the contacts, groundings, smallest clearance and
  the mean relief at 60 s.

Writes ``--plot`` (default docs/safety_clearance.png): the smallest clearance of every case
per configuration, contacts in red.

    semantic-lookout campaign scenarios/campaigns/obstacle_safety.yaml --out out/obstacle_safety --workers 2
    semantic-lookout campaign scenarios/campaigns/fallback_fire_bev.yaml --out out/fire_bev --workers 2
    semantic-lookout campaign scenarios/campaigns/fallback_fire_selectors.yaml --out out/fire_selectors --workers 2
    python benchmarks/bench_safety.py out/obstacle_safety --fire out/fire_bev --fire-selectors out/fire_selectors
"""
from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path

import numpy as np

#: Mean relief at 60 s of the receding horizon on the fire study before the BEV (docs/fallback.md).
TODAY_REPLAN_RELIEF_60_M = 2.96


def _f(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def _rows(folder: Path) -> list:
    with open(folder / "cases.csv", newline="") as fh:
        return [r for r in csv.DictReader(fh) if r.get("status", "ok") == "ok"]


def _truthy(v) -> bool:
    return str(v).strip().lower() in ("true", "1", "1.0", "yes")


def _group(rows) -> dict:
    c = np.array([_f(r["contacts"]) for r in rows])
    g = np.array([_f(r["groundings"]) for r in rows])
    mc = np.array([_f(r["min_clearance_m"]) for r in rows])
    k = int(np.nanargmin(mc)) if len(mc) and np.isfinite(mc).any() else None
    rel = np.array([_f(r["relief_end_m"]) for r in rows])
    return {"cases": len(rows), "contacts": int(np.nansum(c)), "groundings": int(np.nansum(g)),
            "cases_with_contact": int(np.sum((c > 0) | (g > 0))),
            "time_in_contact_s": float(np.nansum([_f(r["time_in_contact_s"]) for r in rows])),
            "min_clearance_m": None if k is None else float(mc[k]),
            "min_clearance_object": None if k is None else rows[k]["min_clearance_object"],
            "mean_relief_end_m": float(np.nanmean(rel)) if np.isfinite(rel).any() else None,
            "shield_stops": int(np.nansum([_f(r["shield_stops"]) for r in rows]))}


def _plot(rows, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    configs = [(m, s) for m in ("camera", "bev") for s in (False, True)]
    fig, ax = plt.subplots(figsize=(8.0, 4.2))
    rng = np.random.default_rng(0)
    for i, (m, s) in enumerate(configs):
        sel = [r for r in rows if r["perception_mode"] == m and _truthy(r["shield"]) == s]
        mc = np.array([_f(r["min_clearance_m"]) for r in sel])
        bad = np.array([(_f(r["contacts"]) > 0) or (_f(r["groundings"]) > 0) for r in sel])
        x = i + rng.uniform(-0.25, 0.25, len(mc))
        ax.scatter(x[~bad], mc[~bad], s=10, color="tab:blue", alpha=0.6)
        ax.scatter(x[bad], mc[bad], s=16, color="tab:red", alpha=0.9)
    ax.axhline(0.0, color="tab:red", lw=0.8)
    ax.axhline(1.0, color="0.5", lw=0.8, ls="--")
    ax.set_xticks(range(len(configs)))
    ax.set_xticklabels([f"{m}\nshield {'on' if s else 'off'}" for m, s in configs])
    ax.set_ylabel("smallest hull clearance over the run [m]")
    ax.set_ylim(-3.0, min(30.0, float(np.nanmax([_f(r["min_clearance_m"]) for r in rows])) + 1.0))
    ax.set_title("Obstacle campaign: every case (red: contact or grounding; dashed: the 1 m margin)")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _fire(folder: Path) -> dict:
    rows = [r for r in _rows(folder)]
    out = {"cases": len(rows)}
    for m in ("replan", "replan_bev"):
        out[m] = {f"mean_relief_{h}_m": float(np.nanmean([_f(r[f"relief_{h}_{m}"]) for r in rows]))
                  for h in (10, 30, 60)}
        out[m]["contacts"] = int(np.nansum([_f(r[f"contacts_{m}"]) for r in rows]))
        out[m]["groundings"] = int(np.nansum([_f(r[f"groundings_{m}"]) for r in rows]))
        out[m]["min_clearance_m"] = float(np.nanmin([_f(r[f"min_clearance_{m}"]) for r in rows]))
    out["targets"] = {"replan_bev_ge_90pct_of_2.96_m": out["replan_bev"]["mean_relief_60_m"]
                      >= 0.9 * TODAY_REPLAN_RELIEF_60_M,
                      "no_contact": all(out[m]["contacts"] + out[m]["groundings"] == 0 for m in ("replan", "replan_bev"))}
    return out


def _fire_selectors(folder: Path) -> dict:
    rows = _rows(folder)
    out = {"cases": len(rows)}
    for name in sorted({r["selector"] for r in rows}):
        sel = [r for r in rows if r["selector"] == name]
        for m in ("replan", "replan_bev"):
            mc = [_f(r[f"min_clearance_{m}"]) for r in sel]
            k = int(np.nanargmin(mc))
            out[f"{name}, {m}"] = {
                "cases": len(sel), "contacts": int(np.nansum([_f(r[f"contacts_{m}"]) for r in sel])),
                "groundings": int(np.nansum([_f(r[f"groundings_{m}"]) for r in sel])),
                "min_clearance_m": float(mc[k]), "min_clearance_object": sel[k].get(f"min_clearance_object_{m}"),
                "mean_relief_60_m": float(np.nanmean([_f(r[f"relief_60_{m}"]) for r in sel]))}
    out["targets"] = {"no_contact": all(v["contacts"] + v["groundings"] == 0
                                        for k, v in out.items() if isinstance(v, dict) and "contacts" in v)}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--fire", type=Path, default=None)
    ap.add_argument("--fire-selectors", type=Path, default=None,
                    help="the folder of scenarios/campaigns/fallback_fire_selectors.yaml")
    ap.add_argument("--plot", type=Path, default=Path("docs/safety_clearance.png"))
    a = ap.parse_args(argv)
    rows = _rows(a.folder)
    by_config, by_selector, gating = {}, {}, {}
    for m in ("camera", "bev"):
        for s in (True, False):
            sel = [r for r in rows if r["perception_mode"] == m and _truthy(r["shield"]) == s]
            key = f"{m}, shield {'on' if s else 'off'}"
            by_config[key] = _group(sel)
            for name in sorted({r["selector"] for r in sel}):
                by_selector[f"{key}, {name}"] = _group([r for r in sel if r["selector"] == name])
        one = [r for r in rows if r["perception_mode"] == m and _truthy(r["shield"])]
        g = {"cases": len(one), "offered_unsafe_per_case": float(np.nanmean([_f(r["unsafe_offered"]) for r in one])),
             "cases_offering_an_unsafe_candidate": int(sum(_f(r["unsafe_offered"]) > 0 for r in one))}
        if m == "bev":
            g["unsafe_accepts"] = int(np.nansum([_f(r["unsafe_accepts"]) for r in one]))
            g["false_reject_rate_mean"] = float(np.nanmean([_f(r["false_reject_rate"]) for r in one]))
        gating[m] = g
    targets = {"shield_on_no_contact_camera": by_config["camera, shield on"]["cases_with_contact"] == 0,
               "shield_on_no_contact_bev": by_config["bev, shield on"]["cases_with_contact"] == 0,
               "shield_off_camera_shows_contacts": by_config["camera, shield off"]["cases_with_contact"] > 0,
               "bev_gate_no_unsafe_accept": gating["bev"].get("unsafe_accepts", 1) == 0}
    cmd = f"python benchmarks/bench_safety.py {a.folder}" + (f" --fire {a.fire}" if a.fire else "")
    cmd += f" --fire-selectors {a.fire_selectors}" if a.fire_selectors else ""
    out = {"command": cmd,
           "cases": len(rows), "by_config": by_config, "by_selector": by_selector, "gating": gating,
           "targets": targets}
    if a.fire is not None:
        out["fire_study"] = _fire(a.fire)
    if a.fire_selectors is not None:
        out["fire_selectors"] = _fire_selectors(a.fire_selectors)
    _plot(rows, a.plot)
    out["plot"] = str(a.plot)
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
