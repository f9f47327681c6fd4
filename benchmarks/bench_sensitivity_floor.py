"""The campaign report's first-order index on a key without effect: the old binned S1, the new one and its
permutation noise floor, over random designs (prints one JSON object).

    .venv/bin/python benchmarks/bench_sensitivity_floor.py --trials 200

For each n: ``s1_old`` (up to 8 quantile bins, or one group per value when 8 or fewer, as before round 3),
``s1_new`` (bins of about 4 cases), ``floor`` (the 95th percentile over 200 shuffles), the share of trials in
which the key without effect is above its floor (``false_alarm``, about 5 % by construction) and, for a key
that explains most of the variance, the share in which it is above its floor (``power``).
"""
from __future__ import annotations

import argparse
import json

import numpy as np

from hil.studies.campaign.report import first_order_share, noise_floor


def old_s1(x, y) -> float:
    uniq = np.unique(x)
    if len(uniq) <= 8:
        codes = np.searchsorted(uniq, x)
    else:
        edges = np.unique(np.quantile(x, np.linspace(0, 1, 9)))
        codes = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, len(edges) - 2)
    means = np.array([y[codes == c].mean() for c in codes])
    return float(np.clip(means.var() / y.var(), 0, 1))


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--trials", type=int, default=200)
    args = ap.parse_args()
    out = {}
    for n in (8, 16, 32, 64, 256):
        rng = np.random.default_rng(n)
        rows = {"s1_old": [], "s1_new": [], "floor": [], "false_alarm": [], "power": []}
        for t in range(args.trials):
            x, z = rng.random(n), rng.random(n)
            y = 2.0 * z + 0.3 * rng.standard_normal(n)
            s_new = first_order_share(list(x), y, "x")
            f = noise_floor(list(x), y, "x", seed=t)
            rows["s1_old"].append(old_s1(x, y))
            rows["s1_new"].append(s_new)
            rows["floor"].append(f)
            rows["false_alarm"].append(s_new > f)
            rows["power"].append(first_order_share(list(z), y, "z") > noise_floor(list(z), y, "z", seed=t))
        out[str(n)] = {k: round(float(np.mean(v)), 3) for k, v in rows.items()}
    print(json.dumps({"trials": args.trials, "no_effect_key": out}, indent=1))


if __name__ == "__main__":
    main()
