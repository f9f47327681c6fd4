"""Closed-loop truth of the fallback: what the chosen maneuver does with the vessel's dynamics.

- :mod:`hil.fallback.execute`: run one frozen choice through the project's
  full closed loop (plant, sensors, navigation, LOS/DP, allocation, the
  supervisor's orders) from a moving start, and measure its relief;
- :mod:`hil.supervisor.predict`: the reduced track model fitted to that closed
  loop, handed to :func:`lookout.candidates.generate_candidates` as the
  predicted track of the dynamics-aware candidates (``lookout`` never
  imports ``hil``);
- :mod:`hil.fallback.closed_loop_eval`: ``evaluate --closed-loop``;
- :mod:`hil.supervisor.selectors`: ``oracle-safe``, a ground-truth selector that
  does not trade the near term (30 s) for the far (60 s);
- :mod:`hil.fallback.study`: the fire-geometry study (a campaign runner).

docs/fallback.md describes all of it with the measured figures.
"""
from hil.fallback.execute import (
    FallbackRun,
    closed_loop_relief,
    relief_from_track,
    run_fallback,
)

__all__ = ["FallbackRun", "closed_loop_relief", "relief_from_track", "run_fallback"]
