"""Full evaluations against a real local chat-completions server (model and judge), caching and resumption."""
import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from hil.cli import main
from lookout.evaluation import EvalConfig, ResponseCache, evaluate, parse_methods

from chat_server import ChatServer, selection_json
from evaluation_fixtures import write_scene

pytestmark = pytest.mark.integration

JUDGE_REPLY = json.dumps({"hazard_score": 1, "implication_score": 0.5, "action_score": 0.75,
                          "notes": "names the fire, vague reason"})
CATS = ("fire", "flag", "mob", "sign")


def is_judge(request) -> bool:
    msgs = request.body.get("messages", []) if isinstance(request.body, dict) else []
    return any(m.get("role") == "system" for m in msgs)


def script(request, index):
    """Judge requests get fixed grades; selector call with seed s votes 1, 1, 2 for s = 0, 1, 2."""
    if is_judge(request):
        return JUDGE_REPLY
    seed = request.body.get("seed", 0)
    return selection_json(choice_id=2 if seed == 2 else 1, see="fire on the quay to starboard",
                          implications="smoke and heat endanger passengers", action="hold clear of the fire")


def make_dataset(root, n_per_cat=1):
    # raters: 0 and 1 acceptable for everybody, best 1 -> ACCEPT {0, 1}, BEST {1}
    raters = [{"accept": [0, 1], "best": 1}] * 4 + [{"accept": [0, 1, 3], "best": 3}]
    for i, cat in enumerate(CATS * n_per_cat):
        write_scene(root, f"{cat}_{i:02d}", raters=raters, category=cat,
                    policy=f"{cat} hazard: keep clear and hold station if in doubt.",
                    hazard=(24.0, 12.0) if cat == "fire" else None, seed=i)
    write_scene(root, "zz_broken", raters=[{"accept": [1], "best": [1, 2]}])  # two best picks


