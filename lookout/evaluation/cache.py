"""Request-hash -> response store that makes evaluation runs resumable.

Every model call (selector or judge) is described by a JSON-serialisable
request description; its SHA-256 over canonical JSON (sorted keys, no
whitespace) is the key. Responses are appended to a JSON-lines file, one
``{"key": ..., "request": {...}, "response": {...}}`` object per line, and
flushed to disk after every call, so a run killed at any moment loses at
most the calls in flight. On load, a torn last line (the process died while
writing it) is ignored; later lines for the same key win.
"""
from __future__ import annotations

import hashlib
import json
import os
import threading
from pathlib import Path

from vessel_model.config import ConfigError

__all__ = ["ResponseCache", "request_hash"]


def request_hash(request: dict) -> str:
    """SHA-256 hex digest of the canonical JSON form of ``request``."""
    blob = json.dumps(request, sort_keys=True, separators=(",", ":"), ensure_ascii=True)
    return hashlib.sha256(blob.encode("utf-8")).hexdigest()


class ResponseCache:
    """Append-only, thread-safe response store.

    Parameters
    ----------
    path : str or Path or None
        JSON-lines file; created (with parents) on first write. ``None`` keeps
        the cache in memory only.

    Attributes
    ----------
    hits, misses, stored : int
        Counters for this process (a rerun of a finished evaluation reports
        ``misses == 0``).
    """

    def __init__(self, path=None):
        self.path = Path(path) if path is not None else None
        self._data: dict[str, dict] = {}
        self._lock = threading.Lock()
        self.hits = 0
        self.misses = 0
        self.stored = 0
        self.torn_lines = 0
        if self.path is not None and self.path.is_file():
            self._load()

    def _load(self) -> None:
        """Read the entries; a torn line (a write cut by a crash) is skipped and counted.

        A file that is not a response cache at all (not UTF-8 text, or lines of which none is an entry, short
        of one unterminated last line) raises :class:`~vessel_model.config.ConfigError`: the cache appends to
        its file, and must not append to someone else's.
        """
        try:
            with open(self.path, "r", encoding="utf-8") as fh:
                text = fh.read()
        except UnicodeDecodeError as exc:
            raise ConfigError(self.path, None, f"not a response cache: not UTF-8 text (byte {exc.start}); expected "
                                               "the JSON lines of an earlier evaluation, or a new file") from None
        last_torn = False
        for line in text.splitlines():
            line = line.strip()
            if not line:
                continue
            try:
                entry = json.loads(line)
                self._data[str(entry["key"])] = entry["response"]
                last_torn = False
            except (json.JSONDecodeError, KeyError, TypeError, IndexError):
                self.torn_lines += 1
                last_torn = True
        if self.torn_lines and not self._data and not (self.torn_lines == 1 and last_torn
                                                        and not text.endswith("\n")):
            raise ConfigError(self.path, None, f"not a response cache: none of its {self.torn_lines} lines is a cache "
                                               "entry ({\"key\": ..., \"response\": ...}); expected the JSON lines "
                                               "of an earlier evaluation, or a new file")

    def __len__(self) -> int:
        return len(self._data)

    def __contains__(self, key: str) -> bool:
        return key in self._data

    def get(self, key: str):
        """The stored response for ``key`` or ``None`` (counts a hit or a miss)."""
        with self._lock:
            out = self._data.get(key)
            if out is None:
                self.misses += 1
            else:
                self.hits += 1
            return out

    def put(self, key: str, response: dict, request: dict | None = None) -> None:
        """Store ``response`` under ``key`` and append it to the file at once."""
        line = json.dumps({"key": key, "request": request, "response": response},
                          sort_keys=True, ensure_ascii=True)
        with self._lock:
            self._data[key] = response
            self.stored += 1
            if self.path is None:
                return
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(self.path, "a", encoding="utf-8") as fh:
                # a torn line from an earlier crash must not swallow this one
                if fh.tell() > 0 and not self._ends_with_newline():
                    fh.write("\n")
                fh.write(line + "\n")
                fh.flush()
                os.fsync(fh.fileno())

    def _ends_with_newline(self) -> bool:
        with open(self.path, "rb") as fh:
            fh.seek(-1, os.SEEK_END)
            return fh.read(1) == b"\n"
