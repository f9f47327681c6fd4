"""OSP export and the libcosim engine.

:func:`export_osp` writes ``OspSystemStructure.xml`` (OSP-IS system
structure, ``<Algorithm>fixedStep</Algorithm>``) next to copies of the FMUs,
so the folder runs as it is in any OSP tool (``cosim run DIR``, libcosimpy,
Kopl). :func:`run_libcosim` runs such a folder through libcosimpy (whose
wheel bundles libcosim) and feeds the same observers as
:meth:`hil.fmi.cosim.master.Master.run`.

libcosim's fixed-step algorithm steps every FMU, then passes outputs to
inputs: a Jacobi scheme. A controller that samples its inputs at the step
start therefore reaches the plant one macro step later than with our
Gauss-Seidel master; run our master with ``algorithm: jacobi`` to get the
same coupling.
"""
from __future__ import annotations

import shutil
import time
from pathlib import Path
from xml.dom import minidom
from xml.etree.ElementTree import Element, SubElement, tostring

from hil.fmi.cosim.blocks import CosimError
from hil.fmi.cosim.system import SystemDescription

__all__ = ["export_osp", "run_libcosim", "OSP_NAMESPACE", "libcosim_available", "libcosim_unavailable_reason"]

OSP_NAMESPACE = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
OSP_FILE = "OspSystemStructure.xml"


#: How to get the engine: libcosimpy is the optional extra ``osp`` (its wheels start at Python 3.11).
OSP_INSTALL_HINT = "pip install 'semantic-lookout[osp]' (libcosimpy >= 0.0.6, Python >= 3.11)"


def libcosim_unavailable_reason() -> str | None:
    """None when libcosimpy and its bundled libcosimc load on this machine, else why not and how to fix it."""
    import importlib.util

    if importlib.util.find_spec("libcosimpy") is None:
        return f"libcosimpy is not installed: {OSP_INSTALL_HINT}"
    try:
        from libcosimpy._internal import libcosimc
        from libcosimpy.CosimExecution import CosimExecution  # noqa: F401
        libcosimc()
        return None
    except Exception as exc:  # noqa: BLE001 - any load failure means "not available"
        return f"libcosimpy is installed but its bundled libcosim does not load ({exc}); try {OSP_INSTALL_HINT}"


def libcosim_available() -> bool:
    """True when libcosimpy and its bundled libcosimc load on this machine."""
    return libcosim_unavailable_reason() is None


def _value_element(parent, value):
    if isinstance(value, bool):
        SubElement(parent, "Boolean", {"value": "true" if value else "false"})
    elif isinstance(value, int):
        SubElement(parent, "Integer", {"value": str(value)})
    elif isinstance(value, float):
        SubElement(parent, "Real", {"value": repr(value)})
    else:
        SubElement(parent, "String", {"value": str(value)})


