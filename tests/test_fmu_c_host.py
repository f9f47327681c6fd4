"""The native Vessel.fmu in a plain C host (no Python in the process)."""
from __future__ import annotations

import shutil
import subprocess
import zipfile

import pytest
from fmpy import read_model_description

from cosim_fixtures import fmu_dir  # noqa: F401 - session fixture
from hil.fmu.native import fmi2_header_dir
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
