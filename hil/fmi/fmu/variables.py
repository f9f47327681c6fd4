"""The FMI variable tables of our FMUs, written once.

One table per block names every FMI scalar variable (OSP variable-group
style, ``thrust[1]`` .. ``thrust[4]``), its value reference, type,
causality, variability, unit and start value. The same table produces

- the ``modelDescription.xml`` of both plant builds (native and pythonfmu),
- the C header of value references the native wrapper compiles against,
- the variable registration of the pythonfmu slave classes, and
- the port map of the master's core-backed blocks,

so the native FMU, the Python FMU and the plain core cannot drift apart.
"""
from __future__ import annotations

import math
import uuid
from dataclasses import dataclass, field
from xml.dom import minidom
from xml.etree.ElementTree import Element, SubElement, tostring

from vessel_model.dynamics import HULL_PARAM_NAMES, hull_vector
from vessel_model.params import VesselParams, milliampere

__all__ = ["Var", "Unit", "UNITS", "VariableTable", "plant_table", "model_description_xml",
           "HULL_PARAM_UNITS", "PLANT_MAX_STEP_S", "PLANT_MAX_INTERNAL_STEP_S", "plant_initial_dependencies",
           "mass_matrix_problem", "hull_range"]


@dataclass(frozen=True)
class Unit:
    """An FMI unit with its SI base-unit exponents (kg, m, s, rad)."""

    name: str
    kg: int = 0
    m: int = 0
    s: int = 0
    rad: int = 0


#: Every unit the FMUs use, by name.
UNITS = {u.name: u for u in (
    Unit("m", m=1), Unit("rad", rad=1), Unit("m/s", m=1, s=-1), Unit("rad/s", rad=1, s=-1),
    Unit("N", kg=1, m=1, s=-2), Unit("N.m", kg=1, m=2, s=-2), Unit("s", s=1),
    Unit("kg", kg=1), Unit("kg.m", kg=1, m=1), Unit("kg.m2", kg=1, m=2),
    Unit("kg/s", kg=1, s=-1), Unit("kg/m", kg=1, m=-1), Unit("kg.s/m2", kg=1, m=-2, s=1),
    Unit("kg.m/s", kg=1, m=1, s=-1), Unit("kg.m2/s", kg=1, m=2, s=-1),
    Unit("kg.m2.s", kg=1, m=2, s=1),
)}

#: Units of the hull coefficients: force (moment) divided by the velocity
#: factors each coefficient multiplies (u, v in m/s; r in 1/s).
HULL_PARAM_UNITS = {
    "m11": "kg", "m22": "kg", "m23": "kg.m", "m32": "kg.m", "m33": "kg.m2",
    "Xu": "kg/s", "Xuu": "kg/m", "Xuuu": "kg.s/m2",
    "Yv": "kg/s", "Yvv": "kg/m", "Yvvv": "kg.s/m2", "Yr": "kg.m/s", "Yrv": "kg", "Yvr": "kg",
    "Yrr": "kg.m",
    "Nv": "kg.m/s", "Nvv": "kg", "Nrv": "kg.m", "Nr": "kg.m2/s", "Nvr": "kg.m", "Nrr": "kg.m2",
    "Nrrr": "kg.m2.s",
}


@dataclass(frozen=True)
class Var:
    """One FMI 2.0 scalar variable.

    ``vr`` is unique across all types of one FMU (pythonfmu numbers its
    variables that way, and the native build follows the same numbering).
    """

    name: str
    vr: int
    type: str = "Real"            #: Real, Integer, Boolean or String
    causality: str = "local"      #: input, output, parameter, local
    variability: str = "continuous"
    start: float | int | bool | str | None = None
    unit: str | None = None
    description: str = ""
    min: float | int | None = None   #: smallest valid value (written to the XML, enforced by the FMU)
    max: float | int | None = None   #: largest valid value

    def check(self, value) -> str | None:
        """Why ``value`` is not valid for this variable (None when it is)."""
        if self.type == "Real":
            try:
                x = float(value)
            except (TypeError, ValueError):
                return f"{self.name}: expected a number, got {value!r}"
            if not math.isfinite(x):
                return f"{self.name}: expected a finite number, got {x!r}"
        elif self.type == "Integer":
            x = value
        else:
            return None
        if self.min is not None and x < self.min:
            return f"{self.name}: {x!r}{_u(self.unit)} is below its minimum {self.min!r}{_u(self.unit)}"
        if self.max is not None and x > self.max:
            return f"{self.name}: {x!r}{_u(self.unit)} is above its maximum {self.max!r}{_u(self.unit)}"
        return None

    @property
    def initial(self) -> str | None:
        if self.causality == "output":
            return "calculated" if self.type == "Real" and self.variability == "continuous" else "exact"
        if self.causality in ("parameter",):
            return "exact"
        return None


