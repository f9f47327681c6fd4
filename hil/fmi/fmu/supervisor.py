"""``Supervisor.fmu``: the supervisory lookout block (:class:`hil.supervisor.Supervisor`) as an FMU.

Inputs: ``alert`` (the raw anomaly flag; OR-ed with the scripted alert of
the parameters ``alert_time`` .. ``alert_clear_time`` [s], negative = none),
``pose[1..3]`` (navigation estimate [N, E, psi], from MotionControl),
``pose_true[1..3]`` (true pose, from the plant: the camera renders from it),
``joystick_active`` and ``hmi_mode`` (0 AUTONOMY, 1 FALLBACK, 2 SHARED,
3 MANUAL, as :data:`hil.loop.MODE_CODES`).

Outputs: the order for MotionControl in its input layout (``order``,
``order_id``, ``path_n``, ``path_north[i]``, ``path_east[i]``,
``path_speed[i]``, ``station[1..3]``), plus ``mode`` (AUTONOMY / FALLBACK /
SHARED from the alert and the joystick; MANUAL needs the operator blend,
which is not part of this system), ``supervisor_order``
(:data:`hil.loop.ORDER_CODES`), ``alert_active``, ``choice_id`` (-1 until
the decision arrives) and ``t_decision`` [s] (-1 before an alert).

The decision latency is modelled in simulated time by the core: the chosen
path becomes active at ``t_alert + latency`` and the vessel holds station
until then. Timing: ``fmi2DoStep(t, h)`` samples ``alert``, ``pose_true``,
``joystick_active`` and ``hmi_mode`` at t and holds the outputs until the
next step (no direct feedthrough, ``dependencies=""``; the master steps this
block first, the order of the system description);
``pose`` is the estimate MotionControl published in the previous step, so
the supervisor sees the estimate one macro step late (the demo loop of
:mod:`hil.studies.demo` uses the estimate of the same step).

A scenario without a voyage plan (DP) has nothing to supervise: the block
then only publishes the station of the scenario.
"""
from __future__ import annotations

import math
from pathlib import Path as FilePath

from hil.fmi.fmu.control import (
    DEFAULT_SCENARIO,
    MAX_WAYPOINTS,
    ORDER_PATH,
    ORDER_STATION,
    SCENARIO_FILE,
    bundle_scenario,
    padded_path,
)
from hil.fmi.fmu.python_build import build_python_fmu
from hil.fmi.fmu.slaves import TableSlave
from hil.fmi.fmu.variables import VariableTable
from hil.hmi.modes import Mode, classify
from hil.loop import DEMO_KEYS, MODE_CODES, ORDER_CODES, load_demo, make_selector
from hil.loop.scenario import Scenario
from hil.supervisor import Supervisor
from vessel_model.config import load_yaml

__all__ = ["SupervisorSlave", "supervisor_table", "build_supervisor_fmu", "SUPERVISOR_INPUT_DEPS"]

#: Inputs the supervisor samples at the step start (not ``pose``, which comes one step late).
SUPERVISOR_INPUT_DEPS = ("alert", "pose_true[1]", "pose_true[2]", "pose_true[3]", "joystick_active", "hmi_mode")


def _setup(resources, config):
    """(scenario, demo setup or None) from the bundled scenario file."""
    path = FilePath(resources) / SCENARIO_FILE if resources and (FilePath(resources) / SCENARIO_FILE).is_file() \
        else FilePath(config.get("scenario", DEFAULT_SCENARIO))
    data = load_yaml(path)
    if "scene" in data:
        setup = load_demo(path)
        return setup.scenario, setup
    for k in DEMO_KEYS:
        data.pop(k, None)
    return Scenario.from_dict(data, source=path), None


