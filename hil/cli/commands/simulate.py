"""``semantic-lookout simulate``: run a closed-loop scenario and write its results.

::

    semantic-lookout simulate SCENARIO.yaml --out DIR [--no-plots] [--quiet]

Writes ``DIR/log.csv`` (one row per control step), ``DIR/summary.json`` and
the PNG plots ``track.png``, ``speeds.png``, ``thrusters.png``,
``wrench.png``. A scenario that cannot be used (unknown key, missing field,
NaN, short legs, non-positive step, ...) gives one error naming the file and
the key, exit status 2, and nothing is written (``DIR`` is not even
created). A run that fails midway keeps what was logged in ``log.csv`` with
``"complete": false`` and the error in ``summary.json`` (exit status 1). Every
file is written under a temporary name and renamed; ``summary.json`` comes
last.
"""
from __future__ import annotations

import json
import sys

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
    p.set_defaults(func=run)


def run(args) -> int:
    from hil.loop.scenario import Scenario
    from hil.studies.simulate import simulate
    from vessel_model.files import begin_output_dir, check_output_dir, mark_incomplete

    out = check_output_dir(args.out)                   # before any work; creates nothing
    scenario = Scenario.from_yaml(args.scenario)      # ConfigError -> exit 2, nothing written
    begin_output_dir(out, command="simulate")
    summary = simulate(scenario, out, plots=not args.no_plots, progress=not args.quiet)
    if not summary["complete"]:
        mark_incomplete(f"run stopped early: {summary.get('error')}")
        print(f"semantic-lookout simulate: run stopped early: {summary.get('error')}; partial log in "
              f"{out / 'log.csv'} (summary.json says complete: false)", file=sys.stderr)
        return 1
    if not args.quiet:
        print(json.dumps(summary, indent=2))
    return 0
