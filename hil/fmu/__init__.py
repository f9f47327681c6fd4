"""FMI 2.0 co-simulation units built from the project's pure cores.

- ``Vessel.fmu``: native; :func:`vessel_model.casadi_plant_step` generated to
  C by CasADi plus our own FMI wrapper (:mod:`hil.fmu.native`), no Python.
- ``VesselPython.fmu``: pythonfmu over :class:`vessel_model.Plant`.
- ``MotionControl.fmu``: pythonfmu over the controller side of the plain
  closed loop (sensors, navigation filter, motion controller, allocator),
  :mod:`hil.fmu.control`.
- ``Supervisor.fmu``: pythonfmu over :class:`hil.supervisor.Supervisor`,
  :mod:`hil.fmu.supervisor`.

Every FMU's variables come from one table (:mod:`hil.fmu.variables`), which
also writes its ``modelDescription.xml``; see ``docs/cosim.md``.
"""
from __future__ import annotations

from pathlib import Path

from .native import BuildError, build_native_vessel
from .variables import VariableTable, model_description_xml, plant_table

__all__ = ["build_native_vessel", "build_python_vessel", "build_fmus", "BuildError",
           "VariableTable", "plant_table", "model_description_xml", "KINDS"]

#: What ``fmu build --only`` accepts.
KINDS = ("native", "python", "control", "supervisor")


def build_python_vessel(out_dir, params_file=None, n_sub: int = 1, x0=None, alpha0=None) -> Path:
    """Build ``out_dir/VesselPython.fmu`` (pythonfmu over :class:`vessel_model.Plant`)."""
    from .python_build import build_python_fmu

    cfg = {"n_sub": int(n_sub)}
    if x0 is not None:
        cfg["x0"] = [float(v) for v in x0]
    if alpha0 is not None:
        cfg["alpha0"] = [float(v) for v in alpha0]
    return build_python_fmu("VesselPython", "VesselPythonSlave", out_dir, cfg, params_file)


def build_fmus(out_dir, kinds=KINDS, params_file=None, n_sub: int = 1, scenario_file=None) -> dict:
    """Build the requested FMUs into ``out_dir``; returns ``{kind: path}``.

    Parameters
    ----------
    kinds : sequence of str
        Any of :data:`KINDS`.
    params_file : path, optional
        Vessel parameter YAML (default: the milliAmpere1 set).
    n_sub : int
        RK4 sub-steps per communication step of the plant.
    scenario_file : path, optional
        Scenario bundled into ``MotionControl.fmu`` and ``Supervisor.fmu``
        (sensors, seed, control step, tuning, start order; a demo scenario
        also brings its scene, alert and selector); default
        ``scenarios/los_transit.yaml``.
    """
    from vessel_model.params import load_params, milliampere

    params = load_params(params_file) if params_file else milliampere()
    out = {}
    for k in kinds:
        if k not in KINDS:
            raise ValueError(f"unknown FMU kind {k!r}; expected one of {list(KINDS)}")
    if "native" in kinds:
        out["native"] = build_native_vessel(out_dir, params, n_sub=n_sub)
    if "python" in kinds:
        out["python"] = build_python_vessel(out_dir, params_file, n_sub=n_sub)
    if "control" in kinds or "supervisor" in kinds:
        from .control import build_control_fmus
        out.update(build_control_fmus(out_dir, [k for k in kinds if k in ("control", "supervisor")],
                                      scenario_file=scenario_file, params_file=params_file))
    return out
