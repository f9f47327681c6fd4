"""The VLM selector against a real local chat-completions server with scripted replies."""
from __future__ import annotations

import base64
import json

import pytest

from chat_server import ChatServer, Reply, chat_server, refused_url, selection_json  # noqa: F401
from lookout.candidate_set import CandidateSet
from lookout.selector import FallbackReason, get_selector, load_prompt
from selector_fixtures import FAN, overlay_png


@pytest.fixture
def overlay(tmp_path):
    return overlay_png(tmp_path / "overlay.png")


def select(srv, overlay, votes=1, cands=FAN, **kw):
    sel = get_selector("vlm", base_url=srv.url, model="test-vlm", votes=votes, **kw)
    return sel.select(cands, overlay)


def test_valid_reply_and_request_content(chat_server, overlay):
    srv = chat_server([selection_json(choice_id=3, confidence=0.7)])
    d = select(srv, overlay)
    assert d.choice_id == 3
    assert d.fallback_reason is None
    assert d.selector == "vlm:test-vlm"
    assert d.votes == (3,)
    assert d.see == "open water ahead" and d.confidence == pytest.approx(0.7)
    assert d.prompt_sha256 == load_prompt("conservative").sha256
    assert d.calls[0].valid and d.calls[0].structured_output is True
    req = srv.requests[0]
    assert req.body["model"] == "test-vlm"
    # the image travels as a base64 PNG data URL of exactly the overlay file
    (url,) = req.image_urls
    assert url.startswith("data:image/png;base64,")
    with open(overlay, "rb") as fh:
        assert base64.b64decode(url.split(",", 1)[1]) == fh.read()
    # the prompt states K and the id-0 rule
    text = "\n".join(req.text_parts)
    assert "ids 1 to 5" in text and "from 0 to 5" in text and "Id 0" in text
    assert "{K}" not in text
    rf = req.body["response_format"]
    assert rf["type"] == "json_schema"
    assert rf["json_schema"]["schema"]["properties"]["choice_id"]["maximum"] == 5


def test_api_key_from_environment_is_sent_not_logged(chat_server, overlay, monkeypatch):
    monkeypatch.setenv("SEMANTIC_LOOKOUT_API_KEY", "sk-secret-123")
    srv = chat_server([selection_json(choice_id=2)])
    d = select(srv, overlay)
    assert srv.requests[0].headers["Authorization"] == "Bearer sk-secret-123"
    assert "sk-secret-123" not in json.dumps(d.to_dict())


@pytest.mark.parametrize("raw", [
    "```json\n" + selection_json(choice_id=4) + "\n```",
    "Here is my answer: " + selection_json(choice_id=4),
])
def test_fenced_or_leading_text_recovered(chat_server, overlay, raw):
    srv = chat_server([raw])
    d = select(srv, overlay)
    assert d.choice_id == 4 and d.fallback_reason is None
    assert d.calls[0].valid
    assert any("recovered" in w for w in d.calls[0].warnings)


@pytest.mark.parametrize("raw, reason", [
    ("I would go left.", FallbackReason.INVALID_JSON),
    ('{"choice_id": 2}', FallbackReason.INVALID_JSON),                      # missing fields
    (selection_json(choice_id="2"), FallbackReason.INVALID_JSON),            # id as a string
    (selection_json(choice_id=2.5), FallbackReason.INVALID_JSON),
    (selection_json(choice_id=True), FallbackReason.INVALID_JSON),
    (selection_json(choice_id=2, extra="x"), FallbackReason.INVALID_JSON),   # extra field
    (selection_json(choice_id=6), FallbackReason.OUT_OF_RANGE),              # K = 5: not clipped onto 5
    (selection_json(choice_id=-1), FallbackReason.OUT_OF_RANGE),
    (selection_json(choice_id=2, confidence=1.5), FallbackReason.OUT_OF_RANGE),
    ("", FallbackReason.INVALID_JSON),
])
def test_non_conforming_replies_vote_zero(chat_server, overlay, raw, reason):
    srv = chat_server([raw])
    d = select(srv, overlay)
    assert d.choice_id == 0
    assert d.fallback_reason is reason
    assert d.calls[0].valid is False and d.calls[0].choice_id == 0 and d.calls[0].error
    assert d.calls[0].raw == raw


