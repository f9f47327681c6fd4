"""The compiled closed loop: the native Vessel and MotionControl C code in one library, one call per run.

``simulate --engine native`` (and the campaign's and tuning runner's
``engine: native``) run a scenario here instead of in
:class:`hil.loop.closed_loop.ClosedLoop`. Nothing is written twice: the
library is compiled from

- ``vessel_fmu2.c`` + ``vessel_casadi.c`` (the sources of the native
  ``Vessel.fmu`` that :func:`hil.fmi.fmu.native.build_native_vessel`
  builds, its generated plant step included), with the FMI functions
  prefixed ``nlv_``;
- ``motion_fmu2.c`` + ``mc_alloc.c`` + DAQP (the native ``MotionControl.fmu``:
  sensors, filter, LOS, DP, allocation) with the scenario's ``mc_params.h``
  from :func:`hil.fmi.fmu.native.motion.params_header`, prefixed ``nlmc_``;
  the sensor-noise seed is a run-time value;
- ``nl_loop.c`` (this package): the loop of ClosedLoop's step order over
  both, without an FMI host, the log rows written straight into the
  :class:`hil.loop.log.Log`;
- ``nl_qp.c`` (this package): the allocation QPs solved in their dual, the
  generated conic's DAQP call rewritten to try it first (:data:`_WARM_EDITS`).

Objects are compiled for this machine (``-O3 -march=native``; the cache key
names its CPU); a scenario without wind gets the plant without its wind load
(the Python plant's is exactly zero there).

The run is driven through cffi (ABI mode). The objects are cached on disk
(:func:`vessel_model.compiled.cache_dir` ``/native-loop``) by what they are
compiled from: the vessel per vessel parameters and plant sub-steps, the
allocation step per allocator configuration, MotionControl per
``mc_params.h`` (gains, sensors, start order), so a tuning trial compiles
one small object and links; the summary comes from the same
:func:`hil.loop.log.summarize` as the Python loop.

Wind: the scenario's wind field is sampled at every step in Python
(:func:`wind_series`, the numbers of ``WindField.at``) and fed to the
plant's wind inputs and, when the native MotionControl has wind inputs
(``wind_speed``/``wind_from`` in its variable table), to its DP wind
feed-forward; the log gets the wind columns of the Python loop.

A lost thruster (``tuning.thruster_lost``): the allocation step is the
allocator on the other thrusters (:class:`allocation.LostThrusterAllocator`,
what the Python loop runs), the native MotionControl allocating on them.

Limits (:func:`check_native`, a ConfigError naming the key): the DP wind
feed-forward while the native MotionControl has no wind inputs, the native
MotionControl's own build limits (waypoint count, the filter's start).
"""
from __future__ import annotations

import dataclasses
import fcntl
import functools
import hashlib
import os
import pickle
import re
import shutil
import subprocess
import tempfile
import threading
import time
import zipfile
from pathlib import Path

import casadi
import cffi
import numpy as np

import allocation.core as _alloc_core
import allocation.options as _alloc_options
import allocation.problem as _alloc_problem
import allocation.qp as _alloc_qp
import hil.fmi.fmu.native as _native_module
import hil.fmi.fmu.variables as _variables_module
import vessel_model.angles as _angles
import vessel_model.dynamics as _dynamics
import vessel_model.vessel as _vessel_module
import vessel_model.wind as _wind
from hil.fmi.cosim.scenario import LOG_MAP
from hil.fmi.fmu.control import MAX_STEP_S, VALIDITY, control_table
from hil.fmi.fmu.native import (
    COMMON_SOURCE,
    WRAPPER_SOURCE,
    BuildError,
    build_native_vessel,
    find_compiler,
    fmi2_header_dir,
)
from hil.fmi.fmu.native import motion as _motion_module
from hil.fmi.fmu.native.motion import CONTROL_SOURCE, generate_control_code, params_header
from hil.fmi.fmu.native.rng import C_SOURCE, c_tables, pcg64_state, ziggurat_tables
from hil.fmi.fmu.variables import plant_table
from hil.loop.closed_loop import ClosedLoop, reconfigured_loop
from hil.loop.log import Log, base_columns, summarize
from vessel_model.compiled import CompileError, cache_dir, daqp_files
from vessel_model.config import ConfigError

