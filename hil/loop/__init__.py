"""The loop layer: the fixed-step closed loop, its HMI extension, scenarios and the log.

One control step of :class:`HmiClosedLoop` (the alert -> fallback -> override
loop of the whole system), in order:

0. wind at t_k (with a ``wind`` section): the plant's input and the
   controller's measured wind;
1. the plant's outputs at t_k (true state, thrusts, azimuths, their wrench);
2. sensors sample the true state, the Kalman filter predicts and fuses;
3. ``control``: the operator input is read and gated, the supervisor steps
   (alert, perception, decision, orders), a new order goes to the motion
   controller, which gives tau_m;
4. ``arbitrate``: the override blend gives tau_d (plain :class:`ClosedLoop`:
   tau_d = tau_m);
5. one thrust allocation of tau_d;
6. row k of the log;
7. the plant steps to t_{k+1} with the commands held.

Modules:

- :mod:`hil.loop.closed_loop`: :class:`ClosedLoop` (plant, sensors, navigation,
  motion control, allocation; the step order in detail);
- :mod:`hil.loop.hmi_loop`: :class:`HmiClosedLoop` (operator, supervisor, blend);
- :mod:`hil.loop.scenario`: the strict scenario format (:class:`Scenario`);
- :mod:`hil.loop.hmi_setup`: the HMI scenario sections (:func:`load_demo`);
- :mod:`hil.loop.log`: the preallocated log, ``summary.json``;

This layer imports :mod:`hil.supervisor`, :mod:`hil.hmi` and the packages
below ``hil``; never the fallback studies, FMI, views, studies or the CLI.
"""
from hil.loop.closed_loop import ClosedLoop, ClosedLoopError
from hil.loop.hmi_loop import (
                                CSV_RENAME,
                                HMI_COLUMNS,
                                MODE_CODES,
                                ORDER_CODES,
                                HmiClosedLoop,
)
from hil.loop.hmi_setup import (
                                DEMO_KEYS,
                                AlertConfig,
                                DemoSetup,
                                MonitorAlert,
                                RocConfig,
                                SelectorConfig,
                                check_decision_in_run,
                                load_demo,
                                make_alert,
                                make_operator,
                                make_selector,
)
from hil.loop.log import Log, summarize, write_results
from hil.loop.scenario import Scenario

__all__ = ["ClosedLoop", "ClosedLoopError", "HmiClosedLoop", "MODE_CODES", "ORDER_CODES", "HMI_COLUMNS",
           "CSV_RENAME", "Scenario", "Log", "summarize", "write_results", "DEMO_KEYS", "AlertConfig",
           "MonitorAlert", "SelectorConfig", "RocConfig", "DemoSetup", "load_demo", "make_alert", "make_operator",
           "make_selector", "check_decision_in_run"]
