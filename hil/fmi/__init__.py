"""The FMI layer: the project's cores as FMI 2.0 co-simulation units, and the hosts that run them.

- :mod:`hil.fmi.fmu`: the FMUs (native C Vessel and MotionControl, pythonfmu
  units over the Python cores, Supervisor), their variable tables and builders;
- :mod:`hil.fmi.cosim`: the fixed-step master over fmpy, OSP export,
  libcosim and Ecos, and a scenario run as a co-simulation.

Adapters only: every FMU wraps a core of the layers below (loop, supervisor,
hmi, vessel_model, guidance, allocation) and never re-implements it.
"""
