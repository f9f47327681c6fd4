"""MotionControl: the controller side of the plain closed loop as one FMU.

Two builds of one variable table (:func:`control_table`):
``MotionControl.fmu``, native C with no Python in the process
(:mod:`hil.fmi.fmu.native.motion`), and ``MotionControlPython.fmu``, pythonfmu
over :class:`MotionControlSlave` (this module), which is also the core the
native one is cross-checked against (:mod:`hil.fmi.cosim.crosscheck`).

The slave hosts a :class:`hil.loop.closed_loop.ClosedLoop` built from the bundled
scenario and calls its own stages, in its own order, every step:
``sense`` (seeded GNSS/compass on the true state from the plant inputs ->
navigation filter), ``control`` (:class:`guidance.MotionController`),
``arbitrate`` (identity) and ``actuate`` (:class:`allocation.AzimuthAllocator`).
Nothing of that logic is repeated here; the plant inside that object is
never stepped (the plant is the other FMU).

Timing: ``fmi2DoStep(t_k, h)`` samples the inputs (the plant's state at
``t_k``), runs one control step of length h and publishes the commands for
``[t_k, t_k + h]``. The outputs change only in ``fmi2DoStep`` (no direct
feedthrough, ``dependencies=""`` in the model description); a Gauss-Seidel
master steps this block before the plant (the order of the system
description). Any step 0 < h <= :data:`MAX_STEP_S` is taken (the scenario's
``dt_s`` is the nominal one; a master's final sliver step is fine).

Outputs are never NaN: a value that does not exist this step (no GNSS or
compass sample, no station set-point while following a path, no cross-track
error while holding station) is output as 0 with its flag
(``gnss_valid``, ``compass_valid``, ``station_valid``, ``cross_track_valid``)
at 0; :data:`VALIDITY` names the flag of each such output.

Orders (inputs): ``order`` 0 = follow the path, 1 = hold the station
``station[1..3]``. The path is ``path_n`` waypoints in ``path_north[i]``,
``path_east[i]`` [m] with leg speeds ``path_speed[i]`` [m/s], up to
:data:`MAX_WAYPOINTS`. A new order is taken when ``order_id`` changes (so a
supervisor can re-issue the same kind of order); the start values are the
bundled scenario's order with ``order_id`` 0.
"""
from __future__ import annotations

import math
from pathlib import Path as FilePath

import numpy as np

from guidance.path import Path
from hil.examples import example_path
from hil.fmi.fmu.slaves import TableSlave
from hil.fmi.fmu.variables import ANGLE_MAX_RAD, WIND_MAX_M_S, VariableTable
from hil.loop import DEMO_KEYS
from hil.loop.closed_loop import ClosedLoop
from hil.loop.log import ALLOC_CODES, MODE_CODES
from hil.loop.scenario import Scenario
from vessel_model.config import load_yaml

__all__ = ["MotionControlSlave", "control_table", "MAX_WAYPOINTS", "bundle_scenario",
           "SCENARIO_FILE", "load_bundled_scenario", "padded_path", "VALIDITY", "MAX_STEP_S", "CONTROL_FMUS"]

#: Waypoint slots of the path inputs.
MAX_WAYPOINTS = 8
SCENARIO_FILE = "scenario.yaml"
#: The shipped ``scenarios/los_transit.yaml`` (from the source tree or the installed package).
DEFAULT_SCENARIO = example_path("scenario", "los_transit")

ORDER_PATH, ORDER_STATION = 0, 1

#: Longest communication step MotionControl takes [s] (its reference models and
#: integrators are explicit; 4 x the nominal 0.05 s keeps them well inside stability).
MAX_STEP_S = 0.2

#: Outputs that only hold a value when their flag output is 1 (else they are 0).
VALIDITY = {"gnss[1]": "gnss_valid", "gnss[2]": "gnss_valid", "compass": "compass_valid",
            "station_sp[1]": "station_valid", "station_sp[2]": "station_valid",
            "station_sp[3]": "station_valid", "cross_track": "cross_track_valid"}

#: Valid ranges of the inputs (positions within 10,000 km, angles within +-4 pi).
_POS = dict(min=-1.0e7, max=1.0e7)
_ANG = dict(min=-4.0 * math.pi, max=4.0 * math.pi)

#: Diagnostic outputs (what the closed-loop log records from the control side).
DIAGNOSTICS = (("feasible", None), ("alloc_ok", None), ("motion_mode", None), ("alloc_mode", None),
               ("psi_d", "rad"), ("U_d", "m/s"), ("cross_track", "m"), ("wp_index", None),
               ("waypoints_reached", None), ("compass", "rad"))


