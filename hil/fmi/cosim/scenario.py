"""A closed-loop scenario as a co-simulation: the system, the run, the log.

:func:`scenario_system` wires ``MotionControl`` and the plant (``Vessel``
native, ``VesselPython``, or their plain cores) for one
:class:`hil.loop.scenario.Scenario`; :func:`run_scenario` runs it on fmpy (our
master) or libcosim and turns the observations into the same
:class:`hil.loop.log.Log` / ``log.csv`` / ``summary.json`` as ``simulate``.

Log alignment: observation j is taken after j macro steps, so it holds the
plant's outputs at t_j and the commands MotionControl computed at t_{j-1}.
Row k of the closed-loop log (values at t_k and the commands computed from
them) is therefore the plant part of observation k and the control part of
observation k + 1.

Coupling delay: with the Gauss-Seidel master (fmpy, default) the commands
computed at t_k drive the plant over [t_k, t_{k+1}], as in the plain loop,
and the runs agree to round-off. libcosim's fixed-step algorithm (Jacobi)
hands them over after the step, so they act over [t_{k+1}, t_{k+2}]: one
macro step (0.05 s) of extra delay. ``algorithm="jacobi"`` on our master
reproduces that coupling exactly, which is what the libcosim run is
compared with.
"""
from __future__ import annotations

import math
import time
from pathlib import Path

import numpy as np

from hil.fmi.cosim.blocks import CosimError
from hil.fmi.cosim.master import Master, MemoryObserver
from hil.fmi.cosim.osp import run_libcosim
from hil.fmi.cosim.system import Component, Connection, SystemDescription
from hil.fmi.fmu import BuildError, build_fmus
from hil.fmi.fmu.control import CONTROL_FMUS, MAX_WAYPOINTS, VALIDITY
from hil.fmi.fmu.native.motion import check_native_control
from hil.loop import load_demo
from hil.loop.log import Log, base_columns
from hil.loop.scenario import Scenario
from vessel_model.config import ConfigError, load_yaml

__all__ = ["scenario_system", "run_scenario", "check_scenario", "log_from_observations", "PLANT_FMUS", "LOG_MAP",
           "build_scenario_fmus", "load_cosim_scenario"]


def load_cosim_scenario(path):
    """The :class:`hil.loop.scenario.Scenario` of a scenario file; a demo scenario (with ``scene:``)
    is loaded by :func:`hil.loop.load_demo` (its alert and scene go to the Supervisor)."""
    if "scene" in load_yaml(path):
        return load_demo(path).scenario
    return Scenario.from_yaml(path)

#: FMU file per ``--fmu-kind``.
PLANT_FMUS = {"native": "Vessel.fmu", "python": "VesselPython.fmu"}


def _log_map(n_thr: int) -> list:
    """(log column, component, variable) for every column of :func:`hil.loop.log.base_columns`."""
    m = [("north", "vessel", "eta[1]"), ("east", "vessel", "eta[2]"), ("psi", "vessel", "eta[3]"),
         ("u", "vessel", "nu[1]"), ("v", "vessel", "nu[2]"), ("r", "vessel", "nu[3]")]
    for i, c in enumerate(("north_hat", "east_hat", "psi_hat")):
        m.append((c, "control", f"eta_hat[{i + 1}]"))
    for i, c in enumerate(("u_hat", "v_hat", "r_hat")):
        m.append((c, "control", f"nu_hat[{i + 1}]"))
    for i, c in enumerate(("tau_x", "tau_y", "tau_n")):
        m.append((c, "vessel", f"tau[{i + 1}]"))
    m += [(f"f{i}", "vessel", f"thrust_actual[{i}]") for i in range(1, n_thr + 1)]
    m += [(f"a{i}", "vessel", f"azimuth_actual[{i}]") for i in range(1, n_thr + 1)]
    for base, var in (("tau_m", "tau_m"), ("tau_d", "tau_d"), ("tau_alloc", "tau_alloc")):
        for i, ax in enumerate("xyn"):
            m.append((f"{base}_{ax}", "control", f"{var}[{i + 1}]"))
    m += [(f"f_cmd{i}", "control", f"thrust_cmd[{i}]") for i in range(1, n_thr + 1)]
    m += [(f"a_cmd{i}", "control", f"azimuth_cmd[{i}]") for i in range(1, n_thr + 1)]
    m += [("feasible", "control", "feasible"), ("alloc_ok", "control", "alloc_ok"),
          ("mode", "control", "motion_mode"), ("alloc_mode", "control", "alloc_mode"),
          ("psi_d", "control", "psi_d"), ("U_d", "control", "U_d"),
          ("cross_track_m", "control", "cross_track"), ("wp_index", "control", "wp_index"),
          ("waypoints_reached", "control", "waypoints_reached"),
          ("station_north", "control", "station_sp[1]"), ("station_east", "control", "station_sp[2]"),
          ("station_psi", "control", "station_sp[3]"),
          ("gnss_north", "control", "gnss[1]"), ("gnss_east", "control", "gnss[2]"),
          ("compass_psi", "control", "compass")]
    return m


