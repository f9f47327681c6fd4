"""The campaign report's statistics: the noise floor beside every index, seed keys as labels, pass shares
over all cases."""
from __future__ import annotations

import math

import numpy as np

from hil.studies.campaign.report import first_order_share, is_seed_key, noise_floor, sensitivity, write_report
from hil.studies.campaign.spec import CampaignSpec


def _rows(n=16, seed=0):
    rng = np.random.default_rng(seed)
    rows = []
    for i in range(n):
        z, x = float(rng.random()), float(rng.random())
        rows.append({"case_id": f"c{i}", "gain": z, "noise_key": x, "seed": i + 1, "status": "ok",
                     "y": 3.0 * z + 0.1 * float(rng.standard_normal()), "held": z < 0.7})
    return rows


def test_key_without_effect_is_below_its_floor_and_the_real_one_above():
    rows = _rows(16)
    ranked = {k: (s, f, r) for k, s, f, r in sensitivity(rows, ["gain", "noise_key", "seed"], "y")}
    s, f, _ = ranked["gain"]
    assert s > f and s > 0.8
    s, f, _ = ranked["noise_key"]
    assert 0 < s <= f                      # biased above 0, but not above what chance gives
    assert sensitivity(rows, ["noise_key", "gain"], "y")[0][0] == "gain"
    # a seed is a label: no rank correlation, grouped by value (16 groups of one: S1 = 1 = its floor)
    s, f, r = ranked["seed"]
    assert math.isnan(r) and s == 1.0 and f == 1.0
    assert is_seed_key("seed") and is_seed_key("wind.gust.seed") and is_seed_key("noise_seed")
    assert not is_seed_key("seeding_rate")


def test_eight_cases_no_longer_give_one_for_every_key():
    rng = np.random.default_rng(5)
    x, y = list(rng.random(8)), rng.random(8)
    assert first_order_share(x, y, "x") < 0.6          # 2 bins of 4, not 8 groups of 1
    assert 0.0 < noise_floor(x, y, "x") < 1.0            # what chance gives 2 groups of 4


def test_report_prints_floors_and_pass_shares_over_all_cases(tmp_path):
    rows = _rows(12)
    rows[0].update(status="failed", error="boom", y=None, held=None)
    rows[1].update(status="timeout", error="over the case time limit of 1 s", y=None, held=None)
    spec = CampaignSpec.build(name="r", base={"x": 1}, runner="simulate",
                              vary={"gain": [0.1, 0.2], "noise_key": [1, 2], "seed": [1, 2, 3]})
    write_report(tmp_path, spec, rows, ["y", "held"], {"scheduler": "in-process", "workers": 1})
    text = (tmp_path / "report.md").read_text()
    ok_held = sum(1 for r in rows if r["status"] == "ok" and r["held"])
    assert f"| `held` | {ok_held} | {10 - ok_held} | 2 | {ok_held / 12:.0%} | {ok_held / 10:.0%} |" in text
    assert "noise floor" in text and "/ " in text
    line = next(ln for ln in text.splitlines() if ln.startswith("| `y` |") and "(" in ln)
    assert line.index("`gain`") < line.index("`noise_key`") and "noise" in line.split("`noise_key`")[1]