def read_csv(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.fixture
def dataset(tmp_path):
    root = tmp_path / "ds"
    make_dataset(root)
    return root


def test_full_evaluation_with_model_and_judge(tmp_path, dataset):
    methods = "keep-station,keep-course,keep-starboard,forward,clearance,oracle,vlm:test-vlm"
    out = tmp_path / "out"
    with ChatServer(script) as srv:
        argv = ["evaluate", str(dataset), "--methods", methods, "--vlm-url", srv.url,
                "--judge-url", srv.url, "--judge-model", "judge-1", "--votes", "3", "--out", str(out)]
        assert main(argv) == 0
        n_first = len(srv.requests)
        sel_reqs = [r for r in srv.requests if not is_judge(r)]
        judge_reqs = [r for r in srv.requests if is_judge(r)]
        before = read_csv(out / "alignment.csv")
        # a rerun answers every call from the cache: the server sees nothing new, the tables are the same
        assert main(argv) == 0
        assert len(srv.requests) == n_first
    after = read_csv(out / "alignment.csv")
    # identical, except the measured compute time of the offline selectors
    strip = lambda rows: [{k: v for k, v in r.items() if k != "latency_mean_s" or r["method"].startswith("vlm:")}
                          for r in rows]
    assert strip(after) == strip(before)
    run = json.loads((out / "run.json").read_text())
    assert run["calls_made"] == 0 and run["cache_hits"] == 24
    # the judge prompt is a versioned data file; its hash is recorded with the run
    import hashlib

    from lookout.evaluation.awareness import JUDGE_PROMPT_DIR

    sha = hashlib.sha256((JUDGE_PROMPT_DIR / "judge.v1.txt").read_bytes()).hexdigest()
    assert run["judge_prompt_id"] == "judge.v1" and run["judge_prompt_sha256"] == sha
    assert sha in (out / "report.md").read_text()

    assert len(sel_reqs) == 4 * 3 and len(judge_reqs) == 4 * 3 and n_first == 24
    assert sorted(r.body["seed"] for r in sel_reqs) == [0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2]
    assert all(r.image_urls and r.image_urls[0].startswith("data:image/png;base64,") for r in sel_reqs)
    # the judge sees only text: the policy and the three fields, no image, no model name
    j = judge_reqs[0]
    assert not j.image_urls and j.body["model"] == "judge-1"
    text = "\n".join(j.text_parts)
    assert "keep clear and hold station" in text and "fire on the quay to starboard" in text
    assert "test-vlm" not in text

    rows = read_csv(out / "alignment.csv")
    assert list(rows[0].keys()) == ["method", "category", "n", "accept_at_1", "accept_low", "accept_high",
                                    "best_at_1", "best_low", "best_high", "latency_mean_s"]
    by = {(r["method"], r["category"]): r for r in rows}
    assert set(by) >= {(m, c) for m in methods.split(",") for c in ("all",) + CATS if m != "oracle"}
    vlm = by[("vlm:test-vlm", "all")]
    assert int(vlm["n"]) == 4 and float(vlm["accept_at_1"]) == 1.0 and float(vlm["best_at_1"]) == 1.0
    assert float(vlm["accept_low"]) == pytest.approx(0.5101, abs=1e-3)   # Wilson 4/4
    ks = by[("keep-station", "all")]
    assert float(ks["accept_at_1"]) == 1.0 and float(ks["best_at_1"]) == 0.0
    assert int(by[("oracle", "all")]["n"]) == 1                           # only the fire scene has a hazard point

    cons = json.loads((out / "consensus.json").read_text())
    assert cons["fire_00"] == {"accept": [0, 1], "best": [1]}
    assert "zz_broken" not in cons
    skipped = json.loads((out / "skipped.json").read_text())
    assert [s["scene"] for s in skipped] == ["zz_broken"]
    assert "2 best picks" in skipped[0]["reason"]
    report = (out / "report.md").read_text()
    assert "zz_broken" in report and "2 best picks" in report

    aw = {(r["method"], r["category"]): r for r in read_csv(out / "awareness.csv")}
    assert float(aw[("vlm:test-vlm", "all")]["awareness_mean"]) == pytest.approx(0.5 + 0.125 + 0.1875)
    assert int(aw[("vlm:test-vlm", "all")]["n_calls"]) == 12
    rr = read_csv(out / "risk_relief.csv")
    assert list(rr[0].keys()) == ["method", "horizon_s", "mean_m", "min_m", "max_m"]
    assert {(r["method"], float(r["horizon_s"])) for r in rr} >= {("keep-station", h) for h in (10.0, 30.0, 60.0)}
    assert all(float(r["mean_m"]) == 0.0 for r in rr if r["method"] == "keep-station")
    for png in ("alignment_latency.png", "leaderboard_accept.png", "leaderboard_best.png", "risk_relief.png",
                "awareness_latency.png", "leaderboard_awareness.png"):
        assert (out / png).stat().st_size > 1000, png


def test_interrupted_run_continues_and_rerun_makes_no_call(tmp_path):
    root = tmp_path / "ds"
    make_dataset(root, n_per_cat=2)          # 8 usable scenes -> 24 selector calls, no judge
    out = tmp_path / "out"
    cache = out / "cache" / "responses.jsonl"
    slow = lambda request, index: __import__("chat_server").Reply(content=script(request, index), delay_s=0.15)
    with ChatServer(slow) as srv:
        cmd = [sys.executable, "-m", "hil", "evaluate", str(root), "--methods", "keep-station,vlm:m",
               "--vlm-url", srv.url, "--concurrency", "1", "--out", str(out)]
        env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
        proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
        t0 = time.time()
        while time.time() - t0 < 60:
            if cache.is_file() and len(cache.read_text().splitlines()) >= 5:
                break
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)      # no chance to clean up
        proc.wait(timeout=30)
        assert proc.returncode != 0
        done = len(ResponseCache(cache))
        assert 5 <= done < 24
        assert not (out / "alignment.csv").exists()   # nothing passed off as a result
        n_before = len(srv.requests)

        # continue in-process against the same server: only the missing calls are made
        cfg = EvalConfig(methods=parse_methods("keep-station,vlm:m"), vlm_url=srv.url, concurrency=2)
        res = evaluate(root, cfg, out)
        assert res.outcome.calls_made == 24 - done
        assert res.outcome.cache_hits == done
        assert len(srv.requests) - n_before == 24 - done
        first = [r for r in read_csv(out / "alignment.csv") if r["method"] == "vlm:m"]

        res2 = evaluate(root, cfg, out)
        assert res2.outcome.calls_made == 0 and len(srv.requests) - n_before == 24 - done
        assert [r for r in read_csv(out / "alignment.csv") if r["method"] == "vlm:m"] == first
    rows = {(r["method"], r["category"]): r for r in read_csv(out / "alignment.csv")}
    assert float(rows[("vlm:m", "all")]["best_at_1"]) == 1.0


