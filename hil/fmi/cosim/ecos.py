"""Ecos (``ecospy``) as a third co-simulation engine for a :class:`~hil.fmi.cosim.system.SystemDescription`.

Ecos is a C++ co-simulation engine with its own FMI 2.0 importer; ``ecospy``
drives it through ctypes. :func:`run_ecos` builds an Ecos simulation
structure from the system (models, Real/Integer/Boolean connections, the
start values as a parameter set), steps it at the system's step size and
feeds the same observers as :meth:`hil.fmi.cosim.master.Master.run`.

Ecos's fixed-step algorithm steps every model and then transfers the
outputs to the connected inputs: Jacobi coupling, like libcosim (one macro
step of command delay for a sampled controller). Compare it with our
master run with ``algorithm: jacobi``.

``ecospy``'s native library needs oneTBB's ``libtbb.so.12`` (the ``tbb``
package installs it into the environment's ``lib/``); :func:`ecos_available`
loads it from there first, so neither ``LD_LIBRARY_PATH`` nor a system
install is needed.
"""
from __future__ import annotations

import ctypes
import sys
import time
from pathlib import Path

import numpy as np

from hil.fmi.cosim.blocks import CosimError
from hil.fmi.cosim.system import SystemDescription

__all__ = ["ecos_available", "run_ecos", "preload_tbb"]


def preload_tbb() -> bool:
    """Load ``libtbb.so.12`` from the environment's ``lib/`` (pip's ``tbb`` package) so ecospy finds it."""
    for base in {sys.prefix, sys.base_prefix}:
        lib = Path(base) / "lib" / "libtbb.so.12"
        if lib.is_file():
            try:
                ctypes.CDLL(str(lib), mode=ctypes.RTLD_GLOBAL)
                return True
            except OSError:
                pass
    return False


def ecos_available() -> bool:
    """True when ``ecospy`` and its native library load here."""
    try:
        preload_tbb()
        import ecospy  # noqa: F401
        return True
    except Exception:  # noqa: BLE001 - any load failure means "not available"
        return False


def _types(system: SystemDescription) -> dict:
    """``{(instance, variable): (type, causality)}`` of every variable, from the model descriptions."""
    from fmpy import read_model_description

    out = {}
    for c in system.components:
        if c.fmu is None:
            raise CosimError(c.name, "Ecos", "a Python core has no FMU; build the FMUs first")
        md = read_model_description(str(system.fmu_path(c)), validate=False)
        for v in md.modelVariables:
            out[(c.name, v.name)] = (v.type, v.causality)
    return out


def run_ecos(system: SystemDescription, observers=(), columns=None) -> dict:
    """Run ``system`` on Ecos until ``stop_time``; observers get one row per macro step.

    Parameters
    ----------
    observers : sequence
        ``start(columns, n_rows)``, ``record(t, row)``, ``finish(complete, error)``
        (as for the fmpy master); the first row is taken after initialisation.
    columns : list of (instance, variable), optional
        What to observe (Real, Integer or Boolean); default ``system.observe``.

    Returns
    -------
    dict
        ``steps``, ``time``, ``wall_s``, ``columns``.
    """
    if not ecos_available():
        raise CosimError("ecos", "load ecospy", "ecospy or its libtbb.so.12 does not load here")
    from ecospy import EcosSimulation, EcosSimulationStructure

    types = _types(system)
    ss = EcosSimulationStructure()
    try:
        for c in system.components:
            ss.add_model(c.name, str(Path(system.fmu_path(c)).resolve()))
        for con in system.connections:
            ty, _ = types[con.src]
            src, dst = "::".join(con.src), "::".join(con.dst)
            {"Real": ss.make_real_connection, "Integer": ss.make_int_connection,
             "Boolean": ss.make_bool_connection}[ty](src, dst)
        params = {}
        for c in system.components:
            for name, value in c.start.items():
                ty, _ = types.get((c.name, name), ("Real", None))
                params[f"{c.name}::{name}"] = float(value) if ty == "Real" else (
                    bool(value) if ty == "Boolean" else int(value))
        if params:
            ss.add_parameter_set("initials", params)
        sim = EcosSimulation(structure=ss, step_size=float(system.step_size))
    except Exception as exc:  # noqa: BLE001 - ecospy raises plain Exception
        ss.free()
        raise CosimError("ecos", "ecos_simulation_create", str(exc)) from None
    cols = list(columns or system.observe)
    getters = []
    for inst, var in cols:
        ty, _ = types.get((inst, var), (None, None))
        if ty is None:
            raise CosimError(inst, "observe", "no such variable in the FMU", var)
        getters.append({"Real": sim.get_real, "Integer": sim.get_integer, "Boolean": sim.get_bool}[ty])
    ids = [f"{i}::{v}" for i, v in cols]
    names = [f"{i}.{v}" for i, v in cols]
    n = int(round((system.stop_time - system.start_time) / system.step_size))
    for o in observers:
        o.start(names, n + 1)

    def sample():
        return np.array([float(g(i)) for g, i in zip(getters, ids)])

    t0 = time.perf_counter()
    k = 0
    try:
        try:
            ok = sim.init(system.start_time, "initials" if params else None)
        except Exception as exc:  # noqa: BLE001
            raise CosimError("ecos", "ecos_simulation_init", str(exc)) from None
        if ok is False:
            raise CosimError("ecos", "ecos_simulation_init", "initialisation failed")
        for o in observers:
            o.record(system.start_time, sample())
        h = system.step_size
        for k in range(1, n + 1):
            try:
                sim.step(1)
            except Exception as exc:  # noqa: BLE001
                raise CosimError("ecos", "ecos_simulation_step (fmi2DoStep)", str(exc)) from None
            row = sample()
            for o in observers:
                o.record(system.start_time + k * h, row)
    except CosimError as exc:
        for o in observers:
            o.finish(False, f"{exc} (at step {k})")
        sim.free()
        ss.free()
        raise
    wall = time.perf_counter() - t0
    try:
        sim.terminate()
    except Exception:  # noqa: BLE001 - best effort on the way out
        pass
    sim.free()
    ss.free()
    for o in observers:
        o.finish(True)
    return {"steps": n, "time": n * system.step_size, "wall_s": wall, "columns": names}
