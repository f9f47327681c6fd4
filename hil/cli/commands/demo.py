"""``semantic-lookout demo``: the closed alert -> fallback -> override run (what ``make demo`` runs)."""
from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path

from hil.cli import UsageError
from hil.cli.vlm_options import add_request_option, request_options
from hil.examples import input_file

HELP = "run the closed alert -> fallback -> override demo in a synthetic harbour (offline by default)"


#: The shipped demo scenario (``scenarios/demo_harbour.yaml``), used from any folder.
DEFAULT_SCENARIO = "demo_harbour"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "demo", help=HELP,
        description=(
            "LOS transit at 2 kn in a synthetic harbour; at a scripted time an anomaly alert; the supervisor "
            "renders the camera, generates candidates, lets the selector choose once (a VLM with --vlm-url and "
            "--model, else the named offline selector, default 'oracle'), freezes the choice in the world, holds "
            "station for the decision latency and follows it at 1 kn; the operator takes over, docks and "
            "releases; autonomy phases back in. Writes log.csv, events.json, summary.json, plots and ROC frames "
            "(PNG + GIF) to --out."))
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--scenario", type=input_file("scenario"), default=DEFAULT_SCENARIO, metavar="SCENARIO",
                   help=f"demo scenario file, or the name of a shipped one (default {DEFAULT_SCENARIO}, "
                        "scenarios/demo_harbour.yaml; demo_harbour_monitor raises the alert by the anomaly monitor)")
    p.add_argument("--selector", default=None, metavar="NAME",
                   help="offline selector: oracle (default), keep-station, keep-course, keep-starboard, forward, "
                        "clearance")
    p.add_argument("--vlm-url", default=None, metavar="URL",
                   help="OpenAI-compatible chat-completions base URL; selects the VLM selector")
    p.add_argument("--model", default=None, help="model name for --vlm-url")
    p.add_argument("--votes", type=int, default=1, help="FB-n votes of the VLM selector (default 1)")
    add_request_option(p)
    p.add_argument("--decision-latency", dest="latency", default=None, metavar="S|measured",
                   help="decision latency in simulated time [s], or 'measured' (default: the scenario's; "
                        "'measured' with --vlm-url; --latency: deprecated spelling)")
    p.add_argument("--no-plots", action="store_true",
                   help="write no figure: no map.png, hmi_wrenches.png, thrusters.png, ROC frames or GIF "
                        "(--no-frames: deprecated spelling)")
    p.set_defaults(func=run)


def run(args) -> int:
    from hil.loop import SelectorConfig, load_demo
    from hil.studies.demo import run_demo
    from vessel_model.files import begin_output_dir, check_output_dir

    check_output_dir(args.out)
    path = args.scenario
    setup = load_demo(path)
    sel = setup.selector
    options = request_options(args)
    if options and (args.selector or not (args.vlm_url or sel.vlm_url)):
        raise UsageError("--request-option is for a model (--vlm-url, --model); the offline selector sends no request")
    if options and not args.vlm_url:
        sel = dataclasses.replace(sel, request_options={**sel.request_options, **options})
    if args.vlm_url:
        if not args.model:
            raise UsageError("--vlm-url needs --model")
        from vessel_model.limits import MAX_VOTES

        if not 1 <= args.votes <= MAX_VOTES:
            raise UsageError(f"--votes: expected an integer 1..{MAX_VOTES}, got {args.votes}")
        try:
            sel = SelectorConfig(name="vlm", vlm_url=args.vlm_url, model=args.model, votes=args.votes,
                                 timeout_s=sel.timeout_s, request_options={**sel.request_options, **options})
        except ValueError as exc:
            raise UsageError(f"--vlm-url/--votes: {exc}") from None
    elif args.model:
        raise UsageError("--model needs --vlm-url")
    elif args.selector:
        sel = offline_selector(args.selector, sel)
    sup = with_decision_latency(setup.supervisor, args.latency, bool(args.vlm_url))
    setup = dataclasses.replace(setup, selector=sel, supervisor=sup)
    from hil.loop import check_decision_in_run

    check_decision_in_run(setup)              # before the output folder is created
    begin_output_dir(args.out, command="demo")
    summary = run_demo(setup, args.out, progress=True, frames=not args.no_plots, plots=not args.no_plots)
    ok = summary["complete"]
    choice = summary.get("choice_id")
    chose = f"chose {choice}" if choice is not None else "made no decision in the run"
    print(f"demo: {'complete' if ok else 'INCOMPLETE'} in {summary['demo_wall_time_s']:.1f} s wall time; "
          f"selector {summary.get('selector')} {chose}; "
          f"events {' -> '.join(summary.get('events', []))}", file=sys.stderr)
    print(f"demo: wrote {args.out}/log.csv, events.json, summary.json"
          + ("" if args.no_plots else ", map.png, hmi_wrenches.png, thrusters.png, roc/*.png, roc.gif"))
    return 0 if ok else 1


def offline_selector(name: str, sel):
    """``--selector NAME``: the scenario's selector section with that offline selector (``demo`` and ``roc``)."""
    from hil.cli import UsageError
    from hil.loop import SelectorConfig
    from lookout.selector import OFFLINE_SELECTORS
    from vessel_model.config import did_you_mean

    if name not in OFFLINE_SELECTORS:
        raise UsageError(f"--selector: unknown offline selector {name!r}{did_you_mean(name, OFFLINE_SELECTORS)}; "
                         f"expected one of {sorted(OFFLINE_SELECTORS)} (or --vlm-url/--model for a VLM)")
    return SelectorConfig(name=name, timeout_s=sel.timeout_s)


def with_decision_latency(sup, latency, vlm: bool):
    """``--decision-latency S|measured`` applied to the supervisor section (``demo`` and ``roc``); a VLM without
    the option runs on its measured latency."""
    from hil.cli import UsageError

    if latency is None:
        return dataclasses.replace(sup, latency_s=None) if vlm else sup
    if latency == "measured":
        return dataclasses.replace(sup, latency_s=None)
    try:
        lat = float(latency)
    except ValueError:
        raise UsageError(f"--decision-latency: expected seconds or 'measured', got {latency!r}") from None
    if not (math.isfinite(lat) and lat >= 0):
        raise UsageError(f"--decision-latency: expected a number >= 0, got {latency!r}")
    return dataclasses.replace(sup, latency_s=lat)
