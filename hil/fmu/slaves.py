"""pythonfmu slave classes: FMI adapters around the project's pure cores.

Each slave registers the variables of one :class:`~hil.fmu.variables.VariableTable`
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
from pathlib import Path

import numpy as np
from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real, String
from pythonfmu.enums import Fmi2Initial

from vessel_model.dynamics import HULL_PARAM_NAMES
from vessel_model.params import load_params, milliampere

from .variables import VariableTable, plant_table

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
    """

    author = "Semantic Lookout"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.config = read_build_config(self.resources)
        self.table: VariableTable = self.make_table()
        self.modelName = self.table.model_name
        self.description = self.table.description
        self.values = {v.name: (v.start if v.start is not None else _zero(v.type))
                       for v in self.table.variables}
        for v in self.table.variables:
            var = _TYPES[v.type](
                v.name, causality=Fmi2Causality[v.causality], variability=Fmi2Variability[v.variability],
                initial=Fmi2Initial[v.initial] if v.initial else None,
                getter=(lambda n=v.name: self.values[n]), setter=(lambda x, n=v.name: self._set(n, x)))
            if v.start is not None:
                var.start = v.start
            self.register_variable(var, nested=False)
            if var.value_reference != v.vr:
                raise RuntimeError(f"{self.modelName}: value reference of {v.name} is {var.value_reference}, "
                                   f"the table says {v.vr}")
        self.core = None
        self._name_of = {v.vr: v.name for v in self.table.variables}
        self._vr_type = {v.vr: v.type for v in self.table.variables}
        self._groups = {}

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
            vals[n] = x

    def get_integer(self, vrs):
        vals = self.values
        return [int(vals[n]) for n in self._names_typed(vrs, "Integer")]

    def set_integer(self, vrs, values):
        vals = self.values
        for n, x in zip(self._names_typed(vrs, "Integer"), values):
            vals[n] = int(x)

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

    def do_step(self, current_time: float, step_size: float) -> bool:
        self.advance(current_time, step_size)
        return True


def _zero(type_):
    return {"Real": 0.0, "Integer": 0, "Boolean": False, "String": ""}[type_]


class VesselPythonSlave(TableSlave):
    """The plant FMU over :class:`vessel_model.Plant` (same variables as the native ``Vessel.fmu``)."""

    def make_table(self) -> VariableTable:
        self.params = vessel_params_from(self.resources)
        c = self.config
        return plant_table(self.params, c.get("n_sub", 1), c.get("x0"), c.get("alpha0"),
                           model_name=c.get("model_name", "VesselPython"))

    def _hull(self):
        return tuple(float(self.values[k]) for k in HULL_PARAM_NAMES)

    def _make_plant(self):
        from vessel_model.vessel import Plant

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

    def advance(self, t: float, dt: float) -> None:
        plant = self.core
        if self._hull() != self._hull_used:  # tunable hull coefficients changed
            state = plant.state.copy()
            plant = self.core = self._make_plant()
            plant.state = state
        out = plant.step(t, dt, {"f_cmd": self.group("thrust"), "alpha_cmd": self.group("azimuth"),
                                 "current": self.group("current")})
        self._publish(out)
