"""Step-by-step cross-check of the native MotionControl against the Python cores.

:func:`lockstep` runs one scenario twice, side by side, each with its own
:class:`vessel_model.Plant`: once with the Python controller side
(:class:`hil.fmi.fmu.control.MotionControlSlave`, i.e. the cores of the plain
closed loop) and once with the native ``MotionControl.fmu`` through fmpy.
Both get the same orders at the same steps (``orders``: e.g. a hold and a
fallback path, as the supervisor would give them) and, with a ``wind``
scenario section, the same wind at every step (mean + gust, from the
scenario's wind field, as the closed loop's environment stage): both plants'
wind input and both controllers' ``wind_speed`` / ``wind_from`` inputs, the
measured wind of the DP wind feed-forward. It returns both
trajectories and the largest differences, so a test or a report can check
the native block against the Python one at every step.
"""
from __future__ import annotations

import numpy as np

from hil.fmi.cosim.blocks import FmuBlock
from hil.fmi.fmu.control import (
    ORDER_PATH,
    ORDER_STATION,
    SCENARIO_FILE,
    MotionControlSlave,
    bundle_scenario,
    padded_path,
)
from vessel_model import Plant, wrap_angle

__all__ = ["lockstep"]


def _order_inputs(order: dict, order_id: int) -> dict:
    """MotionControl input values for an order ``{"station": (n, e, psi)}`` or ``{"path": Path}``."""
    vals = {"order_id": order_id}
    if "station" in order:
        vals["order"] = ORDER_STATION
        for i, x in enumerate(order["station"]):
            vals[f"station[{i + 1}]"] = float(x)
    else:
        p = order["path"]
        n, wp, sp = padded_path(p, fill_speed_m_s=float(p.speeds_m_s[-1]))
        vals.update(order=ORDER_PATH, path_n=int(n))
        for i in range(len(wp)):
            vals[f"path_north[{i + 1}]"], vals[f"path_east[{i + 1}]"] = float(wp[i, 0]), float(wp[i, 1])
        for i in range(len(sp)):
            vals[f"path_speed[{i + 1}]"] = float(sp[i])
    return vals


def lockstep(scenario, fmu_path, n_steps: int | None = None, orders: dict | None = None) -> dict:
    """Run the Python and the native controller side by side on one scenario.

    Parameters
    ----------
    scenario : hil.loop.scenario.Scenario
        The scenario the FMU was built for (same seed, tuning, start order).
    fmu_path : path
        The native ``MotionControl.fmu``.
    n_steps : int, optional
        Steps to run (default the scenario's).
    orders : dict, optional
        ``{step: {"station": (north, east, psi)} | {"path": guidance.Path}}``:
        new orders given to both controllers before that step.

    Returns
    -------
    dict
        ``x_py``, ``x_c`` (n + 1, 6) plant states; ``cmd_py``, ``cmd_c`` (n, 2 n_thr)
        thrust and azimuth commands; ``dpos`` (n + 1,) position difference [m];
        ``dpsi`` (n + 1,) heading difference [rad]; ``max_dpos``, ``max_dpsi``.
    """
    import json
    import tempfile
    from pathlib import Path

    n = scenario.n_steps if n_steps is None else int(n_steps)
    orders = dict(orders or {})
    dt = scenario.dt_s
    params = scenario.params()
    tp = params.thrusters
    ini = scenario.initial
    alpha0 = np.radians(ini.azimuth_deg) if ini.azimuth_deg is not None else np.asarray(tp.transit_angles_rad)
    current = scenario.current.velocity_n
    plants = [Plant(params, x0=ini.x, current=current, alpha0=alpha0, n_sub=scenario.plant_substeps)
              for _ in range(2)]
    wind_field = None if scenario.wind is None else scenario.wind.wind_field()
    with tempfile.TemporaryDirectory(prefix="lockstep_") as tmp:
        bundle_scenario(Path(scenario.source), Path(tmp) / SCENARIO_FILE)
        (Path(tmp) / "build_config.json").write_text(json.dumps({}))
        py = MotionControlSlave(instance_name="python", resources=tmp)
        py.setup_experiment(0.0, None, None)
        py.enter_initialization_mode()
        py.exit_initialization_mode()
    nat = FmuBlock("native", fmu_path)
    nat.initialize(0.0, {})
    ports = nat.ports
    nthr = tp.n
    cmd_names = [f"thrust_cmd[{i}]" for i in range(1, nthr + 1)] + [f"azimuth_cmd[{i}]" for i in range(1, nthr + 1)]
    cmd_vrs = [ports[c].vr for c in cmd_names]
    state_names = ["eta[1]", "eta[2]", "eta[3]", "nu[1]", "nu[2]", "nu[3]"]
    x_py = np.empty((n + 1, 6))
    x_c = np.empty((n + 1, 6))
    cmd_py = np.empty((n, 2 * nthr))
    cmd_c = np.empty((n, 2 * nthr))
    order_id = 0
    try:
        for k in range(n):
            t = k * dt
            xs = [p.outputs()["x"] for p in plants]
            x_py[k], x_c[k] = xs
            if k in orders:
                order_id += 1
                for name, value in _order_inputs(orders[k], order_id).items():
                    py.values[name] = value
                    p = ports[name]
                    nat.set(p.type, [p.vr], [value], names=[name])
            for name, v in zip(state_names, xs[0]):
                py.values[name] = float(v)
            nat.set("Real", [ports[s].vr for s in state_names], [float(v) for v in xs[1]])
            wind = None
            if wind_field is not None:
                wind = np.array(wind_field.at(t), dtype=float)
                py.values["wind_speed"], py.values["wind_from"] = float(wind[0]), float(wind[1])
                nat.set("Real", [ports["wind_speed"].vr, ports["wind_from"].vr], [float(wind[0]), float(wind[1])])
            if not py.do_step(t, dt):
                raise RuntimeError(f"Python MotionControl failed at step {k}: {getattr(py, 'last_error', '')}")
            nat.step(t, dt)
            cmd_py[k] = [py.values[c] for c in cmd_names]
            cmd_c[k] = nat.get("Real", cmd_vrs)
            for p, cmd in zip(plants, (cmd_py[k], cmd_c[k])):
                inputs = {"f_cmd": cmd[:nthr], "alpha_cmd": cmd[nthr:], "current": current}
                if wind is not None:
                    inputs["wind"] = wind
                p.step(t, dt, inputs)
        x_py[n], x_c[n] = plants[0].outputs()["x"], plants[1].outputs()["x"]
    finally:
        nat.terminate()
    dpos = np.hypot(x_py[:, 0] - x_c[:, 0], x_py[:, 1] - x_c[:, 1])
    dpsi = np.abs(np.asarray(wrap_angle(x_py[:, 2] - x_c[:, 2])))
    return {"x_py": x_py, "x_c": x_c, "cmd_py": cmd_py, "cmd_c": cmd_c, "dpos": dpos, "dpsi": dpsi,
            "max_dpos": float(dpos.max()), "max_dpsi": float(dpsi.max())}
