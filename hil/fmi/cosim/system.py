"""System description of a co-simulation: components, connections, start values.

File format (YAML or JSON, our own; see ``docs/cosim.md``)::

    name: plant_alone
    step_size: 0.05          # macro (communication) step [s]
    stop_time: 300.0         # [s]
    start_time: 0.0
    algorithm: gauss-seidel  # or jacobi (what libcosim's fixedStep does)
    components:
      - name: vessel         # instance name
        fmu: Vessel.fmu      # relative to this file's folder ...
        # core: plant        # ... or a plain Python core (hil.fmi.cosim.blocks.CORES)
        start:               # start values of parameters and inputs
          "current[1]": 0.1
    connections:
      - from: "control.thrust_cmd[1]"   # quote names with [ ] in YAML
        to: "vessel.thrust[1]"
    observe: ["vessel.eta[1]", "vessel.eta[2]"]   # optional; default: every output

A component has ``fmu``, ``core`` (the same block as a pure Python core,
stepped without FMI) or both; with both the FMU runs, and
:meth:`SystemDescription.with_kind` picks one kind for every component so
the two can be compared step for step.
"""
from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

from vessel_model.config import ConfigError, load_yaml, reject_unknown, require

__all__ = ["Component", "Connection", "SystemDescription", "load_system", "split_ref"]

ALGORITHMS = ("gauss-seidel", "jacobi")


def split_ref(ref: str, source=None, key: str = "connections") -> tuple[str, str]:
    """``"vessel.eta[1]"`` -> ``("vessel", "eta[1]")`` (the instance name has no dot)."""
    if not isinstance(ref, str) or "." not in ref:
        raise ConfigError(source, key, f"expected 'instance.variable', got {ref!r}")
    inst, var = ref.split(".", 1)
    if not inst or not var:
        raise ConfigError(source, key, f"expected 'instance.variable', got {ref!r}")
    return inst, var


@dataclass(frozen=True)
class Component:
    """One block: an FMU file or a named Python core, with start values."""

    name: str
    fmu: str | None = None
    core: str | None = None
    start: dict = field(default_factory=dict)
    options: dict = field(default_factory=dict)  #: core options (e.g. build config)

    def to_dict(self) -> dict:
        d = {"name": self.name}
        if self.fmu:
            d["fmu"] = self.fmu
        if self.core:
            d["core"] = self.core
        if self.start:
            d["start"] = dict(self.start)
        if self.options:
            d["options"] = dict(self.options)
        return d


@dataclass(frozen=True)
class Connection:
    """Output ``src`` (instance, variable) feeds input ``dst``."""

    src: tuple
    dst: tuple

    def to_dict(self) -> dict:
        return {"from": ".".join(self.src), "to": ".".join(self.dst)}


@dataclass(frozen=True)
class SystemDescription:
    """A co-simulation system; FMU paths are relative to ``base_dir``."""

    name: str
    components: tuple
    connections: tuple = ()
    step_size: float = 0.05
    stop_time: float = 10.0
    start_time: float = 0.0
    algorithm: str = "gauss-seidel"
    observe: tuple = ()
    base_dir: str = "."
    source: str = "<memory>"

    def component(self, name: str) -> Component:
        for c in self.components:
            if c.name == name:
                return c
        raise KeyError(name)

    def fmu_path(self, comp: Component) -> Path:
        p = Path(comp.fmu)
        return p if p.is_absolute() else Path(self.base_dir) / p

    def with_kind(self, kind: str, fmu_dir=None, fmus: dict | None = None) -> "SystemDescription":
        """Same system with every component as a Python ``"core"`` or as an ``"fmu"``.

        ``fmus`` maps core names to FMU file names (for ``kind="fmu"``).
        """
        comps = []
        for c in self.components:
            if kind == "core":
                if c.core is None:
                    raise ConfigError(self.source, f"components.{c.name}", "no 'core' to run it as Python")
                comps.append(dataclasses.replace(c, fmu=None))
            elif kind == "fmu":
                name = (fmus or {}).get(c.core, c.fmu)
                if name is None:
                    raise ConfigError(self.source, f"components.{c.name}", "no FMU for this component")
                comps.append(dataclasses.replace(c, fmu=name))
            else:
                raise ValueError(f"kind: expected 'core' or 'fmu', got {kind!r}")
        base = str(fmu_dir) if fmu_dir is not None else self.base_dir
        return dataclasses.replace(self, components=tuple(comps), base_dir=base)

    def to_dict(self) -> dict:
        d = {"name": self.name, "step_size": self.step_size, "stop_time": self.stop_time,
             "start_time": self.start_time, "algorithm": self.algorithm,
             "components": [c.to_dict() for c in self.components],
             "connections": [c.to_dict() for c in self.connections]}
        if self.observe:
            d["observe"] = [".".join(o) for o in self.observe]
        return d

    def write(self, path) -> Path:
        """Write as JSON (``.json``) or YAML (anything else)."""
        path = Path(path)
        d = self.to_dict()
        if path.suffix == ".json":
            text = json.dumps(d, indent=2)
        else:
            import yaml
            text = yaml.safe_dump(d, sort_keys=False)
        tmp = path.with_name(path.name + ".part")
        tmp.write_text(text)
        tmp.replace(path)
        return path