def _u(unit):
    return f" {unit}" if unit else ""


@dataclass
class VariableTable:
    """The variables of one block, in value-reference order."""

    model_name: str
    description: str
    variables: list = field(default_factory=list)

    def add(self, name, type="Real", causality="local", variability=None, start=None,
            unit=None, description="", min=None, max=None) -> Var:
        """Append one variable (value reference = its position); ``min``/``max`` bound valid values."""
        if variability is None:
            variability = "continuous" if type == "Real" and causality in ("input", "output", "local") \
                else ("tunable" if causality == "parameter" else "discrete")
        v = Var(name, len(self.variables), type, causality, variability, start, unit, description, min, max)
        self.variables.append(v)
        return v

    def group(self, base: str, n: int, **kw) -> list:
        """Add ``base[1]`` .. ``base[n]`` (an OSP-style variable group).

        ``start`` (and ``min``, ``max``) may be a sequence of n values; ``description`` may contain ``{i}``.
        """
        start = kw.pop("start", None)
        lo, hi = kw.pop("min", None), kw.pop("max", None)
        desc = kw.pop("description", "")
        out = []
        for i in range(n):
            s, a, b = (v[i] if isinstance(v, (list, tuple)) else v for v in (start, lo, hi))
            out.append(self.add(f"{base}[{i + 1}]", start=s, description=desc.format(i=i + 1), min=a, max=b,
                                **kw))
        return out

    def __getitem__(self, name: str) -> Var:
        for v in self.variables:
            if v.name == name:
                return v
        raise KeyError(name)

    def _group_index(self) -> dict:
        idx = self.__dict__.get("_groups")
        if idx is None or idx[0] != len(self.variables):
            groups: dict = {}
            for v in self.variables:
                if "[" in v.name:
                    groups.setdefault(v.name.split("[", 1)[0], []).append(v)
            idx = self.__dict__["_groups"] = (len(self.variables), groups)
        return idx[1]

    def names(self, base: str) -> list:
        """Names of the group ``base[1..n]`` in order."""
        return [v.name for v in self._group_index().get(base, ())]

    def vrs(self, base: str) -> list:
        """Value references of the group ``base[1..n]`` in order."""
        return [v.vr for v in self._group_index().get(base, ())]

    def by_causality(self, causality: str) -> list:
        """Variables of one ``causality`` (``"input"``, ``"output"``, ``"parameter"``, ...) in table order."""
        return [v for v in self.variables if v.causality == causality]


#: Largest communication step the plant FMUs accept [s]; a longer one is fmi2Error.
PLANT_MAX_STEP_S = 600.0
#: Longest hull integration step inside the plant FMUs [s]: a communication
#: step h is cut into ceil(h / PLANT_MAX_INTERNAL_STEP_S) equal plant steps
#: (each one thruster update and ``n_sub`` RK4 steps), so any h up to
#: PLANT_MAX_STEP_S gives the state an accurate integration would.
PLANT_MAX_INTERNAL_STEP_S = 0.05

#: Valid ranges of the plant variables (also the ``min``/``max`` of the model
#: description). Positions [m] within 10,000 km of the origin; speeds [m/s].
POS_MAX_M = 1.0e7
SPEED_MAX_M_S = 20.0
YAW_RATE_MAX_RAD_S = 5.0
ANGLE_MAX_RAD = 4.0 * math.pi
CURRENT_MAX_M_S = 5.0
WIND_MAX_M_S = 60.0

