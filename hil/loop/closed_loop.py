"""The plain-Python closed loop: plant -> sensors -> navigation -> motion control -> allocation.

:class:`ClosedLoop` composes the pure cores of the project at a fixed control
step ``dt`` (the scenario's ``dt_s``):

    Plant (vessel_model.Plant, RK4 with ``plant_substeps``)
      -> SensorSuite (GNSS, compass; seeded noise)
      -> NavigationFilter (Kalman filter: eta_hat, nu_hat)
      -> MotionController (LOS + autopilots | DP)        -> tau_m, alloc_mode
      -> arbitrate(t, tau_m, ctx)                        -> tau_d  (identity here)
      -> AzimuthAllocator.allocate(tau_d, alloc_mode)    -> f_cmd, alpha_cmd
      -> Plant

Step order (exactly what :meth:`ClosedLoop.step` does for step k, t_k = k dt;
a co-simulation must reproduce it step for step):

0. ``wind = environment(t_k)``: with a ``wind`` scenario section, the wind
   at t_k (mean + gust) becomes the plant's wind input for the step and the
   measured wind of the controller (its feed-forward); nothing otherwise.
1. ``plant_out = self.plant_out``: the plant's outputs at t_k (true state
   x_k, thrusts f_k, azimuths alpha_k, their wrench tau_k = B(alpha_k) f_k);
   with a contact watch (``contacts=``, :mod:`hil.loop.contacts`), the hull's
   signed clearance to every scene object at x_k and its events.
2. ``nav = sense(t_k)``: sensors sample x_k (a sensor due at t_k gives a
   sample); the filter predicts over dt (not at k = 0) and fuses them.
3. ``ctl = control(t_k, nav)``: the motion controller on (eta_hat, nu_hat).
4. ``tau_d = arbitrate(t_k, ctl["tau"], ctx)``: identity by default; the
   human-in-the-loop demo overrides it (override blend).
5. ``alloc = actuate(t_k, tau_d, ctl["alloc_mode"])``: one allocation.
6. row k of the log: everything above (values at t_k and the commands
   computed from them), plus :meth:`extra_values` of a subclass.
7. ``advance(dt)``: the plant steps from t_k to t_{k+1} with the commands
   held (thrusters move first, then the hull is integrated).

Extending: a subclass may override ``arbitrate`` (or pass ``arbitrate=`` a
callable ``(t, tau_m, ctx) -> tau_d``), set ``extra_columns`` and override
``extra_values(ctx) -> sequence of floats`` to log more columns, and change
orders mid-run through ``self.motion.set_path`` / ``set_station``.
"""
from __future__ import annotations

import math
import sys
import time

import numpy as np

from allocation import AzimuthAllocator, LostThrusterAllocator
from guidance.motion import MotionController, MotionDesign, MotionMode
from guidance.navigation import NavigationFilter, SensorSuite
from hil.loop.log import ALLOC_CODES, Log, base_columns, summarize
from hil.loop.scenario import Scenario
from vessel_model import Plant, VesselParams
from vessel_model.interrupt import check as check_interrupt

__all__ = ["ClosedLoop", "ClosedLoopError", "dp_follow", "reconfigured_loop"]

_MODE_CODE = {MotionMode.PATH_FOLLOWING: 0.0, MotionMode.STATION_KEEPING: 1.0}
# per-step fast paths: identity tests instead of Enum hashing, exact-type tests before conversions
_PATH_FOLLOWING = MotionMode.PATH_FOLLOWING
_STATION_KEEPING = MotionMode.STATION_KEEPING
_NDARRAY = np.ndarray
_F64 = np.dtype(np.float64)


def dp_follow(ctx: dict) -> bool:
    """True when the step's DP demand is not autonomous station keeping: the operator
    commands (``ctx["joystick"]``, set by :class:`hil.loop.HmiClosedLoop`) or the motion
    controller follows a path (the DP hand-over, the hand-back recovery). The allocator
    then uses ``follow_idle_pull_weight`` (``allocation.AllocatorOptions``); in transit it
    changes nothing."""
    return bool(ctx.get("joystick", False)) or ctx["control"].get("mode") is _PATH_FOLLOWING


class ClosedLoopError(RuntimeError):
    """A run stopped early; ``.log`` holds the rows logged so far and ``.wall_time_s``."""

    def __init__(self, message, log, wall_time_s):
        super().__init__(message)
        self.log = log
        self.wall_time_s = wall_time_s


