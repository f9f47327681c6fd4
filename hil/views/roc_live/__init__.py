"""The live ROC: watch and take over the running vessel from a browser (``semantic-lookout roc``).

Modules, each importing only what is below it in this list:

- :mod:`.adapter`: every name taken from the loop, supervisor and HMI layers
  (one place to change when they move);
- :mod:`.protocol`: the websocket messages, their checks, the rate limit;
- :mod:`.session`: the demo's HMI closed loop paced to wall time in a
  thread, the web joystick, the hand-raised alert, alarms, state snapshots;
- :mod:`.camera`: the live camera (render, world-frozen candidate overlay, JPEG);
- :mod:`.recorder`: ``--record`` (the demo's outputs plus inputs and frames);
- :mod:`.replay`: ``--replay`` (a recorded run or a demo folder, by time);
- :mod:`.hub`: the viewers, the helm, fan-out that drops frames, not steps;
- :mod:`.server`: the Starlette application and the uvicorn server.

The command's options and wiring are :mod:`hil.cli.commands.roc`. The page
is ``static/`` (built from ``frontend/roc`` with OpenBridge web components;
see docs/roc.md). This file imports nothing, so that the command's options
(:mod:`.protocol` only) cost nothing at ``semantic-lookout --help``.
"""