def test_word_limit_reported_not_fatal(chat_server, overlay):
    long = " ".join(["word"] * 20)
    srv = chat_server([selection_json(choice_id=1, see=long)])
    d = select(srv, overlay)
    assert d.choice_id == 1 and d.calls[0].valid
    assert any("'see' has 20 words" in w for w in d.calls[0].warnings)


def test_slow_reply_past_deadline_is_timeout(chat_server, overlay):
    srv = chat_server([Reply(selection_json(choice_id=2), delay_s=1.5)])
    d = select(srv, overlay, timeout_s=0.3)
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.TIMEOUT
    assert d.calls[0].latency_s < 1.4  # no waiting past the deadline
    assert len(srv.requests) == 1      # no retry


@pytest.mark.parametrize("reply", [Reply(status=500), Reply(status=404), Reply(body="<html>oops</html>")])
def test_http_errors(chat_server, overlay, reply):
    srv = chat_server([reply])
    d = select(srv, overlay, structured_output="off")
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.HTTP_ERROR
    assert d.calls[0].error


def test_connection_refused(overlay):
    sel = get_selector("vlm", base_url=refused_url(), model="m", timeout_s=2.0)
    d = sel.select(FAN, overlay)
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.HTTP_ERROR
    assert "Connect" in d.calls[0].error


def test_structured_output_rejection_falls_back_to_plain_json(chat_server, overlay):
    srv = chat_server([selection_json(choice_id=2)], reject_structured_output=True)
    sel = get_selector("vlm", base_url=srv.url, model="m", timeout_s=5.0)
    d = sel.select(FAN, overlay)
    assert d.choice_id == 2 and d.fallback_reason is None
    assert d.calls[0].structured_output is False
    assert "response_format" in srv.requests[0].body and "response_format" not in srv.requests[1].body
    # the client remembers: the next decision asks in plain JSON straight away
    d2 = sel.select(FAN, overlay)
    assert d2.choice_id == 2 and len(srv.requests) == 3
    assert "response_format" not in srv.requests[2].body


def test_fb3_majority_and_distinct_seeds(chat_server, overlay):
    srv = chat_server([selection_json(choice_id=3, see="first"), selection_json(choice_id=1),
                       selection_json(choice_id=3, see="third")])
    d = select(srv, overlay, votes=3, seed=10)
    assert sorted(d.votes) == [1, 3, 3]
    assert d.choice_id == 3 and d.fallback_reason is None
    assert d.see in ("first", "third")       # text from a call that voted for the winner
    assert sorted(r.body["seed"] for r in srv.requests) == [10, 11, 12]


def test_fb3_split_votes_no_majority(chat_server, overlay):
    srv = chat_server([selection_json(choice_id=1), selection_json(choice_id=2), selection_json(choice_id=3)])
    d = select(srv, overlay, votes=3)
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.NO_MAJORITY
    assert sorted(d.votes) == [1, 2, 3] and d.see is None


def test_fb3_failures_outvote_a_valid_choice(chat_server, overlay):
    script = lambda req, i: [Reply(status=500), "not json", selection_json(choice_id=2)][i]  # noqa: E731
    srv = chat_server(script)
    d = select(srv, overlay, votes=3, structured_output="off")
    assert d.choice_id == 0
    # one http_error, one invalid_json: the tie goes to http_error by the documented precedence
    assert d.fallback_reason is FallbackReason.HTTP_ERROR
    assert [c.valid for c in d.calls].count(True) == 1


def test_fb3_calls_are_concurrent(chat_server, overlay):
    delay = 1.0
    srv = chat_server([Reply(selection_json(choice_id=1), delay_s=delay)])
    d = select(srv, overlay, votes=3)
    assert d.choice_id == 1
    # all three requests arrived before the first reply was sent (calls in sequence would be >= 1 s apart)
    t = [r.t_received for r in srv.requests]
    assert max(t) - min(t) < delay


def test_empty_candidate_set_makes_no_call(chat_server, overlay):
    srv = chat_server([selection_json(choice_id=1)])
    d = select(srv, overlay, cands=CandidateSet(candidates=(), image_size=(1280, 720)))
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.NO_CANDIDATES
    assert srv.requests == []


