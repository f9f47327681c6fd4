"""CasADi Functions as machine code: CasADi's C code of a Function, compiled once per machine and loaded.

The closed loop's two CasADi steps run every control step: the allocator's
(:class:`allocation.AzimuthAllocator`: bounds, the ``n_iter`` QP solves with
DAQP, the exact achieved wrench; one ``Function`` of MX nodes) and the
plant's (:class:`vessel_model.Plant`: actuators and RK4, SX). Evaluated by
CasADi's virtual machines they cost several times what the same step costs
as C. CasADi generates that C (the native FMUs are built from it), so this
module compiles it with the system's C compiler into a shared library (DAQP
linked statically from the ``libdaqpstat.a`` CasADi's wheel ships, when the
Function solves QPs) and loads it with ``casadi.external``. Same inputs and
outputs, same solver, same numbers (``tests/vessel_model/test_compiled_steps.py`` checks
them equal, bit for bit).

The library is cached by the SHA-256 of the generated source, the flags
and the CasADi version, in ``$SEMANTIC_LOOKOUT_CACHE/compiled`` (default
``$XDG_CACHE_HOME/semantic-lookout`` or ``~/.cache/semantic-lookout``): a
machine compiles each formulation once (about 0.7 s), processes and campaign
workers load it. Without a compiler, without DAQP or with an unwritable
cache, :func:`compile_step` raises :class:`CompileError` with the reason, and
the callers keep the CasADi function (their option ``compiled``: ``"auto"``;
``"on"`` makes that an error, ``"off"`` never compiles).
"""
from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import casadi as ca

__all__ = ["c_compiler", "daqp_files", "cache_dir", "compile_step", "compiled_library", "load", "CompileError"]


class CompileError(RuntimeError):
    """The step could not be compiled or loaded (the message says why and what to do)."""


def c_compiler(cc: str | None = None) -> str | None:
    """The C compiler: ``cc``, else ``$CC``, else ``gcc``; None when it is not on the PATH."""
    cc = cc or os.environ.get("CC", "gcc")
    return cc if shutil.which(cc) is not None else None


def daqp_files() -> tuple[Path, Path]:
    """``(libdaqpstat.a, include folder)`` of the CasADi installation.

    Raises
    ------
    CompileError
        When CasADi's wheel does not ship DAQP's static library and headers.
    """
    cas = Path(ca.__file__).parent
    lib, inc = cas / "libdaqpstat.a", cas / "include"
    if not lib.is_file() or not (inc / "daqp" / "api.h").is_file():
        raise CompileError(f"DAQP (libdaqpstat.a and include/daqp) not found in {cas}")
    return lib, inc


def cache_dir() -> Path:
    """Folder of the compiled steps (created on first use)."""
    root = os.environ.get("SEMANTIC_LOOKOUT_CACHE")
    if root:
        base = Path(root)
    else:
        try:
            base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "semantic-lookout"
        except (RuntimeError, KeyError):          # no HOME and no password entry for this user
            raise CompileError("no home folder for the cache of compiled steps (set SEMANTIC_LOOKOUT_CACHE "
                               "to a writable folder)") from None
    return base / "compiled"


def compile_step(fn: ca.Function, cc: str | None = None, daqp: bool = True) -> ca.Function:
    """``fn`` compiled to machine code and loaded; ``daqp``: link DAQP (a Function with DAQP conic solves).

    Returns
    -------
    casadi.Function
        ``casadi.external`` of the compiled library: same name, inputs and outputs as ``fn``.

    Raises
    ------
    CompileError
        No C compiler, no DAQP, a compilation that failed, or a cache folder that cannot be written.
    """
    return load(fn.name(), compiled_library(fn, cc, daqp))


def load(name: str, library: Path) -> ca.Function:
    """The Function ``name`` of a library made by :func:`compiled_library`."""
    try:
        return ca.external(name, str(library))
    except Exception as exc:  # a damaged cache file: say which, so it can be removed
        raise CompileError(f"loading {library} failed ({exc}); remove the file to compile again") from None


def compiled_library(fn: ca.Function, cc: str | None = None, daqp: bool = True) -> Path:
    """The shared library of ``fn`` in the cache (compiled now if it is not there yet); see :func:`compile_step`."""
    lib, inc = daqp_files() if daqp else (None, None)
    name = fn.name()
    with tempfile.TemporaryDirectory(prefix="casadi_c_") as tmp:
        gen = ca.CodeGenerator(f"{name}.c", {"with_header": False})
        gen.add(fn)
        gen.generate(tmp + os.sep)
        src = Path(tmp) / f"{name}.c"
        text = src.read_bytes()
        flags = ["-shared", "-fPIC", "-O2"]
        key = hashlib.sha256(b"\0".join([text, " ".join(flags).encode(), ca.__version__.encode(),
                                         str(lib.stat().st_size if lib else 0).encode()])).hexdigest()[:24]
        folder = cache_dir()
        target = folder / f"{name}-{key}.so"
        if not target.is_file():        # compiled here before: loading it needs no compiler
            compiler = c_compiler(cc)
            if compiler is None:
                raise CompileError(f"C compiler {cc or os.environ.get('CC', 'gcc')!r} not found "
                                   "(install gcc or set CC)")
            try:
                folder.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise CompileError(f"cache folder {folder}: {exc.strerror or exc} (set SEMANTIC_LOOKOUT_CACHE "
                                   "to a writable folder)") from None
            part = Path(tmp) / target.name
            cmd = [compiler, *flags, *([f"-I{inc}"] if inc else []), str(src), *([str(lib)] if lib else []), "-lm",
                   "-o", str(part)]
            proc = subprocess.run(cmd, capture_output=True, text=True)
            if proc.returncode != 0:
                raise CompileError(f"compiling {name} failed:\n{' '.join(cmd)}\n{proc.stderr[-2000:]}")
            try:
                # another process may compile the same step at the same time: the rename is atomic
                fd, staged = tempfile.mkstemp(dir=folder, suffix=".so.part")
                os.close(fd)
                shutil.copyfile(part, staged)
                os.replace(staged, target)
            except OSError as exc:
                raise CompileError(f"cache folder {folder}: {exc.strerror or exc} (set SEMANTIC_LOOKOUT_CACHE "
                                   "to a writable folder)") from None
    return target
