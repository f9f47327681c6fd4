"""The HMI closed loop: the plain closed loop with the operator, the supervisor and the override blend.

:class:`HmiClosedLoop` is :class:`hil.loop.closed_loop.ClosedLoop` with three
stages extended (the loop itself is not re-implemented). One control step, in
order:

1. ``control``: the operator input is read and gated
   (:class:`hil.hmi.JoystickGate`), the :class:`hil.supervisor.Supervisor`
   steps (alert, perception, one decision, orders) and a new order is applied
   to the motion controller (``set_path`` / ``set_station``); then the motion
   controller runs as usual (tau_m);
2. ``arbitrate``: the override blend (:class:`hil.hmi.Arbiter`), tau_d;
   while the operator has any authority (joystick active or alpha > 0) the
   allocation runs in ``dp`` mode (free azimuths), so a sideways or turning
   demand of the operator can be delivered;
3. allocation, thrusters and plant as in :class:`ClosedLoop`;
4. extra log columns: ``alpha``, the HMI ``mode`` code, ``tau_h_*``,
   ``joystick_active``, the weights, the supervisor's order and the alert flag.

In ``log.csv`` the motion controller's column ``mode`` (path following /
station keeping) is written as ``motion_mode`` and ``mode`` is the HMI mode
(codes :data:`MODE_CODES`): 0 AUTONOMY, 1 FALLBACK, 2 SHARED, 3 MANUAL.
"""
from __future__ import annotations

import numpy as np

from hil.hmi import Arbiter, Mode, NullInput
from hil.loop.closed_loop import ClosedLoop
from hil.loop.contacts import contact_watch
from hil.loop.log import INT_COLUMNS, Log
from hil.loop.scenario import Scenario
from hil.supervisor import ORDER_CODE as ORDER_CODES
from hil.supervisor import Order, Supervisor

__all__ = ["MODE_CODES", "ORDER_CODES", "HMI_COLUMNS", "CSV_RENAME", "HmiClosedLoop"]

MODE_CODES = {Mode.AUTONOMY: 0, Mode.FALLBACK: 1, Mode.SHARED: 2, Mode.MANUAL: 3}
HMI_COLUMNS = ("alpha", "hmi_mode", "tau_h_x", "tau_h_y", "tau_h_n", "joystick_active", "human_weight",
               "autonomy_weight", "order", "alert_active")
#: log.csv header renames (in-memory name -> file name)
CSV_RENAME = {"mode": "motion_mode", "hmi_mode": "mode"}
REQUIRED_EVENTS = ("alert", "decision", "fallback_started", "override_started", "full_override", "released",
                   "autonomy_resumed")
DEMO_KEYS = ("scene", "alert", "selector", "supervisor", "blend", "operator", "roc", "candidates", "perception")


class HmiClosedLoop(ClosedLoop):
    """Closed loop with operator input, supervisor and override blend (module docstring).

    Parameters
    ----------
    scenario : Scenario
    arbiter : Arbiter
    operator : object with ``read(t, x)``, optional
        Operator input (None: nobody at the joystick).
    supervisor : Supervisor, optional
        None: no alert handling (the voyage plan only; used for transients).
    alert : callable ``(t, x) -> bool``, optional
        The raw anomaly flag at time ``t`` with the true state ``x``; default never.
    params, design, allocator
        As for :class:`ClosedLoop`.
    contacts : ContactWatch, None or ``"auto"``
        The contact watch (:mod:`hil.loop.contacts`); ``"auto"`` (default) builds it from the
        supervisor's scene (none without a supervisor or a scene), None measures nothing.
    """

    extra_columns = HMI_COLUMNS

    def __init__(self, scenario: Scenario, arbiter: Arbiter, operator=None, supervisor: Supervisor | None = None,
                 alert=None, params=None, design=None, allocator=None, contacts="auto"):
        if isinstance(contacts, str) and contacts == "auto":
            p = params if params is not None else scenario.params()
            contacts = contact_watch(getattr(supervisor, "scene", None), p)
        super().__init__(scenario, params=params, design=design, allocator=allocator, contacts=contacts)
        self.log = Log(self.columns, scenario.n_steps,
                       int_columns=set(INT_COLUMNS) | {"hmi_mode", "joystick_active", "order", "alert_active"})
        self.arbiter = arbiter
        self.operator = operator if operator is not None else NullInput()
        self.supervisor = supervisor
        self.alert = alert if alert is not None else (lambda t, x=None: False)
        self._gated = (False, np.zeros(3), "silent")
        self._sup = {"alert_active": False, "order": Order.VOYAGE}
        self._hmi = None

    def control(self, t: float, nav: dict) -> dict:
        x = self.plant_out["x"]
        sample = self.operator.read(t, x)
        self._gated = self.arbiter.gate.step(t, sample)
        alert = bool(self.alert(t, x))
        if self.supervisor is not None:
            sup = self.supervisor.step(t, self.dt, {
                "alert": alert, "pose": nav["eta"], "pose_true": x[:3], "nu": nav["nu"], "mode": self.arbiter.modes.mode,
                "blend_phase": None if self._hmi is None else self._hmi["phase"],
                "joystick_active": self._gated[0]})
            if sup["order_changed"]:
                if sup["path"] is not None:
                    self.motion.set_path(sup["path"])
                else:
                    st = sup["station"]
                    self.motion.set_station(st[:2], float(st[2]), eta=nav["eta"], nu=nav["nu"])
        else:
            sup = {"alert_active": alert, "order": Order.VOYAGE}
        self._sup = sup
        # the motion controller is told who commands (held integrals, re-seed at the hand-back)
        return self.motion.step(t, self.dt, {"eta": nav["eta"], "nu": nav["nu"],
                                             "authority": self.arbiter.authority(t, self._gated[0])})

    def arbitrate(self, t: float, tau_m, ctx: dict):
        out = self.arbiter.step(t, self.dt, {"tau_m": tau_m, "gated": self._gated,
                                             "alert_active": self._sup["alert_active"]})
        if out["joystick_active"] or out["alpha"] > 0.0:
            # the operator has authority: free azimuths so any demanded wrench can be delivered, allocated
            # as a joystick demand (allocation.AllocatorOptions.follow_idle_pull_weight)
            ctx["control"]["alloc_mode"] = "dp"
            ctx["joystick"] = True
        ctx["hmi"] = out
        self._hmi = out
        return out["tau_d"]

    def extra_values(self, ctx: dict):
        h = ctx["hmi"]
        th = h["tau_h"]
        if type(th) is np.ndarray:
            th = th.tolist()     # the same numbers as float(th[i])
        sup = self._sup
        return (h["alpha"], MODE_CODES[h["mode"]], float(th[0]), float(th[1]), float(th[2]),
                1.0 if h["joystick_active"] else 0.0, h["human_weight"], h["autonomy_weight"],
                float(ORDER_CODES[sup["order"]]), 1.0 if sup["alert_active"] else 0.0)

    def csv_text(self) -> str:
        """``log.csv`` text with the header renames of :data:`CSV_RENAME`."""
        text = self.log.to_csv_text()
        header, rest = text.split("\n", 1)
        cols = [CSV_RENAME.get(c, c) for c in header.split(",")]
        return ",".join(cols) + "\n" + rest