LOG_MAP = _log_map


def _alpha0(scenario) -> np.ndarray:
    tp = scenario.params().thrusters
    ini = scenario.initial
    return (np.radians(ini.azimuth_deg) if ini.azimuth_deg is not None
            else np.asarray(tp.transit_angles_rad, dtype=float))


def _wind_start(scenario) -> dict:
    """A constant wind as the start values of the ``wind_speed`` / ``wind_from`` inputs of the plant and
    of MotionControl (its measured wind, for the DP wind feed-forward; unconnected inputs keep their start
    values); what this system cannot drive yet is refused by name."""
    w = scenario.wind
    if w is None:
        return {}
    why = [(w.gust is not None, "wind.gust", "gusts"), (w.ramp_s > 0, "wind.ramp_s", "a wind ramp")]
    for bad, key, what in why:
        if bad:
            raise ConfigError(scenario.source, key, f"{what}: not in the co-simulation system yet (it has no "
                              "wind source block; Vessel.fmu and MotionControl take wind_speed/wind_from inputs "
                              "from any host); expected a constant wind here, or run it with 'simulate'")
    return {"wind_speed": float(w.speed_m_s), "wind_from": math.radians(w.from_deg)}


def check_scenario(scenario, fmu_kind: str = "native") -> None:
    """Refuse, before anything is built or written, what the co-simulation of ``fmu_kind`` cannot run.

    The system's own limits (:func:`scenario_system`: a constant wind only) for every kind (``native``,
    ``python``, ``core``); for
    ``native`` also what the native MotionControl build refuses
    (:func:`hil.fmi.fmu.native.motion.check_native_control`), as a ConfigError naming the scenario file.
    """
    _wind_start(scenario)
    if fmu_kind == "native":
        try:
            check_native_control(scenario)
        except BuildError as exc:
            raise ConfigError(scenario.source, None, f"the native MotionControl cannot run it: {exc}; "
                              "expected a scenario within its limits, or --fmu-kind python") from None


