"""End to end with the real parts: render a scene, generate candidates and the overlay, select, freeze."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from chat_server import chat_server, selection_json  # noqa: F401
from hil.cli import main
from lookout.candidate_set import CandidateSet
from lookout.risk import min_standoff
from lookout.selector import Decision, freeze, get_selector
from lookout.selector.scene_hazards import hazards_from_scene

ROOT = Path(__file__).resolve().parents[2]
SCENE = ROOT / "scenarios" / "scenes" / "fire_boat_starboard.yaml"


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    if not SCENE.is_file():
        pytest.skip(f"{SCENE} not present")
    out = tmp_path_factory.mktemp("pipeline")
    assert main(["render-scene", str(SCENE), "--out", str(out / "frame")]) == 0
    assert main(["candidates", str(out / "frame" / "image.png"), "--camera", str(out / "frame" / "camera.yaml"),
                 "--water-mask", str(out / "frame" / "water_mask.png"), "--out", str(out / "cands")]) == 0
    return out


def test_vlm_on_real_overlay(rendered, chat_server):
    cands = CandidateSet.from_json(rendered / "cands" / "candidates.json")
    assert cands.K >= 2
    srv = chat_server([selection_json(choice_id=2)])
    out = rendered / "DECISION.json"
    assert main(["select", str(rendered / "cands"), "--vlm-url", srv.url, "--model", "m", "--out", str(out)]) == 0
    d = Decision.from_json(out)
    assert d.choice_id == 2 and d.fallback_reason is None
    req = srv.requests[0]
    png = (rendered / "cands" / "overlay.png").read_bytes()
    import base64

    assert base64.b64decode(req.image_urls[0].split(",", 1)[1]) == png
    assert f"ids 1 to {cands.K}" in req.text_parts[0]


def test_oracle_from_rendered_scene_json(rendered):
    cands = CandidateSet.from_json(rendered / "cands" / "candidates.json")
    hz = hazards_from_scene(rendered / "frame" / "scene.json")
    out = rendered / "ORACLE.json"
    assert main(["select", str(rendered / "cands"), "--selector", "oracle", "--scene-json",
                 str(rendered / "frame" / "scene.json"), "--out", str(out)]) == 0
    d = json.loads(out.read_text())
    ids = [0] + cands.ids
    anchor = cands.candidates[0].polyline_body_m[0]
    ends = np.array([anchor] + [c.endpoint_body_m for c in cands])
    best = ids[int(np.argmax(min_standoff(np.vstack([anchor, [c.polyline_body_m[0] for c in cands]]), ends, hz, 30.0)))]
    assert d["choice_id"] == best and d["selector"] == "oracle"
    # the same hazards from the scene YAML at its own pose
    np.testing.assert_allclose(hazards_from_scene(SCENE), hz, atol=1e-6)


def test_freeze_rendered_candidates(rendered):
    cands = CandidateSet.from_json(rendered / "cands" / "candidates.json")
    scene = json.loads((rendered / "frame" / "scene.json").read_text())
    n, e, hdg = scene["pose"]
    plan = freeze(cands, [n, e, np.radians(hdg)])
    d = get_selector("keep-course").select(cands)
    path = plan.path_for(d.choice_id)
    c = cands.get(d.choice_id)
    # back in {b}: the frozen polyline is the candidate's
    from lookout.camera import world_to_body

    np.testing.assert_allclose(world_to_body(path, plan.pose_at_alert), c.polyline_body_m, atol=1e-9)
