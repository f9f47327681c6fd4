"""DP capability analysis (DNV-ST-0111 style): Level 1 tables, Level 3 time-domain search, the polar plot.

- :mod:`allocation.capability`: the Level 1 static solver (a property of
  the thrusters and their limits);
- :mod:`hil.studies.capability.level3`: the Level 3 closed-loop search (gusts, the
  real allocator and DP controller), one direction per task;
- :mod:`hil.studies.capability.report`: ``capability.csv``, ``capability.json`` and
  ``capability.png``.

The command is ``semantic-lookout capability`` (:mod:`hil.cli.commands.capability`);
docs/capability.md explains the method and the milliAmpere1 figures.
"""
