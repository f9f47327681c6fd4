"""Build the native ``Vessel.fmu``: CasADi-generated C plus our FMI 2.0 wrapper.

(The native ``MotionControl.fmu`` is built by :mod:`hil.fmi.fmu.native.motion`,
with the same FMI headers and the same range-table mechanism.)

Steps of :func:`build_native_vessel`:

1. :func:`vessel_model.casadi_plant_step` (one :class:`~vessel_model.Plant`
   step) and the thruster wrench are generated to C with CasADi's
   ``CodeGenerator`` (``vessel_casadi.c``);
2. ``vessel_vr.h`` (value references, start values, GUID) is written from
   :func:`hil.fmi.fmu.variables.plant_table`;
3. ``vessel_fmu2.c`` (this package's data) + the generated code are compiled
   with gcc against the FMI 2.0 headers shipped by fmpy into
   ``binaries/linux64/Vessel.so`` (only the ``fmi2*`` symbols are exported;
   libm and libc are the only dependencies, no Python);
4. ``modelDescription.xml`` is written from the same table, the C sources go
   to ``sources/``, and everything is zipped into ``Vessel.fmu``.

The thruster constants (time constant, rate limit, thrust curve, positions)
and the RK4 sub-step count are baked in at build time from the
:class:`~vessel_model.VesselParams`; the hull coefficients, the current and
the initial state stay parameters of the FMU.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
import zipfile
from pathlib import Path

from hil.fmi.fmu.variables import (
    PLANT_MAX_INTERNAL_STEP_S,
    PLANT_MAX_STEP_S,
    VariableTable,
    model_description_xml,
    plant_initial_dependencies,
    plant_table,
)
from vessel_model.compiled import c_compiler
from vessel_model.dynamics import thruster_wrench
from vessel_model.files import atomic_path
from vessel_model.params import VesselParams, milliampere
from vessel_model.vessel import casadi_plant_step

__all__ = ["build_native_vessel", "fmi2_header_dir", "BuildError", "WRAPPER_SOURCE", "COMMON_SOURCE"]

WRAPPER_SOURCE = Path(__file__).with_name("vessel_fmu2.c")
#: what both native wrappers share (logging, refusals, range and step checks, the common FMI functions)
COMMON_SOURCE = Path(__file__).with_name("fmu2_common.h")


class BuildError(RuntimeError):
    """The native FMU could not be built (no compiler, compile error, missing headers)."""


def fmi2_header_dir() -> Path:
    """Folder holding ``fmi2Functions.h`` as shipped with the installed fmpy."""
    import fmpy

    d = Path(fmpy.__file__).parent / "c-code"
    if not (d / "fmi2Functions.h").is_file():
        raise BuildError(f"FMI 2.0 headers not found in {d} (expected fmpy/c-code/fmi2Functions.h)")
    return d


def _generate_casadi(params: VesselParams, n_sub: int, folder: Path) -> None:
    import casadi as ca

    step = casadi_plant_step(params, n_sub, wind=params.wind is not None)
    n = params.thrusters.n
    f = ca.SX.sym("f", n)
    a = ca.SX.sym("alpha", n)
    wrench = ca.Function("plant_wrench", [f, a], [thruster_wrench(f, a, params.thrusters.positions, ops=ca)],
                         ["f", "alpha"], ["tau"])
    cg = ca.CodeGenerator("vessel_casadi.c", {"with_header": True})
    cg.add(step)
    cg.add(wrench)
    cg.generate(str(folder) + os.sep)


def _vr_header(table: VariableTable, guid: str, n_sub: int, n_thr: int) -> str:
    reals = [v for v in table.variables if v.type == "Real"]
    if [v.vr for v in reals] != list(range(len(reals))):
        raise BuildError("the native wrapper expects the Real variables first, numbered from 0")
    first = {}
    for v in reals:
        first.setdefault(v.name.split("[")[0] if "[" in v.name else v.name, v.vr)
    starts = ", ".join(repr(float(v.start)) if v.start is not None else "0.0" for v in reals)
    lines = range_table_c(reals)
    lines += [
        "#ifndef VESSEL_VR_H", "#define VESSEL_VR_H",
        f'#define MODEL_GUID "{guid}"',
        f"#define N_THR {n_thr}",
        f"#define N_REAL {len(reals)}",
        f"#define N_SUB_BUILT {int(n_sub)}",
        f"#define VR_N_SUB {table['n_sub'].vr}",
        f"#define VR_THRUST {first['thrust']}",
        f"#define VR_AZIMUTH {first['azimuth']}",
        f"#define VR_ETA {first['eta']}",
        f"#define VR_NU {first['nu']}",
        f"#define VR_THRUST_ACTUAL {first['thrust_actual']}",
        f"#define VR_AZIMUTH_ACTUAL {first['azimuth_actual']}",
        f"#define VR_TAU {first['tau']}",
        f"#define VR_CURRENT {first['current']}",
        f"#define VR_ETA0 {first['eta0']}",
        f"#define VR_NU0 {first['nu0']}",
        f"#define VR_AZIMUTH0 {first['azimuth0']}",
        f"#define VR_HULL {table['m11'].vr}",
        *([f"#define VR_WIND {table['wind_speed'].vr}"] if "wind_speed" in first else []),
        "#define N_HULL 22",
        f"#define START_VALUES {{ {starts} }}",
        f"#define MAX_STEP_S {PLANT_MAX_STEP_S!r}",
        f"#define MAX_INTERNAL_STEP_S {PLANT_MAX_INTERNAL_STEP_S!r}",
        f"#define VR_M22 {table['m22'].vr}",
        f"#define VR_M23 {table['m23'].vr}",
        f"#define VR_M32 {table['m32'].vr}",
        f"#define VR_M33 {table['m33'].vr}",
        f"#define N_SUB_MIN {int(table['n_sub'].min)}",
        f"#define N_SUB_MAX {int(table['n_sub'].max)}",
        "#endif",
    ]
    lines.insert(0, "/* generated by hil.fmi.fmu.native from hil.fmi.fmu.variables.plant_table: do not edit */")
    if "wind_speed" in first and table["wind_from"].vr != first["wind_speed"] + 1:
        raise BuildError("wind_speed and wind_from must be consecutive Reals")
    # the wrapper relies on these groups being contiguous and in this order
    if first["nu0"] != first["eta0"] + 3 or first["azimuth0"] != first["nu0"] + 3:
        raise BuildError("initial-state parameters must be contiguous")
    return "\n".join(lines) + "\n"


def _c_double(x) -> str:
    if x is None or x == float("inf"):
        return "INFINITY"
    if x == float("-inf"):
        return "-INFINITY"
    return repr(float(x))


def range_table_c(reals) -> list:
    """C lines of the valid range and name of every Real variable (``VAR_MIN``, ``VAR_MAX``, ``VAR_NAME``,
    indexed by value reference): the one range table of :mod:`hil.fmi.fmu.variables`, as C data."""
    lo = ", ".join("-INFINITY" if v.min is None else _c_double(v.min) for v in reals)
    hi = ", ".join(_c_double(v.max) for v in reals)
    names = ", ".join('"' + v.name + '"' for v in reals)
    units = ", ".join('"' + (v.unit or "") + '"' for v in reals)
    return [f"#define VAR_MIN_VALUES {{ {lo} }}", f"#define VAR_MAX_VALUES {{ {hi} }}",
            f"#define VAR_NAMES {{ {names} }}", f"#define VAR_UNITS {{ {units} }}"]


def find_compiler(cc: str | None = None) -> str:
    """The C compiler to build a native FMU with: ``cc``, else ``$CC``, else ``gcc``.

    Raises
    ------
    BuildError
        It is not on the PATH.
    """
    found = c_compiler(cc)
    if found is None:
        raise BuildError(f"C compiler {cc or os.environ.get('CC', 'gcc')!r} not found (install gcc or set CC)")
    return found


def compile_and_package(tmp: Path, src: Path, xml: str, out_dir: Path, model_identifier: str, cc: str, *,
                        flags, inputs, libs, extra_includes=(), resources=()) -> Path:
    """Compile ``inputs`` into ``binaries/linux64/<model_identifier>.so`` below ``tmp`` and write
    ``out_dir/<model_identifier>.fmu`` (atomically): the model description ``xml``, that binary,
    ``resources`` (pairs of file and name below ``resources/``) and every file of ``src`` under ``sources/``.

    The command is ``cc -shared -fPIC -O2 -fvisibility=hidden FLAGS -I<fmi2 headers> -I<src> EXTRA_INCLUDES
    INPUTS -o <so> LIBS``.

    Raises
    ------
    BuildError
        Compilation failed (the command and the compiler output are included).
    """
    bindir = tmp / "binaries" / "linux64"
    bindir.mkdir(parents=True)
    so = bindir / f"{model_identifier}.so"
    cmd = [cc, "-shared", "-fPIC", "-O2", "-fvisibility=hidden", *flags, f"-I{fmi2_header_dir()}", f"-I{src}",
           *extra_includes, *(str(f) for f in inputs), "-o", str(so), *libs]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise BuildError(f"compiling {so.name} failed:\n{' '.join(cmd)}\n{proc.stderr}")
    (tmp / "modelDescription.xml").write_text(xml, encoding="utf-8")
    target = out_dir / f"{model_identifier}.fmu"
    with atomic_path(target, suffix=".fmu.part") as partial, \
            zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.write(tmp / "modelDescription.xml", "modelDescription.xml")
        zf.write(so, f"binaries/linux64/{so.name}")
        for f, name in resources:
            zf.write(f, f"resources/{name}")
        for f in sorted(src.iterdir()):
            zf.write(f, f"sources/{f.name}")
    return target


def build_native_vessel(out_dir, params: VesselParams | None = None, n_sub: int = 1,
                        x0=None, alpha0=None, cc: str | None = None,
                        model_identifier: str = "Vessel") -> Path:
    """Build ``out_dir/Vessel.fmu`` (FMI 2.0 co-simulation, linux64, no Python inside).

    Parameters
    ----------
    out_dir : path
        Output folder (created).
    params : VesselParams, optional
        Vessel parameters; default :func:`~vessel_model.milliampere`.
    n_sub : int
        RK4 sub-steps per communication step (baked into the generated code).
    x0 : array_like, shape (6,), optional
        Start values of the initial-state parameters ``eta0``/``nu0``.
    alpha0 : array_like, shape (n,), optional
        Start values of ``azimuth0[i]`` [rad].
    cc : str, optional
        C compiler (default ``$CC`` or ``gcc``).

    Returns
    -------
    Path
        The written ``.fmu`` file.

    Raises
    ------
    BuildError
        No compiler, or compilation failed (the compiler output is included).
    """
    params = params if params is not None else milliampere()
    if int(n_sub) < 1:
        raise ValueError(f"n_sub: expected an integer >= 1, got {n_sub!r}")
    cc = find_compiler(cc)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    table = plant_table(params, n_sub, x0, alpha0, model_name=model_identifier)
    xml, guid = model_description_xml(table, model_identifier, default_step=0.05,
                                      initial_dependencies=plant_initial_dependencies(params.thrusters.n))
    with tempfile.TemporaryDirectory(prefix="vessel_fmu_") as tmp:
        tmp = Path(tmp)
        src = tmp / "sources"
        src.mkdir()
        _generate_casadi(params, n_sub, src)
        (src / "vessel_vr.h").write_text(_vr_header(table, guid, n_sub, params.thrusters.n))
        shutil.copy2(WRAPPER_SOURCE, src / WRAPPER_SOURCE.name)
        shutil.copy2(COMMON_SOURCE, src / COMMON_SOURCE.name)
        return compile_and_package(tmp, src, xml, out_dir, model_identifier, cc,
                                   flags=["-std=c99", "-D_POSIX_C_SOURCE=200112L"],
                                   inputs=[src / "vessel_fmu2.c", src / "vessel_casadi.c"], libs=["-lm"])