#: Hull coefficients that must be <= 0 (dissipative diagonal damping) or > 0 (masses).
_DISSIPATIVE = {"Xu", "Xuu", "Xuuu", "Yv", "Yvv", "Yvvv", "Nr", "Nrr", "Nrrr"}
_MASSES = {"m11", "m22", "m33"}
HULL_COEFF_ABS_MAX = 1.0e7
MASS_MIN = 1.0


def hull_range(name: str) -> tuple[float, float]:
    """(min, max) of one hull coefficient: masses >= 1 kg, diagonal damping <= 0, the rest finite."""
    if name in _MASSES:
        return MASS_MIN, HULL_COEFF_ABS_MAX
    if name in _DISSIPATIVE:
        return -HULL_COEFF_ABS_MAX, 0.0
    return -HULL_COEFF_ABS_MAX, HULL_COEFF_ABS_MAX


def plant_table(params: VesselParams | None = None, n_sub: int = 1, x0=None, alpha0=None,
                model_name: str = "Vessel") -> VariableTable:
    """Variables of the plant FMUs (``Vessel`` native and ``VesselPython``).

    Inputs ``thrust[i]`` [N] and ``azimuth[i]`` [rad, 0 = ahead, positive to
    starboard]; outputs ``eta[1..3]`` (N, E [m], psi [rad] in {n}),
    ``nu[1..3]`` (u, v [m/s], r [rad/s] in {b}), achieved ``thrust_actual[i]``,
    ``azimuth_actual[i]`` and the wrench ``tau[1..3]``; tunable parameters
    ``current[1..2]`` (north, east [m/s]) and the 22 hull coefficients; fixed
    parameters for the initial state and the RK4 sub-step count ``n_sub``.
    With ``params.wind`` two more inputs a host drives: ``wind_speed`` [m/s]
    and ``wind_from`` [rad, compass direction the wind comes from, 0 = north]
    (the load of :func:`vessel_model.wind.wind_load`, held over a step).

    Every input and parameter has a ``min``/``max`` (thrust within the thrust
    curve, azimuth within +-4 pi, masses >= 1 kg, diagonal damping <= 0, ...):
    the FMUs answer a value outside with fmi2Error and keep the old one.
    Outputs have ranges too: a state outside them ends the step with fmi2Error.
    To add a variable, add a row here with its range; the native wrapper and
    the Python slave both check against this table.
    """
    params = params if params is not None else milliampere()
    tp = params.thrusters
    n = tp.n
    x0 = [0.0] * 6 if x0 is None else [float(a) for a in x0]
    alpha0 = [0.0] * n if alpha0 is None else [float(a) for a in alpha0]
    t = VariableTable(model_name, "milliAmpere1 3-DOF plant: hull, azimuth thrusters, current")
    t.group("thrust", n, causality="input", start=0.0, unit="N",
            min=float(tp.thrust_curve_min_n), max=float(tp.thrust_curve_max_n),
            description="thrust command of thruster {i} (within the thrust curve)")
    t.group("azimuth", n, causality="input", start=0.0, unit="rad", min=-ANGLE_MAX_RAD, max=ANGLE_MAX_RAD,
            description="azimuth command of thruster {i} (0 = pointing ahead, positive to starboard)")
    pos = dict(min=-POS_MAX_M, max=POS_MAX_M)
    spd = dict(min=-SPEED_MAX_M_S, max=SPEED_MAX_M_S)
    yaw = dict(min=-YAW_RATE_MAX_RAD_S, max=YAW_RATE_MAX_RAD_S)
    t.add("eta[1]", causality="output", unit="m", description="north position in {n}", **pos)
    t.add("eta[2]", causality="output", unit="m", description="east position in {n}", **pos)
    t.add("eta[3]", causality="output", unit="rad", description="heading psi in [-pi, pi)",
          min=-math.pi, max=math.pi)
    t.add("nu[1]", causality="output", unit="m/s", description="surge speed u in {b}", **spd)
    t.add("nu[2]", causality="output", unit="m/s", description="sway speed v in {b}", **spd)
    t.add("nu[3]", causality="output", unit="rad/s", description="yaw rate r", **yaw)
    t.group("thrust_actual", n, causality="output", unit="N",
            description="achieved thrust of thruster {i}")
    t.group("azimuth_actual", n, causality="output", unit="rad",
            description="achieved azimuth of thruster {i}")
    t.add("tau[1]", causality="output", unit="N", description="achieved surge force X in {b}")
    t.add("tau[2]", causality="output", unit="N", description="achieved sway force Y in {b}")
    t.add("tau[3]", causality="output", unit="N.m", description="achieved yaw moment N")
    cur = dict(min=-CURRENT_MAX_M_S, max=CURRENT_MAX_M_S)
    t.add("current[1]", causality="parameter", variability="tunable", start=0.0, unit="m/s",
          description="water velocity, north component in {n}", **cur)
    t.add("current[2]", causality="parameter", variability="tunable", start=0.0, unit="m/s",
          description="water velocity, east component in {n}", **cur)
    ranges = (pos, pos, dict(min=-ANGLE_MAX_RAD, max=ANGLE_MAX_RAD), spd, spd, yaw)
    for name, unit, v, rng in zip(("eta0[1]", "eta0[2]", "eta0[3]", "nu0[1]", "nu0[2]", "nu0[3]"),
                                  ("m", "m", "rad", "m/s", "m/s", "rad/s"), x0, ranges):
        t.add(name, causality="parameter", variability="fixed", start=v, unit=unit,
              description="initial state", **rng)
    t.group("azimuth0", n, causality="parameter", variability="fixed", start=alpha0, unit="rad",
            min=-ANGLE_MAX_RAD, max=ANGLE_MAX_RAD, description="initial azimuth of thruster {i}")
    for name, value in zip(HULL_PARAM_NAMES, hull_vector(params.hull)):
        lo, hi = hull_range(name)
        t.add(name, causality="parameter", variability="tunable", start=float(value),
              unit=HULL_PARAM_UNITS[name], description=f"hull coefficient {name} (Fossen notation)",
              min=lo, max=hi)
    if params.wind is not None:
        t.add("wind_speed", causality="input", start=0.0, unit="m/s", min=0.0, max=WIND_MAX_M_S,
              description="true wind speed (mean + gust)")
        t.add("wind_from", causality="input", start=0.0, unit="rad", min=-ANGLE_MAX_RAD, max=ANGLE_MAX_RAD,
              description="compass direction the wind comes from in {n} (0 = north, pi/2 = east)")
    t.add("n_sub", type="Integer", causality="parameter", variability="fixed", start=int(n_sub),
          description="RK4 sub-steps per plant step", min=1, max=1000)
    return t