__all__ = ["run_native", "check_native", "NativeLoop", "LOOP_SOURCE"]

LOOP_SOURCE = Path(__file__).with_name("nl_loop.c")
QP_SOURCE = Path(__file__).with_name("nl_qp.c")
GUID = "semantic-lookout-native-loop"
CDEF = """
int nl_run(int n_steps, double dt, const unsigned long long *seed, const double *dp_gains,
           const char *v_guid, int nvs, const unsigned *vs_vr, const double *vs_val,
           int nvo, const unsigned *vo_vr,
           int nvi, const unsigned *vi_vr, const int *vi_src,
           const char *c_guid, int nci, const unsigned *ci_vr, const int *ci_src,
           int nco, const unsigned *co_vr,
           int ncol, const int *p_src, const int *p_idx, const int *p_flag,
           const double *wind, int nvw, const unsigned *vw_vr, int ncw, const unsigned *cw_vr,
           double *log, char *err, int nerr);
void nl_qp_counts(long *out);
"""
#: The DP gains are run-time values of the native loop: the build's copy of motion_fmu2.c declares them
#: without ``const`` (these declarations, exactly as the FMU source has them) and nl_set_dp_gains sets them.
GAIN_DECLARATIONS = ("static const double DP_KP[3][3] = DP_KP_MATRIX, DP_KD[3][3] = DP_KD_MATRIX, "
                     "DP_KI[3][3] = DP_KI_MATRIX;",
                     "static const double DP_TAU_MAX[3] = DP_TAU_MAX_VALUES, DP_Z_MAX[3] = DP_Z_MAX_VALUES;")
CONTROL_AFTER = (
    "void nl_set_dp_gains(const double *g) {",
    "    memcpy(DP_KP, g, sizeof DP_KP); memcpy(DP_KD, g + 9, sizeof DP_KD); memcpy(DP_KI, g + 18, sizeof DP_KI);",
    "    memcpy(DP_Z_MAX, g + 27, sizeof DP_Z_MAX);",
    "}")
_GAINS = re.compile(r"^#define (DP_KP_MATRIX|DP_KD_MATRIX|DP_KI_MATRIX|DP_Z_MAX_VALUES) .*$", re.M)
_ZERO = {"DP_Z_MAX_VALUES": "{ 0.0, 0.0, 0.0 }"}
_PCG = re.compile(r"^#define (PCG_STATE_HI|PCG_STATE_LO|PCG_INC_HI|PCG_INC_LO) .*$", re.M)
_PCG_INDEX = {"PCG_STATE_HI": 0, "PCG_STATE_LO": 1, "PCG_INC_HI": 2, "PCG_INC_LO": 3}
_LOADED: dict = {}          # library path -> (ffi, lib), per process
_RUN_LOCKS: dict = {}       # library path -> the lock its runs take (cffi releases the GIL in the call)
_MAX_LOADED = 16


def _root() -> Path:
    return cache_dir().parent / "native-loop"


def _digest(*parts) -> str:
    h = hashlib.sha1()
    for p in parts:
        h.update(p if isinstance(p, bytes) else str(p).encode())
        h.update(b"\0")
    return h.hexdigest()[:16]


#: The Python that generates the compiled parts: the plant's equations, the allocation problem, the native
#: Vessel's build and variable table, the native MotionControl's header.
_GENERATORS = tuple(Path(m.__file__) for m in (_angles, _dynamics, _vessel_module, _wind, _alloc_core,
                                                _alloc_options, _alloc_problem, _alloc_qp, _native_module,
                                                _variables_module, _motion_module))


@functools.lru_cache(maxsize=1)
def _host() -> str:
    """The machine the objects are compiled for (``-march=native``): its CPU model and flags."""
    try:
        info = Path("/proc/cpuinfo").read_text(errors="replace")
        keep = [ln for ln in info.splitlines() if ln.startswith(("model name", "flags"))][:2]
    except OSError:
        keep = []
    return _digest(os.uname().machine, *keep)


@functools.lru_cache(maxsize=4)
def _toolchain(cc: str | None) -> str:
    """CasADi's version (the generated code the edits rewrite) and the compiler's identity."""
    try:
        out = subprocess.run([find_compiler(cc), "--version"], capture_output=True, text=True, timeout=30).stdout
    except (OSError, subprocess.SubprocessError, BuildError):
        out = ""
    return _digest(casadi.__version__, out.splitlines()[0] if out else "")


