"""The supervisor layer: alert -> perception -> one decision -> frozen fallback order.

- :mod:`hil.supervisor.core`: :class:`Supervisor` (a pure core with
  ``step(t, dt, inputs) -> outputs``), its orders and configuration;
- :mod:`hil.supervisor.predict`: the reduced track model fitted to the
  closed loop, the predicted tracks of dynamics-aware candidates;
- :mod:`hil.supervisor.selectors`: ``oracle-safe``, a ground-truth selector
  on predicted standoff.

It decides what the *autonomy* commands; the operator's share is the
arbiter's (:mod:`hil.hmi`), the layer below, which is all it imports of ``hil``.
"""
from hil.supervisor.core import (
                                 FLAT_OUTPUTS,
                                 ORDER_CODE,
                                 Order,
                                 Perception,
                                 Supervisor,
                                 SupervisorConfig,
                                 fallback_path,
                                 flat_outputs,
                                 replaces,
)
from hil.supervisor.predict import TrackPredictor
from hil.supervisor.selectors import SafetyFirstOracle

__all__ = ["Order", "SupervisorConfig", "Perception", "Supervisor", "fallback_path", "flat_outputs", "FLAT_OUTPUTS",
           "ORDER_CODE", "replaces", "TrackPredictor", "SafetyFirstOracle"]