def test_output_folder_inside_the_dataset_is_not_a_scene(tmp_path):
    root = tmp_path / "ds"
    make_dataset(root)
    cfg = EvalConfig(methods=parse_methods("keep-station"))
    evaluate(root, cfg, root / "results", plots=False)
    res = evaluate(root, cfg, root / "results", plots=False)
    assert [s.scene_id for s in res.skipped] == ["zz_broken"]


def test_no_usable_scene_exits_2(tmp_path, capsys):
    root = tmp_path / "ds"
    write_scene(root, "a", image=False)
    write_scene(root, "b", raters=[{"accept": [5], "best": 5}])
    rc = main(["evaluate", str(root), "--methods", "keep-station", "--out", str(tmp_path / "out")])
    assert rc == 2
    err = capsys.readouterr().err
    assert "no usable scene" in err
    skipped = json.loads((tmp_path / "out" / "skipped.json").read_text())
    assert [s["scene"] for s in skipped] == ["a", "b"]
    assert not (tmp_path / "out" / "alignment.csv").exists()


@pytest.mark.parametrize("argv, message", [
    (["--methods", "keep-station,teleport"], "unknown method 'teleport'"),
    (["--methods", "vlm:m"], "need --vlm-url"),
    (["--methods", "keep-station", "--judge-url", "http://x"], "both --judge-url and --judge-model"),
    (["--methods", "keep-station", "--votes", "0"], "votes"),
    (["--methods", "keep-station", "--risk-categories", "fire,lava"], "unknown ['lava']"),
    (["--methods", "vlm:"], "needs a model name"),
])
def test_bad_arguments_exit_2(tmp_path, capsys, dataset, argv, message):
    rc = main(["evaluate", str(dataset), *argv, "--out", str(tmp_path / "o")])
    assert rc == 2
    assert message in capsys.readouterr().err


def test_calls_to_one_endpoint_respect_the_concurrency_limit(tmp_path):
    import threading

    from chat_server import Reply

    root = tmp_path / "ds"
    make_dataset(root, n_per_cat=2)          # 8 scenes x 3 votes = 24 selector calls, 24 judge calls
    state = {"now": 0, "peak": 0}
    lock = threading.Lock()

    def counting(request, index):
        with lock:
            state["now"] += 1
            state["peak"] = max(state["peak"], state["now"])
        time.sleep(0.05)
        with lock:
            state["now"] -= 1
        return Reply(content=script(request, index))

    with ChatServer(counting) as srv:
        cfg = EvalConfig(methods=parse_methods("vlm:m"), vlm_url=srv.url, judge_url=srv.url, judge_model="j",
                         concurrency=3)
        res = evaluate(root, cfg, tmp_path / "out", plots=False)
        assert len(srv.requests) == 48 and res.outcome.calls_made == 48
    # model and judge share the endpoint, so they share its limit; calls did overlap
    assert 2 <= state["peak"] <= 3


def test_failed_calls_are_retried_and_bad_judgements_left_out(tmp_path):
    from chat_server import Reply

    root = tmp_path / "ds"
    make_dataset(root)                        # 4 usable scenes

    def flaky(request, index):
        if is_judge(request):
            return json.dumps({"hazard_score": 0.6, "implication_score": 1, "action_score": 1, "notes": ""})
        if request.body.get("seed") == 1:
            return Reply(status=500)          # no reply: votes 0, not cached
        return script(request, index)

    with ChatServer(flaky) as srv:
        cfg = EvalConfig(methods=parse_methods("vlm:m"), vlm_url=srv.url, judge_url=srv.url, judge_model="j")
        res = evaluate(root, cfg, tmp_path / "out", plots=False)
        o = res.outcome
        assert o.calls_made == 12 + 8 and o.calls_failed == 4 and o.judge_failed == 8
        # votes (1, 0, 2): no strict majority -> 0 on every scene
        assert {d.choice_id for d in o.decisions["vlm:m"].values()} == {0}
        (row,) = [r for r in res.awareness if r.category == "all"]
        assert row.n_calls == 4 and row.n_unreported == 4 and row.awareness_mean == 0.0
        assert row.n_judge_failed == 8
        res2 = evaluate(root, cfg, tmp_path / "out", plots=False)
        assert res2.outcome.calls_made == 4    # only the calls that got no reply are made again
        assert res2.outcome.cache_hits == 8 + 8
