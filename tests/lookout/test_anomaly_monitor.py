"""Score and threshold logic (deterministic embeddings) and the monitor on held-out captions (real embedder)."""
from __future__ import annotations

import numpy as np
import pytest

from anomaly_fixtures import caption_embeddings, minilm, split  # noqa: F401
from lookout.anomaly import (ANOMALOUS_CAPTIONS, NOMINAL_CAPTIONS, AnomalyMonitor, HashingEmbedder, NominalCache,
                             anomaly_scores, calibrate, leave_one_out_scores, quantile_threshold, read_captions)
from vessel_model.config import ConfigError


def brute_force_quantile(scores, alpha):
    s = np.sort(scores)
    for q in s:   # the infimum is attained at an order statistic
        if np.mean(scores <= q) >= alpha:
            return q
    raise AssertionError


@pytest.mark.parametrize("n", [1, 2, 10, 19, 20, 21, 100, 200, 364])
@pytest.mark.parametrize("alpha", [0.5, 0.9, 0.95, 0.99, 1.0])
def test_quantile_is_the_infimum(n, alpha, rng):
    scores = rng.random(n)
    assert quantile_threshold(scores, alpha) == brute_force_quantile(scores, alpha)


def test_quantile_exact_at_decimal_alpha():
    scores = np.arange(200) / 200.0          # share(<= s_k) = (k + 1) / 200
    assert quantile_threshold(scores, 0.95) == scores[189]   # 190 / 200 = 0.95 exactly
    assert quantile_threshold(np.arange(20.0), 0.95) == 18.0
    with pytest.raises(ValueError):
        quantile_threshold([], 0.95)
    with pytest.raises(ValueError):
        quantile_threshold([1.0], 0.0)


def test_scores_closed_form():
    cache = np.eye(3)
    q = np.array([[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [-1.0, -1.0, -1.0]])
    np.testing.assert_allclose(anomaly_scores(q, cache), [0.0, 1 - 1 / np.sqrt(2), 1 + 1 / np.sqrt(3)], atol=1e-12)
    # leave-one-out: two copies of e1 score 0, e2 and e3 are orthogonal to everything else
    c = np.array([[1.0, 0, 0], [2.0, 0, 0], [0, 1.0, 0], [0, 0, 3.0]])
    np.testing.assert_allclose(leave_one_out_scores(c), [0.0, 0.0, 1.0, 1.0], atol=1e-12)
    with pytest.raises(ValueError):
        leave_one_out_scores(c[:1])
    with pytest.raises(ValueError):
        anomaly_scores(np.ones((1, 2)), cache)


def test_calibrate_and_monitor_with_deterministic_embedder(tmp_path):
    emb = HashingEmbedder(512)
    nominal = read_captions(NOMINAL_CAPTIONS)
    cache = calibrate(nominal, emb, alpha=0.95)
    assert cache.threshold == quantile_threshold(leave_one_out_scores(emb.embed(nominal)), 0.95)
    assert np.mean(cache.loo_scores <= cache.threshold) >= 0.95
    mon = AnomalyMonitor(cache, emb)
    r = mon.score(nominal[7])
    assert r.score == pytest.approx(0.0, abs=1e-6) and not r.anomalous and r.nearest == nominal[7]
    r = mon.score("zebra giraffe xylophone quantum")
    assert r.anomalous and r.score > cache.threshold
    assert set(r.to_dict()) == {"caption", "score", "threshold", "anomalous"}
    # the block form holds its last output between captions
    out = mon.step(0.0, 0.1, {"caption": "zebra giraffe xylophone quantum"})
    assert out["anomalous"] and mon.step(0.1, 0.1, {"caption": None}) == out
    # cache round trip, no pickles
    path = cache.save(tmp_path / "cache.npz")
    back = NominalCache.load(path)
    assert back.threshold == cache.threshold and back.captions == cache.captions
    np.testing.assert_array_equal(back.embeddings, cache.embeddings)
    with pytest.raises(ValueError, match="recalibrate"):
        AnomalyMonitor(back, HashingEmbedder(256))
    with pytest.raises(ConfigError):
        NominalCache.load(tmp_path / "missing.npz")


def test_caption_files_ship_enough_data():
    nominal, anomalous = read_captions(NOMINAL_CAPTIONS), read_captions(ANOMALOUS_CAPTIONS)
    assert len(nominal) >= 200 and len(set(nominal)) == len(nominal)
    assert len(anomalous) >= 20 and not set(nominal) & set(anomalous)


def test_threshold_separates_held_out_captions(caption_embeddings):
    nom, e_nom, _, e_anom = caption_embeddings
    fprs, tprs = [], []
    for seed in range(3):
        cal, held = split(len(nom), 350, seed)
        tau = quantile_threshold(leave_one_out_scores(e_nom[cal]), 0.95)
        s_held = anomaly_scores(e_nom[held], e_nom[cal])
        s_anom = anomaly_scores(e_anom, e_nom[cal])
        auc = np.mean(s_anom[:, None] > s_held[None, :])
        assert auc >= 0.9
        fprs.append(np.mean(s_held > tau))
        tprs.append(np.mean(s_anom > tau))
    assert np.mean(fprs) <= 0.15      # about 1 - alpha on held-out nominal captions
    assert np.mean(tprs) >= 0.7


def test_monitor_with_real_embedder(minilm):
    nominal = read_captions(NOMINAL_CAPTIONS)[:60]
    mon = AnomalyMonitor(calibrate(nominal, minilm), minilm)
    fire = mon.score("Flames and thick black smoke pour from a burning boat right in front of us.")
    calm = mon.score(nominal[3])
    assert fire.anomalous and fire.score > calm.score
    assert not calm.anomalous
