"""The views layer: what people look at, drawn from a run.

- :mod:`hil.views.plots`: PNG plots of a closed-loop log (track, speeds,
  thrusters, wrench) and the shared figure helpers;
- :mod:`hil.views.roc_view`: the ROC view of the HMI loop (camera frames with
  the numbered overlay and the mode banner, map, HMI plots).

Views read the loop's results (:mod:`hil.loop`, :mod:`hil.supervisor`); they
never run a study and never import the CLI.
"""