def supervisor_table(scenario, setup=None, model_name: str = "Supervisor") -> VariableTable:
    """Variables of ``Supervisor`` (start values: the scenario's order, no alert)."""
    t = VariableTable(model_name, "Supervisory lookout block: alert -> perception -> selection -> "
                                  "frozen fallback order, with the decision latency in simulated time")
    t.add("alert", type="Boolean", causality="input", variability="discrete", start=False,
          description="anomaly alert flag")
    for base, what in (("pose", "estimated"), ("pose_true", "true")):
        for i, (n, u, lim) in enumerate((("north", "m", 1.0e7), ("east", "m", 1.0e7),
                                         ("heading", "rad", 4.0 * math.pi))):
            t.add(f"{base}[{i + 1}]", causality="input", start=0.0, unit=u, min=-lim, max=lim,
                  description=f"{what} {n} in {{n}}")
    t.add("joystick_active", type="Boolean", causality="input", variability="discrete", start=False,
          description="operator is deflecting the joystick")
    t.add("hmi_mode", type="Integer", causality="input", variability="discrete", start=0, min=0, max=3,
          description="mode of the previous step: 0 AUTONOMY, 1 FALLBACK, 2 SHARED, 3 MANUAL")
    a = setup.alert if setup is not None else None
    t.add("alert_time", causality="parameter", variability="fixed",
          start=float(a.time_s) if a is not None else -1.0, unit="s", min=-1.0, max=1.0e9,
          description="scripted alert start [s] (negative: none)")
    t.add("alert_clear_time", causality="parameter", variability="fixed",
          start=float(a.clear_s) if a is not None and a.clear_s is not None else -1.0, unit="s",
          min=-1.0, max=1.0e9,
          description="scripted alert end [s] (negative: never)")
    path = scenario.path
    n_wp, wp, sp = padded_path(path)
    st = scenario.control.setpoint if scenario.control.setpoint is not None else (0.0, 0.0, 0.0)
    t.add("order", type="Integer", causality="output", variability="discrete",
          start=ORDER_PATH if path is not None else ORDER_STATION, description="0 = path, 1 = station")
    t.add("order_id", type="Integer", causality="output", variability="discrete", start=0,
          description="incremented at every new order")
    t.add("path_n", type="Integer", causality="output", variability="discrete", start=int(n_wp),
          description="valid waypoints of the path")
    t.group("path_north", MAX_WAYPOINTS, causality="output", variability="discrete", unit="m",
            start=[float(v) for v in wp[:, 0]], description="waypoint {i}, north")
    t.group("path_east", MAX_WAYPOINTS, causality="output", variability="discrete", unit="m",
            start=[float(v) for v in wp[:, 1]], description="waypoint {i}, east")
    t.group("path_speed", MAX_WAYPOINTS - 1, causality="output", variability="discrete", unit="m/s",
            start=[float(v) for v in sp], description="speed on leg {i}")
    for i, (n, u) in enumerate((("north", "m"), ("east", "m"), ("heading", "rad"))):
        t.add(f"station[{i + 1}]", causality="output", variability="discrete", unit=u,
              start=float(st[i]), description=f"station to hold, {n}")
    t.add("mode", type="Integer", causality="output", variability="discrete", start=0,
          description="0 AUTONOMY, 1 FALLBACK, 2 SHARED, 3 MANUAL")
    t.add("supervisor_order", type="Integer", causality="output", variability="discrete", start=0,
          description="0 VOYAGE, 1 HOLD_AT_ALERT, 2 FALLBACK_PATH, 3 FALLBACK_STATION, 4 HOLD_AT_RELEASE")
    t.add("alert_active", type="Boolean", causality="output", variability="discrete", start=False,
          description="an alert is being handled")
    t.add("choice_id", type="Integer", causality="output", variability="discrete", start=-1,
          description="chosen candidate (0 = station keeping), -1 before the decision")
    t.add("t_decision", causality="output", variability="discrete", unit="s", start=-1.0,
          description="time the decision becomes active [s] (-1 before an alert)")
    return t


class SupervisorSlave(TableSlave):
    """pythonfmu slave over :class:`hil.supervisor.Supervisor`."""

    def make_table(self) -> VariableTable:
        self.scenario, self.setup = _setup(self.resources, self.config)
        return supervisor_table(self.scenario, self.setup, self.config.get("model_name", "Supervisor"))

    def start(self):
        if self.scenario.path is None:
            return None

        s = self.setup
        params = self.scenario.params()
        if s is None:
            return Supervisor(None, self.scenario.path, params=params)
        return Supervisor(s.scene, self.scenario.path, selector=make_selector(s.selector),
                          selector_name=s.selector.name, config=s.supervisor, params=params,
                          candidate_params=s.candidates)

    def _scripted_alert(self, t: float) -> bool:
        t0, t1 = float(self.values["alert_time"]), float(self.values["alert_clear_time"])
        return t0 >= 0.0 and t >= t0 - 1e-9 and (t1 < 0.0 or t < t1 - 1e-9)

    def advance(self, t: float, dt: float) -> None:
        v = self.values
        if self.core is None:
            return
        alert = bool(v["alert"]) or self._scripted_alert(t)
        modes = {c: m for m, c in MODE_CODES.items()}
        js = bool(v["joystick_active"])
        out = self.core.step(t, dt, {"alert": alert, "pose": self.group("pose"),
                                     "pose_true": self.group("pose_true"),
                                     "mode": modes.get(int(v["hmi_mode"]), Mode.AUTONOMY),
                                     "joystick_active": js})
        if out["order_changed"]:
            v["order_id"] = int(v["order_id"]) + 1
            if out["path"] is not None:
                p = out["path"]
                n, wp, sp = padded_path(p, fill_speed_m_s=p.speeds_m_s[-1])
                v["order"], v["path_n"] = ORDER_PATH, int(n)
                self.put("path_north", wp[:, 0])
                self.put("path_east", wp[:, 1])
                self.put("path_speed", sp)
            else:
                v["order"] = ORDER_STATION
                self.put("station", out["station"])
        v["supervisor_order"] = int(ORDER_CODES[out["order"]])
        v["alert_active"] = bool(out["alert_active"])
        v["mode"] = int(MODE_CODES[classify(bool(out["alert_active"]), 0.0, js)])
        d = out["decision"]
        v["choice_id"] = -1 if d is None else int(d.choice_id)
        v["t_decision"] = -1.0 if out["t_decision"] is None else float(out["t_decision"])


def build_supervisor_fmu(out_dir, scenario_file=None) -> FilePath:
    """Build ``out_dir/Supervisor.fmu`` with ``scenario_file`` bundled (a demo scenario brings its scene)."""
    import tempfile

    scenario_file = FilePath(scenario_file) if scenario_file else DEFAULT_SCENARIO
    with tempfile.TemporaryDirectory() as tmp:
        bundled = FilePath(tmp) / SCENARIO_FILE
        bundle_scenario(scenario_file, bundled)
        return build_python_fmu("Supervisor", "SupervisorSlave", out_dir, {}, module="hil.fmi.fmu.supervisor",
                                extra_files=[bundled])
