"""Blocks the master steps: FMUs through fmpy's ``FMU2Slave``, or plain Python cores.

Both kinds expose the same interface (:class:`Block`): named ports with FMI
types and causalities, ``initialize(t0, start)``, ``set``/``get`` by value
reference, ``step(t, dt)``, ``terminate()``. A :class:`CoreBlock` drives the
same :class:`~hil.fmi.fmu.slaves.TableSlave` object a pythonfmu FMU wraps, but
in-process and without FMI, so "FMU" and "plain core" runs of one system
can be compared step for step.

Every failure becomes a :class:`CosimError` that names the component, the
variable (when there is one) and the FMI call.
"""
from __future__ import annotations

import collections
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

__all__ = ["CosimError", "Port", "Block", "FmuBlock", "CoreBlock", "CORES", "register_core"]


class CosimError(RuntimeError):
    """A co-simulation failed: names the component, the variable and the FMI call."""

    def __init__(self, component: str, call: str, message: str, variable: str | None = None):
        self.component = component
        self.call = call
        self.variable = variable
        self.detail = message
        var = f", variable '{variable}'" if variable else ""
        super().__init__(f"component '{component}'{var}: {call}: {message}")


@dataclass(frozen=True)
class Port:
    """One FMI scalar variable of a block."""

    name: str
    vr: int
    type: str          #: Real, Integer, Boolean, String
    causality: str     #: input, output, parameter, local, ...
    variability: str
    depends: tuple | None = None  #: inputs an output depends on directly (None: not declared)


class Block:
    """Common interface of :class:`FmuBlock` and :class:`CoreBlock`."""

    name: str
    ports: dict

    @property
    def feedthrough(self) -> bool:
        """True when an output is declared to depend on an input (sampled at the step start)."""
        return any(p.causality == "output" and p.depends for p in self.ports.values())

    def port(self, variable: str, call: str = "system description") -> Port:
        try:
            return self.ports[variable]
        except KeyError:
            near = [n for n in self.ports if n.split("[")[0] == variable.split("[")[0]][:6]
            hint = f" (similar: {', '.join(near)})" if near else ""
            raise CosimError(self.name, call, f"no variable named '{variable}'{hint}", variable) from None

    def set_start(self, start: dict) -> None:
        for name, value in start.items():
            p = self.port(name, "start values")
            if p.causality not in ("input", "parameter"):
                raise CosimError(self.name, "start values",
                                 f"cannot set a start value on a {p.causality} variable", name)
            self.set(p.type, [p.vr], [_coerce(self.name, p, value)], names=[name])


def _coerce(component, port: Port, value):
    try:
        if port.type == "Real":
            if isinstance(value, bool):
                raise TypeError
            return float(value)
        if port.type == "Integer":
            if isinstance(value, bool) or int(value) != value:
                raise TypeError
            return int(value)
        if port.type == "Boolean":
            if not isinstance(value, bool):
                raise TypeError
            return value
        return str(value)
    except (TypeError, ValueError):
        raise CosimError(component, "start values",
                         f"type mismatch: {port.type} variable, got {value!r}", port.name) from None


#: Message queues of the live FmuBlocks by instance name (see ``FmuBlock._callbacks``).
_LOG_SINKS: dict = {}
_CALLBACKS: list = []


def _process_callbacks():
    """The one FMI callback table of this process, shared by every FmuBlock.

    fmpy's varargs proxy (``fmpy.logging.addLoggerProxy``) keeps a single Python logger per
    process, and fmpy's own default callbacks go through it too. A logger owned by one block
    would be freed with the block and leave the proxy pointing at released memory (a
    segmentation fault in the next FMU that logs), so the table and its logger live as long as
    the process and route each message to the queue of its instance.
    """
    if _CALLBACKS:
        return _CALLBACKS[0][0]
    from ctypes import byref

    from fmpy.fmi1 import calloc, free
    from fmpy.fmi2 import (
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )

    def logger(component, instance, status, category, message):
        text = message.decode("utf-8", "replace") if isinstance(message, bytes) else str(message)
        name = instance.decode("utf-8", "replace") if isinstance(instance, bytes) else str(instance)
        sink = _LOG_SINKS.get(name)
        if sink is not None:
            if status >= 2:  # discard, error, fatal
                sink.append(text)
        elif status >= 1:  # an FMU of another host in this process: print as fmpy does
            label = ["OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING"][min(int(status), 5)]
            print(f"[{label}] {text}")

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    try:
        from fmpy.logging import addLoggerProxy
        addLoggerProxy(byref(cb))
    except Exception:  # noqa: BLE001 - the proxy only formats varargs
        pass
    _CALLBACKS.append((cb, logger))
    return cb


