"""Atomic file output shared by every package: nothing half-written is left under a result's name.

A result is written to a temporary file in the same directory and renamed onto its
final name only when the write succeeded; on any error the temporary file is removed.
"""
from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path

__all__ = ["atomic_path", "atomic_write_text", "FILE_MODE"]

#: Mode of a finished file: readable by everyone, as an ordinary ``open`` would leave it
#: (``mkstemp`` creates 0600 files).
FILE_MODE = 0o644


@contextmanager
def atomic_path(path, suffix: str | None = None):
    """Yield a temporary file name beside ``path``; it is renamed onto ``path`` if the block succeeds.

    Parameters
    ----------
    path : str or Path
        Final file name; its directory must exist.
    suffix : str, optional
        Suffix of the temporary name (default: that of ``path``), for writers that choose
        the format by it or append their own (``numpy.savez`` adds ``.npz`` otherwise).

    Yields
    ------
    str
        The temporary file name (the file exists and is empty).
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=path.suffix if suffix is None else suffix,
                               dir=path.parent)
    os.close(fd)
    try:
        yield tmp
        os.chmod(tmp, FILE_MODE)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def atomic_write_text(path, text: str) -> None:
    """Write ``text`` (UTF-8, ``\\n`` line ends) to ``path`` through :func:`atomic_path`."""
    with atomic_path(path, suffix=".tmp") as tmp:
        with open(tmp, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(text)
