"""``semantic-lookout campaign``: run a scenario over many cases on Dask (see docs/campaign.md)."""
from __future__ import annotations

import sys
from pathlib import Path

from hil.cli import UsageError
from hil.examples import input_file

HELP = "run a scenario across many cases (grid/random/sobol/lhs) on a Dask LocalCluster or cluster"


def register(subparsers) -> None:
    p = subparsers.add_parser(
        "campaign", help=HELP,
        description=(
            "Turn one scenario into a study: CAMPAIGN.yaml names a base scenario, a runner (simulate, demo, "
            "cosim, override-timing), the keys to vary (dotted paths) and how to sample them (grid, random, "
            "sobol, lhs). Every case runs on a Dask LocalCluster (default: one process per CPU), on a running "
            "Dask scheduler (--scheduler) or in this process (--workers 1). Writes DIR/cases.csv, "
            "DIR/cases/<case_id>/{scenario.yaml,summary.json[,log.csv]}, DIR/campaign.json, DIR/report.md and "
            "DIR/plots/. A rerun resumes: finished cases are not run again. See docs/campaign.md."))
    p.add_argument("campaign", type=input_file("campaign"), metavar="CAMPAIGN",
                   help="campaign file, or the name of a shipped one (dp_current_sweep, ...; "
                        "'semantic-lookout examples --kind campaign' lists them)")
    p.add_argument("--out", required=True, type=Path, metavar="DIR", help="output folder")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="worker processes of the local cluster (default: the CPU count); 1 runs the cases in "
                        "this process without Dask (debugging, profiling), same outputs")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="a running Dask scheduler, e.g. tcp://10.0.0.5:8786 (workers started with "
                        "'dask worker ADDRESS' where semantic-lookout is installed)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--resume", dest="fresh", action="store_false",
                   help="keep every finished case in DIR and run the rest (default)")
    g.add_argument("--fresh", dest="fresh", action="store_true", help="remove DIR's campaign outputs, rerun all")
    p.add_argument("--keep-logs", action="store_true", help="keep each case's log.csv (and other run files)")
    p.add_argument("--no-report", action="store_true", help="skip report.md and the plots")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--dashboard", action="store_true",
                   help="serve Dask's dashboard from the local cluster and print its address (needs bokeh: "
                        "pip install 'semantic-lookout[dashboard]'; costs about 15 %% of the throughput on 2 "
                        "cores); a --scheduler serves its own")
    p.set_defaults(func=run, fresh=False)


def run(args) -> int:
    from hil.studies.campaign import CampaignError, load_campaign, run_campaign
    from vessel_model.files import begin_output_dir, check_output_dir, mark_incomplete

    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers: expected an integer >= 1, got {args.workers}")
    if args.scheduler is not None and args.workers is not None:
        raise UsageError("--workers: only for the local cluster; with --scheduler the cluster has its own workers")
    check_output_dir(args.out)
    spec = load_campaign(args.campaign)
    try:
        res = run_campaign(spec, args.out, workers=args.workers, scheduler=args.scheduler, fresh=args.fresh,
                           keep_logs=args.keep_logs, progress=not args.quiet, report=not args.no_report,
                           dashboard=args.dashboard,
                           on_start=lambda out: begin_output_dir(out, command="campaign"))
    except CampaignError as exc:
        raise UsageError(str(exc)) from None
    if res.status != "complete":
        mark_incomplete(f"{res.counts['incomplete']} of {len(res.rows)} cases not finished; rerun to finish them")
    c = res.counts
    print(f"campaign {spec.name}: {res.status}: {c['ok']} ok, {c['failed']} failed, {c['incomplete']} incomplete "
          f"({res.ran} run now, {len(res.rows) - res.ran - c['incomplete']} from before) -> {args.out / 'cases.csv'}"
          + ("" if args.no_report or not (c["ok"] + c["failed"]) else f", {args.out / 'report.md'}"), file=sys.stderr)
    return 0 if res.status == "complete" else 1
