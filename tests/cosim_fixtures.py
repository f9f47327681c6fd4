"""Session-wide artefacts for the FMU and co-simulation tests.

The real FMUs are built once per test session (in a pytest temporary
folder) and shared by ``tests/fmi/``;
the fresh virtual environment with only fmpy is created once per session.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

_CACHE: dict = {}


def built_fmus(tmp_path_factory, kinds=("native", "python")) -> Path:
    """Folder with the requested FMUs, built once per session."""
    from hil.fmi.fmu import build_fmus

    root = _CACHE.get("dir")
    if root is None:
        root = _CACHE["dir"] = tmp_path_factory.mktemp("fmus")
    missing = [k for k in kinds if k not in _CACHE]
    if missing:
        out = build_fmus(root, missing)
        _CACHE.update(out)
    return root


@pytest.fixture(scope="session")
def fmu_dir(tmp_path_factory) -> Path:
    """``Vessel.fmu`` and ``VesselPython.fmu``."""
    return built_fmus(tmp_path_factory, ("native", "python"))


@pytest.fixture(scope="session")
def fresh_venv(tmp_path_factory) -> Path:
    """Python of a new venv that has fmpy (from PyPI) but not this project."""
    if "venv" in _CACHE:
        return _CACHE["venv"]
    d = tmp_path_factory.mktemp("fresh_venv")
    subprocess.run([sys.executable, "-m", "venv", str(d)], check=True)
    py = d / "bin" / "python"
    env = dict(os.environ, PIP_DISABLE_PIP_VERSION_CHECK="1")
    env.pop("PYTHONPATH", None)
    proc = subprocess.run([str(py), "-m", "pip", "install", "--quiet", "fmpy"], capture_output=True,
                          text=True, env=env, timeout=600)
    if proc.returncode != 0:
        pytest.fail(f"pip install fmpy into a fresh venv failed:\n{proc.stderr[-2000:]}")
    _CACHE["venv"] = py
    return py
