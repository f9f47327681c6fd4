"""pythonfmu slave classes: FMI adapters around the project's pure cores.

Each slave registers the variables of one :class:`~hil.fmi.fmu.variables.VariableTable`
(so its value references equal the table's) and, in ``do_step``, hands the
input values to the core's ``step(t, dt, inputs)`` and copies the core's
outputs back. No model logic lives here.

The FMUs built from these classes need a Python that has this project
installed (``needsExecutionTool="true"``); the native ``Vessel.fmu`` is the
one for hosts without Python.
"""
from __future__ import annotations

import dataclasses
import json
import sys
from pathlib import Path

import numpy as np
from pythonfmu import (
    Boolean,
    Fmi2Causality,
    Fmi2Slave,
    Fmi2Variability,
    Integer,
    Real,
    String,
)
from pythonfmu.enums import Fmi2Initial, Fmi2Status

from hil.fmi.fmu.exit_guard import pin_interpreter_state
from hil.fmi.fmu.variables import (
    PLANT_MAX_INTERNAL_STEP_S,
    PLANT_MAX_STEP_S,
    VariableTable,
    mass_matrix_problem,
    plant_initial_dependencies,
    plant_table,
)
from vessel_model.dynamics import HULL_PARAM_NAMES
from vessel_model.params import load_params, milliampere
from vessel_model.vessel import Plant

__all__ = ["TableSlave", "VesselPythonSlave", "read_build_config"]

_TYPES = {"Real": Real, "Integer": Integer, "Boolean": Boolean, "String": String}
BUILD_CONFIG = "build_config.json"
PARAMS_FILE = "vessel_params.yaml"


def read_build_config(resources) -> dict:
    """The build-time settings written into the FMU's ``resources/`` folder."""
    if resources:
        p = Path(resources) / BUILD_CONFIG
        if p.is_file():
            return json.loads(p.read_text())
    return {}


def vessel_params_from(resources):
    """The vessel parameters bundled in ``resources/`` or the default set."""
    if resources and (Path(resources) / PARAMS_FILE).is_file():
        return load_params(Path(resources) / PARAMS_FILE)
    return milliampere()