def export_osp(system: SystemDescription, folder, copy_fmus: bool = True) -> Path:
    """Write ``folder/OspSystemStructure.xml`` and copy the system's FMUs beside it.

    Start values are written as ``InitialValues`` typed after the Python
    value (float -> Real, int -> Integer, bool -> Boolean), so write Real
    start values as floats.

    Returns
    -------
    Path
        The written ``OspSystemStructure.xml``.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    root = Element("OspSystemStructure", {"xmlns": OSP_NAMESPACE, "version": "0.1"})
    SubElement(root, "StartTime").text = repr(float(system.start_time))
    SubElement(root, "BaseStepSize").text = repr(float(system.step_size))
    SubElement(root, "Algorithm").text = "fixedStep"
    sims = SubElement(root, "Simulators")
    for c in system.components:
        if c.fmu is None:
            raise CosimError(c.name, "OSP export", "a Python core has no FMU; build the FMUs first")
        src = system.fmu_path(c)
        if not src.is_file():
            raise CosimError(c.name, "OSP export", f"FMU file not found: {src}")
        if copy_fmus and src.resolve() != (folder / src.name).resolve():
            shutil.copy2(src, folder / src.name)
        s = SubElement(sims, "Simulator", {"name": c.name, "source": src.name,
                                           "stepSize": repr(float(system.step_size))})
        if c.start:
            iv = SubElement(s, "InitialValues")
            for name, value in c.start.items():
                e = SubElement(iv, "InitialValue", {"variable": name})
                _value_element(e, value)
    conns = SubElement(root, "Connections")
    for c in system.connections:
        vc = SubElement(conns, "VariableConnection")
        SubElement(vc, "Variable", {"simulator": c.src[0], "name": c.src[1]})
        SubElement(vc, "Variable", {"simulator": c.dst[0], "name": c.dst[1]})
    text = minidom.parseString(tostring(root, encoding="unicode")).toprettyxml(indent="  ", encoding="UTF-8")
    path = folder / OSP_FILE
    part = path.with_name(path.name + ".part")
    part.write_bytes(text)
    part.replace(path)
    return path


def _last_error() -> str:
    try:
        from libcosimpy._internal import get_last_error_message
        return str(get_last_error_message())
    except Exception:  # noqa: BLE001
        return "no message"


def run_libcosim(system: SystemDescription, folder, observers=(), columns=None) -> dict:
    """Export ``system`` to ``folder`` and run it with libcosim until ``stop_time``.

    Parameters
    ----------
    observers : sequence
        Objects with ``start(columns, n_rows)``, ``record(t, row)`` and
        ``finish(complete, error)`` (as for the fmpy master); each gets one
        row per macro step, from the first step's end (libcosim initialises
        inside its first step, so the start row is the initial values read
        after initialisation).
    columns : list of (instance, variable), optional
        What to observe; default ``system.observe``, else every Real output.

    Returns
    -------
    dict
        ``steps``, ``time``, ``wall_s``, ``columns``.
    """
    from libcosimpy.CosimEnums import CosimVariableCausality, CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    export_osp(system, folder)
    try:
        ex = CosimExecution.from_osp_config_file(str(Path(folder).resolve()))
    except AssertionError:
        raise CosimError("libcosim", "cosim_osp_config_execution_create (instantiate FMUs)",
                         _last_error()) from None
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    index = {c.name: ex.slave_index_from_instance_name(c.name) for c in system.components}
    varmap = {}
    for name, i in index.items():
        if i is None:
            raise CosimError(name, "cosim_execution_get_slave_infos", "instance not found in libcosim execution")
        varmap[name] = {v.name.decode(): (v.reference, v.type, v.causality) for v in ex.slave_variables(i)}
    cols = list(columns or system.observe)
    if not cols:
        for c in system.components:
            cols += [(c.name, n) for n, (_, ty, ca) in varmap[c.name].items()
                     if ca == CosimVariableCausality.OUTPUT.value and ty == CosimVariableType.REAL.value]
    plan = []
    for j, (inst, var) in enumerate(cols):
        if var not in varmap.get(inst, {}):
            raise CosimError(inst, "observe", "no such variable in the FMU", var)
        ref, ty, _ = varmap[inst][var]
        if ty != CosimVariableType.REAL.value:
            raise CosimError(inst, "observe", "only Real variables are logged from libcosim", var)
        plan.append((index[inst], ref, j))
    by_slave = {}
    for si, ref, j in plan:
        by_slave.setdefault(si, ([], []))
        by_slave[si][0].append(ref)
        by_slave[si][1].append(j)
    names = [f"{i}.{v}" for i, v in cols]
    n = int(round((system.stop_time - system.start_time) / system.step_size))
    for o in observers:
        o.start(names, n + 1)
    import numpy as np

    def sample():
        row = np.empty(len(cols))
        for si, (refs, js) in by_slave.items():
            row[js] = observer.last_real_values(si, refs)
        return row

    t0 = time.perf_counter()
    h = system.step_size
    k = 0
    try:
        for k in range(1, n + 1):
            if not ex.step(1):
                raise CosimError("libcosim", "cosim_execution_step (fmi2DoStep)", _last_error())
            for o in observers:
                o.record(system.start_time + k * h, sample())
    except CosimError as exc:
        for o in observers:
            o.finish(False, f"{exc} (at step {k})")
        raise
    for o in observers:
        o.finish(True)
    wall = time.perf_counter() - t0
    return {"steps": n, "time": n * h, "wall_s": wall, "columns": names}
