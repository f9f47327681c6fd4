"""The allocation step as machine code (allocation.compiled): same numbers as the CasADi function, cached, and a
clear fallback when there is no compiler."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from allocation import AllocationMode, AzimuthAllocator
from allocation import qp as qp_module
from vessel_model import milliampere

ROOT = Path(__file__).resolve().parents[1]
DT = 0.05


@pytest.fixture
def fresh_builds(monkeypatch):
    """No step shared from earlier allocators of this process (each allocator here builds its own)."""
    monkeypatch.setattr(qp_module, "_BUILT", {})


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
    libs = list((tmp_path / "cache" / "allocation").glob("azimuth_allocation-*.so"))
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
