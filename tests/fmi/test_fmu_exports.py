"""The native FMUs export the FMI 2.0 functions and nothing else, and a host cannot replace their internals.

``nm -D`` lists the dynamic symbols of both shared objects: only ``fmi2*`` may
be defined there (DAQP, linked statically into MotionControl, stays internal).
The interposition test loads a library with a no-op ``update_d`` (a DAQP
function) ``RTLD_GLOBAL`` into the host process before the FMU, as a host
built with ``-rdynamic`` would provide it; the FMU must still solve its QP.
"""
from __future__ import annotations

import subprocess
import sys
import textwrap
import zipfile
from pathlib import Path

import pytest

from cosim_fixtures import built_fmus

pytestmark = pytest.mark.integration

ROOT = Path(__file__).resolve().parents[2]
#: symbols the C runtime puts into every shared object (not ours to hide)
CRT = {"_init", "_fini", "__bss_start", "_edata", "_end"}


def _so(tmp_path, fmus: Path, name: str) -> Path:
    with zipfile.ZipFile(fmus / f"{name}.fmu") as zf:
        zf.extract(f"binaries/linux64/{name}.so", tmp_path)
    return tmp_path / f"binaries/linux64/{name}.so"


def _defined_dynamic(so: Path) -> list:
    out = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    return [line.split()[-1] for line in out.splitlines() if line.strip()]


@pytest.mark.parametrize("name", ["Vessel", "MotionControl"])
def test_only_fmi2_functions_exported(name, tmp_path_factory, tmp_path):
    fmus = built_fmus(tmp_path_factory, ("native", "control"))
    names = [n for n in _defined_dynamic(_so(tmp_path, fmus, name)) if n not in CRT]
    assert names, "nm -D found no symbols"
    assert [n for n in names if not n.startswith("fmi2")] == []
    for required in ("fmi2Instantiate", "fmi2DoStep", "fmi2FreeInstance", "fmi2GetReal", "fmi2SetReal"):
        assert required in names


def test_daqp_linked_in_but_hidden(tmp_path_factory, tmp_path):
    """The solver is there (static symbol table), just not in the dynamic one."""
    so = _so(tmp_path, built_fmus(tmp_path_factory, ("control",)), "MotionControl")
    static = subprocess.run(["nm", str(so)], capture_output=True, text=True, check=True).stdout
    assert " update_d" in static and " daqp_solve" in static
    undefined = subprocess.run(["nm", "-D", "--undefined-only", str(so)], capture_output=True, text=True,
                               check=True).stdout
    assert "update_d" not in undefined and "daqp" not in undefined


_HOST = textwrap.dedent("""
    import ctypes, json, sys
    ctypes.CDLL(sys.argv[1], mode=ctypes.RTLD_GLOBAL)      # the hostile library, first in the global scope
    import numpy as np
    from hil.fmi.cosim.crosscheck import lockstep
    from hil.loop.scenario import Scenario
    r = lockstep(Scenario.from_yaml(sys.argv[2]), sys.argv[3], n_steps=60)
    n = r["cmd_c"].shape[1] // 2
    print(json.dumps({"max_thrust_c": float(np.max(np.abs(r["cmd_c"][:, :n]))),
                      "max_cmd_diff": float(np.max(np.abs(r["cmd_c"] - r["cmd_py"])))}))
""")


def test_host_library_cannot_replace_the_solver(tmp_path_factory, tmp_path):
    fmus = built_fmus(tmp_path_factory, ("control",))
    fake = tmp_path / "fake.c"
    fake.write_text("void update_d(void *work) { (void)work; }\nvoid tic(void *t) { (void)t; }\n")
    lib = tmp_path / "libfake.so"
    subprocess.run(["gcc", "-shared", "-fPIC", str(fake), "-o", str(lib)], check=True)
    script = tmp_path / "host.py"
    script.write_text(_HOST)
    proc = subprocess.run([sys.executable, str(script), str(lib), str(ROOT / "scenarios" / "los_transit.yaml"),
                           str(fmus / "MotionControl.fmu")], capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    import json

    r = json.loads(proc.stdout.strip().splitlines()[-1])
    assert r["max_thrust_c"] > 1.0           # the FMU's own DAQP ran, not the no-op
    assert r["max_cmd_diff"] <= 1e-5         # and gave the Python allocator's commands