def test_missing_overlay_makes_no_call(chat_server, tmp_path):
    srv = chat_server([selection_json(choice_id=1)])
    d = select(srv, str(tmp_path / "nope.png"), votes=3)
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.NO_CANDIDATES
    assert d.votes == (0, 0, 0) and "overlay missing" in d.calls[0].error
    assert srv.requests == []


def test_array_overlay_sent_as_jpeg(chat_server):
    import numpy as np

    srv = chat_server([selection_json(choice_id=1)])
    img = np.full((40, 60, 3), 128, np.uint8)
    d = select(srv, img, image_format="jpeg")
    assert d.choice_id == 1
    assert srv.requests[0].image_urls[0].startswith("data:image/jpeg;base64,")


@pytest.mark.parametrize("variant", ["conservative", "neutral", "proactive"])
def test_prompt_variants_state_k_and_rules(variant):
    p = load_prompt(variant)
    text = p.render(7)
    assert "ids 1 to 7" in text and "from 0 to 7" in text
    for field in ("see", "implications", "action", "choice_id", "confidence"):
        assert f'"{field}"' in text
    assert "15 words" in text and "JSON" in text
    assert len(p.sha256) == 64 and p.version >= 1
    with pytest.raises(ValueError):
        p.render()


def test_http_400_for_another_cause_does_not_disable_structured_output(chat_server, overlay):
    # every request fails with 400 (say the image is too large): the plain retry fails too
    srv = chat_server([Reply(status=400)])
    sel = get_selector("vlm", base_url=srv.url, model="m", timeout_s=5.0)
    d = sel.select(FAN, overlay)
    assert d.fallback_reason is FallbackReason.HTTP_ERROR and len(srv.requests) == 2
    assert "structured-output request failed" in d.calls[0].error
    sel.select(FAN, overlay)
    assert "response_format" in srv.requests[2].body     # still asks for a schema next time


def test_structured_output_on_never_falls_back(chat_server, overlay):
    srv = chat_server([selection_json(choice_id=2)], reject_structured_output=True)
    d = select(srv, overlay, structured_output="on")
    assert d.fallback_reason is FallbackReason.HTTP_ERROR and len(srv.requests) == 1


def test_select_from_inside_a_running_event_loop(chat_server, overlay):
    import asyncio

    srv = chat_server([selection_json(choice_id=4)])
    sel = get_selector("vlm", base_url=srv.url, model="m")

    async def inside():
        sync = sel.select(FAN, overlay)              # runs on a helper thread, the loop is not blocked forever
        native = await sel.aselect(FAN, overlay)
        return sync, native

    sync, native = asyncio.run(inside())
    assert sync.choice_id == native.choice_id == 4


#: released prompt files never change; a new wording is a new version (the hashes are logged in decisions)
RELEASED_PROMPTS = {
    ("conservative", 1): "c8421f4b34c5bf923cbb42840fae0e906755245b8bce92606b4ea4a4642fadef",
    ("neutral", 1): "dea55032af5371a632a59385704b5b247acf6f909b4c5d3c0733fdf39d084544",
    ("proactive", 1): "15360957e1bce8b70f960de09ca894f01e6a3dfa6011afb694adf69cc5c360c9",
    ("caption", 1): "4465d512d8fecec9d30cfdfe4adea705e5135bc9a24c8cd9c84e1b69e12d5b20",
    ("conservative", 2): "cc487b72c27a442bf0f527e30ff3dde5ea80dddf5e196a6df8ff41d5f78664ab",
    ("neutral", 2): "865108adec453ee565ae6932264e33e85941b1096d98ec0c73001dd1f4d419d3",
    ("proactive", 2): "8711d1f6930839ee2a1d455b854885fb0a03c38ce19351cc99b9f7aecbcfcc31",
    ("conservative", 3): "f4793fc27be16194fa28a818a1123100c1ba4aeaf2411dadf4b7ba24a9aa4762",
    ("neutral", 3): "2b99817b3713abc67ebd21d5b0aa3ea400ce60d4851a730ee69d8860ea42e49e",
    ("proactive", 3): "e80b07187bd9f2d46dc05509d2a3317cd8c629cb3c0615d8277422fec3ab6d7c",
}


