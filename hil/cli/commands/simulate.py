"""``semantic-lookout simulate``: run a closed-loop scenario and write its results.

::

    semantic-lookout simulate SCENARIO.yaml --out DIR [--no-plots] [--quiet] [--engine python|native]
                              [--override FILE ...] [--tuning-metrics]

Writes ``DIR/log.csv`` (one row per control step), ``DIR/summary.json`` and
the PNG plots ``track.png``, ``speeds.png``, ``thrusters.png``,
``wrench.png``. A scenario that cannot be used (unknown key, missing field,
NaN, short legs, non-positive step, ...) gives one error naming the file and
the key, exit status 2, and nothing is written (``DIR`` is not even
created). A run that fails midway keeps what was logged in ``log.csv`` with
``"complete": false`` and the error in ``summary.json`` (exit status 1). Every
file is written under a temporary name and renamed; ``summary.json`` comes
last.

``--override FILE`` merges a nested YAML mapping into the scenario before it
is checked (a tuning study's ``best.yaml``; several are applied in order).
``--engine native`` runs the whole loop in compiled code
(:mod:`hil.fmi.native_loop`; DP and path scenarios, wind included, without a
lost thruster; same log and summary as the Python loop). ``--tuning-metrics``
adds the tuning runner's metrics (p95 errors, power, azimuth travel).
"""
from __future__ import annotations

import json
import sys
from pathlib import Path

from hil.examples import input_file


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "simulate", help="run a closed-loop scenario (LOS transit, DP hold) and write log, summary, plots",
        description=("Run a scenario through plant -> sensors -> Kalman filter -> motion control -> "
                     "thrust allocation at fixed steps, and write DIR/log.csv, DIR/summary.json and PNG "
                     "plots. See docs/simulation.md for the scenario format."))
    p.add_argument("scenario", metavar="SCENARIO", type=input_file("scenario"),
                   help="scenario file, or the name of a shipped one (dp_hold, los_transit; "
                        "'semantic-lookout examples' lists them)")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--quiet", action="store_true", help="no progress bar and no summary on stdout")
    p.add_argument("--engine", choices=("python", "native"), default="python",
                   help="python: the Python loop (default); native: plant, sensors, filter, control and "
                        "allocation in compiled C, one call per run (no lost thruster)")
    p.add_argument("--override", action="append", default=[], metavar="FILE",
                   help="YAML mapping merged into the scenario before it is checked (e.g. a tuning study's "
                        "best.yaml); repeatable")
    p.add_argument("--tuning-metrics", action="store_true",
                   help="add the tuning metrics to summary.json (p95 errors, power, azimuth travel)")
    p.set_defaults(func=run)


def run(args) -> int:
    from hil.loop.scenario import Scenario
    from hil.studies.simulate import check_setup, deep_merge, split_setup
    from hil.studies.tuning.runner import run_scenario
    from vessel_model.config import ConfigError, load_yaml
    from vessel_model.files import begin_output_dir, check_output_dir, mark_incomplete

    out = check_output_dir(args.out)                   # before any work; creates nothing
    data = load_yaml(args.scenario)
    if not isinstance(data, dict):
        raise ConfigError(args.scenario, None, f"expected a mapping at the top level, got {type(data).__name__}")
    for f in args.override:
        over = load_yaml(f)
        if not isinstance(over, dict):
            raise ConfigError(f, None, f"--override: expected a mapping of scenario keys, got {type(over).__name__}")
        data = deep_merge(data, over)
    src = str(args.scenario) if not args.override else f"{args.scenario} (+ {', '.join(map(str, args.override))})"
    data, setup = split_setup(data, src)
    v = data.get("vessel")
    if isinstance(v, str) and not Path(v).is_absolute():     # relative to the scenario file, not the overrides
        data["vessel"] = str(Path(args.scenario).resolve().parent / v)
    scenario = Scenario.from_dict(data, source=src)          # ConfigError -> exit 2, nothing written
    check_setup(setup, scenario, src)
    if args.engine == "native":
        from hil.fmi.native_loop import check_native
        check_native(scenario, setup, src)
    begin_output_dir(out, command="simulate")
    summary = run_scenario(scenario, setup, out, engine=args.engine, plots=not args.no_plots,
                           progress=not args.quiet, extra=args.tuning_metrics)
    if not summary["complete"]:
        mark_incomplete(f"run stopped early: {summary.get('error')}")
        print(f"semantic-lookout simulate: run stopped early: {summary.get('error')}; partial log in "
              f"{out / 'log.csv'} (summary.json says complete: false)", file=sys.stderr)
        return 1
    if not args.quiet:
        print(json.dumps(summary, indent=2))
        written = sorted(f.name for f in out.iterdir()
                         if f.is_file() and not f.name.startswith(".") and f.name != "INCOMPLETE.json")
        print(f"semantic-lookout simulate: {scenario.name} complete, {scenario.duration_s:g} s simulated; "
              f"wrote {out}/{{{','.join(written)}}}", file=sys.stderr)
    return 0