class TableSlave(Fmi2Slave):
    """A pythonfmu slave whose variables come from a :class:`VariableTable`.

    Subclasses implement :meth:`make_table`, :meth:`start` (build the core
    after initialisation) and :meth:`advance` (one core step).

    Bad values: a value outside its variable's ``min``/``max`` (or not
    finite) is refused, the old value kept and an error logged at once.
    pythonfmu turns an exception in a setter into fmi2Fatal and has no way
    to answer ``fmi2SetReal`` with fmi2Error, so the refusal is reported by
    the next ``fmi2DoStep``, which returns fmi2Error without stepping; the
    instance stays usable. A step <= 0, non-finite or longer than
    :attr:`max_step_s` is fmi2Error too, as is any exception of the core
    during a step (logged with its message, never fmi2Fatal).
    """

    author = "Semantic Lookout"
    #: Longest communication step accepted [s].
    max_step_s: float = PLANT_MAX_STEP_S
    #: Direct-feedthrough outputs ``{output: [inputs]}`` (none: outputs change only in do_step).
    output_dependencies: dict = {}
    #: ``{initial output: [parameters]}`` for ``ModelStructure/InitialUnknowns``.
    initial_dependencies: dict = {}

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        # pythonfmu's loader releases its interpreter state twice at process exit (see exit_guard)
        self.exit_guard = pin_interpreter_state(self.resources)
        self.log(f"pythonfmu exit guard: {self.exit_guard}")
        self.config = read_build_config(self.resources)
        self.table: VariableTable = self.make_table()
        self.modelName = self.table.model_name
        self.description = self.table.description
        self.values = {v.name: (v.start if v.start is not None else _zero(v.type))
                       for v in self.table.variables}
        # the accessors reach the values through the dict, not through self: no reference cycle, so the
        # instance (and the CasADi objects of its core) is freed at fmi2FreeInstance, while CasADi is intact
        values = self.values
        for v in self.table.variables:
            var = _TYPES[v.type](
                v.name, causality=Fmi2Causality[v.causality], variability=Fmi2Variability[v.variability],
                initial=Fmi2Initial[v.initial] if v.initial else None,
                getter=(lambda n=v.name: values[n]), setter=(lambda x, n=v.name: values.__setitem__(n, x)))
            if v.start is not None:
                var.start = v.start
            self.register_variable(var, nested=False)
            if var.value_reference != v.vr:
                raise RuntimeError(f"{self.modelName}: value reference of {v.name} is {var.value_reference}, "
                                   f"the table says {v.vr}")
        self.core = None
        self._name_of = {v.vr: v.name for v in self.table.variables}
        self._vr_type = {v.vr: v.type for v in self.table.variables}
        self._var = {v.name: v for v in self.table.variables}
        self._checked = {v.name for v in self.table.variables
                         if v.causality in ("input", "parameter") and v.type in ("Real", "Integer")}
        self._groups = {}
        self._refused: list = []

    # pythonfmu's accessors check the type of every variable on every call;
    # these check against the table once per value reference and read the dict
    def _names_typed(self, vrs, type_):
        names = []
        for vr in vrs:
            if self._vr_type.get(vr) != type_:
                raise TypeError(f"Variable with valueReference={vr} is not of type {type_}!")
            names.append(self._name_of[vr])
        return names

    def get_real(self, vrs):
        vals = self.values
        return [float(vals[n]) for n in self._names_typed(vrs, "Real")]

    def set_real(self, vrs, values):
        vals = self.values
        for n, x in zip(self._names_typed(vrs, "Real"), values):
            if n in self._checked and self._refuse(n, x):
                continue
            vals[n] = x

    def get_integer(self, vrs):
        vals = self.values
        return [int(vals[n]) for n in self._names_typed(vrs, "Integer")]

    def set_integer(self, vrs, values):
        vals = self.values
        for n, x in zip(self._names_typed(vrs, "Integer"), values):
            if n in self._checked and self._refuse(n, int(x)):
                continue
            vals[n] = int(x)

    def _refuse(self, name: str, value) -> bool:
        """Log and remember a value outside the variable's range; True when refused."""
        why = self._var[name].check(value)
        if why is None:
            why = self.check_value(name, value)
        if why is None:
            return False
        msg = f"{self.instance_name}: {why}; value not taken"
        self._refused.append(msg)
        self.log(msg, Fmi2Status.error)
        return True

    def check_value(self, name: str, value) -> str | None:
        """Block-specific check beyond the table's range (subclasses); None when valid."""
        return None

    def get_boolean(self, vrs):
        vals = self.values
        return [bool(vals[n]) for n in self._names_typed(vrs, "Boolean")]

    def set_boolean(self, vrs, values):
        vals = self.values
        for n, x in zip(self._names_typed(vrs, "Boolean"), values):
            vals[n] = bool(x)

    def _group_names(self, base: str) -> list:
        g = self._groups.get(base)
        if g is None:
            g = self._groups[base] = self.table.names(base)
        return g

    def _set(self, name, value):
        self.values[name] = value

    def make_table(self) -> VariableTable:  # pragma: no cover - abstract
        raise NotImplementedError

    def group(self, base: str) -> np.ndarray:
        """Values of the variable group ``base[1..n]`` as a float array."""
        return np.array([self.values[n] for n in self._group_names(base)], dtype=float)

    def put(self, base: str, values) -> None:
        vals = self.values
        for n, x in zip(self._group_names(base), np.asarray(values, dtype=float).ravel().tolist()):
            vals[n] = x

    def exit_initialization_mode(self):
        self.core = self.start()

    def terminate(self):
        """fmi2Terminate: free the core now (see :meth:`release`)."""
        self.release()

    def release(self) -> None:
        """Drop the core (freed at once: the cores hold no reference cycles) while the process is intact.

        The cores hold CasADi Functions. In a C host with libpython, pythonfmu
        finalises the interpreter from a static destructor at process exit,
        after libcasadi's own static data is gone; a CasADi object still alive
        then crashes the process in its destructor. Freeing the core at
        fmi2Terminate, and keeping the slave free of reference cycles so that
        fmi2FreeInstance frees it at once, leaves nothing for that late
        collection. The allocation steps that allocators share within a
        process (:func:`allocation.qp.release_shared_steps`) go with it.
        """
        self.core = None
        # only where allocators ran: importing the allocation package here would load CasADi (and scipy)
        # into a unit that never used them, and CasADi's exit path is what must be avoided
        qp = sys.modules.get("allocation.qp")
        if qp is not None:
            qp.release_shared_steps()

    def do_step(self, current_time: float, step_size: float) -> bool:
        if self._refused:
            why = self._refused[-1]
            n = len(self._refused)
            self._refused.clear()
            return self._error(f"fmi2DoStep at t = {current_time} s not taken: {n} value(s) refused since "
                               f"the last step, the last: {why}")
        h = float(step_size)
        if not (np.isfinite(h) and h > 0.0):
            return self._error(f"fmi2DoStep: communication step size must be a finite number > 0, got {h!r} s")
        if h > self.max_step_s:
            return self._error(f"fmi2DoStep: communication step {h} s is longer than the maximum step "
                               f"{self.max_step_s} s of this FMU")
        try:
            self.advance(current_time, h)
        except Exception as exc:  # noqa: BLE001 - every failure is fmi2Error with its message, never fatal
            return self._error(f"fmi2DoStep at t = {current_time} s, step {h} s: {type(exc).__name__}: {exc}")
        return True

    def _error(self, msg: str) -> bool:
        self.log(f"{self.instance_name}: {msg}", Fmi2Status.error)
        self.last_error = msg
        return False


