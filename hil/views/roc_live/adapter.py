"""Every name the live ROC takes from the loop, supervisor and HMI layers, imported in one place.

The live ROC reuses the demo's closed loop as it is (the HMI closed loop,
the demo scenario loader and the factories of its selector, alert and
operator) and the ROC view's frame writer for ``--record``. When those
modules move, only the imports below change.
"""
from __future__ import annotations

# the loop layer (the HMI closed loop, the demo scenario sections and their factories, the log)
from hil.loop import (CSV_RENAME, MODE_CODES, ORDER_CODES, ClosedLoopError, DemoSetup, HmiClosedLoop,
                      SelectorConfig, check_decision_in_run, load_demo, make_alert, make_operator, make_selector,
                      summarize)
# the shipped example files (a scenario name or a path)
from hil.examples import input_file, resolve
# the supervisor and HMI layers
from hil.supervisor import Order, Supervisor
from hil.hmi import Arbiter, GateStatus, JoystickSample, Mode, NullInput
# the views layer this package is part of (the after-the-run ROC frames and plots of --record)
from hil.views import roc_view

__all__ = ["CSV_RENAME", "MODE_CODES", "ORDER_CODES", "DemoSetup", "HmiClosedLoop", "SelectorConfig",
           "check_decision_in_run", "load_demo", "make_alert", "make_operator", "make_selector", "ClosedLoopError",
           "summarize", "input_file", "resolve", "Order", "Supervisor", "Arbiter", "GateStatus", "JoystickSample",
           "Mode", "NullInput", "roc_view"]