def plant_initial_dependencies(n_thr: int) -> dict:
    """Initial outputs of the plant and the parameters they are computed from
    (``eta[i]`` from ``eta0[i]``, ``nu[i]`` from ``nu0[i]``, ``azimuth_actual[i]`` from ``azimuth0[i]``)."""
    d = {f"eta[{i}]": [f"eta0[{i}]"] for i in (1, 2, 3)}
    d.update({f"nu[{i}]": [f"nu0[{i}]"] for i in (1, 2, 3)})
    d.update({f"azimuth_actual[{i}]": [f"azimuth0[{i}]"] for i in range(1, n_thr + 1)})
    return d


def mass_matrix_problem(values: dict) -> str | None:
    """Why the hull masses do not give a positive definite M (None when they do).

    ``M = [[m11, 0, 0], [0, m22, m23], [0, m32, m33]]``; the model needs
    m11 > 0 and the symmetric part of the lower block positive definite.
    """
    m22, m23, m32, m33 = (float(values[k]) for k in ("m22", "m23", "m32", "m33"))
    s = 0.5 * (m23 + m32)
    if not (m22 * m33 - s * s > 0.0):
        return (f"mass matrix not positive definite: m22 m33 - ((m23 + m32) / 2)^2 = {m22 * m33 - s * s:.6g} "
                f"(m22 = {m22}, m23 = {m23}, m32 = {m32}, m33 = {m33})")
    return None


