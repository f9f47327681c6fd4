"""Keep pythonfmu's exit path from writing into freed memory (Linux, pythonfmu 0.7.0 loader).

pythonfmu's export library keeps the interpreter state in a namespace-scope
``std::shared_ptr<pythonfmu::PyState> pyState``. At process exit (or
``dlclose``) two things release it: the static's own destructor (registered
with ``__cxa_atexit``: it finalises the interpreter and frees the shared
control block) and then the library's ``__attribute__((destructor))``
``onLibraryUnload``, which assigns ``nullptr`` to the already destroyed
pointer and so decrements the use count inside the freed control block.
If glibc has by then put that chunk into its unsorted bin, the 4-byte
decrement lands on the chunk's ``bk`` link and the next ``malloc``/``free``
aborts (``free(): corrupted unsorted chunks``); whether it does depends on
what else was freed in between, i.e. on the modules loaded.

:func:`pin_interpreter_state` takes one extra *weak* reference on that
control block (found through the loaded library's symbol table, and only
if the block looks exactly as expected). The first release then still
finalises the interpreter (the use count reaches 0 as before) but does not
free the block (its weak count stays at 1), so the second release finds
live memory with a use count of 0 and does nothing. The cost is one
128-byte block (pythonfmu 0.7.0's ``PyState`` with its worker thread)
never freed, once per FMU binary per process.

Where the loader started the interpreter itself (a C host: the process's
executable is not the Python interpreter), the guard also takes two extra
*strong* references, so neither release finalises the interpreter at
process exit. By the time either runs, the exit handlers of the extension
libraries loaded later (CasADi's C++ statics, numpy's) have already run,
and ``Py_FinalizeEx`` then frees objects whose libraries are gone: heap
corruption found in ``malloc_consolidate`` during ``finalize_modules``, in
4 of 40 exits of the C-host test under ``PYTHONMALLOC=malloc`` with the
weak reference alone, 0 of 80 with the strong ones. The operating system
reclaims the interpreter with the process; the FMU's files are closed by
``fmi2FreeInstance`` before that. A C host that unloads the FMU library
before it ends leaves the loader's worker thread waiting on its condition
variable (nothing wakes it) and the interpreter initialised, which a later
load of the same FMU reuses. In a Python host (fmpy, libcosimpy,
ecospy) the interpreter is the host's and the loader never finalises it,
so only the weak reference is taken there.

``SEMANTIC_LOOKOUT_NO_EXIT_GUARD=1`` turns the guard off (to measure
the crash it prevents).
"""
from __future__ import annotations

import ctypes
import os
import struct
import sys
from pathlib import Path

__all__ = ["pin_interpreter_state", "started_by_loader"]

_STATE = "_ZN12_GLOBAL__N_17pyStateE"
_VTABLE = "_ZTVSt23_Sp_counted_ptr_inplaceIN9pythonfmu7PyStateESaIS1_ELN9__gnu_cxx12_Lock_policyE2EE"
_PINNED: set = set()          # control blocks pinned in this process


def _symbols(path: Path, names) -> dict:
    """Values of the named symbols in the ELF64 ``.symtab`` of ``path``."""
    data = path.read_bytes()
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        return {}
    shoff, = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]
    want, found = set(names), {}
    for sh in sections:
        if sh[1] != 2:            # SHT_SYMTAB
            continue
        strtab = sections[sh[6]]
        for off in range(sh[4], sh[4] + sh[5], 24):
            st_name, _, _, _, st_value, _ = struct.unpack_from("<IBBHQQ", data, off)
            start = strtab[4] + st_name
            name = data[start:data.index(b"\0", start)].decode("ascii", "replace")
            if name in want:
                found[name] = st_value
    return found


def _load_base(path: Path):
    """Start address of the mapping of ``path`` at file offset 0 in this process."""
    real = os.path.realpath(path)
    with open("/proc/self/maps") as maps:
        for line in maps:
            parts = line.split(maxsplit=5)
            if len(parts) == 6 and parts[5].strip() == real and int(parts[2], 16) == 0:
                return int(parts[0].split("-")[0], 16)
    return None


def started_by_loader() -> bool:
    """True when this interpreter runs inside a host program that is not the Python interpreter (a C host:
    pythonfmu's loader started it): the process's executable is not ``sys.executable`` (Linux)."""
    try:
        return os.path.realpath("/proc/self/exe") != os.path.realpath(sys.executable or "")
    except OSError:
        return False


def pin_interpreter_state(resources) -> str:
    """Pin pythonfmu's interpreter-state control block of the FMU whose resources are ``resources``.

    Returns what was done (``"pinned"``, ``"pinned (the loader's interpreter: ...)"``, ``"already pinned"``) or why
    nothing was done (another platform, another loader layout, a Python
    host that loaded the classes without the FMU binary); never raises.
    """
    if os.environ.get("SEMANTIC_LOOKOUT_NO_EXIT_GUARD"):
        return "disabled by SEMANTIC_LOOKOUT_NO_EXIT_GUARD"
    if not sys.platform.startswith("linux") or not resources:
        return "not Linux or no resources"
    try:
        binaries = Path(resources).resolve().parent / "binaries" / "linux64"
        for so in sorted(binaries.glob("*.so")):
            base = _load_base(so)
            if base is None:
                continue
            syms = _symbols(so, (_STATE, _VTABLE))
            if len(syms) != 2:
                return f"{so.name}: pythonfmu symbols not found"
            block = ctypes.c_void_p.from_address(base + syms[_STATE] + 8).value
            if not block:
                return f"{so.name}: no interpreter state yet"
            if block in _PINNED:
                return "already pinned"
            if ctypes.c_void_p.from_address(block).value != base + syms[_VTABLE] + 16:
                return f"{so.name}: unexpected control block layout"
            use = ctypes.c_int.from_address(block + 8)
            weak = ctypes.c_int.from_address(block + 12)
            if use.value < 1 or weak.value < 1:
                return f"{so.name}: unexpected reference counts {use.value}/{weak.value}"
            weak.value += 1       # under the GIL, from the thread that instantiates: no concurrent release
            if started_by_loader():
                use.value += 2    # the interpreter is left to the process's end (module docstring)
                _PINNED.add(block)
                return "pinned (the loader's interpreter: kept to the end of the process)"
            _PINNED.add(block)
            return "pinned"
        return "FMU binary not loaded in this process"
    except Exception as exc:   # noqa: BLE001 - a guard must never break instantiation
        return f"not pinned: {exc!r}"