class FmuBlock(Block):
    """An FMI 2.0 co-simulation FMU stepped through :class:`fmpy.fmi2.FMU2Slave`.

    Parameters
    ----------
    name : str
        Instance name.
    path : path
        The ``.fmu`` file (or an extracted folder).
    """

    def __init__(self, name: str, path):
        from fmpy import extract, read_model_description

        self.name = name
        self.path = Path(path)
        if not self.path.exists():
            raise CosimError(name, "read_model_description", f"FMU file not found: {self.path}")
        try:
            self.md = read_model_description(str(self.path), validate=False)
        except Exception as exc:  # noqa: BLE001 - fmpy raises many kinds
            raise CosimError(name, "read_model_description", f"{self.path}: {exc}") from None
        if self.md.coSimulation is None:
            raise CosimError(name, "read_model_description", f"{self.path} is not a co-simulation FMU")
        deps = {}
        for u in self.md.outputs:
            deps[u.variable.name] = None if u.dependencies is None else tuple(d.name for d in u.dependencies)
        self.ports = {v.name: Port(v.name, v.valueReference, v.type, v.causality, v.variability,
                                   deps.get(v.name)) for v in self.md.modelVariables}
        self._tmp = tempfile.mkdtemp(prefix=f"cosim_{name}_")
        self.unzipdir = self.path if self.path.is_dir() else Path(extract(str(self.path), self._tmp))
        self.slave = None
        self.messages = collections.deque(maxlen=20)
        self._t = 0.0

    # --- FMI call wrapper -------------------------------------------------
    def _call(self, call: str, fn, *args, variable=None):
        try:
            return fn(*args)
        except Exception as exc:  # noqa: BLE001 - FMICallException and ctypes errors
            why = str(exc)
            if self.messages:
                why += " | FMU log: " + " / ".join(self.messages)
            raise CosimError(self.name, call, why, variable) from None

    def _callbacks(self):
        _LOG_SINKS[self.name] = self.messages
        return _process_callbacks()

    def initialize(self, t0: float, start: dict) -> None:
        """Instantiate, set start values, and run the FMI initialisation."""
        from fmpy.fmi2 import FMU2Slave

        try:
            self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=str(self.unzipdir),
                                   modelIdentifier=self.md.coSimulation.modelIdentifier,
                                   instanceName=self.name)
        except Exception as exc:  # noqa: BLE001
            raise CosimError(self.name, "load shared library", str(exc)) from None
        try:
            # loggingOn: pythonfmu forwards its error messages only with logging on
            self._call("fmi2Instantiate", self.slave.instantiate, False, self._callbacks(), True)
        except CosimError:
            try:
                self.slave.freeLibrary()
            except Exception:  # noqa: BLE001
                pass
            self.slave = None
            raise
        s = self.slave
        self._set = {"Real": s.setReal, "Integer": s.setInteger, "Boolean": s.setBoolean, "String": s.setString}
        self._get = {"Real": s.getReal, "Integer": s.getInteger, "Boolean": s.getBoolean, "String": s.getString}
        self._call("fmi2SetupExperiment", s.setupExperiment, None, t0)
        self.set_start(start)
        self._call("fmi2EnterInitializationMode", s.enterInitializationMode)
        self._call("fmi2ExitInitializationMode", s.exitInitializationMode)

    def set(self, type_: str, vrs, values, names=None) -> None:
        try:
            self._set[type_](vrs, values)
        except Exception as exc:  # noqa: BLE001
            var = ", ".join(names) if names else self._names(vrs)
            why = str(exc) + (" | FMU log: " + " / ".join(self.messages) if self.messages else "")
            raise CosimError(self.name, f"fmi2Set{type_}", why, var) from None

    def get(self, type_: str, vrs) -> list:
        try:
            return self._get[type_](vrs)
        except Exception as exc:  # noqa: BLE001
            raise CosimError(self.name, f"fmi2Get{type_}", str(exc), self._names(vrs)) from None

    def _names(self, vrs):
        vrs = set(vrs)
        return ", ".join(p.name for p in self.ports.values() if p.vr in vrs)

    def step(self, t: float, dt: float) -> None:
        self._call("fmi2DoStep", self.slave.doStep, t, dt)

    def terminate(self) -> None:
        if self.slave is not None and getattr(self.slave, "component", None):
            try:
                self.slave.terminate()
                self.slave.freeInstance()
            except Exception:  # noqa: BLE001 - best effort on the way out
                pass
            self.slave = None
        shutil.rmtree(self._tmp, ignore_errors=True)