class ClosedLoop:
    """Fixed-step closed loop of one scenario.

    Parameters
    ----------
    scenario : Scenario
    params : VesselParams, optional
        Overrides the scenario's vessel parameters.
    design : MotionDesign, optional
        Motion-controller tuning.
    allocator : object, optional
        Anything with ``allocate(tau, mode) -> result`` (``f, alpha, tau =
        result``, optional ``.feasible``/``.ok``); default
        ``allocation.AzimuthAllocator(params, dt)``.
    arbitrate : callable, optional
        ``(t, tau_m, ctx) -> tau_d``; default identity.
    contacts : hil.loop.contacts.ContactWatch, optional
        The hull against the scene's objects every step (log column
        ``clearance_m``, events in ``contacts.events``, summary keys
        :data:`hil.loop.contacts.CONTACT_KEYS`); None: no scene, not measured.
    """

    #: Extra log columns of a subclass (values from :meth:`extra_values`).
    extra_columns: tuple = ()

    def __init__(self, scenario: Scenario, params: VesselParams | None = None,
                 design: MotionDesign | None = None, allocator=None, arbitrate=None, contacts=None):
        self.scenario = scenario
        self.contacts = contacts
        self.params = params if params is not None else scenario.params()
        p = self.params
        tp = p.thrusters
        self.dt = scenario.dt_s
        self.n_thr = tp.n
        ini = scenario.initial
        alpha0 = (np.radians(ini.azimuth_deg) if ini.azimuth_deg is not None
                  else np.asarray(tp.transit_angles_rad, dtype=float))
        self.current = scenario.current.velocity_n
        self.plant = Plant(p, x0=ini.x, current=self.current, alpha0=alpha0,
                           n_sub=scenario.plant_substeps)
        self._plant_inputs = {"f_cmd": np.zeros(self.n_thr), "alpha_cmd": alpha0.copy(),
                              "current": self.current}
        self.wind_field = None if scenario.wind is None else scenario.wind.wind_field()
        self._wind = None
        self.plant_out = self.plant.outputs()
        self.sensors = SensorSuite(scenario.sensors, seed=scenario.seed)
        self.nav = NavigationFilter(scenario.sensors)
        if allocator is None:
            allocator = AzimuthAllocator(p, self.dt)
            allocator.reset(alpha=alpha0)
        self.allocator = allocator
        # the project's result type, when its allocation package is in use (actuate reads it directly)
        core = sys.modules.get("allocation.core")
        self._trusted_result = None if core is None else core.AllocationResult
        c = scenario.control
        if c.dp_design is not None:
            import dataclasses
            design = dataclasses.replace(design or MotionDesign(), dp=c.dp_design)
        if c.wind_feedforward:
            import dataclasses
            design = design if design is not None else MotionDesign()
            design = dataclasses.replace(design, dp=dataclasses.replace(design.dp, wind_feedforward=True))
        self.motion = MotionController(p, self.dt, design)
        if c.path is not None:
            if c.lookahead_m != self.motion.design.lookahead_m or \
                    c.path.acceptance_radius != self.motion.design.acceptance_radius_m:
                import dataclasses
                self.motion = MotionController(p, self.dt, dataclasses.replace(
                    self.motion.design, lookahead_m=c.lookahead_m,
                    acceptance_radius_m=c.path.acceptance_radius))
            self.motion.set_path(c.path)
        else:
            self.motion.set_station(c.setpoint[:2], c.setpoint[2])
        if arbitrate is not None:
            self.arbitrate = arbitrate
        self.wind_columns = () if self.wind_field is None else ("wind_speed", "wind_from")
        self.contact_columns = () if contacts is None else ("clearance_m",)
        self.columns = (base_columns(self.n_thr) + list(self.wind_columns) + list(self.contact_columns)
                        + list(self.extra_columns))
        self.log = Log(self.columns, scenario.n_steps)
        self.k = 0
        self.t = 0.0
        self._last_meas = None

    # --- stages --------------------------------------------------------------
    def environment(self, t: float):
        """The wind at ``t``: ``(speed [m/s], from [rad])`` or None without wind.

        Sets the plant's wind input for the coming step and the wind the
        controller measures (an ideal anemometer).
        """
        if self.wind_field is None:
            return None
        return self.set_wind(self.wind_field.at(t))

    def set_wind(self, wind) -> np.ndarray:
        """The wind for the coming step from outside (a host's ``wind_speed`` / ``wind_from`` inputs):
        ``(speed [m/s], from [rad])``, the plant's wind input and the wind the controller measures."""
        self._wind = np.array([float(wind[0]), float(wind[1])])
        self._plant_inputs["wind"] = self._wind
        return self._wind

    def sense(self, t: float) -> dict:
        """Sample the sensors at ``t`` and update the navigation estimate.

        Returns ``{"eta": (3,), "nu": (3,), "meas": {"gnss", "compass"}}``.
        """
        meas = self.sensors.step(t, self.dt, {"x": self.plant_out["x"]})
        est = self.nav.step(t, self.dt, meas)
        est["meas"] = meas
        return est

    def control(self, t: float, nav: dict) -> dict:
        """Motion controller on the estimate (and the measured wind); see :class:`guidance.MotionController`."""
        inputs = {"eta": nav["eta"], "nu": nav["nu"]}
        if self._wind is not None:
            inputs["wind"] = self._wind
        return self.motion.step(t, self.dt, inputs)

    def arbitrate(self, t: float, tau_m: np.ndarray, ctx: dict) -> np.ndarray:
        """Wrench given to the allocator; identity (no operator) by default."""
        return tau_m

    def actuate(self, t: float, tau_d, alloc_mode: str, follow: bool = False) -> dict:
        """Allocate ``tau_d``; returns ``{"f_cmd", "alpha_cmd", "tau", "feasible", "ok"}``
        and sets the plant's commands. ``follow``: :func:`dp_follow` of the step (an allocator
        with ``follow_aware`` True is told, see ``allocation.AzimuthAllocator.allocate``)."""
        if follow and getattr(self.allocator, "follow_aware", False):
            res = self.allocator.allocate(tau_d, alloc_mode, follow=True)
        else:
            res = self.allocator.allocate(tau_d, alloc_mode)
        if type(res) is self._trusted_result:
            # an allocation.AllocationResult: f, alpha, tau are read-only float64 arrays already (what
            # np.asarray would return), feasible and ok are set
            f, alpha = res.f, res.alpha
            out = {"f_cmd": f, "alpha_cmd": alpha, "tau": res.tau, "feasible": bool(res.feasible),
                   "ok": bool(res.ok)}
        else:
            f, alpha, tau = res
            f, alpha = np.asarray(f, dtype=float), np.asarray(alpha, dtype=float)
            out = {"f_cmd": f, "alpha_cmd": alpha, "tau": np.asarray(tau, dtype=float),
                   "feasible": bool(getattr(res, "feasible", True)), "ok": bool(getattr(res, "ok", True))}
        pi = self._plant_inputs
        pi["f_cmd"] = f
        pi["alpha_cmd"] = alpha
        return out

    def advance(self, dt: float | None = None) -> dict:
        """Step the plant from t_k to t_{k+1} with the current commands."""
        dt = self.dt if dt is None else dt
        self.plant_out = self.plant.step(self.t, dt, self._plant_inputs)
        self.k += 1
        self.t = self.k * self.dt
        return self.plant_out

    def extra_values(self, ctx: dict):
        """Values of :attr:`extra_columns` for the row of this step (subclasses)."""
        return ()

    # --- loop ------------------------------------------------------------------
    def step(self) -> dict:
        """One control step (the order of the module docstring); returns its context."""
        t = self.t
        self.environment(t)
        po = self.plant_out
        if self.contacts is not None:
            self.contacts.step(t, self.dt, po["x"])
        nav = self.sense(t)
        ctl = self.control(t, nav)
        ctx = {"t": t, "plant": po, "nav": nav, "control": ctl}
        tau_d = self.arbitrate(t, ctl["tau"], ctx)
        if type(tau_d) is not _NDARRAY or tau_d.dtype is not _F64:
            tau_d = np.asarray(tau_d, dtype=float)
        alloc = self.actuate(t, tau_d, ctl["alloc_mode"], dp_follow(ctx))
        ctx["tau_d"] = tau_d
        ctx["alloc"] = alloc
        self._log_row(ctx)
        self.advance()
        return ctx

    def _log_row(self, ctx) -> None:
        po, nav, ctl, alloc = ctx["plant"], ctx["nav"], ctx["control"], ctx["alloc"]
        meas = nav["meas"]
        g = meas["gnss"]
        c = meas["compass"]
        st = ctl["station"]
        if type(st) is _NDARRAY:
            st = st.tolist()       # the same numbers as float(st[i]), one call instead of three
        if type(g) is _NDARRAY:
            g = g.tolist()
        ct = ctl["tau"]
        m = ctl["mode"]
        mode = 0.0 if m is _PATH_FOLLOWING else 1.0 if m is _STATION_KEEPING else _MODE_CODE[m]
        row = [ctx["t"], *po["x"].tolist(), *nav["eta"].tolist(), *nav["nu"].tolist(),
               *po["tau"].tolist(), *po["f"].tolist(), *po["alpha"].tolist(),
               *(ct.tolist() if type(ct) is _NDARRAY else np.asarray(ct).tolist()), *ctx["tau_d"].tolist(),
               *alloc["tau"].tolist(), *alloc["f_cmd"].tolist(), *alloc["alpha_cmd"].tolist(),
               1.0 if alloc["feasible"] else 0.0, 1.0 if alloc["ok"] else 0.0,
               mode, float(ALLOC_CODES[ctl["alloc_mode"]]),
               ctl["psi_d"], ctl["U_d"], ctl["cross_track_m"], ctl["wp_index"], ctl["waypoints_reached"],
               float(st[0]), float(st[1]), float(st[2]),
               math.nan if g is None else float(g[0]), math.nan if g is None else float(g[1]),
               math.nan if c is None else float(c)]
        if self.wind_columns:
            row.extend((float(self._wind[0]), float(self._wind[1])))
        if self.contact_columns:
            c = self.contacts.last_clearance_m
            row.append(c if math.isfinite(c) else math.nan)
        if self.extra_columns:
            row.extend(self.extra_values(ctx))
        self.log.append(row)

    def run(self, progress: bool = True) -> Log:
        """Run all steps of the scenario; returns the log.

        Raises
        ------
        ClosedLoopError
            When a step fails; the partial log is attached.
        """
        n = self.scenario.n_steps - self.k
        bar = None
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=n, desc=self.scenario.name, unit="step", file=sys.stderr,
                       disable=not sys.stderr.isatty(), mininterval=0.5)
        t0 = time.perf_counter()
        try:
            for i in range(n):
                check_interrupt()   # a Ctrl-C that a C extension swallowed still stops the run
                self.step()
                if bar is not None and (i & 63) == 63:
                    bar.update(64)
        except Exception as exc:
            self.wall_time_s = time.perf_counter() - t0
            raise ClosedLoopError(f"step {self.k} (t = {self.t:.3f} s): {type(exc).__name__}: {exc}",
                                  self.log, self.wall_time_s) from exc
        finally:
            if bar is not None:
                bar.close()
        self.wall_time_s = time.perf_counter() - t0
        return self.log

    def summary(self, complete: bool = True, error: str | None = None) -> dict:
        """:func:`hil.loop.log.summarize` of the rows logged so far, with the contact figures."""
        out = summarize(self.log, self.scenario, self.params,
                        wall_time_s=getattr(self, "wall_time_s", 0.0), complete=complete,
                        error=error, n_thrusters=self.n_thr)
        out.update(self.contact_summary())
        return out

    def contact_summary(self) -> dict:
        """The contact watch's summary keys (:data:`hil.loop.contacts.CONTACT_KEYS`); {} when not measured."""
        return {} if self.contacts is None else self.contacts.summary()


def reconfigured_loop(scenario: Scenario, thruster_lost: int | None = None, allocation: dict | None = None
                      ) -> ClosedLoop:
    """The closed loop of ``scenario`` with its allocator reconfigured: ``thruster_lost`` (0-based; the
    allocator on the other thrusters, :class:`allocation.LostThrusterAllocator`) and ``allocation`` (fields of
    :class:`allocation.AllocatorOptions`). Neither: the plain :class:`ClosedLoop`. The tuning runner's
    ``tuning`` section and the compiled loop (:mod:`hil.fmi.native_loop`) build their loops here."""
    if thruster_lost is None and not allocation:
        return ClosedLoop(scenario)
    params = scenario.params()
    ini = scenario.initial
    alpha0 = (np.radians(ini.azimuth_deg) if ini.azimuth_deg is not None
              else np.asarray(params.thrusters.transit_angles_rad, dtype=float))
    if thruster_lost is not None:
        alloc = LostThrusterAllocator(params, scenario.dt_s, thruster_lost, alpha0, **(allocation or {}))
    else:
        alloc = AzimuthAllocator(params, scenario.dt_s, **allocation)
        alloc.reset(alpha=alpha0)
    return ClosedLoop(scenario, params=params, allocator=alloc)