def _zero(type_):
    return {"Real": 0.0, "Integer": 0, "Boolean": False, "String": ""}[type_]


class VesselPythonSlave(TableSlave):
    """The plant FMU over :class:`vessel_model.Plant` (same variables as the native ``Vessel.fmu``)."""

    def make_table(self) -> VariableTable:
        self.params = vessel_params_from(self.resources)
        c = self.config
        self.initial_dependencies = plant_initial_dependencies(self.params.thrusters.n)
        return plant_table(self.params, c.get("n_sub", 1), c.get("x0"), c.get("alpha0"),
                           model_name=c.get("model_name", "VesselPython"))

    def _hull(self):
        return tuple(float(self.values[k]) for k in HULL_PARAM_NAMES)

    def _make_plant(self):
        hull = dataclasses.replace(self.params.hull, **dict(zip(HULL_PARAM_NAMES, self._hull())))
        params = dataclasses.replace(self.params, hull=hull)
        x0 = np.concatenate([self.group("eta0"), self.group("nu0")])
        plant = Plant(params, x0=x0, alpha0=self.group("azimuth0"), n_sub=int(self.values["n_sub"]))
        self._hull_used = self._hull()
        return plant

    def start(self):
        plant = self._make_plant()
        self._publish(plant.outputs())
        return plant

    def _publish(self, out: dict) -> None:
        x = out["x"]
        self.put("eta", x[:3])
        self.put("nu", x[3:])
        self.put("thrust_actual", out["f"])
        self.put("azimuth_actual", out["alpha"])
        self.put("tau", out["tau"])

    def check_value(self, name: str, value) -> str | None:
        if name in ("m22", "m23", "m32", "m33"):
            return mass_matrix_problem(dict(self.values, **{name: value}))
        return None

    def advance(self, t: float, dt: float) -> None:
        """One communication step cut into ceil(dt / PLANT_MAX_INTERNAL_STEP_S) equal plant steps
        (as the native Vessel.fmu); a state outside its range leaves the plant as it was."""
        import math

        plant = self.core
        if self._hull() != self._hull_used:  # tunable hull coefficients changed
            state = plant.state.copy()
            plant = self.core = self._make_plant()
            plant.state = state
        saved = plant.state.copy(), plant._tau.copy()
        m = max(1, math.ceil(dt / PLANT_MAX_INTERNAL_STEP_S - 1e-9))
        inputs = {"f_cmd": self.group("thrust"), "alpha_cmd": self.group("azimuth"),
                  "current": self.group("current")}
        if "wind_speed" in self.values:
            inputs["wind"] = np.array([self.values["wind_speed"], self.values["wind_from"]])
        for k in range(m):
            out = plant.step(t + k * dt / m, dt / m, inputs)
        x = out["x"]
        for name, value in zip(self.table.names("eta") + self.table.names("nu"), x):
            why = self._var[name].check(value)
            if why is not None:
                plant.state, plant._tau = saved
                raise ValueError(f"step [{t}, {t + dt}] s refused, the state would leave its valid range "
                                 f"(unstable hull parameters?): {why}; state kept")
        self._publish(out)