def _number(data, key, source, default, positive=False):
    v = data.get(key, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ConfigError(source, key, f"expected a number, got {v!r}")
    if positive and not v > 0:
        raise ConfigError(source, key, f"expected a number > 0, got {v!r}")
    return float(v)


def system_from_mapping(data: dict, source="<memory>", base_dir=".") -> SystemDescription:
    """Build and check a :class:`SystemDescription` from a parsed mapping."""
    reject_unknown(data, {"name", "components", "connections", "step_size", "stop_time",
                          "start_time", "algorithm", "observe"}, source)
    comps = []
    names = set()
    raw = require(data, "components", source)
    if not isinstance(raw, list) or not raw:
        raise ConfigError(source, "components", "expected a non-empty list of components")
    for i, c in enumerate(raw):
        key = f"components[{i}]"
        if not isinstance(c, dict):
            raise ConfigError(source, key, "expected a mapping with name and fmu or core")
        reject_unknown(c, {"name", "fmu", "core", "start", "options"}, source, key + ".")
        name = require(c, "name", source, key + ".")
        if not isinstance(name, str) or not name or "." in name:
            raise ConfigError(source, key + ".name", f"expected a name without dots, got {name!r}")
        if name in names:
            raise ConfigError(source, key + ".name", f"duplicate component name {name!r}")
        names.add(name)
        if "fmu" not in c and "core" not in c:
            raise ConfigError(source, key, "expected 'fmu' (a file) and/or 'core' (a Python core name)")
        start = c.get("start", {}) or {}
        if not isinstance(start, dict):
            raise ConfigError(source, key + ".start", "expected a mapping variable -> value")
        comps.append(Component(name, c.get("fmu"), c.get("core"), dict(start), dict(c.get("options", {}) or {})))
    conns = []
    for i, c in enumerate(data.get("connections", []) or []):
        key = f"connections[{i}]"
        if not isinstance(c, dict):
            raise ConfigError(source, key, "expected a mapping with 'from' and 'to'")
        reject_unknown(c, {"from", "to"}, source, key + ".")
        src = split_ref(require(c, "from", source, key + "."), source, key + ".from")
        dst = split_ref(require(c, "to", source, key + "."), source, key + ".to")
        for ref, k in ((src, "from"), (dst, "to")):
            if ref[0] not in names:
                raise ConfigError(source, f"{key}.{k}", f"no component named {ref[0]!r} (have {sorted(names)})")
        conns.append(Connection(src, dst))
    seen = {}
    for i, c in enumerate(conns):
        if c.dst in seen:
            raise ConfigError(source, f"connections[{i}].to",
                              f"input {'.'.join(c.dst)} is already fed by {'.'.join(seen[c.dst])}")
        seen[c.dst] = c.src
    algorithm = data.get("algorithm", "gauss-seidel")
    if algorithm not in ALGORITHMS:
        raise ConfigError(source, "algorithm", f"expected one of {list(ALGORITHMS)}, got {algorithm!r}")
    observe = tuple(split_ref(r, source, "observe") for r in (data.get("observe") or []))
    step = _number(data, "step_size", source, 0.05, positive=True)
    stop = _number(data, "stop_time", source, 10.0)
    start = _number(data, "start_time", source, 0.0)
    if stop <= start:
        raise ConfigError(source, "stop_time", f"expected stop_time > start_time ({start}), got {stop}")
    return SystemDescription(str(data.get("name", Path(str(source)).stem)), tuple(comps), tuple(conns),
                             step, stop, start, algorithm, observe, str(base_dir), str(source))


def load_system(path) -> SystemDescription:
    """Load a system description file (YAML or JSON); FMU paths are relative to its folder."""
    path = Path(path)
    return system_from_mapping(load_yaml(path), path, path.parent)