def padded_path(path, fill_speed_m_s: float = 0.5):
    """A path in the fixed order layout: its waypoints and leg speeds padded to :data:`MAX_WAYPOINTS` slots.

    Parameters
    ----------
    path : guidance path or None
        ``waypoints`` (n, 2) [m] in {n}, ``speeds_m_s`` (n - 1,) [m/s]; None gives an empty layout.
    fill_speed_m_s : float
        Speed written into the unused leg slots [m/s].

    Returns
    -------
    n : int
        Valid waypoints (0 without a path).
    waypoints : ndarray, shape (MAX_WAYPOINTS, 2)
        North, east [m]; unused rows zero.
    speeds : ndarray, shape (MAX_WAYPOINTS - 1,)
        Leg speeds [m/s].

    Raises
    ------
    ValueError
        If the path has more than :data:`MAX_WAYPOINTS` waypoints.
    """
    wp = np.zeros((MAX_WAYPOINTS, 2))
    sp = np.full(MAX_WAYPOINTS - 1, float(fill_speed_m_s))
    if path is None:
        return 0, wp, sp
    n = path.waypoints.shape[0]
    if n > MAX_WAYPOINTS:
        raise ValueError(f"path of {n} waypoints; the MotionControl order layout holds at most {MAX_WAYPOINTS}")
    wp[:n] = path.waypoints
    sp[: n - 1] = path.speeds_m_s
    return n, wp, sp


def load_bundled_scenario(resources, config: dict):
    """The scenario bundled in ``resources/`` (or named in the build config)."""
    path = FilePath(resources) / SCENARIO_FILE
    if not (resources and path.is_file()):
        path = FilePath(config.get("scenario", DEFAULT_SCENARIO))
    data = load_yaml(path)
    for k in DEMO_KEYS:  # a demo scenario: its extra sections are the supervisor's business
        data.pop(k, None)
    return Scenario.from_dict(data, source=path)