@pytest.mark.parametrize("key", sorted(RELEASED_PROMPTS))
def test_released_prompt_files_are_unchanged(key):
    assert load_prompt(key[0], key[1]).sha256 == RELEASED_PROMPTS[key]


def test_unknown_prompt_or_version():
    with pytest.raises(ValueError, match="unknown prompt"):
        load_prompt("aggressive")
    with pytest.raises(ValueError, match="no version 99"):
        load_prompt("neutral", 99)


@pytest.mark.parametrize("variant", ["conservative", "neutral", "proactive"])
def test_v3_prompts_say_which_ids_are_turns(variant):
    p = load_prompt(variant)
    assert p.version == 3
    plain = p.render(7)                        # no turns: paths 1..7, nothing about turns
    assert "ids 1 to 7." in plain and "turn" not in plain and "from 0 to 7" in plain
    assert plain.replace("possible escape paths", "possible straight escape paths") == load_prompt(variant, 2).render(7)
    text = p.render(9, n_paths=5, turns=[(6, -60.0), (7, -30.0), (8, 30.0), (9, 60.0)])
    assert "ids 1 to 5." in text and "from 0 to 9" in text and "<whole number 0 to 9>" in text
    assert "Ids 6 to 9 are not paths but turns on the spot" in text
    assert "6: 60 degrees to port, 7: 30 degrees to port, 8: 30 degrees to starboard, 9: 60 degrees to starboard" in text
    one = p.render(2, n_paths=1, turns=[(2, 30.0)])
    assert "id 1." in one and "Id 2 is not a path but a turn on the spot" in one and "2: 30 degrees to starboard" in one
    none = p.render(2, n_paths=0, turns=[(1, -30.0), (2, 30.0)])
    assert "No escape path is drawn." in none and "Ids 1 to 2 are not paths" in none


def test_request_states_the_turn_ids(chat_server, overlay):
    """A set with turn-to-look primitives (ids after the paths): the prompt sent says which ids are turns."""
    import dataclasses
    import math

    import numpy as np

    base = FAN.candidates
    turns = tuple(dataclasses.replace(base[0], id=len(base) + 1 + j, heading_change_rad=math.radians(d),
                                      endpoint_body_m=np.array(base[0].anchor))
                  for j, d in enumerate((-60.0, 60.0)))
    cands = CandidateSet(candidates=base + turns, image_size=FAN.image_size)
    srv = chat_server([selection_json(choice_id=6, confidence=0.6)])
    d = select(srv, overlay, cands=cands)
    assert d.choice_id == 6 and d.prompt_id == "conservative.v3"
    text = " ".join(srv.requests[0].text_parts)
    assert "ids 1 to 5." in text and "Ids 6 to 7 are not paths but turns on the spot" in text
    assert "6: 60 degrees to port, 7: 60 degrees to starboard" in text and "from 0 to 7" in text


def test_bev_prompt_sends_the_overlay_and_the_map(chat_server, overlay, tmp_path):
    import numpy as np

    srv = chat_server([selection_json(choice_id=2)])
    sel = get_selector("vlm", base_url=srv.url, model="test-vlm", prompt="bev")
    bev = np.zeros((64, 64, 3), np.uint8)
    bev[20:40, 20:40] = (40, 170, 70)
    d = sel.select(FAN, overlay, bev=bev)
    assert d.choice_id == 2 and d.prompt_id == "bev.v1"
    first, second = srv.requests[0].image_urls            # the overlay, then the map
    with open(overlay, "rb") as fh:
        assert base64.b64decode(first.split(",", 1)[1]) == fh.read()
    assert second.startswith("data:image/png;base64,") and first != second
    text = "\n".join(srv.requests[0].text_parts)
    assert "map seen from above" in text and "ids 1 to 5" in text and "{K}" not in text
    # without the map nothing is asked: keep station
    d = sel.select(FAN, overlay)
    assert d.choice_id == 0 and d.fallback_reason is FallbackReason.NO_CANDIDATES
    assert "bev image missing" in d.calls[0].error and len(srv.requests) == 1
    # the one-image prompts ignore a map
    srv2 = chat_server([selection_json(choice_id=1)])
    d = get_selector("vlm", base_url=srv2.url, model="test-vlm").select(FAN, overlay, bev=bev)
    assert d.choice_id == 1 and len(srv2.requests[0].image_urls) == 1
