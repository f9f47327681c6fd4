"""The synthetic benchmark (make-dataset), candidate freezing, and a full evaluation on rendered scenes."""
import csv
import json
import shutil

import numpy as np
import pytest

from hil.cli import main
from lookout.evaluation import load_dataset
from lookout.evaluation.synthetic import RATER_SLIP, simulate_raters

from chat_server import ChatServer, selection_json
from evaluation_fixtures import candidate_set

pytestmark = pytest.mark.integration


@pytest.fixture(scope="session")
def synthetic(tmp_path_factory):
    """Four rendered scenes (one per kind) written by the real make-dataset command."""
    out = tmp_path_factory.mktemp("synthetic") / "ds"
    assert main(["make-dataset", "--out", str(out), "--per-category", "1", "--seed", "3"]) == 0
    return out


def test_make_dataset_writes_the_documented_format(synthetic):
    summary = json.loads((synthetic / "dataset.json").read_text())
    assert summary["synthetic"] is True and summary["rater_rule"] == "standoff-30s.v1"
    assert summary["scenes"] == ["fire_000", "flag_000", "mob_000", "sign_000"]
    ds = load_dataset(synthetic)
    assert not ds.skipped and [s.category.value for s in ds.scenes] == ["fire", "flag", "mob", "sign"]
    for s in ds.scenes:
        meta = json.loads((s.path / "meta.json").read_text())
        assert meta["synthetic"] is True and meta["policy"]
        assert len(meta["hazard_body_m"]) == 2 and meta["hazard_body_m"][0] > 4.0   # ahead of the bow
        assert s.candidates.K >= 3 and not s.candidates_generated
        assert len(s.sheets) == 11
        assert (s.path / "overlay.png").is_file() and s.image_size == (1280, 720)


def test_make_dataset_is_seeded(synthetic, tmp_path):
    from lookout.evaluation.synthetic import make_dataset

    # a scene's random stream depends on (seed, kind, index) only: redrawing the mob scene alone
    # reproduces it byte for byte
    again = tmp_path / "again"
    make_dataset(again, per_category=1, seed=3, kinds=("mob",))
    assert sorted(p.name for p in again.iterdir() if p.is_dir()) == ["mob_000"]
    for name in ("ratings.json", "candidates.json", "meta.json"):
        assert (again / "mob_000" / name).read_text() == (synthetic / "mob_000" / name).read_text()
    with pytest.raises(ValueError, match="kinds"):
        make_dataset(tmp_path / "x", kinds=("whale",))


def test_simulated_raters_follow_the_rule():
    # fire 40 m abeam to port; at 2 m/s for 30 s candidate 1 runs 40 m to starboard (ends 80 m away),
    # candidate 2 runs 39 m straight at the fire (ends 1 m from it); station keeping stays 40 m away
    cs = candidate_set([(4.0, 40.0), (4.0, -39.0)])
    hazard = np.array([4.0, -40.0])
    sheets = simulate_raters(cs, hazard, "fire", np.random.default_rng(5), n_raters=400, speed_m_s=2.0)
    share = {k: np.mean([k in s["accept"] for s in sheets]) for k in (0, 1, 2)}
    # comfort distances are U(15, 35) m for a fire: 80 m and 40 m are acceptable to everybody unless a
    # slip flips the judgement, 1 m to nobody unless a slip does
    assert share[1] == pytest.approx(1 - RATER_SLIP, abs=0.04)
    assert share[0] == pytest.approx(1 - RATER_SLIP, abs=0.04)
    assert share[2] == pytest.approx(RATER_SLIP, abs=0.04)
    # moving away has utility 40 m + lambda 40 m > 0 = station keeping: best whenever accepted
    best = [s["best"] for s in sheets]
    assert np.mean([b == 1 for b in best]) == pytest.approx(share[1], abs=1e-12)
    again = simulate_raters(cs, hazard, "fire", np.random.default_rng(5), n_raters=400, speed_m_s=2.0)
    assert again == sheets
    with pytest.raises(ValueError):
        simulate_raters(cs, hazard, "whale", np.random.default_rng(0))


def test_missing_candidates_are_generated_and_frozen(synthetic, tmp_path):
    root = tmp_path / "ds"
    shutil.copytree(synthetic / "fire_000", root / "fire_000")
    (root / "fire_000" / "candidates.json").unlink()
    (root / "fire_000" / "overlay.png").unlink()
    ds = load_dataset(root)
    s = ds.scenes[0]
    assert s.candidates_generated and (root / "fire_000" / "candidates.json").is_file()
    frozen = (root / "fire_000" / "candidates.json").read_text()
    data = json.loads(frozen)
    assert data["params"]["k"] == 15 and data["params"]["d_min_px"] == 40.0
    assert (root / "fire_000" / "overlay.png").is_file()
    again = load_dataset(root).scenes[0]
    assert not again.candidates_generated and again.candidates.ids == s.candidates.ids
    assert (root / "fire_000" / "candidates.json").read_text() == frozen


def _script(request, index):
    msgs = request.body.get("messages", [])
    if any(m.get("role") == "system" for m in msgs):
        return json.dumps({"hazard_score": 0.75, "implication_score": 1, "action_score": 0.5, "notes": "ok"})
    # the model keeps station twice and picks 1 once: FB-3 majority 0
    return selection_json(choice_id=1 if request.body.get("seed") == 2 else 0)


def test_full_evaluation_of_the_synthetic_set(synthetic, tmp_path):
    out = tmp_path / "out"
    with ChatServer(_script) as srv:
        rc = main(["evaluate", str(synthetic), "--methods",
                   "keep-station,keep-course,keep-starboard,forward,clearance,oracle,vlm:scripted",
                   "--vlm-url", srv.url, "--judge-url", srv.url, "--judge-model", "judge",
                   "--risk-categories", "fire", "--out", str(out)])
        assert rc == 0 and len(srv.requests) == 4 * 3 * 2
    with open(out / "alignment.csv") as fh:
        rows = {(r["method"], r["category"]): r for r in csv.DictReader(fh)}
    # FB-3 majority is 0 on every scene: the model scores exactly like keep-station
    for key in ("accept_at_1", "best_at_1", "n"):
        assert rows[("vlm:scripted", "all")][key] == rows[("keep-station", "all")][key]
    with open(out / "risk_relief.csv") as fh:
        rr = list(csv.DictReader(fh))
    assert {r["method"] for r in rr} >= {"vlm:scripted", "oracle"}
    vlm = [r for r in rr if r["method"] == "vlm:scripted"]
    assert all(float(r["mean_m"]) == 0.0 for r in vlm)       # station keeping never moves
    with open(out / "awareness.csv") as fh:
        aw = {(r["method"], r["category"]): r for r in csv.DictReader(fh)}
    assert float(aw[("vlm:scripted", "all")]["awareness_mean"]) == pytest.approx(0.375 + 0.25 + 0.125)
    assert "synthetic" in (out / "report.md").read_text()
    decisions = [json.loads(x) for x in (out / "decisions.jsonl").read_text().splitlines()]
    vd = [d for d in decisions if d["method"] == "vlm:scripted"]
    assert len(vd) == 4 and all(d["votes"] == [0, 0, 1] and d["choice_id"] == 0 for d in vd)
