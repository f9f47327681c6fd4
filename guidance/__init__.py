"""World-fixed paths, LOS path following, DP station keeping, navigation and tuning.

Public API
----------
- :class:`Path`: immutable world polyline with per-leg speeds.
- :class:`LOSGuidance`: lookahead-based LOS with waypoint switching.
- :class:`HeadingController`, :class:`SurgeSpeedController`,
  :class:`DPController` (+ :class:`LoopDesign`, :class:`ReferenceDesign`,
  :class:`DPDesign`): controllers with gains from the vessel parameters.
- :class:`MotionMode`, :class:`MotionController`, :class:`MotionDesign`: the
  block between navigation and allocation.
- :mod:`guidance.navigation`: simulated GNSS/compass and the Kalman filter.
- :mod:`guidance.tuning`: linear models, margins and step responses (python-control).
"""
from .controllers import (DPController, DPDesign, HeadingController, LoopDesign, ReferenceDesign,
                          ReferenceModel3, SurgeSpeedController, linear_damping, natural_frequency,
                          pid_gains, wrench_capacity)
from .los import LOSGuidance
from .motion import MotionController, MotionDesign, MotionMode
from .path import DEFAULT_ACCEPTANCE_RADIUS_M, DEFAULT_LOOKAHEAD_M, Path

__all__ = ["Path", "DEFAULT_ACCEPTANCE_RADIUS_M", "DEFAULT_LOOKAHEAD_M", "LOSGuidance",
           "HeadingController", "SurgeSpeedController", "DPController", "DPDesign", "LoopDesign",
           "ReferenceDesign", "ReferenceModel3", "linear_damping", "natural_frequency", "pid_gains",
           "wrench_capacity", "MotionController", "MotionDesign", "MotionMode"]