def _sources_digest(cc: str | None = None) -> str:
    # the C sources, this module (how they are rewritten and compiled), the Python that generates code, the
    # CasADi and compiler versions, the host
    return _digest(*(f.read_bytes() for f in (LOOP_SOURCE, QP_SOURCE, CONTROL_SOURCE, COMMON_SOURCE, WRAPPER_SOURCE,
                                              Path(__file__), *_GENERATORS)), _toolchain(cc), _host())


def _run(cmd) -> None:
    proc = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if proc.returncode != 0:
        raise BuildError(f"native loop: compiling failed:\n{' '.join(map(str, cmd))}\n{proc.stderr[-2000:]}")


def _publish(tmp: Path, final: Path) -> Path:
    """Move a finished build folder into place (another process may have won the race: keep theirs)."""
    final.parent.mkdir(parents=True, exist_ok=True)
    try:
        os.rename(tmp, final)
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
        if not final.is_dir():
            raise
    return final


def _build_dir(kind: str, key: str, build) -> Path:
    """The cache folder ``kind/key``, built by ``build(tmp)`` once: a process that finds another one building
    the same key waits for it (a lock file) instead of compiling the same thing beside it."""
    final = _root() / kind / key
    if (final / "done").is_file():
        return final
    (_root() / kind).mkdir(parents=True, exist_ok=True)
    with open(_root() / kind / f".{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if (final / "done").is_file():
            return final
        tmp = Path(tempfile.mkdtemp(prefix=f".{key}-", dir=_root() / kind))
        try:
            build(tmp)
            (tmp / "done").write_text("ok\n")
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return _publish(tmp, final)


def _prefixed_unit(source_name: str, prefix: str, before=(), after=()) -> str:
    """A translation unit that compiles ``source_name`` with every FMI function renamed ``<prefix>fmi2...``.

    (fmpy's ``fmi2Functions.h`` ignores ``FMI2_FUNCTION_PREFIX``: the header is read first, then each of its
    name macros is pointed at the prefixed name, so one library can hold both blocks.)
    """
    header = (fmi2_header_dir() / "fmi2Functions.h").read_text(errors="replace")
    names = re.findall(r"^#define\s+(fmi2\w+)\s+fmi2FullName\(", header, re.M)
    lines = [*before, '#include "fmi2Functions.h"']
    for n in names:
        lines += [f"#undef {n}", f"#define {n} {prefix}{n}"]
    lines.append(f'#include "{source_name}"')
    lines += list(after)
    return "\n".join(lines) + "\n"


def _cflags():
    return ["-O3", "-march=native", "-fno-math-errno", "-fno-trapping-math", "-fno-semantic-interposition",
            "-fno-plt", "-fPIC", "-fvisibility=hidden", f"-I{fmi2_header_dir()}"]


def _link_flags():
    return ["-shared", "-fPIC", "-O3"]


# --------------------------------------------------------------------------- the parts

def _vessel(params, n_sub: int, cc: str) -> tuple:
    """``(folder with vessel.o, guid)``: the native Vessel.fmu's sources, compiled with the nlv_ prefix."""
    key = _digest("vessel", pickle.dumps((params.hull, params.thrusters, params.wind)), n_sub, _sources_digest(cc))

    def build(tmp: Path):
        fmu = build_native_vessel(tmp / "fmu", params, n_sub=n_sub, cc=cc)
        src = tmp / "src"
        with zipfile.ZipFile(fmu) as zf:
            for name in zf.namelist():
                if name.startswith("sources/"):
                    (src / Path(name).name).parent.mkdir(parents=True, exist_ok=True)
                    (src / Path(name).name).write_bytes(zf.read(name))
            xml = zf.read("modelDescription.xml").decode()
        guid = re.search(r'guid="([^"]+)"', xml).group(1)
        (tmp / "guid").write_text(guid)
        (src / "nl_vessel.c").write_text(_prefixed_unit("vessel_fmu2.c", "nlv_"))
        (src / "vessel_casadi.c").write_text(inline_minmax((src / "vessel_casadi.c").read_text()))
        _run([cc, *_cflags(), "-std=c99", "-D_POSIX_C_SOURCE=200112L", f"-I{src}", "-c", src / "nl_vessel.c",
              "-o", tmp / "nl_vessel.o"])
        _run([cc, *_cflags(), "-std=c99", f"-I{src}", "-c", src / "vessel_casadi.c", "-o", tmp / "vessel_casadi.o"])
        shutil.rmtree(tmp / "fmu", ignore_errors=True)

    d = _build_dir("vessel", key, build)
    return d, (d / "guid").read_text()


def _alloc(loop, cc: str) -> Path:
    """Folder with ``mc_alloc.o`` / ``mc_alloc.h``: the allocator's compiled step (per allocator configuration)."""
    a = getattr(loop.allocator, "inner", loop.allocator)      # a lost thruster: the allocator on the others
    # what the generated code depends on: the allocator, the step, the DP wind feed-forward's parameters (its
    # load function joins the generated file when on) and the generator itself
    key = _digest("alloc", pickle.dumps((loop.params, a.params.thrusters, a.options, loop.dt,
                                         getattr(loop.motion.dp, "_w", None))),
                  Path(_motion_module.__file__).read_bytes(), _sources_digest(cc))

    def build(tmp: Path):
        daqp, inc = daqp_files()
        generate_control_code(loop, tmp)
        f = tmp / "mc_alloc.c"
        f.write_text(inline_minmax(warm_start_conic(f.read_text())))
        _run([cc, *_cflags(), "-std=gnu99", "-DCASADI_SYMBOL_EXPORT=", f"-I{inc}", "-c", tmp / "mc_alloc.c",
              "-o", tmp / "mc_alloc.o"])

    return _build_dir("alloc", key, build)


#: The DAQP call of CasADi's generated conic (mc_alloc.c), rewritten by :func:`warm_start_conic`: (old, new).
#: Each QP goes to the dual solver of ``nl_qp.c`` first (``nl_qp_casadi``); what it hands back is solved by
#: DAQP from a cold start, as the Python loop's allocator solves it (the multipliers DAQP picks where they
#: are not unique are then the Python loop's).
_WARM_EDITS = (
    ("#include <daqp/api.h>\n",
     "#include <daqp/api.h>\n"
     "/* hil.fmi.native_loop: each QP goes to the dual solver of nl_qp.c first; what it hands back is solved by\n"
     "   DAQP from a cold start, as the Python loop's allocator solves every QP (nl_alloc_reset at the start\n"
     "   of a run forgets the dual solver's warm start) */\n"
     "void nl_qp_reset(void);\n"
     "void nl_alloc_reset(void) { nl_qp_reset(); }\n"
     "int nl_qp_solve(int n, int m, const double *h, const double *g, const double *A, const double *b,\n"
     "                const double *l, const double *u, double *x, double *lam_a, double *lam_x, double *f);\n"),
    ("int casadi_daqp_solve(struct casadi_daqp_data* d, const double** arg, double** res, casadi_int* iw, "
     "double* w) {\n",
     "static int nl_qp_casadi(struct casadi_daqp_data* d) {\n"
     "  const struct casadi_qp_prob* p_qp = d->prob->qp;\n"
     "  struct casadi_qp_data* d_qp = d->qp;\n"
     "  static const casadi_int *nl_sp_ok[2];   /* the sparsity pair last found to be diagonal / dense */\n"
     "  const casadi_int *sh = p_qp->sp_h, *sa = p_qp->sp_a;\n"
     "  casadi_int nx = p_qp->nx, na = p_qp->na, i, k;\n"
     "  double x[64];   /* the solution, when the caller does not ask for it */\n"
     "  if (nx > 64 || na > 8 || !d_qp->h || !d_qp->a || !d_qp->g || !d_qp->lbx || !d_qp->ubx || !d_qp->lba ||\n"
     "      !d_qp->uba) return 0;\n"
     "  if (nl_sp_ok[0] != sh || nl_sp_ok[1] != sa) {\n"
     "    /* a diagonal Hessian (every diagonal entry structurally there) and a dense A: their nonzeros are\n"
     "       the diagonal and the column-major matrix */\n"
     "    if (sh[0] != nx || sh[1] != nx || sa[0] != na || sa[1] != nx || sa[2 + nx] != nx * na) return 0;\n"
     "    for (i = 0; i < nx; ++i) {\n"
     "      if (sh[3 + i] - sh[2 + i] != 1 || sh[3 + nx + sh[2 + i]] != i || sa[2 + i] != i * na) return 0;\n"
     "      for (k = 0; k < na; ++k) if (sa[3 + nx + i * na + k] != k) return 0;\n"
     "    }\n"
     "    nl_sp_ok[0] = sh; nl_sp_ok[1] = sa;\n"
     "  }\n"
     "  for (i = 0; i < na; ++i) if (d_qp->lba[i] != d_qp->uba[i]) return 0;\n"
     "  if (!nl_qp_solve((int)nx, (int)na, d_qp->h, d_qp->g, d_qp->a, d_qp->lba, d_qp->lbx, d_qp->ubx,\n"
     "                   d_qp->x ? d_qp->x : x, d_qp->lam_a, d_qp->lam_x, d_qp->f)) return 0;\n"
     "  d->return_status = EXIT_OPTIMAL;\n"
     "  d_qp->success = 1;\n"
     "  return 1;\n"
     "}\n"
     "int casadi_daqp_solve(struct casadi_daqp_data* d, const double** arg, double** res, casadi_int* iw, "
     "double* w) {\n"
     "  if (nl_qp_casadi(d)) return 0;\n"),
)


#: CasADi's fmin / fmax helpers call libm; these are the same numbers inline (glibc's x86-64 fmax is
#: ``x > y ? x : y`` unless one is NaN, fmin ``x < y ? x : y``; a NaN still goes to libm).
_MINMAX_EDITS = (("  return fmin(x, y);", "  return (x == x && y == y) ? (x < y ? x : y) : fmin(x, y);"),
                 ("  return fmax(x, y);", "  return (x == x && y == y) ? (x > y ? x : y) : fmax(x, y);"))


def inline_minmax(text: str) -> str:
    """CasADi generated C with its fmin / fmax helpers inline (:data:`_MINMAX_EDITS`); text without them
    is returned as it is (the same results, a libm call each)."""
    for old, new in _MINMAX_EDITS:
        text = text.replace(old, new)
    return text


def warm_start_conic(text: str) -> str:
    """CasADi's generated DAQP conic with the dual solver (warm-started from the previous QP) first (see
    :data:`_WARM_EDITS`); BuildError when CasADi's generated code no longer has the lines it rewrites."""
    for old, new in _WARM_EDITS:
        if text.count(old) != 1:
            raise BuildError(f"native loop: CasADi's generated DAQP conic changed (expected {old.strip()!r} once); "
                             "update hil.fmi.native_loop._WARM_EDITS")
        text = text.replace(old, new)
    return text


def _control_header(loop, table) -> str:
    """``mc_params.h`` with the PCG64 seed and the DP gains made run-time values (zeros in the header)."""
    text = params_header(loop, table, GUID, MAX_STEP_S)
    text = _PCG.sub(lambda m: f"#define {m.group(1)} nl_pcg_state[{_PCG_INDEX[m.group(1)]}]", text)
    text = _GAINS.sub(lambda m: f"#define {m.group(1)} {_ZERO.get(m.group(1), '{ { 0.0 } }')}", text)
    return text.replace("#define MC_PARAMS_H", "#define MC_PARAMS_H\nextern unsigned long long nl_pcg_state[4];", 1)


def _runtime_gains_source() -> str:
    """motion_fmu2.c with the DP gain arrays writable (``static`` instead of ``static const``)."""
    text = CONTROL_SOURCE.read_text()
    for decl in GAIN_DECLARATIONS:
        if text.count(decl) != 1:
            raise BuildError(f"native loop: {CONTROL_SOURCE.name} no longer declares the DP gains as "
                             f"{decl!r}; update hil.fmi.native_loop.GAIN_DECLARATIONS")
        text = text.replace(decl, decl.replace("static const double", "static double", 1))
    return text


def _control(loop, table, alloc_dir: Path, cc: str) -> Path:
    header = _control_header(loop, table)
    key = _digest("control", header, (alloc_dir / "mc_alloc.h").read_bytes(), _sources_digest(cc))

    def build(tmp: Path):
        (tmp / "mc_params.h").write_text(header)
        (tmp / "mc_rng.h").write_text("/* numpy default_rng normal: PCG64 + ziggurat (hil.fmi.fmu.native.rng) */\n"
                                      + c_tables(ziggurat_tables()) + C_SOURCE)
        shutil.copy2(alloc_dir / "mc_alloc.h", tmp / "mc_alloc.h")
        (tmp / CONTROL_SOURCE.name).write_text(_runtime_gains_source())
        shutil.copy2(COMMON_SOURCE, tmp / COMMON_SOURCE.name)
        (tmp / "nl_control.c").write_text(_prefixed_unit("motion_fmu2.c", "nlmc_", after=CONTROL_AFTER))
        _, inc = daqp_files()
        _run([cc, *_cflags(), "-std=gnu99", "-DCASADI_SYMBOL_EXPORT=", f"-I{tmp}", f"-I{inc}", "-c",
              tmp / "nl_control.c", "-o", tmp / "nl_control.o"])

    return _build_dir("control", key, build)


def _library(vessel_dir: Path, alloc_dir: Path, control_dir: Path, cc: str) -> Path:
    key = _digest("lib", vessel_dir.name, alloc_dir.name, control_dir.name)
    final = _root() / "lib" / f"{key}.so"
    if final.is_file():
        return final
    final.parent.mkdir(parents=True, exist_ok=True)
    daqp, _ = daqp_files()
    with tempfile.TemporaryDirectory(prefix="nl-link-", dir=final.parent) as tmp:
        obj = Path(tmp) / "nl_loop.o"
        qp_obj = Path(tmp) / "nl_qp.o"
        _run([cc, *_cflags(), "-std=gnu99", "-c", LOOP_SOURCE, "-o", obj])
        _run([cc, *_cflags(), "-std=gnu99", "-c", QP_SOURCE, "-o", qp_obj])
        part = Path(tmp) / "lib.so"
        _run([cc, *_link_flags(), obj, qp_obj, vessel_dir / "nl_vessel.o", vessel_dir / "vessel_casadi.o",
              control_dir / "nl_control.o", alloc_dir / "mc_alloc.o", daqp, "-o", part, "-lm", "-lpthread"])
        os.replace(part, final)
    return final


def _load(path: Path):
    hit = _LOADED.get(str(path))
    if hit is not None:
        return hit
    ffi = cffi.FFI()
    ffi.cdef(CDEF)
    lib = ffi.dlopen(str(path))
    if len(_LOADED) >= _MAX_LOADED:
        old = next(iter(_LOADED))
        f, lb = _LOADED.pop(old)
        f.dlclose(lb)
    _LOADED[str(path)] = (ffi, lib)
    return ffi, lib


# --------------------------------------------------------------------------- checks

def _why_not(scenario, setup) -> tuple | None:
    if scenario.wind is not None and scenario.control.wind_feedforward and \
            "wind_speed" not in _names(control_table(scenario, scenario.params().thrusters.n)):
        return ("control.wind_feedforward", "the native MotionControl has no wind inputs for the DP wind "
                                            "feed-forward yet; set it false, or use --engine python "
                                            "(engine: python)")
    return None


def _names(table) -> set:
    return {v.name for v in table.variables}


def wind_series(field, n_steps: int, dt: float) -> np.ndarray:
    """``(n_steps, 2)``: :meth:`vessel_model.gust.WindField.at` at t_k = k dt (speed, from), vectorised."""
    t = np.arange(n_steps) * dt
    s = np.full(n_steps, float(field.mean_speed))
    if field.gust is not None:
        s = s + field.gust(t)
    if field.ramp_s > 0.0:
        s = np.where(t >= field.ramp_s, 1.0, np.maximum(t, 0.0) / field.ramp_s) * s
    return np.ascontiguousarray(np.column_stack([np.maximum(s, 0.0), np.full(n_steps, float(field.from_rad))]))


def check_native(scenario, setup=None, source: str | None = None) -> None:
    """Raise ConfigError when the native engine cannot run ``scenario`` (named key, what to do instead)."""
    src = source or scenario.source
    why = _why_not(scenario, setup)
    if why is not None:
        raise ConfigError(src, *why)
    try:
        find_compiler()
        daqp_files()
        loop = _python_loop(scenario, setup)
        params_header(loop, control_table(scenario, loop.n_thr), GUID, MAX_STEP_S)
    except (BuildError, CompileError) as exc:
        raise ConfigError(src, "engine", f"native: {exc}") from None


def _python_loop(scenario, setup):
    if setup is None:
        return ClosedLoop(scenario)
    return reconfigured_loop(scenario, setup.thruster_lost, setup.allocation)


# --------------------------------------------------------------------------- the run

class NativeLoop:
    """The compiled loop of one scenario (and allocator setup): built (or found in the cache) on creation.

    ``run()`` returns ``(log, wall_time_s, error)``; ``wall_time_s`` is the C call alone.
    """

    def __init__(self, scenario, setup=None, cc: str | None = None):
        why = _why_not(scenario, setup)
        if why is not None:
            raise ConfigError(scenario.source, *why)
        self.scenario = scenario
        cc = find_compiler(cc)
        loop = _python_loop(scenario, setup)
        self.params = p = loop.params
        n = loop.n_thr
        ctable = control_table(scenario, n)
        # a scenario without wind runs the plant without its wind load: the Python loop's plant adds a load
        # of exactly zero there (the same bits; tests/fmi/test_native_loop.py), and the calm plant costs less
        pv = p if loop.wind_field is not None else dataclasses.replace(p, wind=None)
        vdir, self.v_guid = _vessel(pv, scenario.plant_substeps, cc)
        adir = _alloc(loop, cc)
        cdir = _control(loop, ctable, adir, cc)
        lib_path = _library(vdir, adir, cdir, cc)
        self.ffi, self.lib = _load(lib_path)
        # the library's C state is per process (warm starts, the noise seed, the DP gains): one run at a time
        self._lock = _RUN_LOCKS.setdefault(str(lib_path), threading.Lock())
        vtable = plant_table(pv, scenario.plant_substeps)
        ff = self.ffi
        # vessel start values: initial state, azimuths, current (the start values of scenario_system)
        x0 = scenario.initial.x
        a0 = loop.plant.outputs()["alpha"]
        vc = scenario.current.velocity_n
        start = {f"eta0[{i + 1}]": x0[i] for i in range(3)}
        start.update({f"nu0[{i + 1}]": x0[3 + i] for i in range(3)})
        start.update({f"azimuth0[{i + 1}]": a0[i] for i in range(n)})
        start.update({f"azimuth[{i + 1}]": a0[i] for i in range(n)})
        start.update({"current[1]": vc[0], "current[2]": vc[1]})
        self._vs = (ff.new("unsigned[]", [vtable[k].vr for k in start]),
                    ff.new("double[]", [float(v) for v in start.values()]), len(start))
        cols = base_columns(n) + list(loop.wind_columns)
        vo = [var for _, comp, var in LOG_MAP(n) if comp == "vessel"]
        co = list(dict.fromkeys([var for _, comp, var in LOG_MAP(n) if comp == "control"]
                                + sorted(set(VALIDITY.values()))))
        src, idx, flag = [], [], []
        lmap = {c: (comp, var) for c, comp, var in LOG_MAP(n)}
        for c in cols:
            if c == "t":
                src.append(0), idx.append(0), flag.append(-1)
                continue
            if c in loop.wind_columns:         # the wind series of the run (speed, from)
                src.append(3), idx.append(loop.wind_columns.index(c)), flag.append(-1)
                continue
            comp, var = lmap[c]
            if comp == "vessel":
                src.append(1), idx.append(vo.index(var)), flag.append(-1)
            else:
                src.append(2), idx.append(co.index(var))
                flag.append(co.index(VALIDITY[var]) if var in VALIDITY else -1)
        self.columns = cols
        ci = [f"eta[{i}]" for i in (1, 2, 3)] + [f"nu[{i}]" for i in (1, 2, 3)]
        vi = [f"thrust[{i}]" for i in range(1, n + 1)] + [f"azimuth[{i}]" for i in range(1, n + 1)]
        vi_src = [co.index(f"thrust_cmd[{i}]") for i in range(1, n + 1)] + \
                 [co.index(f"azimuth_cmd[{i}]") for i in range(1, n + 1)]
        keep = self._keep = []

        def arr(kind, values):
            a = ff.new(f"{kind}[]", list(values))
            keep.append(a)
            return a

        self._args = (arr("unsigned", [vtable[v].vr for v in vo]), len(vo),
                      arr("unsigned", [vtable[v].vr for v in vi]), arr("int", vi_src), len(vi),
                      arr("unsigned", [ctable[v].vr for v in ci]), arr("int", [vo.index(v) for v in ci]), len(ci),
                      arr("unsigned", [ctable[v].vr for v in co]), len(co),
                      arr("int", src), arr("int", idx), arr("int", flag))
        dp = loop.motion.dp
        self._gains = arr("double", np.concatenate([np.asarray(dp.Kp, float).ravel(), np.asarray(dp.Kd, float).ravel(),
                                                     np.asarray(dp.Ki, float).ravel(),
                                                     np.asarray(dp.z_max, float).ravel()]).tolist())
        st, inc = pcg64_state(scenario.seed)
        m = (1 << 64) - 1
        self._seed = arr("unsigned long long", [st >> 64, st & m, inc >> 64, inc & m])
        # the wind: a series per step (the plant's wind input, the controller's measured wind)
        self._wind = None
        vw = cw = []
        if loop.wind_field is not None:
            self._wind = wind_series(loop.wind_field, scenario.n_steps, scenario.dt_s)
            vw = [vtable[k].vr for k in ("wind_speed", "wind_from")]
            if "wind_speed" in _names(ctable):
                cw = [ctable[k].vr for k in ("wind_speed", "wind_from")]
        self._vw, self._cw = (arr("unsigned", vw), len(vw)), (arr("unsigned", cw), len(cw))
        self._vguid = ff.new("char[]", self.v_guid.encode())
        self._cguid = ff.new("char[]", GUID.encode())

    def qp_counts(self) -> dict:
        """The allocation QPs of this library since it was loaded (every run of its process): ``solves`` by
        the dual Newton solver (nl_qp.c), its ``newton_iterations``, the QPs ``handed_to_daqp`` and, of those,
        the ones solved but handed on because their multipliers are not unique (``multipliers_not_unique``)."""
        out = self.ffi.new("long[4]")
        self.lib.nl_qp_counts(out)
        return {"solves": int(out[0]), "newton_iterations": int(out[1]), "handed_to_daqp": int(out[2]),
                "multipliers_not_unique": int(out[3])}

    def run(self) -> tuple:
        sc = self.scenario
        log = Log(self.columns, sc.n_steps)
        log.n = sc.n_steps
        buf = log.table                      # the preallocated rows, written in place by the C loop
        ff = self.ffi
        (vo, nvo, vi, vi_src, nvi, ci, ci_src, nci, co, nco, p_src, p_idx, p_flag) = self._args
        vs_vr, vs_val, nvs = self._vs
        err = ff.new("char[]", 600)
        with self._lock:
            t0 = time.perf_counter()
            rows = self.lib.nl_run(sc.n_steps, sc.dt_s, self._seed, self._gains, self._vguid, nvs, vs_vr, vs_val,
                                   nvo, vo, nvi, vi, vi_src, self._cguid, nci, ci, ci_src, nco, co, len(self.columns),
                                   p_src, p_idx, p_flag,
                                   ff.NULL if self._wind is None else ff.from_buffer("double[]", self._wind),
                                   self._vw[1], self._vw[0], self._cw[1], self._cw[0],
                                   ff.from_buffer("double[]", buf), err, 600)
            wall = time.perf_counter() - t0
        message = ff.string(err).decode(errors="replace")
        log.n = max(0, rows)
        if rows < sc.n_steps:
            t = rows * sc.dt_s
            return log, wall, f"step {rows} (t = {t:.3f} s): native loop: {message or 'stopped'}"
        return log, wall, None


def run_native(scenario, setup=None) -> tuple:
    """``(log, summary, params)`` of ``scenario`` on the compiled loop (the summary of :func:`summarize`)."""
    nl = NativeLoop(scenario, setup)
    log, wall, error = nl.run()
    summary = summarize(log, scenario, nl.params, wall_time_s=wall, complete=error is None, error=error,
                        n_thrusters=nl.params.thrusters.n)
    return log, summary, nl.params
