"""Provider request options, the placeholder example of prompt v2, and method parameters of ``evaluate``.

Everything that reaches a model is checked in the request bodies received by
the real local chat-completions server of tests/chat_server.py.
"""
from __future__ import annotations

import json

import numpy as np
import pytest

from chat_server import chat_server, selection_json  # noqa: F401
from evaluation_fixtures import candidate_set, write_scene
from hil.cli import main
from lookout.evaluation import EvalConfig, evaluate, parse_methods
from lookout.evaluation.methods import candidate_subset
from lookout.selector import get_selector
from lookout.selector.client import ClientConfig, parse_request_options
from lookout.selector.parsing import parse_reply
from lookout.selector.prompts import load_prompt
from selector_fixtures import cdir  # noqa: F401 - a fixture

THINKING = {"type": "enabled", "budget_tokens": 512}
OPTION_ARGS = ["--request-option", "reasoning_effort=low", "--request-option", f"thinking={json.dumps(THINKING)}",
               "--request-option", "temperature=0.2", "--request-option", 'label="7"']
OPTIONS = {"reasoning_effort": "low", "thinking": THINKING, "temperature": 0.2, "label": "7"}


def test_parse_request_options_json_where_it_parses():
    assert parse_request_options(["a=low", "b=0.5", "c=true", "d=[1, 2]", 'e="3"', "f=x=y", "g="]) == {
        "a": "low", "b": 0.5, "c": True, "d": [1, 2], "e": "3", "f": "x=y", "g": ""}
    for bad, word in (("effort", "KEY=VALUE"), ("=3", "field name"), ("model=x", "cannot be overridden"),
                      ("messages=[]", "messages"), ("response_format={}", "response_format")):
        with pytest.raises(ValueError, match=word):
            parse_request_options([bad])
    with pytest.raises(ValueError, match="given twice"):
        parse_request_options(["a=1", "a=2"])
    with pytest.raises(ValueError, match="temperature"):
        ClientConfig("http://x", "m", temperature=0.1, request_options={"temperature": 0.3})


def test_select_sends_request_options_and_records_them(cdir, tmp_path, chat_server):
    srv = chat_server([selection_json(choice_id=2)])
    out = tmp_path / "DECISION.json"
    assert main(["select", str(cdir), "--vlm-url", srv.url, "--model", "m", "--votes", "2", *OPTION_ARGS,
                 "--out", str(out)]) == 0
    assert len(srv.requests) == 2
    for i, req in enumerate(srv.requests):
        body = req.body
        for key, value in OPTIONS.items():
            assert body[key] == value
        # the selector's own fields are untouched
        assert body["model"] == "m" and body["response_format"]["type"] == "json_schema"
        assert body["messages"][0]["content"][0]["type"] == "text"
    assert sorted(r.body["seed"] for r in srv.requests) == [0, 1]
    d = json.loads(out.read_text())
    assert d["request_options"] == OPTIONS and d["choice_id"] == 2
    assert d["prompt_id"] == "conservative.v3"


@pytest.mark.parametrize("argv, word", [
    (["--request-option", "reasoning_effort"], "reasoning_effort"),
    (["--request-option", "model=other"], "model"),
    (["--request-option", "response_format={}"], "response_format"),
    (["--request-option", "messages=[]"], "messages"),
])
def test_bad_request_options_exit_2_on_every_vlm_command(cdir, tmp_path, argv, word, capsys):
    url = "http://127.0.0.1:9/v1"
    cmds = [
        ["select", str(cdir), "--vlm-url", url, "--model", "m", "--out", str(tmp_path / "d.json")],
        ["demo", "--vlm-url", url, "--model", "m", "--out", str(tmp_path / "demo")],
        ["evaluate", str(tmp_path), "--methods", "vlm:m", "--vlm-url", url, "--out", str(tmp_path / "ev")],
        ["anomaly", "score", str(tmp_path / "cache.npz"), "--image", str(cdir / "overlay.png"), "--vlm-url", url,
         "--model", "m"],
    ]
    for cmd in cmds:
        assert main([*cmd, *argv]) == 2, cmd[0]
        err = capsys.readouterr().err
        assert "--request-option" in err and word in err, (cmd[0], err)


