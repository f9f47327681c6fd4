"""The studies layer: runs that answer a question, built on the loop, the FMI units and the views.

- :mod:`hil.studies.demo`: the closed alert -> fallback -> override run;
- :mod:`hil.studies.timing`: override-timing verification and the hand-back;
- :mod:`hil.studies.simulate`: one closed-loop scenario run with its outputs;
- :mod:`hil.studies.campaign`: one scenario over many cases on Dask;
- :mod:`hil.studies.capability`: DP capability (Level 1 and 3).
"""
