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
    p.add_argument("--retry-failed", action="store_true",
                   help="also run the failed and timed-out cases of an earlier run again (cases with an "
                        "environment failure always are)")
    p.add_argument("--case-timeout", type=float, default=None, metavar="S",
                   help="wall-time limit of one case in seconds; over it the case is 'timeout' (default: none, "
                        "600 for the demo runner and 1800 for cosim, whose selectors may call out; 0: no limit)")
    p.add_argument("--max-failed-share", type=float, default=None, metavar="F",
                   help="exit 1 when more than this share of the cases failed or timed out (default 0.5; "
                        "all failed always exits 1)")
    p.add_argument("--keep-logs", action="store_true", help="keep each case's log.csv (and other run files)")
    p.add_argument("--no-report", action="store_true", help="skip report.md and the plots")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--dashboard", action="store_true",
                   help="serve Dask's dashboard from the local cluster and print its address (needs bokeh: "
                        "pip install 'semantic-lookout[dashboard]'; costs about 15 %% of the throughput on 2 "
                        "cores); a --scheduler serves its own")
    p.set_defaults(func=run, fresh=False)


def run(args) -> int:
    # the option checks first, with the light limits module: a refused option costs no import of the stack
    from hil.studies.campaign_limits import FAILED_SHARE_LIMIT, CampaignError, check_scheduler_address, max_workers

    if args.workers is not None and args.workers < 1:
        raise UsageError(f"--workers: expected an integer >= 1, got {args.workers}")
    if args.workers is not None and args.workers > max_workers():
        raise UsageError(f"--workers {args.workers}: at most {max_workers()} worker processes on this machine "
                         "(4 per CPU, at most 64); for more, start a Dask cluster and use --scheduler")
    if args.scheduler is not None and args.workers is not None:
        raise UsageError("--workers: only for the local cluster; with --scheduler the cluster has its own workers")
    if args.scheduler is not None:
        try:
            check_scheduler_address(args.scheduler)
        except CampaignError as exc:
            raise UsageError(str(exc)) from None
    if args.case_timeout is not None and not (args.case_timeout == 0 or 0.1 <= args.case_timeout < 1e7):
        raise UsageError(f"--case-timeout: expected seconds in [0.1, 1e7) (0: no limit), got {args.case_timeout:g}")
    share = FAILED_SHARE_LIMIT if args.max_failed_share is None else args.max_failed_share
    if not 0.0 <= share <= 1.0:
        raise UsageError(f"--max-failed-share: expected a share in [0, 1], got {share:g}")
    from hil.studies.campaign import load_campaign, run_campaign
    from vessel_model.files import begin_output_dir, check_output_dir, mark_incomplete

    check_output_dir(args.out)
    spec = load_campaign(args.campaign)
    try:
        res = run_campaign(spec, args.out, workers=args.workers, scheduler=args.scheduler, fresh=args.fresh,
                           keep_logs=args.keep_logs, progress=not args.quiet, report=not args.no_report,
                           dashboard=args.dashboard, retry_failed=args.retry_failed, case_timeout=args.case_timeout,
                           on_start=lambda out: begin_output_dir(out, command="campaign"))
    except CampaignError as exc:
        raise UsageError(str(exc)) from None
    c = res.counts
    if res.status != "complete":
        mark_incomplete(f"{c['incomplete'] + c['environment']} of {len(res.rows)} cases not finished "
                        f"({c['environment']} by an environment failure); rerun to finish them")
    info = res.info
    ex = "" if info.get("executions") is None else (
        f"; {info['executions']} executions, {info.get('reruns') or 0} reruns after lost workers, "
        f"{info.get('recomputed') or 0} recomputed")
    extra = "".join(f", {c[s]} {s}" for s in ("timeout", "environment") if c[s])
    print(f"campaign {spec.name}: {res.status}: {c['ok']} ok, {c['failed']} failed{extra}, {c['incomplete']} "
          f"incomplete ({res.ran} run now, {info.get('resumed', 0)} from before{ex}) -> {args.out / 'cases.csv'}"
          + ("" if args.no_report or not (c["ok"] + c["failed"]) else f", {args.out / 'report.md'}"), file=sys.stderr)
    if c["environment"]:
        print(f"campaign {spec.name}: {c['environment']} cases had an environment failure (their worker misses a "
              "file or cannot import the runner; see cases.csv): fix the workers and rerun, those cases run again",
              file=sys.stderr)
    if res.status != "complete":
        return 1
    if res.too_many_failed(share):
        print(f"campaign {spec.name}: {res.failed_share:.0%} of the cases failed or timed out (more than "
              f"{share:.0%}, or all): exit 1; --retry-failed reruns them", file=sys.stderr)
        return 1
    return 0