def test_request_options_without_a_model_are_refused(cdir, tmp_path, capsys):
    assert main(["select", str(cdir), "--selector", "keep-course", "--request-option", "a=1",
                 "--out", str(tmp_path / "d.json")]) == 2
    assert "offline" in capsys.readouterr().err
    with pytest.raises(ValueError, match="request-option"):
        EvalConfig(methods=parse_methods("keep-station"), request_options={"a": 1})


def test_v2_prompts_use_a_placeholder_for_the_choice_and_the_parser_stays_strict():
    for variant in ("conservative", "neutral", "proactive"):
        assert load_prompt(variant).version == 3            # v3: the same example, the turn ids explained
        for p in (load_prompt(variant, 2), load_prompt(variant)):
            text = p.render(7)
            assert '"choice_id": 0' not in text and '"choice_id": <whole number 0 to 7>' in text
        p = load_prompt(variant, 2)
        text = p.render(7)
        assert '"choice_id": 0' not in text and '"choice_id": <whole number 0 to 7>' in text
        assert '"choice_id": 0' in load_prompt(variant, 1).render(7)   # the released v1 keeps its example
    # a model that copies the placeholder does not get a vote
    copied = '{"see": "<text>", "implications": "<text>", "action": "<text>", "choice_id": <whole number 0 to 7>, ' \
             '"confidence": <number 0 to 1>}'
    r = parse_reply(copied, 7)
    assert not r.valid and r.choice_id == 0


def test_method_grammar(tmp_path, capsys):
    ms = parse_methods("keep-station,vlm:m@prompt=neutral|proactive,k=3|8,votes=1,vlm:org/m@2024,vlm:m")
    names = [m.name for m in ms]
    assert names == ["keep-station", "vlm:m@prompt=neutral,k=3,votes=1", "vlm:m@prompt=neutral,k=8,votes=1",
                     "vlm:m@prompt=proactive,k=3,votes=1", "vlm:m@prompt=proactive,k=8,votes=1", "vlm:org/m@2024",
                     "vlm:m"]
    assert ms[1].prompt == "neutral" and ms[1].k == 3 and ms[1].votes == 1 and ms[1].model == "m"
    assert ms[5].model == "org/m@2024" and ms[5].k is None
    assert parse_methods("vlm:m@version=1")[0].prompt_version == 1
    for bad, word in (("vlm:m@k=0", "k expects"), ("vlm:m@colour=red", "colour")):   # the command: exit 2
        assert main(["evaluate", str(tmp_path), "--methods", bad, "--vlm-url", "http://127.0.0.1:9/v1", "--out",
                     str(tmp_path / "ev")]) == 2
        assert word in capsys.readouterr().err
    for bad, word in (("vlm:m@k=0", "k expects"), ("vlm:m@k=21", "k expects"), ("vlm:m@prompt=bold", "prompt"),
                      ("vlm:m@colour=red", "unknown parameter"), ("k=3", "does not follow"),
                      ("vlm:m@k=3,k=4", "twice"), ("vlm:m@k=3|", "empty value"),
                      ("vlm:m@k=3,vlm:m@k=3", "listed twice"), ("vlm:m@2024,k=3", "expected vlm:MODEL@KEY")):
        with pytest.raises(ValueError, match=word):
            parse_methods(bad)


def test_candidate_subset_is_the_thinning_to_k():
    from lookout.candidates import farthest_point_thinning

    ends = [(4.0 + 20 * np.cos(np.radians(b)), 20 * np.sin(np.radians(b))) for b in (-30, -15, 0, 15, 30)]
    full = candidate_set(ends)
    sub, ids = candidate_subset(full, 3)
    want = [int(i) + 1 for i in farthest_point_thinning(np.array([c.endpoint_px for c in full]), 3)]
    assert list(ids) == want and sub.K == 3 and sub.ids == [1, 2, 3]
    np.testing.assert_array_equal(sub.get(1).endpoint_px, full.get(want[0]).endpoint_px)
    # a frozen set that is itself a thinning of more survivors: its first k ids are the thinning to k
    import dataclasses
    thinned = dataclasses.replace(full, params={"n_survivors": 40})
    assert candidate_subset(thinned, 2)[1] == (1, 2)
    assert candidate_subset(full, 9)[0] is full