def control_table(scenario, n_thr: int, model_name: str = "MotionControl") -> VariableTable:
    """Variables of ``MotionControl`` for ``scenario`` (its order gives the start values)."""
    t = VariableTable(model_name, "LOS/DP motion control, navigation filter and azimuth allocation "
                                  "of the milliAmpere1 closed loop")
    names = ("north", "east", "heading psi")
    units = ("m", "m", "rad")
    for i in range(3):
        t.add(f"eta[{i + 1}]", causality="input", start=0.0, unit=units[i],
              description=f"true {names[i]} in {{n}} (from the plant)", **(_ANG if i == 2 else _POS))
    for i, (n, u, lim) in enumerate((("surge u", "m/s", 20.0), ("sway v", "m/s", 20.0),
                                     ("yaw rate r", "rad/s", 5.0))):
        t.add(f"nu[{i + 1}]", causality="input", start=0.0, unit=u, description=f"true {n} (from the plant)",
              min=-lim, max=lim)
    c = scenario.control
    path = c.path
    n_wp, wp, sp = padded_path(path)
    station = c.setpoint if c.setpoint is not None else (0.0, 0.0, 0.0)
    t.add("order", type="Integer", causality="input", variability="discrete",
          start=ORDER_PATH if path is not None else ORDER_STATION, min=ORDER_PATH, max=ORDER_STATION,
          description="0 = follow the path inputs, 1 = hold the station inputs")
    t.add("order_id", type="Integer", causality="input", variability="discrete", start=0,
          description="a new order is taken when this changes")
    t.add("path_n", type="Integer", causality="input", variability="discrete", start=int(n_wp),
          min=0, max=MAX_WAYPOINTS, description=f"number of valid waypoints (2..{MAX_WAYPOINTS} for a path order)")
    t.group("path_north", MAX_WAYPOINTS, causality="input", variability="discrete",
            start=[float(v) for v in wp[:, 0]], unit="m", description="waypoint {i}, north in {{n}}", **_POS)
    t.group("path_east", MAX_WAYPOINTS, causality="input", variability="discrete",
            start=[float(v) for v in wp[:, 1]], unit="m", description="waypoint {i}, east in {{n}}", **_POS)
    t.group("path_speed", MAX_WAYPOINTS - 1, causality="input", variability="discrete",
            start=[float(v) for v in sp], unit="m/s", description="speed on leg {i}", min=0.01, max=10.0)
    for i, (n, u) in enumerate((("north", "m"), ("east", "m"), ("heading", "rad"))):
        t.add(f"station[{i + 1}]", causality="input", variability="discrete", start=float(station[i]),
              unit=u, description=f"station-keeping set-point, {n}", **(_ANG if i == 2 else _POS))
    if scenario.wind is not None:
        # the measured wind of the DP wind feed-forward (an ideal anemometer, as in the closed loop)
        w = scenario.wind
        t.add("wind_speed", causality="input", start=float(w.speed_m_s), unit="m/s", min=0.0, max=WIND_MAX_M_S,
              description="measured true wind speed (mean + gust), for the DP wind feed-forward")
        t.add("wind_from", causality="input", start=math.radians(w.from_deg), unit="rad", min=-ANGLE_MAX_RAD,
              max=ANGLE_MAX_RAD, description="measured compass direction the wind comes from (0 = north)")
    t.group("thrust_cmd", n_thr, causality="output", unit="N", description="thrust command {i}")
    t.group("azimuth_cmd", n_thr, causality="output", unit="rad", description="azimuth command {i}")
    for base, unit3, what in (("eta_hat", ("m", "m", "rad"), "estimated pose"),
                              ("nu_hat", ("m/s", "m/s", "rad/s"), "estimated velocity"),
                              ("tau_m", ("N", "N", "N.m"), "motion-controller wrench"),
                              ("tau_d", ("N", "N", "N.m"), "wrench given to the allocator"),
                              ("tau_alloc", ("N", "N", "N.m"), "wrench of the allocated commands"),
                              ("station_sp", ("m", "m", "rad"), "active DP set-point (0 in transit, "
                                                                "see station_valid)")):
        for i in range(3):
            t.add(f"{base}[{i + 1}]", causality="output", unit=unit3[i], description=what)
    t.add("gnss[1]", causality="output", unit="m", description="GNSS north sample (0 when gnss_valid = 0)")
    t.add("gnss[2]", causality="output", unit="m", description="GNSS east sample (0 when gnss_valid = 0)")
    for name, unit in DIAGNOSTICS:
        t.add(name, causality="output", unit=unit, description="closed-loop diagnostic (codes as in hil.loop.log)")
    for flag, what in (("gnss_valid", "a GNSS sample arrived this step"),
                       ("compass_valid", "a compass sample arrived this step"),
                       ("station_valid", "station_sp holds the active DP set-point"),
                       ("cross_track_valid", "cross_track holds the LOS cross-track error")):
        t.add(flag, causality="output", description=f"1 when {what}, else 0")
    return t