#: Python cores by name: ``name -> (slave class path, build config)``. The
#: classes are the pythonfmu slaves of :mod:`hil.fmi.fmu.slaves` (and those of
#: the control and supervisor blocks), driven without FMI.
CORES: dict = {"plant": "hil.fmi.fmu.slaves:VesselPythonSlave",
                "motion_control": "hil.fmi.fmu.control:MotionControlSlave",
                "supervisor": "hil.fmi.fmu.supervisor:SupervisorSlave"}


def register_core(name: str, target: str) -> None:
    """Make ``module:Class`` (a :class:`~hil.fmi.fmu.slaves.TableSlave`) available as core ``name``."""
    CORES[name] = target


class CoreBlock(Block):
    """A plain Python core, through the same variable table as its FMU.

    Parameters
    ----------
    name : str
        Instance name.
    core : str
        A key of :data:`CORES` (``"plant"``, ``"motion_control"``, ...).
    options : dict, optional
        Build configuration the slave would read from its FMU resources.
    """

    def __init__(self, name: str, core: str, options: dict | None = None):
        import importlib

        self.name = name
        if core not in CORES:
            raise CosimError(name, "system description", f"unknown core {core!r}; expected one of {sorted(CORES)}")
        mod, cls = CORES[core].split(":")
        self._cls = getattr(importlib.import_module(mod), cls)
        self._options = dict(options or {})
        self._tmp = tempfile.mkdtemp(prefix=f"core_{name}_")
        import json
        (Path(self._tmp) / "build_config.json").write_text(json.dumps(self._options))
        try:
            self.slave = self._cls(instance_name=name, resources=self._tmp)
        except Exception as exc:  # noqa: BLE001
            raise CosimError(name, "instantiate", f"{type(exc).__name__}: {exc}") from None
        table = self.slave.table
        deps = getattr(self.slave, "output_dependencies", {}) or {}
        self.ports = {v.name: Port(v.name, v.vr, v.type, v.causality, v.variability,
                                   tuple(deps[v.name]) if v.name in deps else
                                   (() if v.causality == "output" else None))
                      for v in table.variables}
        self._by_vr = {v.vr: v.name for v in table.variables}

    def initialize(self, t0: float, start: dict) -> None:
        self.set_start(start)
        try:
            self.slave.setup_experiment(t0, None, None)
            self.slave.enter_initialization_mode()
            self.slave.exit_initialization_mode()
        except Exception as exc:  # noqa: BLE001
            raise CosimError(self.name, "exit_initialization_mode", f"{type(exc).__name__}: {exc}") from None

    def set(self, type_: str, vrs, values, names=None) -> None:
        vals = self.slave.values
        for vr, x in zip(vrs, values):
            vals[self._by_vr[vr]] = x

    def get(self, type_: str, vrs) -> list:
        vals = self.slave.values
        return [vals[self._by_vr[vr]] for vr in vrs]

    def step(self, t: float, dt: float) -> None:
        try:
            self.slave.do_step(t, dt)
        except Exception as exc:  # noqa: BLE001
            raise CosimError(self.name, "do_step", f"{type(exc).__name__}: {exc}") from None

    def terminate(self) -> None:
        shutil.rmtree(self._tmp, ignore_errors=True)