def _five_dataset(root):
    ends = [(4.0 + 20 * np.cos(np.radians(b)), 20 * np.sin(np.radians(b))) for b in (-30, -15, 0, 15, 30)]
    raters = [{"accept": [0, 1, 3], "best": 3}] * 5
    for i in range(2):
        write_scene(root, f"fire_{i}", endpoints=ends, raters=raters, seed=i)
    return ends


def test_evaluate_prompt_and_k_variants_in_one_command(tmp_path, chat_server):
    root = tmp_path / "ds"
    _five_dataset(root)
    srv = chat_server(lambda req, i: selection_json(choice_id=2))
    out = tmp_path / "ev"
    assert main(["evaluate", str(root), "--methods", "keep-station,vlm:m@prompt=neutral|proactive,k=3,vlm:m",
                 "--vlm-url", srv.url, "--votes", "1", "--request-option", "reasoning_effort=low",
                 "--no-plots", "--out", str(out)]) == 0
    assert len(srv.requests) == 3 * 2
    for req in srv.requests:
        assert req.body["reasoning_effort"] == "low" and req.body["model"] == "m"
    texts = {r.text_parts[0] for r in srv.requests}
    assert len(texts) == 3                                  # neutral k=3, proactive k=3, conservative K=5
    assert sum("ids 1 to 3" in t for t in texts) == 2 and sum("ids 1 to 5" in t for t in texts) == 1
    assert sum("Pick a numbered path whenever" in t for t in texts) == 1      # the proactive wording
    images = {r.image_urls[0] for r in srv.requests}
    assert len(images) == 4                                 # two scenes x (subset overlay, full overlay)
    rows = [json.loads(line) for line in (out / "decisions.jsonl").read_text().splitlines()]
    by = {(r["method"], r["scene"]): r for r in rows}
    full = by[("vlm:m", "fire_0")]
    assert full["choice_id"] == 2 and "shown_ids" not in full
    sub = by[("vlm:m@prompt=neutral,k=3", "fire_0")]
    assert len(sub["shown_ids"]) == 3 and sub["choice_id"] == sub["shown_ids"][1]   # shown 2 -> frozen id
    assert sub["calls"][0]["choice_id"] == 2
    assert (out / "overlays" / "k3" / "fire_0.png").is_file()
    run = json.loads((out / "run.json").read_text())
    assert run["request_options"] == {"reasoning_effort": "low"}
    meth = {m["name"]: m for m in run["methods"]}
    assert meth["vlm:m@prompt=proactive,k=3"]["params"] == {"prompt": "proactive", "k": 3}
    assert meth["vlm:m@prompt=proactive,k=3"]["prompt"]["id"] == "proactive.v3"
    # a rerun is answered from the cache; changing an option is a different request
    n = len(srv.requests)
    cfg = EvalConfig(methods=parse_methods("vlm:m@prompt=neutral|proactive,k=3,vlm:m"), vlm_url=srv.url, votes=1,
                     request_options={"reasoning_effort": "low"})
    assert evaluate(root, cfg, out, plots=False).outcome.calls_made == 0 and len(srv.requests) == n
    cfg = EvalConfig(methods=parse_methods("vlm:m"), vlm_url=srv.url, votes=1,
                     request_options={"reasoning_effort": "high"})
    assert evaluate(root, cfg, out, plots=False).outcome.calls_made == 2


def test_demo_selector_and_captioner_carry_request_options(chat_server):
    from hil.loop import SelectorConfig, make_selector
    from lookout.anomaly import Captioner
    from vessel_model.config import ConfigError  # noqa: F401

    srv = chat_server(["open water ahead"])
    sel = make_selector(SelectorConfig(name="vlm", vlm_url=srv.url, model="m", request_options={"top_k": 20}))
    assert sel.client.config.request_options == {"top_k": 20}
    cap = Captioner(srv.url, "m", request_options={"reasoning_effort": "minimal"})
    assert cap.caption(np.zeros((8, 8, 3), dtype=np.uint8)).text == "open water ahead"
    assert srv.requests[0].body["reasoning_effort"] == "minimal"
    with pytest.raises(ValueError, match="seed"):
        SelectorConfig(name="vlm", vlm_url=srv.url, model="m", request_options={"seed": 3})
    assert get_selector("vlm:m", base_url=srv.url, request_options={"a": 1}).client.config.request_options == {"a": 1}
