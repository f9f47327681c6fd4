"""``semantic-lookout cosim``: a scenario as an FMI co-simulation (fmpy or libcosim)."""
from __future__ import annotations

import sys
from pathlib import Path

from hil.cli import UsageError
from hil.examples import input_file


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "cosim", help="run a scenario as an FMU co-simulation (fmpy master, libcosim or Ecos)",
        description="Builds Supervisor.fmu, MotionControl.fmu and the plant FMU for SCENARIO, "
                    "wires them (supervisor -> control <-> vessel) and runs them on our fixed-step fmpy master or on "
                    "libcosim (OSP). Writes OUT/log.csv and OUT/summary.json in the layout of "
                    "'simulate', OUT/system.yaml (the system description it ran), OUT/fmus/ and, for "
                    "libcosim, OUT/osp/OspSystemStructure.xml with the FMUs.")
    p.add_argument("scenario", type=input_file("scenario"), metavar="SCENARIO",
                   help="scenario YAML (as for simulate), or a system description (a file with "
                        "'components:', see docs/cosim.md) to run as it is")
    p.add_argument("--engine", choices=("fmpy", "libcosim", "ecos"), default="fmpy",
                   help="co-simulation engine (default fmpy: our Gauss-Seidel master; libcosim (OSP) and ecos "
                        "(ecospy) couple as jacobi)")
    p.add_argument("--fmu-kind", choices=("native", "python", "core"), default="native",
                   help="native: Vessel.fmu and MotionControl.fmu (C, no Python inside; default); python: "
                        "VesselPython.fmu and MotionControlPython.fmu (pythonfmu); "
                        "'core' runs the same system on the plain Python cores, without FMUs (fmpy engine "
                        "only; with --algorithm jacobi it is the plain loop with libcosim's coupling delay)")
    p.add_argument("--algorithm", choices=("gauss-seidel", "jacobi"), default=None,
                   help="fmpy master coupling (default gauss-seidel: no added delay; jacobi couples "
                        "as libcosim does, one macro step of command delay)")
    p.add_argument("--realtime", type=float, default=None, metavar="FACTOR",
                   help="pace the fmpy run to FACTOR x real time (1 = real time)")
    p.add_argument("--no-supervisor", action="store_true",
                   help="two blocks only (MotionControl keeps the scenario's order); default: three blocks "
                        "with Supervisor.fmu")
    p.add_argument("--out", required=True, type=Path, help="output folder")
    p.set_defaults(func=_run)


def _run(args) -> int:
    from vessel_model.config import load_yaml
    from vessel_model.files import check_output_dir

    check_output_dir(args.out)

    if "components" in load_yaml(args.scenario):
        return _run_system(args)
    return _run_scenario(args)


def _run_system(args) -> int:
    """Run a system description file; writes OUT/observer.csv and OUT/system.yaml."""
    import json

    from hil.fmi.cosim.blocks import CosimError
    from hil.fmi.cosim.master import CsvObserver, Master
    from hil.fmi.cosim.osp import (
        libcosim_available,
        libcosim_unavailable_reason,
        run_libcosim,
    )
    from hil.fmi.cosim.system import load_system

    system = load_system(args.scenario)
    if args.algorithm is not None:
        import dataclasses
        system = dataclasses.replace(system, algorithm=args.algorithm)
    from vessel_model.files import begin_output_dir, mark_incomplete

    out = begin_output_dir(args.out, command="cosim")
    obs = CsvObserver(out / "observer.csv")
    if args.engine in ("libcosim", "ecos"):
        if args.engine == "libcosim" and not libcosim_available():
            raise UsageError(f"--engine libcosim: {libcosim_unavailable_reason()}")
        from hil.fmi.cosim.ecos import ecos_available, run_ecos

        if args.engine == "ecos" and not ecos_available():
            raise UsageError("--engine ecos: ecospy (with the tbb package's libtbb.so.12) does not load here; "
                             "pip install 'semantic-lookout[ecos]'")
        try:
            res = run_libcosim(system, out / "osp", [obs]) if args.engine == "libcosim" else run_ecos(system, [obs])
        except CosimError as exc:
            mark_incomplete(f"run stopped early: {exc}")
            print(f"semantic-lookout cosim: error: {exc}", file=sys.stderr)
            return 1
        info = {"engine": args.engine, "steps": res["steps"], "wall_time_s": res["wall_s"]}
    else:
        try:
            master = Master(system, realtime_factor=args.realtime)
        except CosimError as exc:  # the description does not fit the FMUs: bad input
            raise UsageError(str(exc)) from None
        try:
            res = master.run([obs], progress=True)
        except CosimError as exc:
            mark_incomplete(f"run stopped early: {exc}")
            print(f"semantic-lookout cosim: error: {exc} (partial log: {obs.written_path})", file=sys.stderr)
            return 1
        info = {"engine": "fmpy", "algorithm": system.algorithm, "steps": res.steps,
                "wall_time_s": res.wall_s, "order": res.order}
    system.write(out / "system.yaml")
    (out / "status.json").write_text(json.dumps(dict(info, complete=True, log="observer.csv"), indent=1))
    print(f"{system.name}: {info['engine']}, {info['steps']} steps -> {out / 'observer.csv'}")
    return 0


def _run_scenario(args) -> int:
    from hil.fmi.cosim.run import check_options, cosim_scenario
    from hil.fmi.cosim.scenario import check_scenario, load_cosim_scenario
    from hil.fmi.fmu import BuildError
    from vessel_model.files import begin_output_dir, mark_incomplete

    scenario = load_cosim_scenario(args.scenario)
    algorithm = check_options(args.engine, args.fmu_kind, args.algorithm, args.realtime)
    # what the chosen FMU kind cannot run is refused before the output folder or an FMU is written
    check_scenario(scenario, args.fmu_kind)
    out = begin_output_dir(args.out, command="cosim")
    try:
        summary = cosim_scenario(scenario, args.scenario, out, engine=args.engine, fmu_kind=args.fmu_kind,
                                 algorithm=algorithm, supervisor=not args.no_supervisor, realtime=args.realtime,
                                 progress=True)
    except BuildError as exc:
        print(f"semantic-lookout cosim: error: {exc}", file=sys.stderr)
        return 1
    if not summary["complete"]:
        mark_incomplete(f"run stopped early: {summary.get('error')}")
        print(f"semantic-lookout cosim: error: {summary.get('error')} (partial log kept, summary complete=false)",
              file=sys.stderr)
        return 1
    rtf = summary.get("real_time_factor")
    print(f"{scenario.name}: {args.engine} ({algorithm}), {summary['steps']} steps, "
          f"{float('nan') if rtf is None else rtf:.1f}x real time -> {out}")
    return 0
