"""The supervisor layer: alert -> perception -> one decision -> frozen fallback order.

- :mod:`hil.supervisor.core`: :class:`Supervisor` (a pure core with
  ``step(t, dt, inputs) -> outputs``), its orders and configuration;
- :mod:`hil.supervisor.predict`: the reduced track model fitted to the
  closed loop, the predicted tracks of dynamics-aware candidates;
- :mod:`hil.supervisor.selectors`: ``oracle-safe``, a ground-truth selector
  on predicted standoff;
- :mod:`hil.supervisor.shield`: the runtime safety shield (the order in force
  checked against the BEV every 0.2 s, stopped before a predicted contact);
- :mod:`hil.supervisor.bev_mode`: ``perception.mode`` (camera | bev), the
  candidates all around the vessel gated on the BEV;
- :mod:`hil.supervisor.guard`: the supervisor's BEV fusion and shield step;
- :mod:`hil.supervisor.orders`: the orders and their flat form.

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
from hil.supervisor.bev_mode import PerceptionConfig, perception_config
from hil.supervisor.predict import TrackPredictor
from hil.supervisor.selectors import SafetyFirstOracle
from hil.supervisor.shield import SafetyShield, ShieldConfig

__all__ = ["Order", "SupervisorConfig", "Perception", "Supervisor", "fallback_path", "flat_outputs", "FLAT_OUTPUTS",
           "ORDER_CODE", "replaces", "TrackPredictor", "SafetyFirstOracle", "SafetyShield", "ShieldConfig",
           "PerceptionConfig", "perception_config"]
