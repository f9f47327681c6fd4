"""Dataset loading: the documented format, and every bad input skipped with its reason."""
import json

import numpy as np
import pytest

from lookout.evaluation import Category, ResponseCache, SceneError, load_dataset, parse_ratings, request_hash
from vessel_model.config import ConfigError

from evaluation_fixtures import write_scene


def test_loads_a_valid_scene(tmp_path):
    write_scene(tmp_path, "s1", raters=[{"accept": [0, 2], "best": 2}, {"accept": [], "best": None},
                                        {"accept": [2, 3], "best": 2, "rater": "r3"}], category="flag")
    ds = load_dataset(tmp_path)
    assert len(ds) == 1 and not ds.skipped
    s = ds.scenes[0]
    assert s.scene_id == "s1" and s.category is Category.FLAG
    assert s.candidates.K == 3 and s.ids == [0, 1, 2, 3]
    assert s.sheets[1].effective_accept == frozenset({0}) and s.sheets[1].best == 0
    # 0: 2/3, 2: 2/3 accepted -> ACCEPT {0, 2}; votes 2 -> 2, 0 -> 1, theta = max(1, 1) = 1
    assert s.consensus.accept == (0, 2) and s.consensus.best == (0, 2)
    np.testing.assert_allclose(s.hazard_body_m, [24.0, 10.0])


@pytest.mark.parametrize("kwargs, raters, reason", [
    ({"image": False}, None, "missing image.png"),
    ({"ratings": False}, None, "missing ratings.json"),
    ({}, [{"accept": [1, 7], "best": 1}], "id(s) [7] that the candidate set lacks"),
    ({}, [{"accept": [1], "best": 9}], "id(s) [9] that the candidate set lacks"),
    ({}, [{"accept": [1, 2], "best": [1, 2]}], "2 best picks"),
    ({}, [], "no raters"),
    ({}, [{"accept": [1]}], "missing 'best'"),
    ({}, [{"accept": "1", "best": 1}], "expected a list of integer ids"),
    ({"category": "whale"}, None, "category 'whale' is not one of"),
    ({"hazard": (1.0,)}, None, "hazard_body_m"),
])
def test_bad_scene_is_skipped_with_reason(tmp_path, kwargs, raters, reason):
    write_scene(tmp_path, "bad", raters=raters, **kwargs)
    write_scene(tmp_path, "good")
    ds = load_dataset(tmp_path)
    assert [s.scene_id for s in ds.scenes] == ["good"]
    assert len(ds.skipped) == 1 and ds.skipped[0].scene_id == "bad"
    assert reason in ds.skipped[0].reason


def test_unknown_keys_are_warnings_not_errors(tmp_path):
    write_scene(tmp_path, "s", raters=[{"accept": [1], "best": 1, "score": 3}], extra_meta={"weather": "fog"})
    ds = load_dataset(tmp_path)
    (s,) = ds.scenes
    assert not ds.skipped
    assert any("'score'" in w for w in s.warnings) and any("'weather'" in w for w in s.warnings)


def test_a_jpeg_under_the_png_name_is_read_with_a_warning(tmp_path):
    import cv2

    d = write_scene(tmp_path, "j")
    img = cv2.imread(str(d / "image.png"))
    (d / "image.png").write_bytes(cv2.imencode(".jpg", img)[1].tobytes())
    (s,) = load_dataset(tmp_path).scenes
    assert s.image_size == (160, 90) and "not a PNG" in s.warnings[0]


def test_not_json_and_size_mismatch(tmp_path):
    d = write_scene(tmp_path, "a")
    (d / "ratings.json").write_text("{not json")
    d = write_scene(tmp_path, "b")
    from evaluation_fixtures import CAMERA

    CAMERA.scaled(320, 180).to_yaml(d / "camera.yaml")
    d = write_scene(tmp_path, "c")
    (d / "image.png").write_bytes(b"GIF89a not a png")
    ds = load_dataset(tmp_path)
    reasons = {s.scene_id: s.reason for s in ds.skipped}
    assert "ratings.json is not valid JSON" in reasons["a"]
    assert "160x90 but camera.yaml says 320x180" in reasons["b"]
    assert "not a PNG file and cannot be decoded" in reasons["c"]
    assert len(ds) == 0


def test_missing_dataset_folder_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="dataset folder not found"):
        load_dataset(tmp_path / "nope")


def test_parse_ratings_direct():
    with pytest.raises(SceneError, match="expected an object"):
        parse_ratings([1, 2])
    with pytest.raises(SceneError, match="expected one integer id"):
        parse_ratings({"raters": [{"accept": [1], "best": True}]})
    (s,) = parse_ratings({"raters": [{"accept": [1], "best": [1]}]})
    assert s.best == 1


def test_response_cache_survives_a_torn_line(tmp_path):
    path = tmp_path / "c" / "responses.jsonl"
    cache = ResponseCache(path)
    k1, k2 = request_hash({"a": 1, "b": [1, 2]}), request_hash({"b": [1, 2], "a": 2})
    assert request_hash({"b": [1, 2], "a": 1}) == k1   # key order does not matter
    cache.put(k1, {"content": "x"}, {"a": 1})
    with open(path, "a") as fh:                         # a process killed mid-write
        fh.write('{"key": "zzz", "resp')
    again = ResponseCache(path)
    assert again.torn_lines == 1 and again.get(k1) == {"content": "x"} and again.get(k2) is None
    again.put(k2, {"content": "y"})
    third = ResponseCache(path)
    assert third.get(k2) == {"content": "y"} and third.get(k1) == {"content": "x"}
    lines = [json.loads(x) for x in path.read_text().splitlines() if x.startswith('{"key"') and x.endswith("}")]
    assert {e["key"] for e in lines} >= {k1, k2}
