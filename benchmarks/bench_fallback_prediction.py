"""Predicted vs closed-loop track of fallbacks (the reduced model of hil.supervisor.predict); its fit.

Ground truth: :func:`hil.fallback.execute.run_fallback` (the full closed loop)
for station keeping and eight straight legs (-35, -10, 20, 35 deg; 12 and
30 m from the bow anchor) from 1, 1.5 and 2 kn with decision latencies of
2, 8 and 30 s (81 runs). Prediction: the reduced model from the same start
(hold for the latency, then the leg). Error: position of the vessel reference
point over the execution (the alert to latency + 60 s). Prints one JSON
object with the RMS per run (mean, worst, 90th percentile; target: every run
<= 1.0 m); ``--fit`` refits the parameters by least squares first and prints
them (paste them into hil.supervisor.predict.ReducedModel).

    python benchmarks/bench_fallback_prediction.py [--fit] [--cache /tmp/fallback_gt.npy]
"""
from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

import numpy as np

LEGS = [(a, L) for a in (-35.0, -10.0, 20.0, 35.0) for L in (12.0, 30.0)]
SPEEDS = (0.51, 0.77, 1.03)
LATENCIES = (2.0, 8.0, 30.0)
ANCHOR = (4.0, 0.0)
NAMES = ("t_hold_s", "a_hold_m_s2", "k_hold_per_s", "t_path_s", "a_path_m_s2", "k_end_per_s")


def ground_truth(cache: Path | None):
    if cache is not None and cache.is_file():
        return list(np.load(cache, allow_pickle=True))
    from hil.fallback.execute import run_fallback
    from lookout.candidate_set import Candidate, CandidateSet
    a = np.asarray(ANCHOR)
    ends = [a + L * np.array([math.cos(math.radians(b)), math.sin(math.radians(b))]) for b, L in LEGS]
    cs = CandidateSet(candidates=tuple(
        Candidate(id=i, endpoint_body_m=e, endpoint_px=np.zeros(2),
                  polyline_body_m=a + np.linspace(0, 1, 24)[:, None] * (e - a), polyline_px=np.zeros((24, 2)),
                  min_clearance_px=60.0) for i, e in enumerate(ends, start=1)), image_size=(160, 90))
    out = []
    for u0 in SPEEDS:
        for lat in LATENCIES:
            for cid in range(len(ends) + 1):
                r = run_fallback(cs, cid, (30.0, 30.0), initial_speed_m_s=u0, latency_s=lat, horizon_s=lat + 62.0)
                out.append({"u0": u0, "lat": lat, "end": a if cid == 0 else ends[cid - 1], "t": r.t_s,
                            "xy": r.track_body()})
    if cache is not None:
        np.save(cache, np.array(out, dtype=object), allow_pickle=True)
    return out


def errors(model, g):
    from hil.supervisor.predict import HOLD, PATH, simulate_phase
    u0, lat = g["u0"], g["lat"]
    ta, pa, _, st = simulate_phase(model, np.zeros((1, 2)), np.array([[u0, 0.0]]), np.zeros(1), HOLD, lat,
                                   station=np.zeros((1, 2)), heading=np.zeros(1))
    dur = model.dt_leg_s * math.ceil(62.0 / model.dt_leg_s)
    if np.allclose(g["end"], ANCHOR):
        tb, pb, _, _ = simulate_phase(model, st[0], st[1], st[2], HOLD, dur, station=np.zeros((1, 2)),
                                      heading=np.zeros(1), dt_s=model.dt_leg_s)
    else:
        tb, pb, _, _ = simulate_phase(model, st[0], st[1], st[2], PATH, dur, wa=np.array([ANCHOR]),
                                      wb=np.array([g["end"]]), speed_m_s=0.5144, dt_s=model.dt_leg_s)
    t = np.concatenate([ta, ta[-1] + tb[1:]])
    p = np.concatenate([pa[0], pb[0, 1:]])
    tt = g["t"]
    sel = tt <= lat + 60.0
    px, py = np.interp(tt[sel], t, p[:, 0]), np.interp(tt[sel], t, p[:, 1])
    return np.hypot(px - g["xy"][sel, 0], py - g["xy"][sel, 1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--fit", action="store_true", help="refit the reduced model's parameters first")
    ap.add_argument("--cache", type=Path, default=None, help="ground-truth cache (.npy), written if missing")
    args = ap.parse_args()
    from hil.supervisor.predict import FITTED
    gt = ground_truth(args.cache)
    model = FITTED
    fitted = None
    if args.fit:
        from scipy.optimize import least_squares

        def res(x):
            m = FITTED.replace(**dict(zip(NAMES, x)))
            return np.concatenate([errors(m, g)[::10] for g in gt])
        x0 = [getattr(FITTED, n) for n in NAMES]
        sol = least_squares(res, x0, bounds=([0.2, 0.02, 0.0, 0.3, 0.01, 0.01], [10, 2, 1, 15, 2, 1]),
                            diff_step=1e-2, max_nfev=60)
        fitted = dict(zip(NAMES, [round(float(v), 4) for v in sol.x]))
        model = FITTED.replace(**fitted)
    rms = np.array([float(np.sqrt(np.mean(errors(model, g) ** 2))) for g in gt])
    print(json.dumps({"benchmark": "fallback_prediction", "runs": len(gt), "rms_mean_m": round(float(rms.mean()), 3),
                      "rms_max_m": round(float(rms.max()), 3), "rms_p90_m": round(float(np.percentile(rms, 90)), 3),
                      "target_rms_m": 1.0, "meets_target": bool(rms.max() <= 1.0), "fitted": fitted}))


if __name__ == "__main__":
    main()