def scenario_system(scenario, fmu_dir, fmu_kind: str = "native", algorithm: str = "gauss-seidel",
                    scenario_file=None, supervisor: bool = True) -> SystemDescription:
    """The system of ``scenario``: ``supervisor`` -> ``control`` <-> ``vessel``.

    With ``supervisor`` (default) the three blocks: the supervisor's order
    (path / station) feeds MotionControl's order inputs, it reads the
    estimate (``control.eta_hat``) and the true pose (``vessel.eta``).
    Without it, MotionControl keeps the scenario's order (its start values).

    Components carry both the FMU file and the core name, so
    ``.with_kind("core")`` runs the same system on the plain Python cores.
    """
    if fmu_kind not in PLANT_FMUS:
        raise ValueError(f"fmu_kind: expected one of {sorted(PLANT_FMUS)}, got {fmu_kind!r}")
    n = scenario.params().thrusters.n
    x0 = scenario.initial.x
    a0 = _alpha0(scenario)
    vc = scenario.current.velocity_n
    start = {f"eta0[{i + 1}]": float(x0[i]) for i in range(3)}
    start.update({f"nu0[{i + 1}]": float(x0[3 + i]) for i in range(3)})
    start.update({f"azimuth0[{i + 1}]": float(a0[i]) for i in range(n)})
    start.update({f"azimuth[{i + 1}]": float(a0[i]) for i in range(n)})
    start.update({"current[1]": float(vc[0]), "current[2]": float(vc[1]),
                  "n_sub": int(scenario.plant_substeps)})
    wind = _wind_start(scenario)
    start.update(wind)
    opts = {"scenario": str(Path(scenario_file or scenario.source).resolve())}
    vessel_opts = {"n_sub": int(scenario.plant_substeps)}

    comps = (Component("control", CONTROL_FMUS[fmu_kind], "motion_control", dict(wind), opts),
             Component("vessel", PLANT_FMUS[fmu_kind], "plant", start, vessel_opts))
    conns = []
    if supervisor:
        comps = (Component("supervisor", "Supervisor.fmu", "supervisor", {}, opts),) + comps
        order = ["order", "order_id", "path_n"] + [f"station[{i}]" for i in range(1, 4)]
        order += [f"path_north[{i}]" for i in range(1, MAX_WAYPOINTS + 1)]
        order += [f"path_east[{i}]" for i in range(1, MAX_WAYPOINTS + 1)]
        order += [f"path_speed[{i}]" for i in range(1, MAX_WAYPOINTS)]
        conns += [Connection(("supervisor", v), ("control", v)) for v in order]
        conns += [Connection(("control", f"eta_hat[{i}]"), ("supervisor", f"pose[{i}]")) for i in range(1, 4)]
        conns += [Connection(("vessel", f"eta[{i}]"), ("supervisor", f"pose_true[{i}]")) for i in range(1, 4)]
    for g in ("eta", "nu"):
        conns += [Connection(("vessel", f"{g}[{i}]"), ("control", f"{g}[{i}]")) for i in range(1, 4)]
    conns += [Connection(("control", f"thrust_cmd[{i}]"), ("vessel", f"thrust[{i}]")) for i in range(1, n + 1)]
    conns += [Connection(("control", f"azimuth_cmd[{i}]"), ("vessel", f"azimuth[{i}]")) for i in range(1, n + 1)]

    observe = tuple((comp, var) for _, comp, var in _log_map(n))
    observe += tuple(("control", f) for f in sorted(set(VALIDITY.values())))
    return SystemDescription(name=f"{scenario.name}_cosim", components=comps, connections=tuple(conns),
                             step_size=scenario.dt_s, stop_time=scenario.n_steps * scenario.dt_s,
                             algorithm=algorithm, observe=observe, base_dir=str(fmu_dir),
                             source=str(scenario_file or scenario.source))


def log_from_observations(obs: np.ndarray, columns: list, scenario, n_rows: int | None = None):
    """:class:`hil.loop.log.Log` rows from master observations (see the module docstring).

    Parameters
    ----------
    obs : ndarray, shape (m, 1 + n_columns)
        Time then the observed ``component.variable`` columns, observation
        0 (after initialisation) first.
    columns : list of str
        Names of the observed columns.
    """
    n_thr = scenario.params().thrusters.n
    cols = base_columns(n_thr)
    log = Log(cols, scenario.n_steps)
    idx = {c: i + 1 for i, c in enumerate(columns)}
    # a control output with a validity flag is NaN in the log where its flag is 0 (as in simulate)
    plan = [(cols.index(lc), idx[f"{comp}.{var}"], comp == "vessel",
             idx.get(f"control.{VALIDITY[var]}") if comp == "control" and var in VALIDITY else None)
            for lc, comp, var in _log_map(n_thr)]
    rows = obs.shape[0] - 1 if n_rows is None else n_rows
    dt = scenario.dt_s
    for k in range(min(rows, scenario.n_steps)):
        row = np.full(len(cols), np.nan)
        row[0] = k * dt
        for ci, oi, plant_side, fi in plan:
            j = k if plant_side else k + 1
            row[ci] = obs[j, oi] if fi is None or obs[j, fi] != 0.0 else np.nan
        log.append(row)
    return log


