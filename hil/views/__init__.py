"""The views layer: what people look at, drawn from a run.

- :mod:`hil.views.plots`: PNG plots of a closed-loop log (track, speeds,
  thrusters, wrench) and the shared figure helpers;
- :mod:`hil.views.roc_view`: the ROC view of the HMI loop (camera frames with
  the numbered overlay and the mode banner, map, HMI plots);
- :mod:`hil.views.handback`: the hand-back transients of the override-timing study.
- :mod:`hil.views.roc_live`: the live ROC page (``semantic-lookout roc``):
  the HMI loop paced to wall time, served to browsers, taken over from them.

Views read the loop's results (:mod:`hil.loop`, :mod:`hil.supervisor`; the
live ROC also runs the loop and feeds it the page's inputs through
:mod:`hil.hmi`); they never run a study and never import the CLI.
"""
