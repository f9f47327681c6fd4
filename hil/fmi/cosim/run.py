"""A closed-loop scenario run as a co-simulation: option checks, FMU build, run, outputs.

The core of ``semantic-lookout cosim SCENARIO`` and of the campaign's ``cosim`` runner.
"""
from __future__ import annotations

from pathlib import Path

from hil.fmi.cosim.osp import libcosim_available, libcosim_unavailable_reason
from hil.fmi.cosim.scenario import build_scenario_fmus, check_scenario, run_scenario, scenario_system
from hil.loop.log import summarize, write_results
from vessel_model.config import UsageError

__all__ = ["check_options", "cosim_scenario", "write_system"]


def check_options(engine: str, fmu_kind: str, algorithm, realtime) -> str:
    """Check a combination of co-simulation options (UsageError); returns the coupling algorithm."""
    if engine not in ("fmpy", "libcosim", "ecos"):
        raise UsageError(f"engine: expected 'fmpy', 'libcosim' or 'ecos', got {engine!r}")
    if fmu_kind not in ("native", "python", "core"):
        raise UsageError(f"fmu-kind: expected 'native', 'python' or 'core', got {fmu_kind!r}")
    if algorithm not in (None, "gauss-seidel", "jacobi"):
        raise UsageError(f"algorithm: expected 'gauss-seidel' or 'jacobi', got {algorithm!r}")
    if engine == "ecos":
        # deferred: ecospy is the optional [ecos] extra
        from hil.fmi.cosim.ecos import ecos_available

        if not ecos_available():
            raise UsageError("--engine ecos: ecospy (with the tbb package's libtbb.so.12) does not load here; "
                             "pip install 'semantic-lookout[ecos]'")
        if algorithm == "gauss-seidel" or realtime or fmu_kind == "core":
            raise UsageError("--engine ecos: runs FMUs with its fixed-step (jacobi) algorithm, as fast as it can; "
                             "--algorithm gauss-seidel, --realtime and --fmu-kind core are fmpy options")
    if engine == "libcosim" and algorithm == "gauss-seidel":
        raise UsageError("--algorithm gauss-seidel: libcosim's fixedStep algorithm always couples as jacobi")
    if engine == "libcosim" and realtime:
        raise UsageError("--realtime: only with --engine fmpy")
    if realtime is not None and not (0.01 <= realtime <= 1000.0):
        raise UsageError(f"--realtime: expected a factor in [0.01, 1000] (1 = real time), got {realtime}")
    if engine == "libcosim" and not libcosim_available():
        raise UsageError(f"--engine libcosim: {libcosim_unavailable_reason()}")
    if engine == "libcosim" and fmu_kind == "core":
        raise UsageError("--fmu-kind core: libcosim runs FMUs only; use --engine fmpy")
    return algorithm or ("jacobi" if engine in ("libcosim", "ecos") else "gauss-seidel")


def cosim_scenario(scenario, scenario_file, out: Path, *, engine: str = "fmpy", fmu_kind: str = "native",
                   algorithm=None, supervisor: bool = True, realtime=None, progress: bool = True,
                   fmu_dir: Path | None = None) -> dict:
    """Build the FMUs of ``scenario``, run the co-simulation and write ``out/{system.yaml,log.csv,summary.json}``.

    The core of this command (and of campaign cases). ``fmu_dir`` (default ``out/fmus``) receives the FMUs;
    returns the summary (``complete`` False with ``error`` when the run stopped early).

    Raises
    ------
    vessel_model.config.ConfigError
        The scenario asks for what this system or FMU kind cannot run (:func:`check_scenario`),
        raised before any file is written.
    hil.fmi.fmu.BuildError
        An FMU could not be built.
    """
    algorithm = check_options(engine, fmu_kind, algorithm, realtime)
    check_scenario(scenario, fmu_kind)
    out = Path(out)
    fmu_dir = out / "fmus" if fmu_dir is None else Path(fmu_dir)
    core = fmu_kind == "core"
    if not core:
        build_scenario_fmus(scenario, scenario_file, fmu_dir, fmu_kind)
    system = scenario_system(scenario, fmu_dir.resolve(), "native" if core else fmu_kind, algorithm,
                             scenario_file, supervisor=supervisor)
    out.mkdir(parents=True, exist_ok=True)
    write_system(system, out / "system.yaml", fmu_dir)
    if core:
        system = system.with_kind("core")
    log, info = run_scenario(scenario, system, engine, osp_dir=out / "osp", realtime_factor=realtime,
                             progress=progress)
    summary = summarize(log, scenario, scenario.params(), wall_time_s=info["wall_time_s"],
                        complete=info["complete"], error=info["error"],
                        n_thrusters=scenario.params().thrusters.n)
    summary["cosim"] = {
        "engine": engine, "algorithm": algorithm, "fmu_kind": fmu_kind,
        "fmus": [] if core else [c.fmu for c in system.components],
        "macro_step_s": system.step_size,
        "command_delay_steps": 1 if algorithm == "jacobi" else 0,
        "system": "system.yaml",
    }
    write_results(out, log, summary)
    return summary


def write_system(system, path: Path, fmu_dir: Path | None = None) -> None:
    """The system description, with FMU paths relative to the output folder (absolute when elsewhere)."""
    import dataclasses
    import os

    rel = "fmus" if fmu_dir is None else os.path.relpath(Path(fmu_dir).resolve(), path.parent.resolve())
    if rel.startswith(".."):
        rel = str(Path(fmu_dir).resolve())
    rel = dataclasses.replace(system, components=tuple(
        dataclasses.replace(c, fmu=f"{rel}/{c.fmu}") for c in system.components), base_dir=str(path.parent))
    rel.write(path)
