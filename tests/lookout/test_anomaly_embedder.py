"""The numpy MiniLM embedder against sentence-transformers reference embeddings and the Rust tokenizer."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from anomaly_fixtures import minilm, needs_minilm  # noqa: F401
from lookout.anomaly import HashingEmbedder, get_embedder

REFERENCE = Path(__file__).with_name("anomaly_minilm_reference.json")


@needs_minilm
def test_matches_sentence_transformers_reference(minilm):
    ref = json.loads(REFERENCE.read_text())
    v = minilm.embed(ref["texts"])
    np.testing.assert_allclose(v, np.array(ref["embeddings"]), atol=2e-6)
    np.testing.assert_allclose(np.linalg.norm(v, axis=1), 1.0, rtol=1e-5)
    assert v.shape == (len(ref["texts"]), 384) and minilm.dim == 384


@needs_minilm
def test_batching_does_not_change_embeddings(minilm):
    texts = ["short", "a much longer sentence about a ferry leaving the quay in light rain", "two words"]
    together = minilm.embed(texts)
    alone = np.vstack([minilm.embed([t]) for t in texts])
    np.testing.assert_allclose(together, alone, atol=1e-5)


@needs_minilm
def test_tokenizer_matches_huggingface_tokenizers(minilm):
    tokenizers = pytest.importorskip("tokenizers")
    from lookout.anomaly.embedder import minilm_model_dir

    ref = tokenizers.Tokenizer.from_file(str(minilm_model_dir() / "tokenizer.json"))
    ref.no_padding()
    ref.no_truncation()
    texts = ["A ferry crosses the calm harbour past moored sailboats.",
             "Café naïve résumé — it's 3.5m! Über-cool, #tags & [brackets]",
             "东京 harbour 港", "  \t weird\u00a0spaces\u200b here  ", "unbelievably-hyphenated pontoon's",
             "RIB @ 12:30, 0.5 kn; MOB?!"]
    for t in texts:
        assert minilm.tokenizer.encode(t) == ref.encode(t).ids, t


@needs_minilm
def test_truncation_to_max_length(minilm):
    ids = minilm.tokenizer.encode("water " * 400)
    assert len(ids) == 256 and ids[0] == minilm.tokenizer.cls_id and ids[-1] == minilm.tokenizer.sep_id


def test_hashing_embedder_is_deterministic_and_unit():
    a, b = HashingEmbedder(64), HashingEmbedder(64)
    x = a.embed(["calm water ahead", "smoke and fire", "", "Calm WATER ahead!"])
    np.testing.assert_array_equal(x, b.embed(["calm water ahead", "smoke and fire", "", "Calm WATER ahead!"]))
    np.testing.assert_allclose(np.linalg.norm(x, axis=1), 1.0)
    np.testing.assert_allclose(x[0], x[3])          # case and punctuation do not matter
    assert get_embedder("hashing:64").id == a.id
    with pytest.raises(ValueError, match="unknown embedder"):
        get_embedder("bert")
