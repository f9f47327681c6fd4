"""The installed package works outside the repository, on the oldest and newest Python it claims.

One wheel is built from a copy of the source tree (no stale ``build/``, nothing
written into the checkout), then installed into a fresh virtual environment
per interpreter: the one running the tests, and the oldest and the newest
Python of the ``Programming Language :: Python :: 3.x`` classifiers in
pyproject.toml (the versions the README states). Each runs the CLI from an
empty temporary folder with no repository on the path: ``demo --no-frames``,
``simulate dp_hold`` (a shipped name) and ``fmu build --only native``, plus
the error paths a new user meets first. A missing interpreter is skipped
with the reason. Virtual environments are made by uv (the ``test`` extra)
from its cache, so a warm run costs seconds per environment; without uv,
venv + pip do the same, slower.
"""
from __future__ import annotations

import glob
import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = [pytest.mark.packaging, pytest.mark.integration]

ROOT = Path(__file__).resolve().parents[2]
#: What a wheel is built from (everything else in the checkout is not packaged).
SOURCE_IGNORE = shutil.ignore_patterns(".git", ".venv*", "build", "dist", "out", "*.egg-info", "__pycache__",
                                       ".pytest_cache", ".hypothesis", "tests", "benchmarks", "docs", "*.fmu")


def claimed_versions() -> list:
    """``(3, x)`` of every Python classifier in pyproject.toml, sorted (regex: tomllib is 3.11+)."""
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    found = {int(m) for m in re.findall(r"Programming Language :: Python :: 3\.(\d+)\"", text)}
    return [(3, m) for m in sorted(found)]


def _uv() -> str | None:
    try:
        from uv import find_uv_bin
        return find_uv_bin()
    except (ImportError, FileNotFoundError):
        return shutil.which("uv")