def _fmt(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def model_description_xml(table: VariableTable, model_identifier: str, guid: str | None = None,
                          *, needs_execution_tool: bool = False, generation_tool: str = "semantic-lookout",
                          default_step: float | None = None, output_dependencies=None,
                          initial_dependencies=None,
                          extra_cs_attributes: dict | None = None) -> tuple[str, str]:
    """An FMI 2.0 co-simulation ``modelDescription.xml`` for ``table``.

    Parameters
    ----------
    output_dependencies : dict, optional
        ``{output name: [input names]}`` for outputs with direct feedthrough;
        every other output depends on no input (its value only changes in
        ``fmi2DoStep``), which is written as ``dependencies=""``. None of our
        FMUs has direct feedthrough: the controllers sample their inputs in
        ``fmi2DoStep`` and hold their outputs until the next one.
    initial_dependencies : dict, optional
        ``{output name: [parameter names]}``: the parameters an initial
        output is computed from (e.g. ``eta[1]`` from ``eta0[1]``); every
        other initial output depends on nothing (``dependencies=""``).
        Without the attribute FMI 2.0 would mean "depends on every input",
        which hosts read as an algebraic loop.

    Returns
    -------
    xml, guid : str, str
    """
    guid = guid or "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, model_identifier + repr(table.variables))) + "}"
    root = Element("fmiModelDescription", {
        "fmiVersion": "2.0", "modelName": table.model_name, "guid": guid,
        "description": table.description, "generationTool": generation_tool,
        "variableNamingConvention": "structured", "numberOfEventIndicators": "0"})
    cs = {"modelIdentifier": model_identifier,
          "needsExecutionTool": _fmt(needs_execution_tool),
          "canHandleVariableCommunicationStepSize": "true",
          "canBeInstantiatedOnlyOncePerProcess": "false",
          "canNotUseMemoryManagementFunctions": "true",
          "canGetAndSetFMUstate": "false", "canSerializeFMUstate": "false"}
    cs.update(extra_cs_attributes or {})
    SubElement(root, "CoSimulation", cs)
    used = sorted({v.unit for v in table.variables if v.unit})
    ud = SubElement(root, "UnitDefinitions")
    for name in used:
        u = UNITS[name]
        e = SubElement(ud, "Unit", {"name": name})
        base = {k: str(getattr(u, k)) for k in ("kg", "m", "s", "rad") if getattr(u, k)}
        SubElement(e, "BaseUnit", base)
    cats = SubElement(root, "LogCategories")
    for c in ("logStatusError", "logAll"):
        SubElement(cats, "Category", {"name": c})
    if default_step:
        SubElement(root, "DefaultExperiment", {"startTime": "0.0", "stepSize": _fmt(float(default_step))})
    mv = SubElement(root, "ModelVariables")
    index = {}
    for i, v in enumerate(table.variables, start=1):
        index[v.name] = i
        attrs = {"name": v.name, "valueReference": str(v.vr), "causality": v.causality,
                 "variability": v.variability}
        if v.description:
            attrs["description"] = v.description
        if v.initial:
            attrs["initial"] = v.initial
        sv = SubElement(mv, "ScalarVariable", attrs)
        tattrs = {}
        if v.unit:
            tattrs["unit"] = v.unit
        if v.min is not None:
            tattrs["min"] = _fmt(float(v.min) if v.type == "Real" else int(v.min))
        if v.max is not None:
            tattrs["max"] = _fmt(float(v.max) if v.type == "Real" else int(v.max))
        if v.start is not None and v.initial != "calculated":
            tattrs["start"] = _fmt(v.start)
        elif v.causality == "input":
            tattrs["start"] = _fmt(v.start if v.start is not None else 0.0)
        SubElement(sv, v.type, tattrs)
    ms = SubElement(root, "ModelStructure")
    deps = output_dependencies or {}
    outs = table.by_causality("output")
    if outs:
        o = SubElement(ms, "Outputs")
        for v in outs:
            d = " ".join(str(index[n]) for n in deps.get(v.name, []))
            SubElement(o, "Unknown", {"index": str(index[v.name]), "dependencies": d})
    init = [v for v in outs if v.initial == "calculated"]
    if init:
        iu = SubElement(ms, "InitialUnknowns")
        ideps = initial_dependencies or {}
        for v in init:
            d = " ".join(str(index[n]) for n in ideps.get(v.name, []))
            SubElement(iu, "Unknown", {"index": str(index[v.name]), "dependencies": d})
    xml = minidom.parseString(tostring(root, encoding="unicode")).toprettyxml(indent="  ", encoding="UTF-8")
    return xml.decode("utf-8"), guid
