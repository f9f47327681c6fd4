"""The allocation and plant steps as machine code (vessel_model.compiled): the numbers of the CasADi functions,
bit for bit, a cache that another process loads without a compiler, and a clear fallback without one."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from allocation import AllocationMode, AzimuthAllocator
from allocation import qp as qp_module
from vessel_model import Plant, milliampere
from vessel_model import vessel as vessel_module

ROOT = Path(__file__).resolve().parents[2]
DT = 0.05


@pytest.fixture
def fresh_builds(monkeypatch):
    """No step shared from earlier allocators or plants of this process (each here builds its own)."""
    monkeypatch.setattr(qp_module, "_BUILT", {})
    monkeypatch.setattr(vessel_module, "_STEP_FUNCTIONS", {})


def _history(alloc, taus, modes):
    out = []
    for tau, mode in zip(taus, modes):
        r = alloc.allocate(tau, mode)
        out.append(np.concatenate([r.f, r.alpha, r.tau, [r.feasible, r.ok]]))
    return np.array(out), alloc.state["memory"]


def test_compiled_step_gives_the_numbers_of_the_casadi_function(fresh_builds):
    """A random history through both dp and transit, with infeasible demands: every output equal, bit for bit."""
    params = milliampere()
    compiled = AzimuthAllocator(params, DT, compiled="on")
    plain = AzimuthAllocator(params, DT, compiled="off")
    assert compiled.compiled_note == "compiled" and plain.compiled_note.startswith("off")
    assert compiled._step_fn is not compiled._solve_fn and plain._step_fn is plain._solve_fn
    rng = np.random.default_rng(7)
    taus = np.cumsum(rng.normal(0.0, 60.0, (1500, 3)), axis=0) * np.array([1.0, 0.6, 0.8])
    taus[700:720] *= 20.0                                   # far beyond the capacity: slack steps
    modes = [AllocationMode.TRANSIT if (k // 300) % 2 else AllocationMode.DP for k in range(len(taus))]
    a, mem_a = _history(compiled, taus, modes)
    b, mem_b = _history(plain, taus, modes)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(mem_a, mem_b)
    assert not a[700:720, -2].all(), "the history has infeasible steps"


def test_the_library_is_cached_and_reused_by_another_process(tmp_path, fresh_builds, monkeypatch):
    monkeypatch.setenv("SEMANTIC_LOOKOUT_CACHE", str(tmp_path / "cache"))
    AzimuthAllocator(milliampere(), DT, compiled="on")
    libs = list((tmp_path / "cache" / "compiled").glob("azimuth_allocation-*.so"))
    assert len(libs) == 1
    stamp = libs[0].stat().st_mtime_ns
    code = ("import sys; from allocation import AzimuthAllocator; from vessel_model import milliampere; "
            "a = AzimuthAllocator(milliampere(), 0.05, compiled='on'); print(a.compiled_note)")
    env = dict(os.environ, PYTHONPATH=str(ROOT), CC="no-such-compiler")   # loading must not need a compiler
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "compiled"
    assert libs[0].stat().st_mtime_ns == stamp and len(list(libs[0].parent.glob("*.so"))) == 1


def test_without_a_compiler_auto_falls_back_and_on_says_what_to_do(tmp_path, fresh_builds, monkeypatch):
    monkeypatch.setenv("SEMANTIC_LOOKOUT_CACHE", str(tmp_path / "empty"))
    monkeypatch.setenv("CC", "no-such-compiler")
    a = AzimuthAllocator(milliampere(), DT)
    assert a._step_fn is a._solve_fn
    assert "not compiled" in a.compiled_note and "no-such-compiler" in a.compiled_note
    for _ in range(60):                                     # 3 s: the azimuths have turned in
        r = a.allocate([150.0, 30.0, -20.0])
    assert r.ok and r.feasible
    np.testing.assert_allclose(r.tau, [150.0, 30.0, -20.0], atol=1e-3)
    with pytest.raises(ValueError, match=r"compiled='on'.*no-such-compiler.*install gcc or set CC"):
        AzimuthAllocator(milliampere(), DT, compiled="on")
    with pytest.raises(ValueError, match="compiled: expected 'auto', 'on' or 'off'"):
        AzimuthAllocator(milliampere(), DT, compiled="yes")


def test_an_unwritable_cache_falls_back_with_the_folder_named(tmp_path, fresh_builds, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("SEMANTIC_LOOKOUT_CACHE", str(blocker))
    a = AzimuthAllocator(milliampere(), DT)
    assert a._step_fn is a._solve_fn and str(blocker) in a.compiled_note
    assert "SEMANTIC_LOOKOUT_CACHE" in a.compiled_note


@pytest.mark.parametrize("wind", [False, True])
def test_compiled_plant_step_gives_the_numbers_of_the_casadi_function(fresh_builds, wind):
    """Random thrust and azimuth commands (and a gusting wind): states, thrusts, azimuths, wrench equal."""
    params = milliampere()
    compiled = Plant(params, current=[0.1, -0.05], n_sub=2, compiled="on")
    plain = Plant(params, current=[0.1, -0.05], n_sub=2, compiled="off")
    assert compiled.compiled_note == "compiled" and plain.compiled_note.startswith("off")
    rng = np.random.default_rng(3)
    for k in range(2000):
        inputs = {"f_cmd": rng.uniform(-300.0, 500.0, 4), "alpha_cmd": rng.uniform(-np.pi, np.pi, 4)}
        if wind:
            inputs["wind"] = np.array([8.0 + 2.0 * np.sin(0.01 * k), 1.0])
        a, b = compiled.step(0.05 * k, 0.05, inputs), plain.step(0.05 * k, 0.05, inputs)
        for name in ("x", "f", "alpha", "tau"):
            np.testing.assert_array_equal(a[name], b[name], err_msg=f"{name} at step {k}")
    assert np.hypot(*a["x"][:2]) > 1.0, "the hull moved"


def test_plant_without_a_compiler_runs_the_casadi_function(tmp_path, fresh_builds, monkeypatch):
    monkeypatch.setenv("SEMANTIC_LOOKOUT_CACHE", str(tmp_path / "empty"))
    monkeypatch.setenv("CC", "no-such-compiler")
    p = Plant(milliampere())
    assert "not compiled" in p.compiled_note and "no-such-compiler" in p.compiled_note
    out = p.step(0.0, 0.05, {"f_cmd": np.full(4, 100.0), "alpha_cmd": np.zeros(4)})
    assert out["f"][0] > 0.0
    with pytest.raises(ValueError, match="compiled='on'.*install gcc or set CC"):
        Plant(milliampere(), compiled="on")
    with pytest.raises(ValueError, match="compiled: expected 'auto', 'on' or 'off'"):
        Plant(milliampere(), compiled="maybe")
