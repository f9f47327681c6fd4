"""Atomic file output: a result appears whole under its name or not at all."""
import stat

import pytest

from vessel_model.files import atomic_path, atomic_write_text


def test_atomic_write_text_writes_readable_file(tmp_path):
    out = tmp_path / "summary.json"
    atomic_write_text(out, "{}\n")
    assert out.read_text(encoding="utf-8") == "{}\n"
    assert stat.S_IMODE(out.stat().st_mode) == 0o644
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]


def test_atomic_path_keeps_old_file_and_leaves_no_temporary_on_error(tmp_path):
    out = tmp_path / "map.png"
    out.write_bytes(b"old")
    with pytest.raises(RuntimeError, match="boom"):
        with atomic_path(out) as tmp:
            assert tmp.endswith(".png")
            with open(tmp, "wb") as fh:
                fh.write(b"half")
            raise RuntimeError("boom")
    assert out.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["map.png"]


def test_atomic_path_suffix_override(tmp_path):
    out = tmp_path / "cache"
    with atomic_path(out, suffix=".part.npz") as tmp:
        assert tmp.endswith(".part.npz")
        with open(tmp, "wb") as fh:
            fh.write(b"x")
    assert out.read_bytes() == b"x"
