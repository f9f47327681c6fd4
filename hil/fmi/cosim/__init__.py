"""Fixed-step co-simulation of the project's FMUs (or their plain cores), OSP export, libcosim.

- :mod:`hil.fmi.cosim.system`: system description (components, connections, start values);
- :mod:`hil.fmi.cosim.blocks`: :class:`FmuBlock` (fmpy ``FMU2Slave``) and :class:`CoreBlock`;
- :mod:`hil.fmi.cosim.master`: :class:`Master`, observers (memory, CSV), real-time pacing;
- :mod:`hil.fmi.cosim.osp`: ``OspSystemStructure.xml`` export and the libcosim runner;
- :mod:`hil.fmi.cosim.scenario`: a closed-loop scenario as a co-simulation, with the ``simulate`` log.

See ``docs/cosim.md``.
"""
from hil.fmi.cosim.blocks import CoreBlock, CosimError, FmuBlock
from hil.fmi.cosim.master import CsvObserver, Master, MemoryObserver, RunResult
from hil.fmi.cosim.osp import export_osp, libcosim_available, run_libcosim
from hil.fmi.cosim.system import (
           Component,
           Connection,
           SystemDescription,
           load_system,
           system_from_mapping,
)

__all__ = ["CosimError", "FmuBlock", "CoreBlock", "Master", "MemoryObserver", "CsvObserver", "RunResult",
           "export_osp", "run_libcosim", "libcosim_available", "Component", "Connection",
           "SystemDescription", "load_system", "system_from_mapping"]