def build_scenario_fmus(scenario, scenario_file, fmu_dir, fmu_kind: str = "native") -> dict:
    """Build the plant and MotionControl of ``fmu_kind`` (native: ``Vessel.fmu``, ``MotionControl.fmu``;
    python: ``VesselPython.fmu``, ``MotionControlPython.fmu``) and ``Supervisor.fmu`` for ``scenario``."""
    kinds = ["native", "control"] if fmu_kind == "native" else ["python", "control-python"]
    kinds.append("supervisor")
    return build_fmus(fmu_dir, kinds, params_file=scenario.vessel_file, n_sub=scenario.plant_substeps,
                      scenario_file=scenario_file)


def _initial_plant_row(system: SystemDescription, columns: list) -> np.ndarray:
    """Observation 0 for an engine that reports only after the first step (libcosim)."""
    start = system.component("vessel").start
    row = np.full(len(columns) + 1, np.nan)
    row[0] = system.start_time
    for j, c in enumerate(columns):
        comp, var = c.split(".", 1)
        if comp != "vessel":
            continue
        base, _, rest = var.partition("[")
        src = {"eta": "eta0", "nu": "nu0", "azimuth_actual": "azimuth0"}.get(base)
        if src is not None:
            row[j + 1] = start.get(f"{src}[{rest}", 0.0)
        elif base in ("thrust_actual", "tau"):
            row[j + 1] = 0.0
    if "eta[3]" in {c.split(".", 1)[1] for c in columns}:
        j = columns.index("vessel.eta[3]")
        row[j + 1] = math.atan2(math.sin(row[j + 1]), math.cos(row[j + 1]))
    return row


def run_scenario(scenario, system: SystemDescription, engine: str = "fmpy", osp_dir=None,
                 realtime_factor: float | None = None, progress: bool = False):
    """Run ``system`` (from :func:`scenario_system`) and build the closed-loop log.

    Returns
    -------
    log : hil.loop.log.Log
    info : dict
        ``engine``, ``algorithm``, ``wall_time_s``, ``cpu_time_s`` (this process),
        ``complete``, ``error``.
    """
    obs = MemoryObserver()
    t0 = time.perf_counter()
    c0 = time.process_time()
    error = None
    try:
        if engine == "fmpy":
            Master(system, realtime_factor=realtime_factor).run([obs], progress=progress)
        elif engine == "libcosim":
            run_libcosim(system, osp_dir, [obs], columns=list(system.observe))
        elif engine == "ecos":
            # deferred: ecospy is the optional [ecos] extra
            from hil.fmi.cosim.ecos import run_ecos

            run_ecos(system, [obs], columns=list(system.observe))
        else:
            raise ValueError(f"engine: expected 'fmpy', 'libcosim' or 'ecos', got {engine!r}")
    except CosimError as exc:
        error = obs.error or str(exc)  # the observer's text adds the time and step
    wall = time.perf_counter() - t0
    cpu = time.process_time() - c0
    a = obs.array
    if engine == "libcosim" and a.size:
        a = np.vstack([_initial_plant_row(system, obs.columns), a])
    elif engine == "libcosim":
        a = _initial_plant_row(system, obs.columns)[None, :]
    log = log_from_observations(a, obs.columns, scenario)
    return log, {"engine": engine, "algorithm": "jacobi" if engine in ("libcosim", "ecos") else system.algorithm,
                 "wall_time_s": wall, "cpu_time_s": cpu, "complete": error is None, "error": error}