class MotionControlSlave(TableSlave):
    """pythonfmu slave over the control stages of :class:`hil.loop.closed_loop.ClosedLoop`."""

    def make_table(self) -> VariableTable:
        self.scenario = load_bundled_scenario(self.resources, self.config)
        self.n_thr = self.scenario.params().thrusters.n
        return control_table(self.scenario, self.n_thr, self.config.get("model_name", "MotionControl"))

    max_step_s = MAX_STEP_S

    def start(self):
        loop = ClosedLoop(self.scenario)
        self._order_key = (int(self.values["order"]), int(self.values["order_id"]))
        self._initial_key = self._order_key
        self._publish_idle(loop)
        return loop

    def _publish_idle(self, loop) -> None:
        """Outputs before the first step: hold the initial azimuths at zero thrust."""
        self.put("thrust_cmd", np.zeros(self.n_thr))
        self.put("azimuth_cmd", loop._plant_inputs["alpha_cmd"])
        for base in ("eta_hat", "nu_hat", "tau_m", "tau_d", "tau_alloc", "station_sp"):
            self.put(base, np.zeros(3))

    def _new_order(self):
        """The order to take this step, checked before anything moves: None, or
        ``(key, apply(nav))``. Raises ValueError for an order that cannot be taken."""
        key = (int(self.values["order"]), int(self.values["order_id"]))
        if key == self._order_key:
            return None
        motion = self.core.motion
        if key[0] == ORDER_STATION:
            st = self.group("station")
            return key, lambda nav: motion.set_station(st[:2], float(st[2]), eta=nav["eta"], nu=nav["nu"])
        if key[0] == ORDER_PATH:
            n = int(self.values["path_n"])
            if not 2 <= n <= MAX_WAYPOINTS:
                raise ValueError(f"path_n: expected 2..{MAX_WAYPOINTS} waypoints for a path order, got {n}; "
                                 "order not taken")
            wp = np.column_stack([self.group("path_north")[:n], self.group("path_east")[:n]])
            path = Path(wp, self.group("path_speed")[: n - 1], acceptance_radius=motion.design.acceptance_radius_m,
                        source=f"{self.instance_name} inputs", key="path_north")
            return key, lambda nav: motion.set_path(path)
        raise ValueError(f"order: expected 0 (path) or 1 (station), got {key[0]}")

    def advance(self, t: float, dt: float) -> None:
        loop = self.core
        order = self._new_order()
        loop.plant_out = {"x": np.concatenate([self.group("eta"), self.group("nu")])}
        if "wind_speed" in self.values:
            loop.set_wind((self.values["wind_speed"], self.values["wind_from"]))
        nav = loop.sense(t)  # sensors and filter run on t (the step length does not enter)
        if order is not None:  # as the demo loop does: after sensing, before the controller
            self._order_key = order[0]
            order[1](nav)
        if dt == loop.dt:
            ctl = loop.control(t, nav)
        else:  # a step of another length: the same controller, integrated over dt
            ctl = loop.motion.step(t, dt, {"eta": nav["eta"], "nu": nav["nu"]})
        ctx = {"t": t, "plant": loop.plant_out, "nav": nav, "control": ctl}
        tau_d = np.asarray(loop.arbitrate(t, ctl["tau"], ctx), dtype=float)
        if dt == loop.dt:
            alloc = loop.actuate(t, tau_d, ctl["alloc_mode"])
        else:  # the allocator's rate limit over dt
            res = loop.allocator.allocate(tau_d, ctl["alloc_mode"], dt=dt)
            alloc = {"f_cmd": np.asarray(res.f, dtype=float), "alpha_cmd": np.asarray(res.alpha, dtype=float),
                     "tau": np.asarray(res.tau, dtype=float), "feasible": bool(res.feasible), "ok": bool(res.ok)}
        self._publish(nav, ctl, tau_d, alloc)

    def _publish(self, nav, ctl, tau_d, alloc) -> None:
        v = self.values
        self.put("thrust_cmd", alloc["f_cmd"])
        self.put("azimuth_cmd", alloc["alpha_cmd"])
        self.put("eta_hat", nav["eta"])
        self.put("nu_hat", nav["nu"])
        self.put("tau_m", ctl["tau"])
        self.put("tau_d", tau_d)
        self.put("tau_alloc", alloc["tau"])
        st = np.asarray(ctl["station"], dtype=float)
        v["station_valid"] = 1.0 if np.all(np.isfinite(st)) else 0.0
        self.put("station_sp", st if v["station_valid"] else np.zeros(3))
        g = nav["meas"]["gnss"]
        c = nav["meas"]["compass"]
        v["gnss_valid"] = 0.0 if g is None else 1.0
        v["gnss[1]"] = 0.0 if g is None else float(g[0])
        v["gnss[2]"] = 0.0 if g is None else float(g[1])
        v["compass_valid"] = 0.0 if c is None else 1.0
        v["compass"] = 0.0 if c is None else float(c)
        v["feasible"] = 1.0 if alloc["feasible"] else 0.0
        v["alloc_ok"] = 1.0 if alloc["ok"] else 0.0
        v["motion_mode"] = float(MODE_CODES[ctl["mode"].value])
        v["alloc_mode"] = float(ALLOC_CODES[ctl["alloc_mode"]])
        v["psi_d"] = float(ctl["psi_d"])
        v["U_d"] = float(ctl["U_d"])
        e = float(ctl["cross_track_m"])
        v["cross_track_valid"] = 1.0 if math.isfinite(e) else 0.0
        v["cross_track"] = e if math.isfinite(e) else 0.0
        v["wp_index"] = float(ctl["wp_index"])
        v["waypoints_reached"] = float(ctl["waypoints_reached"])


#: MotionControl FMU file per kind: the native C build and the pythonfmu one.
CONTROL_FMUS = {"native": "MotionControl.fmu", "python": "MotionControlPython.fmu"}


def bundle_scenario(src: FilePath, dst: FilePath) -> None:
    """Copy a scenario, making a relative ``vessel:`` path absolute so it still resolves."""
    import yaml

    data = load_yaml(src)
    for key in ("vessel", "scene"):
        if isinstance(data.get(key), str) and not FilePath(data[key]).is_absolute():
            data[key] = str((FilePath(src).parent / data[key]).resolve())
    dst.write_text(yaml.safe_dump(data, sort_keys=False))

