"""The native Vessel.fmu in a plain C host (no Python in the process)."""
from __future__ import annotations

import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from cosim_fixtures import fmu_dir  # noqa: F401 - session fixture
from hil.fmi.fmu.native import fmi2_header_dir
from vessel_model import Vessel

pytestmark = pytest.mark.integration

HOST = r"""
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include "fmi2Functions.h"

#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(lib, #name); \
    if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }

int main(int argc, char **argv) {
    /* argv: so guid vr_thrust1..4 vr_u */
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)
    fmi2CallbackFunctions cb = {0};
    fmi2Component c = fmi2Instantiate("host", fmi2CoSimulation, argv[2], "", &cb, fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
    fmi2ValueReference thr[4];
    fmi2Real f[4] = {100.0, 100.0, 100.0, 100.0};
    for (int i = 0; i < 4; i++) thr[i] = (fmi2ValueReference)atoi(argv[3 + i]);
    fmi2ValueReference vu = (fmi2ValueReference)atoi(argv[7]);
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return 4;
    if (fmi2EnterInitializationMode(c) != fmi2OK || fmi2ExitInitializationMode(c) != fmi2OK) return 4;
    if (fmi2SetReal(c, thr, 4, f) != fmi2OK) return 5;
    double t = 0.0, h = 0.05;
    for (int k = 0; k < 6000; k++, t += h)
        if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) return 6;
    fmi2Real u;
    if (fmi2GetReal(c, &vu, 1, &u) != fmi2OK) return 7;
    printf("%.12f\n", u);
    fmi2Terminate(c);
    fmi2FreeInstance(c);
    return 0;
}
"""


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no C compiler")
def test_native_fmu_runs_in_a_c_host_without_python(fmu_dir, tmp_path):
    with zipfile.ZipFile(fmu_dir / "Vessel.fmu") as zf:
        zf.extract("binaries/linux64/Vessel.so", tmp_path)
    md = read_model_description(str(fmu_dir / "Vessel.fmu"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    (tmp_path / "host.c").write_text(HOST)
    exe = tmp_path / "host"
    subprocess.run(["gcc", "-std=c99", "-D_POSIX_C_SOURCE=200809L", f"-I{fmi2_header_dir()}",
                    str(tmp_path / "host.c"), "-o", str(exe), "-ldl"], check=True, capture_output=True)
    proc = subprocess.run([str(exe), str(tmp_path / "binaries/linux64/Vessel.so"), md.guid,
                           *[str(vr[f"thrust[{i}]"]) for i in range(1, 5)], str(vr["nu[1]"])],
                          capture_output=True, text=True, env={"PATH": "/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stderr
    ldd = subprocess.run(["ldd", str(exe)], capture_output=True, text=True).stdout
    assert "python" not in ldd.lower()
    assert float(proc.stdout) == pytest.approx(Vessel().steady_surge_speed(400.0), rel=0.01)


PY_HOST = r"""
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include "fmi2Functions.h"
#define LOAD(name) name##TYPE *name = (name##TYPE *)dlsym(lib, #name); \
    if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }
static void logger(fmi2ComponentEnvironment e, fmi2String inst, fmi2Status s, fmi2String cat, fmi2String msg, ...) {
    (void)e; (void)cat; fprintf(stderr, "[%s %d] %s\n", inst, (int)s, msg);
}
int main(int argc, char **argv) {
    /* argv: libpython (or "") so guid resource_uri steps: two instances one after the other */
    if (argc < 6) return 2;
    if (argv[1][0] && !dlopen(argv[1], RTLD_NOW | RTLD_GLOBAL)) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    void *lib = dlopen(argv[2], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep) LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    int n = atoi(argv[5]);
    for (int rep = 0; rep < 2; rep++) {
        fmi2Component c = fmi2Instantiate("host", fmi2CoSimulation, argv[3], argv[4], &cb, fmi2False, fmi2True);
        if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
        if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return 4;
        if (fmi2EnterInitializationMode(c) != fmi2OK || fmi2ExitInitializationMode(c) != fmi2OK) return 4;
        double t = 0.0, h = 0.05;
        for (int k = 0; k < n; k++, t += h)
            if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) { fprintf(stderr, "doStep failed at %d\n", k); return 6; }
        fmi2Terminate(c);
        fmi2FreeInstance(c);
    }
    printf("done\n");
    return 0;
}
"""


def _libpython():
    import sysconfig
    from pathlib import Path

    lib = Path(sysconfig.get_config_var("LIBDIR") or "") / (sysconfig.get_config_var("INSTSONAME") or "")
    return lib if lib.is_file() else None


def _py_host(tmp_path):
    (tmp_path / "pyhost.c").write_text(PY_HOST)
    exe = tmp_path / "pyhost"
    subprocess.run(["gcc", "-std=c99", "-D_POSIX_C_SOURCE=200809L", f"-I{fmi2_header_dir()}",
                    str(tmp_path / "pyhost.c"), "-o", str(exe), "-ldl"], check=True, capture_output=True)
    return exe


def _run_in_c_host(exe, fmu, model, tmp_path, libpython, extra_env=None):
    import os
    import site
    import sys
    from pathlib import Path

    d = tmp_path / model
    with zipfile.ZipFile(fmu) as zf:
        zf.extractall(d)
    md = read_model_description(str(fmu))
    root = Path(__file__).resolve().parents[2]
    env = {"PATH": "/usr/bin:/bin",
           "PYTHONPATH": os.pathsep.join([str(root)] + site.getsitepackages()
                                         + [p for p in sys.path if p and Path(p).exists()])}
    env.update(extra_env or {})
    return subprocess.run([str(exe), str(libpython or ""), str(d / "binaries/linux64" / f"{model}.so"), md.guid,
                           (d / "resources").as_uri(), "40"], capture_output=True, text=True, env=env, timeout=300)


@pytest.mark.skipif(shutil.which("gcc") is None, reason="no C compiler")
def test_native_motion_control_runs_in_a_c_host_without_python(tmp_path_factory, tmp_path):
    from cosim_fixtures import built_fmus

    fmus = built_fmus(tmp_path_factory, ("control",))
    proc = _run_in_c_host(_py_host(tmp_path), fmus / "MotionControl.fmu", "MotionControl", tmp_path, None,
                          {"PYTHONPATH": ""})
    assert proc.returncode == 0 and proc.stdout.strip() == "done", proc.stderr


@pytest.mark.skipif(shutil.which("gcc") is None or _libpython() is None,
                    reason="no C compiler or no shared libpython")
@pytest.mark.parametrize("model", ["VesselPython", "MotionControlPython"])
def test_pythonfmu_units_free_cleanly_in_a_c_host_with_libpython(tmp_path_factory, tmp_path, model):
    """Two instances in turn, then process exit: no crash in a CasADi destructor during the
    interpreter's last garbage collection (the cores are freed at fmi2Terminate and the slaves
    hold no reference cycles). pythonfmu's own exit path reads freed memory (valgrind:
    finalizePythonInterpreter after its PyState is deleted), which hil.fmi.fmu.exit_guard defuses;
    MotionControlPython still corrupts the heap under Python's small-object allocator (another,
    earlier fault), so docs/cosim.md says to run such hosts with PYTHONMALLOC=malloc, as here."""
    from cosim_fixtures import built_fmus

    fmus = built_fmus(tmp_path_factory, ("python", "control-python", "supervisor"))
    proc = _run_in_c_host(_py_host(tmp_path), fmus / f"{model}.fmu", model, tmp_path, _libpython(),
                          {"PYTHONMALLOC": "malloc"})
    assert proc.returncode == 0 and proc.stdout.strip() == "done", (proc.returncode, proc.stderr[-2000:])


#: allocator settings for the repeated exit test: Python's small-object allocator, plain malloc,
#: and plain malloc without glibc's thread cache (the freed control block then goes straight to
#: the bins whose links the stale release overwrites). With the guard turned off
#: (SEMANTIC_LOOKOUT_NO_EXIT_GUARD=1) Supervisor aborted in 20 of 20 processes under each.
_EXIT_ALLOCATORS = {"pymalloc": {},
                    "malloc": {"PYTHONMALLOC": "malloc"},
                    "malloc-no-tcache": {"PYTHONMALLOC": "malloc", "GLIBC_TUNABLES": "glibc.malloc.tcache_count=0"}}


@pytest.mark.skipif(shutil.which("gcc") is None or _libpython() is None,
                    reason="no C compiler or no shared libpython")
@pytest.mark.parametrize("allocator", sorted(_EXIT_ALLOCATORS))
def test_supervisor_exits_cleanly_in_a_c_host_every_time(tmp_path_factory, tmp_path, allocator):
    """Supervisor.fmu in the C host with libpython, 6 processes per allocator setting, each two
    instances in turn: every process exits 0. pythonfmu's loader releases its interpreter state
    twice at exit (the second time inside the freed block, which aborted with ``free(): corrupted
    unsorted chunks``); hil.fmi.fmu.exit_guard keeps that block alive, and the slave reports that it did."""
    from cosim_fixtures import built_fmus

    fmus = built_fmus(tmp_path_factory, ("python", "control-python", "supervisor"))
    exe = _py_host(tmp_path)
    for run in range(6):
        proc = _run_in_c_host(exe, fmus / "Supervisor.fmu", "Supervisor", tmp_path, _libpython(),
                              _EXIT_ALLOCATORS[allocator])
        assert proc.returncode == 0 and proc.stdout.strip() == "done", (run, proc.returncode, proc.stderr[-2000:])
        assert "pythonfmu exit guard: pinned" in proc.stderr, proc.stderr[-2000:]
