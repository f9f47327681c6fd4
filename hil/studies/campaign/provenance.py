"""What a finished case depends on besides its scenario: referenced files, the code, the worker's environment.

A case's ``case_id`` hashes its scenario as written (file references as
written), so it does not change when a referenced file is edited or the code
changes. Each finished case therefore also records its **provenance**:

- ``inputs``: the SHA-1 of the content of every file its scenario references
  (:data:`hil.studies.campaign.spec.PATH_KEYS`: ``vessel``, ``scene``),
  by absolute path;
- ``code``: :func:`code_fingerprint`, a SHA-1 over the Python sources of the
  packages that compute a case (``vessel_model``, ``allocation``,
  ``guidance``, ``lookout``, ``hil`` without the command line and the
  campaign's own bookkeeping) and of a custom runner's module.

On resume :func:`stale_reasons` compares them with the current files and
code: a case whose inputs or code changed is run again, and the campaign says
why.

Environment failures (:func:`environment_error`) are the faults of the
machine a case ran on, not of the case: its runner cannot be imported there,
or a referenced file is missing or unreadable there. They are recorded as
``status: environment`` and always run again on resume.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
from functools import lru_cache
from pathlib import Path

__all__ = ["referenced_files", "file_digest", "input_digests", "code_fingerprint", "stale_reasons",
           "environment_error", "unreadable", "CODE_PACKAGES"]

#: Packages whose sources make the code fingerprint.
CODE_PACKAGES = ("vessel_model", "allocation", "guidance", "lookout", "hil")
#: Parts of ``hil`` that do not change what a case computes (left out of the fingerprint).
_NOT_CASE_CODE = (("hil", "cli"), ("hil", "studies", "campaign", "execute.py"),
                  ("hil", "studies", "campaign", "executors.py"), ("hil", "studies", "campaign", "report.py"),
                  ("hil", "studies", "campaign", "provenance.py"), ("hil", "studies", "campaign_limits.py"))


def referenced_files(scenario: dict, keys=("vessel", "scene")) -> list:
    """The absolute file names a resolved scenario references (its ``keys`` that hold a string)."""
    out = []
    for k in keys:
        v = scenario.get(k) if isinstance(scenario, dict) else None
        if isinstance(v, str) and v and os.path.isabs(v):
            out.append(v)
    return out


def file_digest(path: str):
    """SHA-1 of the file's content, or None when it cannot be read."""
    h = hashlib.sha1()
    try:
        with open(path, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                h.update(block)
    except OSError:
        return None
    return h.hexdigest()


def input_digests(scenario: dict, cache: dict | None = None) -> dict:
    """``{path: sha1}`` of the files ``scenario`` references (``cache``: digests already computed)."""
    out = {}
    for p in referenced_files(scenario):
        if cache is not None and p in cache:
            out[p] = cache[p]
            continue
        out[p] = file_digest(p)
        if cache is not None:
            cache[p] = out[p]
    return out


def _sources(package: str) -> list:
    spec = importlib.util.find_spec(package)
    if spec is None or not spec.submodule_search_locations:
        return []
    root = Path(list(spec.submodule_search_locations)[0])
    files = []
    for p in sorted(root.rglob("*.py")):
        rel = (package,) + p.relative_to(root).parts
        if any(rel[:len(skip)] == skip for skip in _NOT_CASE_CODE):
            continue
        files.append((("/".join(rel)), p))
    return files


@lru_cache(maxsize=8)
def code_fingerprint(extra_module: str | None = None) -> str:
    """SHA-1 (12 hex digits) of the sources that compute a case (see the module docstring).

    ``extra_module``: the module of a custom runner, whose source is included.
    """
    h = hashlib.sha1()
    files = [f for pkg in CODE_PACKAGES for f in _sources(pkg)]
    if extra_module and extra_module.split(".")[0] not in CODE_PACKAGES:
        spec = importlib.util.find_spec(extra_module)
        if spec is not None and spec.origin and spec.origin.endswith(".py"):
            files.append((extra_module, Path(spec.origin)))
    for name, p in files:
        h.update(name.encode())
        try:
            h.update(p.read_bytes())
        except OSError:
            h.update(b"?")
    return h.hexdigest()[:12]


def stale_reasons(rec: dict, inputs: dict, code: str) -> list:
    """Why the finished record ``rec`` no longer matches the current inputs and code (empty: up to date)."""
    out = []
    old = rec.get("provenance")
    if not isinstance(old, dict):
        return ["recorded without provenance (an older campaign)"]
    old_inputs = old.get("inputs") or {}
    for p, digest in inputs.items():
        if old_inputs.get(p) != digest:
            out.append(f"{Path(p).name} changed" if p in old_inputs else f"{Path(p).name} is new")
    if old.get("code") != code:
        out.append(f"code changed ({old.get('code')} -> {code})")
    return out


def unreadable(paths) -> list:
    """The paths of ``paths`` that this process cannot read (missing, not a file, no permission)."""
    return [p for p in paths if not (os.path.isfile(p) and os.access(p, os.R_OK))]


def environment_error(exc: BaseException, scenario: dict):
    """A one-line reason when ``exc`` is the fault of the machine (not of the case), else None.

    Environment faults: a module that cannot be imported (the runner or a package it needs is not
    installed there), or a referenced file that is missing or unreadable there.
    """
    if isinstance(exc, ImportError):
        return f"cannot import {exc.name or 'a module'} here: {exc}"
    if isinstance(exc, (FileNotFoundError, PermissionError, IsADirectoryError)):
        name = getattr(exc, "filename", None)
        refs = referenced_files(scenario)
        if name is not None and any(os.path.abspath(str(name)) == os.path.abspath(r) for r in refs):
            return f"referenced file {name} cannot be read here ({exc.strerror or type(exc).__name__})"
    return None