def _version_of(exe) -> tuple | None:
    try:
        out = subprocess.run([str(exe), "-c", "import sys, venv; print(*sys.version_info[:2])"],
                             capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return tuple(int(v) for v in out.stdout.split()) if out.returncode == 0 else None


def find_python(version: tuple) -> str | None:
    """An interpreter of ``version``: pyenv's versions first, then PATH (pyenv shims excluded)."""
    major, minor = version
    pyenv = Path(os.environ.get("PYENV_ROOT", Path.home() / ".pyenv"))
    candidates = sorted(glob.glob(str(pyenv / "versions" / f"{major}.{minor}.*" / "bin" / f"python{major}.{minor}")),
                        reverse=True)
    for d in os.environ.get("PATH", "").split(os.pathsep):
        if d and "shims" not in Path(d).parts:
            candidates.append(str(Path(d) / f"python{major}.{minor}"))
    for exe in candidates:
        if Path(exe).is_file() and _version_of(exe) == version:
            return exe
    return None


def _clean_env(venv: Path) -> dict:
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PYTHONSTARTUP", "PYTHONSAFEPATH")}
    env["PATH"] = str(venv / "bin") + os.pathsep + env.get("PATH", "")
    env.update(MPLBACKEND="Agg", UV_PYTHON_DOWNLOADS="never", PYTHONNOUSERSITE="1", TQDM_DISABLE="1")
    return env


def _run(cmd, cwd, env, timeout=300) -> subprocess.CompletedProcess:
    res = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    return res


def _check(res, what):
    assert res.returncode == 0, f"{what} failed ({res.returncode}):\n{res.stdout[-3000:]}\n{res.stderr[-3000:]}"
    return res


@pytest.fixture(scope="module")
def source_copy(tmp_path_factory) -> Path:
    """What would be packaged, copied out of the checkout (builds write nothing into it)."""
    src = tmp_path_factory.mktemp("source") / "semantic-lookout"
    shutil.copytree(ROOT, src, ignore=SOURCE_IGNORE)
    return src


@pytest.fixture(scope="module")
def wheel(tmp_path_factory, source_copy) -> Path:
    """One wheel of the current tree, built from a copy of it."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = source_copy
    dist = tmp / "dist"
    uv = _uv()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    if uv:
        # sdist first, then the wheel from the sdist: the sdist must carry scenarios/ too
        cmd = [uv, "build", "-q", "--out-dir", dist, "-p", sys.executable, src]
    else:
        cmd = [sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", dist, src]
    _check(_run(cmd, tmp, env), "building the wheel")
    wheels = sorted(dist.glob("semantic_lookout-*.whl"))
    assert len(wheels) == 1, f"expected one wheel in {dist}, got {wheels}"
    return wheels[0]


def test_wheel_ships_the_examples_in_the_package_namespace(wheel):
    import zipfile

    names = zipfile.ZipFile(wheel).namelist()
    shipped = {n for n in names if n.startswith("hil/example_files/")}
    source = {"hil/example_files/" + p.relative_to(ROOT / "scenarios").as_posix()
              for p in (ROOT / "scenarios").rglob("*.yaml")}
    assert source and source <= shipped, f"not in the wheel: {sorted(source - shipped)}"
    assert {"hil/example_files/dp_hold.yaml", "hil/example_files/scenes/fire_boat_ahead.yaml",
            "hil/example_files/cameras/milliampere1_forward.yaml"} <= shipped
    assert not [n for n in names if n.split("/")[0] == "scenarios"], "a top-level 'scenarios' in site-packages"
    assert "hil/fmi/fmu/native/vessel_fmu2.c" in names and "vessel_model/data/milliampere1.yaml" in names
    meta = zipfile.ZipFile(wheel).read(next(n for n in names if n.endswith(".dist-info/METADATA"))).decode()
    assert "License-Expression: BSD-3-Clause" in meta
    assert re.search(r"^Requires-Dist: libcosimpy.*extra == \"osp\"", meta, re.M), "libcosimpy must be the osp extra"
    assert "Requires-Python: >=3.10" in meta


def _interpreters():
    current = tuple(sys.version_info[:2])
    claimed = claimed_versions()
    wanted = [("current", current)]
    if claimed:
        wanted += [(f"oldest", claimed[0]), ("newest", claimed[-1])]
    seen, out = set(), []
    for label, v in wanted:
        if v not in seen:
            seen.add(v)
            out.append(pytest.param(label, v, id=f"py{v[0]}.{v[1]}-{label}"))
    return out


@pytest.mark.parametrize("label, version", _interpreters())
def test_installed_cli_runs_from_an_empty_folder(wheel, tmp_path, label, version):
    exe = getattr(sys, "_base_executable", sys.executable) if label == "current" else find_python(version)
    if exe is None:
        pytest.skip(f"Python {version[0]}.{version[1]} ({label} claimed) is not on this machine "
                    f"(looked in pyenv's versions and on PATH)")
    venv = tmp_path / "venv"
    env = _clean_env(venv)
    uv = _uv()
    if uv:
        _check(_run([uv, "venv", "-q", "-p", exe, venv], tmp_path, env), "uv venv")
        _check(_run([uv, "pip", "install", "-q", "-p", venv / "bin" / "python", wheel], tmp_path, env, timeout=900),
               "installing the wheel")
    else:
        _check(_run([exe, "-m", "venv", venv], tmp_path, env), "python -m venv")
        _check(_run([venv / "bin" / "python", "-m", "pip", "install", "-q", wheel], tmp_path, env, timeout=900),
               "installing the wheel")
    work = tmp_path / "work"
    work.mkdir()
    site = json.loads(_check(_run([venv / "bin" / "python", "-c",
                                   "import json, sys, hil, hil.examples as e, importlib.util as u; "
                                   "print(json.dumps([hil.__file__, str(e.examples_root()), sys.version_info[:2], "
                                   "u.find_spec('scenarios') is None]))"], work, env), "import").stdout)
    assert Path(site[0]).is_relative_to(venv) and not Path(site[0]).is_relative_to(ROOT), site
    assert Path(site[1]).parts[-2:] == ("hil", "example_files"), site
    assert tuple(site[2]) == version and site[3], site

    cli = venv / "bin" / "semantic-lookout"
    out = _check(_run([cli, "--version"], work, env), "--version").stdout
    assert out.startswith(f"semantic-lookout 0.1.0 (Python {version[0]}.{version[1]}."), out
    for lib in ("casadi", "fmpy", "libcosimpy", "opencv", "onnxruntime"):
        assert lib in out, out

    res = _check(_run([cli, "simulate", "dp_hold", "--out", "dp", "--quiet", "--verbose"], work, env),
                 "simulate dp_hold")
    summary = json.loads((work / "dp" / "summary.json").read_text())
    assert summary["complete"] and summary["scenario"] == "dp_hold"
    assert Path(summary["source"]).is_relative_to(venv), summary["source"]   # the shipped copy
    assert summary["dp_position_error_rms_m"] < 0.5 and summary["dp_heading_error_rms_deg"] < 2.0
    assert "shipped scenario" in res.stderr

    _check(_run([cli, "demo", "--no-frames", "--out", "demo"], work, env), "demo --no-frames")
    demo = json.loads((work / "demo" / "summary.json").read_text())
    assert demo["complete"] and demo["event_order_ok"] and demo["voyage_plan_unchanged"], demo
    assert demo["choice_id"] >= 0 and (work / "demo" / "map.png").is_file()

    _check(_run([cli, "fmu", "build", "--only", "native", "--out", "fmus"], work, env), "fmu build --only native")
    fmu = work / "fmus" / "Vessel.fmu"
    assert fmu.is_file() and fmu.stat().st_size > 1000
    import zipfile
    assert "modelDescription.xml" in zipfile.ZipFile(fmu).namelist()

    bad = _run([cli, "simulate", "dp_hol", "--out", "x"], work, env)
    assert bad.returncode == 2 and "dp_hold" in bad.stderr and "los_transit" in bad.stderr, bad.stderr
    assert not (work / "x").exists()

    osp = _run([cli, "cosim", "dp_hold", "--engine", "libcosim", "--out", "c"], work, env)
    assert osp.returncode == 2 and "semantic-lookout[osp]" in osp.stderr, osp.stderr

    _check(_run([cli, "examples", "--copy", "ex"], work, env), "examples --copy")
    assert (work / "ex" / "demo_harbour.yaml").is_file() and (work / "ex" / "scenes" / "harbour_demo_fire.yaml").is_file()


def test_editable_install_finds_the_examples_in_the_source_tree(source_copy, tmp_path):
    """``pip install -e``: the examples are the tree's own scenarios/ (setuptools' editable finder does not
    make the mapped data package importable, which is why :mod:`hil.examples` looks by path)."""
    uv = _uv()
    venv = tmp_path / "venv"
    env = _clean_env(venv)
    exe = getattr(sys, "_base_executable", sys.executable)
    if uv:
        _check(_run([uv, "venv", "-q", "-p", exe, venv], tmp_path, env), "uv venv")
        _check(_run([uv, "pip", "install", "-q", "-p", venv / "bin" / "python", "-e", source_copy], tmp_path, env,
                    timeout=900), "editable install")
    else:
        _check(_run([exe, "-m", "venv", venv], tmp_path, env), "python -m venv")
        _check(_run([venv / "bin" / "python", "-m", "pip", "install", "-q", "-e", source_copy], tmp_path, env,
                    timeout=900), "editable install")
    work = tmp_path / "work"
    work.mkdir()
    cli = venv / "bin" / "semantic-lookout"
    out = _check(_run([cli, "examples", "--kind", "scenario", "--paths"], work, env), "examples").stdout
    assert str(source_copy / "scenarios" / "dp_hold.yaml") in out, out
    _check(_run([cli, "simulate", "dp_hold", "--out", "dp", "--quiet", "--no-plots"], work, env), "simulate")
    summary = json.loads((work / "dp" / "summary.json").read_text())
    assert Path(summary["source"]) == source_copy / "scenarios" / "dp_hold.yaml"
