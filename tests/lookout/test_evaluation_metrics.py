"""Consensus, Wilson and t intervals, alignment and risk relief against hand-worked cases."""
import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from lookout.evaluation import (RaterSheet, alignment_table, consensus, mean_ci, pareto_front, relief_curve,
                                summarise_relief, wilson_interval)
from lookout.risk import anomaly_speed_m_s

from evaluation_fixtures import candidate_set


def sheets(*pairs):
    return [RaterSheet(frozenset(a), b) for a, b in pairs]


# ----------------------------------------------------------------------------- consensus

def test_consensus_five_raters_threshold_exactly_met():
    # shares: 0 -> 4/5 (r4's "none acceptable" counts), 2 -> 3/5, 3 -> 3/5 (0.6 sits on the threshold)
    # votes: 0 -> 2, 2 -> 2, 3 -> 1; theta = max(ceil(2/2), ceil(5/4)) = 2
    c = consensus(sheets(({0, 2}, 2), ({2, 3}, 2), ({0, 2, 3}, 3), (set(), 0), ({0, 3}, 0)))
    assert c.accept == (0, 2, 3)
    assert c.theta == 2
    assert c.best == (0, 2)
    assert c.accept_share[0] == pytest.approx(0.8)


def test_consensus_cap_three_with_tie_breaks():
    # 12 raters, 3 best votes each for 1, 2, 3, 4 -> theta = max(2, 3) = 3, all four qualify;
    # acceptance: 1 -> 12, 2 -> 8, 3 -> 10, 4 -> 10; rank 1, then 3 and 4 (tie -> smaller id), 2 dropped
    raters = []
    for r in range(12):
        acc = {1}
        if r < 8:
            acc.add(2)
        if r < 10:
            acc.add(3)
        if r >= 2:
            acc.add(4)
        raters.append((acc, 1 + r // 3))
    c = consensus(sheets(*raters))
    assert c.accept == (1, 2, 3, 4)
    assert c.best_ranked == (1, 3, 4)
    assert c.best == (1, 3, 4)


def test_consensus_best_must_be_acceptable():
    # 5 raters: 5 gets 3 best votes but only 2/5 acceptance -> not in ACCEPT, so not BEST
    c = consensus(sheets(({5}, 5), ({5, 0}, 5), ({0}, 5), ({0}, 0), ({0}, 0)))
    assert c.accept == (0,)
    assert c.best == (0,)


def test_consensus_quarter_of_raters_floor():
    # 11 raters: votes 1 -> 6, 0 -> 3, 2 -> 2; theta = max(ceil(3), ceil(2.75)) = 3
    raters = [({0, 1, 2}, 1)] * 6 + [({0, 1, 2}, 0)] * 3 + [({0, 1, 2}, 2)] * 2
    c = consensus(sheets(*raters))
    assert c.theta == 3
    assert c.best == (0, 1)


def test_consensus_all_none_acceptable_is_station_keeping():
    c = consensus(sheets((set(), 0), (set(), 0), (set(), 0)))
    assert c.accept == (0,) and c.best == (0,)


def test_consensus_needs_a_rater():
    with pytest.raises(ValueError):
        consensus([])


# ----------------------------------------------------------------------------- intervals

@pytest.mark.parametrize("k, n, low, high", [
    (27, 40, 0.52018, 0.79915),   # paper: 0.68 [0.52, 0.80]
    (18, 40, 0.30705, 0.60171),   # paper: 0.45 [0.31, 0.60]
    (5, 40, 0.05460, 0.26112),    # paper: 0.13 [0.05, 0.26]
    (0, 10, 0.0, 0.27753),
    (10, 10, 0.72247, 1.0),
])
def test_wilson_hand_worked(k, n, low, high):
    p, lo, hi = wilson_interval(k, n)
    assert p == pytest.approx(k / n)
    assert lo == pytest.approx(low, abs=5e-5)
    assert hi == pytest.approx(high, abs=5e-5)


def test_wilson_formula_by_hand():
    # k = 3, n = 8, z = 1.959964: centre = (0.375 + z^2/16) / (1 + z^2/8)
    z = 1.959963984540054
    p = 3 / 8
    centre = (p + z * z / 16) / (1 + z * z / 8)
    half = z / (1 + z * z / 8) * math.sqrt(p * (1 - p) / 8 + z * z / 256)
    _, lo, hi = wilson_interval(3, 8)
    assert_allclose([lo, hi], [centre - half, centre + half], rtol=1e-12)


def test_wilson_rejects_bad_counts():
    with pytest.raises(ValueError):
        wilson_interval(5, 4)
    assert all(math.isnan(v) for v in wilson_interval(0, 0))


def test_mean_ci_t_interval():
    # x = 1..5: mean 3, s = sqrt(2.5), t_{0.975,4} = 2.776445
    ci = mean_ci([1, 2, 3, 4, 5])
    half = 2.7764451051977987 * math.sqrt(2.5) / math.sqrt(5)
    assert ci.mean == pytest.approx(3.0)
    assert ci.low == pytest.approx(3.0 - half, rel=1e-9)
    assert ci.high == pytest.approx(3.0 + half, rel=1e-9)
    assert ci.median == 3.0
    one = mean_ci([2.5])
    assert (one.low, one.high) == (2.5, 2.5)
    assert math.isnan(mean_ci([]).mean)


def test_pareto_front():
    # (latency, score): b dominates c; a and b and d are on the front
    lat = [0.0, 5.0, 6.0, 20.0, float("nan")]
    score = [0.4, 0.6, 0.5, 0.8, 1.0]
    assert pareto_front(lat, score) == [0, 1, 3]


# ----------------------------------------------------------------------------- alignment

class _S:
    def __init__(self, sid, cat, c):
        self.scene_id, self.category, self.consensus = sid, cat, c


def test_alignment_table_counts_and_intervals():
    from lookout.evaluation import Category

    c_a = consensus(sheets(({0, 1}, 1), ({0, 1}, 1), ({0, 1}, 1)))    # ACCEPT {0,1}, BEST {1}
    c_b = consensus(sheets(({2}, 2), ({2}, 2), ({2, 1}, 2)))           # ACCEPT {2}, BEST {2}
    scenes = [_S("a", Category.FIRE, c_a), _S("b", Category.MOB, c_b)]
    choices = {"m": {"a": (0, 1.0), "b": (2, 3.0)}}
    rows = alignment_table(scenes, choices, ["m"])
    assert [(r.category, r.n, r.accept_hits, r.best_hits) for r in rows] == [
        ("all", 2, 2, 1), ("fire", 1, 1, 0), ("mob", 1, 1, 1)]
    assert rows[0].accept_at_1 == 1.0 and rows[0].best_at_1 == 0.5
    assert rows[0].best_low == pytest.approx(wilson_interval(1, 2)[1])
    assert rows[0].latency_mean_s == pytest.approx(2.0)


# ----------------------------------------------------------------------------- risk relief

def test_risk_relief_closed_form_abeam_hazard():
    # move straight ahead 20 m from the anchor (4, 0); hazard 10 m abeam of the anchor at (4, 10):
    # Delta d(t) = sqrt((U t)^2 + 10^2) - 10 until the endpoint (t = 20/U), then sqrt(20^2 + 10^2) - 10
    U = anomaly_speed_m_s()
    cs = candidate_set([(24.0, 0.0)])
    t = np.array([0.0, 10.0, 30.0, 60.0])
    d = relief_curve(cs, 1, (4.0, 10.0), t)
    travelled = np.minimum(U * t, 20.0)
    assert_allclose(d, np.hypot(travelled, 10.0) - 10.0, atol=1e-9)
    assert d[-1] == pytest.approx(math.sqrt(500.0) - 10.0, abs=1e-9)
    assert U == pytest.approx(0.5144, abs=1e-3)


def test_risk_relief_summary_head_on_and_station():
    # hazard dead ahead at (40, 0): going straight at it shrinks the distance by U t (stops after 20 m);
    # station keeping is 0 at every horizon
    U = anomaly_speed_m_s()
    cs = candidate_set([(24.0, 0.0)])
    s = summarise_relief("fwd", [("x", cs, 1, np.array([40.0, 0.0])), ("y", cs, 1, np.array([4.0, 30.0]))])
    head_on = -np.minimum(U * np.array([10.0, 30.0, 60.0]), 20.0)
    abeam = np.hypot(np.minimum(U * np.array([10.0, 30.0, 60.0]), 20.0), 30.0) - 30.0
    assert_allclose(s.min_m, head_on, atol=1e-9)
    assert_allclose(s.max_m, abeam, atol=1e-9)
    assert_allclose(s.mean_m, (head_on + abeam) / 2, atol=1e-9)
    st = summarise_relief("keep-station", [("x", cs, 0, np.array([40.0, 0.0]))])
    assert_allclose(st.mean_m, 0.0, atol=1e-12)
    assert_allclose(st.curve_max_m, 0.0, atol=1e-12)
    assert summarise_relief("none", []).n == 0


# ----------------------------------------------------------------------------- judge replies

def test_parse_judgement_strict_grades():
    from lookout.evaluation import parse_judgement

    ok = parse_judgement('{"hazard_score": 1, "implication_score": 0.25, "action_score": "0.75", "notes": "x"}')
    assert ok.valid and ok.awareness == pytest.approx(0.5 + 0.0625 + 0.1875)
    fenced = parse_judgement('Here:\n```json\n{"hazard_score": 0, "implication_score": 0, "action_score": 0.5}\n```')
    assert fenced.valid and fenced.awareness == pytest.approx(0.125)
    assert not parse_judgement('{"hazard_score": 0.6, "implication_score": 1, "action_score": 1}').valid
    assert not parse_judgement('{"hazard_score": 1, "implication_score": 1}').valid
    assert not parse_judgement('{"hazard_score": true, "implication_score": 1, "action_score": 1}').valid
    assert not parse_judgement("great job").valid and not parse_judgement("").valid


def test_judge_prompt_is_versioned_data():
    from lookout.evaluation import load_judge_prompt

    p = load_judge_prompt()
    assert p.id == "judge.v1" and len(p.sha256) == 64
    msgs = p.messages("POLICY TEXT", "a fire", "", "move away")
    assert msgs[0]["role"] == "system" and "hazard_score" in msgs[0]["content"]
    user = msgs[1]["content"]
    assert "POLICY TEXT" in user and "see: a fire" in user and "implications: (empty)" in user
    assert "{policy}" not in user
